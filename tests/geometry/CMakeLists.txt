rrsim_add_test(geometry_tests
  SOURCES
    obstacles_test.cpp
    segment_distance_test.cpp
    ball_distance_test.cpp
    pillar_distance_test.cpp
    wall_distance_test.cpp
    obstacle_distance_test.cpp
  LIBS rrsim::geometry)

# Mesh surface queries and automatic modeling (issue 6), on the meshes of data/meshes.
rrsim_add_test(mesh_model_tests
  SOURCES
    mesh_surface_test.cpp
    mesh_model_test.cpp
  LIBS rrsim::geometry)

# Repair and orientation of triangle soups (CGAL PMP), as mesh import uses it.
rrsim_add_test(mesh_repair_tests
  SOURCES
    mesh_repair_test.cpp
  LIBS rrsim::geometry)
