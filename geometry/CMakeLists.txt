find_package(CGAL 5.5 REQUIRED)
rrsim_add_layer(geometry
  SOURCES
    src/obstacles.cpp
    src/segment_distance.cpp
    src/ball_distance.cpp
    src/pillar_distance.cpp
    src/wall_distance.cpp
    src/obstacle_distance.cpp
    src/mesh_repair.cpp
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS CGAL::CGAL)
