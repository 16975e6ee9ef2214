# Broken on purpose: a number where a list belongs
format: rrsim-scene/1
name: links_scalar
robot:
  joints: R P P' P R
  links: 0.1
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
