# Broken on purpose: no robot
format: rrsim-scene/1
name: missing_robot
obstacles:
  - {name: b, type: ball, center: [0.3, 0.3, 0.3], radius: 0.05}
goal: {position: [0.3, 0.0, 0.5]}
