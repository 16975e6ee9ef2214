# Broken on purpose (with --hold-orientation goal): the goal has no orientation to hold
format: rrsim-scene/1
name: hold_position_only_goal
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
start: {q: [0, 0, 0, 0, 0]}
