rrsim_add_layer(kinematics
  SOURCES
    src/chain.cpp
    src/forward_kinematics.cpp
    src/jacobian.cpp
    src/validity.cpp
    src/analytic/trig_roots.cpp
    src/analytic/joint_geometry.cpp
    src/analytic/obstacle_constraints.cpp
  PUBLIC_DEPENDS rrsim::geometry)
