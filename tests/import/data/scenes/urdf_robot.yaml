# A robot read from a URDF file next to this scene, with its link radius overridden.
format: rrsim-scene/1
name: urdf_robot
robot:
  urdf: robots/arm3.urdf
  radius: 0.03
start: {q: [0, 80, -170]}
