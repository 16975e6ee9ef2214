# Broken on purpose: the second hole of wall w overlaps the first one.
format: rrsim-scene/1
name: overlapping_openings
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
obstacles:
  - name: w
    type: wall
    center: [0.5, 0, 0.3]
    normal: [1, 0, 0]
    thickness: 0.02
    size: [1.0, 1.0]
    openings:
      - {type: hole, at: [0.0, 0.0], radius: 0.1}
      - {type: hole, at: [0.15, 0.0], radius: 0.1}
