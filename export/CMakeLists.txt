find_package(assimp 5.2 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
rrsim_add_layer(export
  SOURCES
    src/atomic_file.cpp
    src/check_report.cpp
    src/solutions_json.cpp
    src/path_files.cpp
    src/urdf_export.cpp
    src/scene_writer.cpp
    src/render_image.cpp
    src/render_projection.cpp
    src/render_labels.cpp
    src/render_canvas.cpp
    src/render_sheet_layout.cpp
    src/render_scene.cpp
    src/render_model.cpp
    src/render_convergence.cpp
    src/render_path.cpp
    src/gltf_shapes.cpp
    src/gltf_memory_io.cpp
    src/gltf_export.cpp
  PUBLIC_DEPENDS rrsim::kinematics
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json yaml-cpp ${OpenCV_LIBS} assimp::assimp)
target_include_directories(rrsim_export SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
