rrsim_add_test(export_tests
  SOURCES
    atomic_file_test.cpp
  LIBS rrsim::export)

find_package(OpenCV REQUIRED COMPONENTS core videoio)
rrsim_add_test(export_render_tests
  SOURCES
    render_labels_test.cpp
    render_scene_test.cpp
    render_model_test.cpp
    render_path_test.cpp
  LIBS rrsim::export rrsim::import ${OpenCV_LIBS})

find_package(assimp 5.2 REQUIRED)
rrsim_add_test(gltf_export_tests
  SOURCES
    gltf_export_test.cpp
  LIBS rrsim::export rrsim::import assimp::assimp)
