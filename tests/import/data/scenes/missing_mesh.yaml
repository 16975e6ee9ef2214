# Broken on purpose: the mesh file does not exist next to this scene.
format: rrsim-scene/1
name: missing_mesh
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
obstacles:
  - name: cube
    type: mesh
    file: meshes/box.obj
  - name: lost
    type: mesh
    file: meshes/no_such_mesh.stl
    scale: 0.001
