rrsim_add_test(geometry_tests
  SOURCES
    obstacles_test.cpp
    clearance_test.cpp
  LIBS rrsim::geometry)
