# Broken on purpose: a passage through a hole of 1.5 cm radius for a link of 2 cm
format: rrsim-scene/1
name: hole_smaller_than_link
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: w, type: hole, center: [0.25, 0, 0.3], normal: [1, 0, 0], up: [0, 0, 1], thickness: 0.02, size: [1, 1], radius: 0.015}
goal: {position: [0.45, 0.0, 0.3]}
passages:
  - {obstacle: w, link: 3}
