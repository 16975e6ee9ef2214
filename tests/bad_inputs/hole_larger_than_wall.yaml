# Broken on purpose: a hole wider than its wall
format: rrsim-scene/1
name: hole_larger_than_wall
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: w, type: hole, center: [0.3, 0, 0.3], normal: [1, 0, 0], up: [0, 0, 1], thickness: 0.05, size: [0.2, 0.2], radius: 0.3}
goal: {position: [0.3, 0.0, 0.5]}
