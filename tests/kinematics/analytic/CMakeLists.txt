rrsim_add_test(analytic_tests
  SOURCES
    trig_roots_test.cpp
  LIBS rrsim::kinematics)
