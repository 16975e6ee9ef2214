rrsim_add_test(kinematics_tests
  SOURCES
    chain_test.cpp
    forward_kinematics_test.cpp
    jacobian_test.cpp
  LIBS rrsim::kinematics)
rrsim_add_test(validity_tests
  SOURCES
    validity_test.cpp
  LIBS rrsim::import)
rrsim_add_test(solver_tests
  SOURCES
    constraint_equations_test.cpp
    newton_solver_test.cpp
    ik_solver_test.cpp
  LIBS rrsim::import)
add_subdirectory(analytic)
rrsim_add_test(scene_generator_tests
  SOURCES
    scene_generator_test.cpp
  LIBS rrsim::import rrsim::export)
rrsim_add_test(path_tests
  SOURCES
    path_test.cpp
  LIBS rrsim::import rrsim::export)
rrsim_add_test(path_blending_tests
  SOURCES
    path_blending_test.cpp
  LIBS rrsim::kinematics)
rrsim_add_test(middle_configurations_tests
  SOURCES
    middle_configurations_test.cpp
  LIBS rrsim::import)
rrsim_add_test(generated_rrcheck_tests
  SOURCES
    generated_rrcheck_test.cpp
  LIBS rrsim::import rrsim::export)
rrsim_add_test(pose_solver_tests
  SOURCES
    pose_solver_test.cpp
  LIBS rrsim::import)
rrsim_add_test(tool_orientation_hold_tests
  SOURCES
    tool_orientation_hold_test.cpp
  LIBS rrsim::import)
rrsim_add_test(feed_check_tests
  SOURCES
    feed_check_test.cpp
  LIBS rrsim::import)
