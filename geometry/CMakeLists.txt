rrsim_add_layer(geometry
  SOURCES
    src/obstacles.cpp
    src/clearance.cpp
  PUBLIC_DEPENDS Eigen3::Eigen)
