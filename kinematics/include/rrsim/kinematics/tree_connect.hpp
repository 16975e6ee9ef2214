#pragma once
/// @file
/// A joint-space connection between two valid configurations by two random trees grown towards
/// each other (RRT-Connect, Kuffner and LaValle 2000), each edge a straight joint-space motion
/// proven by certify_motion() (motion_certificate.hpp). It is the planner's fallback where the
/// straight connection to the start, pushed off the obstacles, runs into a local minimum (a link
/// held against a pillar or a wall face it must go around).
///
/// Samples are uniform in the box of the two ends, widened by `spread` on every joint and cut to
/// the joint limits. A share `prefix_share` of them draw only the joints from the base up to Jk,
/// k log-uniform in 1..n (J1 alone as likely as J2..J3, as J4..J7, ...), and take the joints
/// beyond from one random point of the straight line between the two ends: a link held against an
/// obstacle near the base goes around it by the few joints before it, while the arm beyond keeps a
/// shape between its two ends (long-arm seed 173, a pillar across L3: the uniform samples alone
/// find no connection in 20000 checks from any of 5 seeds; with them, 4 of the 5 find one).
/// Each tree in turn extends its nearest node (Euclidean in joint space) towards
/// the sample by at most `max_move` metres of robot motion (motion_bound()), then the other tree
/// extends towards that new node until it reaches it or is blocked. Found: the tree path, then
/// shortcut by proven segments (path_shortcut.hpp).

#include "rrsim/kinematics/deadline.hpp"
#include "rrsim/kinematics/path_validity.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rrsim {

/// Options of tree_connect().
struct TreeConnectOptions {
  int max_checks = 20000;    ///< segment proofs it may spend (the shortcuts included)
  double spread = 1.5;       ///< radians the sampling box reaches beyond the two ends on each joint
  double max_move = 0.4;     ///< metres of robot motion per tree edge
  double prefix_share = 0.8; ///< of the samples that draw only the joints up to a random one (above)
  std::uint64_t seed = 1;    ///< of the samples
  MotionOptions motion;      ///< of certify_motion()
  Deadline deadline;         ///< checked before every segment proof
};

/// What tree_connect() found.
struct TreeConnectResult {
  bool found = false;
  bool expired = false;                    ///< the deadline stopped it
  std::vector<Eigen::VectorXd> waypoints;  ///< qa first, qb last (when found)
  int checks = 0;                          ///< segment proofs spent
  std::string failure;                     ///< when not found: why, and the last problem met
};

/// Connects qa to qb (both valid) by proven straight segments, as above.
TreeConnectResult tree_connect(const Scene& scene, KinematicsWorkspace& ws, const Eigen::VectorXd& qa,
                               const Eigen::VectorXd& qb, const TreeConnectOptions& options = {});

}  // namespace rrsim
