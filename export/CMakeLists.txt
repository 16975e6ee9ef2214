rrsim_add_layer(export
  SOURCES
    src/atomic_file.cpp
    src/urdf_export.cpp
  PUBLIC_DEPENDS rrsim::kinematics)
