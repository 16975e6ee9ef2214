rrsim_add_test(analytic_tests
  SOURCES
    trig_roots_test.cpp
    obstacle_constraints_test.cpp
    position_orientation_test.cpp
  LIBS rrsim::kinematics)
