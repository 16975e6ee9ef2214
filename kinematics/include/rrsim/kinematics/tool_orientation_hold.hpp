#pragma once
/// @file
/// Holding the tool's orientation along a planned path (the paper's section IV: while the
/// other joints thread the obstacles, the three wrist joints are free). For every waypoint
/// between the start and the goal the last three joints are set analytically
/// (analytic::wrist_orientation: the tool frame's rotation depends on the joints' axis
/// directions only) so that the tool has the chosen rotation: one branch along the whole path,
/// each waypoint's setting within the joint limits the nearest to its neighbour's, followed from
/// the end that has the rotation (the goal, for `--hold-orientation goal`), so that the held
/// wrist moves no more between waypoints than the arm makes it. A waypoint at fraction f has its
/// wrist joints the fraction f of the way from their planned setting (0) to the held one (1), and
/// is taken only where that turns the tool no further from the chosen rotation than planned.
///
/// The wrist ramps into and out of the held rotation: over a segment a wrist joint turns at most
/// max_wrist_turn_per_metre per metre the wrist moves (the first wrist joint's position, which
/// only the arm moves, so that the length is the same before and after), or as much as planned
/// where the plan turns it faster; f changes over a segment by at most what that leaves beyond
/// the larger of the planned and the held turn, over the turn from planned to held. Every changed
/// segment is proven by certify_motion() and keeps the clearance of the planned segment (or
/// keep_clearance when that is less), so the path stays valid wherever it is changed.
///
/// One mechanism decides it: a pass sets the waypoints in order, each at the largest fraction
/// its cap and the slope from its predecessor allow, lower (bisection) where its segment from
/// the predecessor fails the proof, the clearance or the wrist's limit. A waypoint that falls
/// short lowers its cap (or its predecessor's, where nothing near the predecessor passes); the
/// caps are then limited backwards (at most the next one plus the slope), so the next pass ramps
/// down before it; passes repeat until none falls short (after `passes`, a waypoint that still
/// does keeps its planned wrist, which ends it: the planned segments always pass). The start and
/// the goal are never changed.

#include "rrsim/kinematics/path_validity.hpp"

#include <vector>

namespace rrsim {

/// Options of hold_tool_orientation().
struct OrientationHoldOptions {
  MotionOptions motion;
  double keep_clearance = 0.002;  ///< metres: a changed waypoint's segments keep this, or the planned ones' clearance when less
  int bisections = 5;             ///< of the fraction where the one aimed at is refused (0: none)
  /// radians a wrist joint may turn over a segment per metre the wrist moves (0: no limit)
  double max_wrist_turn_per_metre = 20.0;
  int passes = 8;  ///< before a waypoint still short of its fraction keeps its planned wrist
};

/// What hold_tool_orientation() did.
struct OrientationHold {
  std::vector<bool> held;  ///< per waypoint: the tool has the chosen rotation there (start and goal: false)
  int held_count = 0;      ///< waypoints changed to the chosen rotation
  int inner_count = 0;     ///< waypoints between the start and the goal
  std::vector<double> deviation;          ///< per waypoint: radians between the tool's rotation and the chosen one
  std::vector<double> planned_deviation;  ///< the same on the path as planned
  /// per waypoint: how far its wrist joints went from their planned setting (0) to the held one
  /// (1: held; the start and the goal: 1 where they have the chosen rotation, else 0)
  std::vector<double> fraction;
  double wrist_step = 0.0;          ///< radians: the largest turn of a wrist joint over one segment
  double planned_wrist_step = 0.0;  ///< the same on the path as planned
  double wrist_rate = 0.0;          ///< radians per metre the wrist moves: the largest over the segments where it moves
  double planned_wrist_rate = 0.0;  ///< the same on the path as planned
  int passes = 0;                   ///< passes until no waypoint fell short
};

/// Sets the wrist of `waypoints[1 .. size - 2]` to give the tool frame rotation `rotation` (R_WT)
/// wherever the motion stays valid; see the file comment. A robot of fewer than four joints has
/// no free wrist: nothing changes.
OrientationHold hold_tool_orientation(const Scene& scene, std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::Matrix3d& rotation, const OrientationHoldOptions& options = {});

}  // namespace rrsim
