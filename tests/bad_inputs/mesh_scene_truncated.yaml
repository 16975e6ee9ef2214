# Broken on purpose: the scene's mesh obstacle is a binary STL whose header claims 100 million
# triangles in a file of 184 bytes (refused from the header, before anything is allocated)
format: rrsim-scene/1
name: mesh_scene_truncated
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: m, type: mesh, file: meshes/claims_100m_triangles.stl, scale: 0.001}
goal: {position: [0.3, 0.0, 0.5]}
start: {q: [0, 0, 0, 0, 0]}
