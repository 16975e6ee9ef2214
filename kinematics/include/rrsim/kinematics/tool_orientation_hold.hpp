#pragma once
/// @file
/// Holding the tool's orientation along a planned path (the paper's section IV: while the
/// other joints thread the obstacles, the three wrist joints are free). For every waypoint
/// between the start and the goal, in order, the last three joints are set analytically
/// (analytic::wrist_orientation: the tool frame's rotation depends on the joints' axis
/// directions only) so that the tool has the chosen rotation: of the branches within the joint
/// limits, the one nearest to the previous waypoint's wrist first. A waypoint keeps the change
/// only when the segments to its predecessor (as already decided) and to its successor (as
/// planned) are both proven by certify_motion(), so the path stays valid wherever it is
/// changed, and keep the clearance of the planned segments (or keep_clearance). Where the
/// chosen rotation is refused (a wrist link inside an opening, say), the tool is turned from its
/// planned rotation towards the chosen one as far as the same test allows (bisection on the
/// fraction of the turn, slerp); if not at all, the planned wrist stays. The start and the goal
/// are never changed.

#include "rrsim/kinematics/path_validity.hpp"

#include <vector>

namespace rrsim {

/// Options of hold_tool_orientation().
struct OrientationHoldOptions {
  MotionOptions motion;
  double keep_clearance = 0.002;  ///< metres: a changed waypoint's segments keep this, or the planned ones' clearance when less
  int bisections = 5;             ///< of the partial turn where the chosen rotation is refused (0: none)
};

/// What hold_tool_orientation() did.
struct OrientationHold {
  std::vector<bool> held;  ///< per waypoint: the tool has the chosen rotation there (start and goal: false)
  int held_count = 0;      ///< waypoints changed to the chosen rotation
  int inner_count = 0;     ///< waypoints between the start and the goal
  std::vector<double> deviation;          ///< per waypoint: radians between the tool's rotation and the chosen one
  std::vector<double> planned_deviation;  ///< the same on the path as planned
};

/// Sets the wrist of `waypoints[1 .. size - 2]` to give the tool frame rotation `rotation` (R_WT)
/// wherever the motion stays valid; see the file comment. A robot of fewer than four joints has
/// no free wrist: nothing changes.
OrientationHold hold_tool_orientation(const Scene& scene, std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::Matrix3d& rotation, const OrientationHoldOptions& options = {});

}  // namespace rrsim
