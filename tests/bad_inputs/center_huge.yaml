# Broken on purpose: a coordinate of 1e300 m
format: rrsim-scene/1
name: center_huge
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [1e300, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
