# Broken on purpose: a tab in the indentation
format: rrsim-scene/1
name: tab_indent
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
	radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
