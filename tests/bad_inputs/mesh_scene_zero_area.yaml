# Broken on purpose: the scene's mesh obstacle has only zero-area triangles
format: rrsim-scene/1
name: mesh_scene_zero_area
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: m, type: mesh, file: meshes/zero_area.stl}
goal: {position: [0.3, 0.0, 0.5]}
start: {q: [0, 0, 0, 0, 0]}
