# Broken on purpose: the goal is 5 m away (with a start, for plan) from a robot of 0.85 m reach
format: rrsim-scene/1
name: unreachable_plan
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [5.0, 0.0, 0.5]}
start: {q: [0, 0, 0, 0, 0]}
