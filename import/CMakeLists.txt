rrsim_add_layer(import
  SOURCES
    src/input_error.cpp
    src/scene_loader.cpp
    src/scene_obstacles.cpp
    src/yaml_fields.cpp
    src/urdf_import.cpp
    src/result_files.cpp
  PUBLIC_DEPENDS rrsim::kinematics
  PRIVATE_DEPENDS yaml-cpp ${urdfdom_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(rrsim_import PRIVATE ${urdfdom_INCLUDE_DIRS})
