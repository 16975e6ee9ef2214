find_package(CGAL 5.5 REQUIRED)
rrsim_add_layer(geometry
  SOURCES
    src/number_text.cpp
    src/obstacles.cpp
    src/segment_distance.cpp
    src/ball_distance.cpp
    src/pillar_distance.cpp
    src/wall_distance.cpp
    src/obstacle_distance.cpp
    src/mesh_repair.cpp
    src/mesh_surface.cpp
    src/mesh_components.cpp
    src/mesh_boxes.cpp
    src/mesh_fit.cpp
    src/mesh_slab.cpp
    src/mesh_split.cpp
    src/mesh_pairs.cpp
    src/mesh_measure.cpp
    src/mesh_model.cpp
  PUBLIC_DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS CGAL::CGAL)
# CGAL's optimal bounding box needs its Eigen support (Eigen is already a dependency).
set_property(SOURCE src/mesh_boxes.cpp APPEND PROPERTY COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
