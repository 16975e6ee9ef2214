# Broken on purpose: the mesh file does not exist
format: rrsim-scene/1
name: missing_mesh
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: desk, type: mesh, file: meshes/no_such_desk.stl}
goal: {position: [0.3, 0.0, 0.5]}
