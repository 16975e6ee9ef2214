# Broken on purpose: NaN
format: rrsim-scene/1
name: radius_nan
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: .nan
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
