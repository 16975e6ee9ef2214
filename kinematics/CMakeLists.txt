rrsim_add_layer(kinematics
  SOURCES
    src/chain.cpp
    src/forward_kinematics.cpp
    src/jacobian.cpp
    src/validity.cpp
    src/constraint_equations.cpp
    src/newton_solver.cpp
    src/backbone.cpp
    src/sweep_plan.cpp
    src/semi_analytic_solver.cpp
    src/ik_solver.cpp
    src/analytic/trig_roots.cpp
    src/analytic/joint_geometry.cpp
    src/analytic/obstacle_constraints.cpp
    src/analytic/position_orientation.cpp
    src/scene_generator.cpp
  PUBLIC_DEPENDS rrsim::geometry)
