find_package(assimp 5.2 REQUIRED)
rrsim_add_layer(import
  SOURCES
    src/input_error.cpp
    src/scene_loader.cpp
    src/scene_obstacles.cpp
    src/yaml_fields.cpp
    src/urdf_import.cpp
    src/result_files.cpp
    src/mesh_import.cpp
    src/mesh_file_limits.cpp
    src/mesh_file_model.cpp
    src/scene_meshes.cpp
  PUBLIC_DEPENDS rrsim::kinematics
  PRIVATE_DEPENDS yaml-cpp ${urdfdom_LIBRARIES} nlohmann_json::nlohmann_json assimp::assimp)
target_include_directories(rrsim_import PRIVATE ${urdfdom_INCLUDE_DIRS})
