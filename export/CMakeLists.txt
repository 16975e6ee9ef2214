rrsim_add_layer(export
  SOURCES
    src/atomic_file.cpp
    src/check_report.cpp
    src/solutions_json.cpp
    src/urdf_export.cpp
    src/scene_writer.cpp
  PUBLIC_DEPENDS rrsim::kinematics
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json yaml-cpp)
