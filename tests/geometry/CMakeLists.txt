rrsim_add_test(geometry_tests
  SOURCES
    obstacles_test.cpp
    segment_distance_test.cpp
    ball_distance_test.cpp
    pillar_distance_test.cpp
    wall_distance_test.cpp
    obstacle_distance_test.cpp
  LIBS rrsim::geometry)
