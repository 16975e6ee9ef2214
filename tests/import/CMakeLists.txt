rrsim_add_test(scene_loader_tests
  SOURCES
    scene_loader_test.cpp
  LIBS rrsim::import)
rrsim_add_test(urdf_tests
  SOURCES
    urdf_import_test.cpp
    urdf_roundtrip_test.cpp
  LIBS rrsim::import rrsim::export)
rrsim_add_test(mesh_import_tests
  SOURCES
    mesh_import_test.cpp
  LIBS rrsim::import)
add_executable(rrsim_mesh_probe mesh_probe.cpp)
target_link_libraries(rrsim_mesh_probe PRIVATE rrsim::import rrsim_warnings)
rrsim_add_test(scene_meshes_tests
  SOURCES
    scene_meshes_test.cpp
  LIBS rrsim::import)
