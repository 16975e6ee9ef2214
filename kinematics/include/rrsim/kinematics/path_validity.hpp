#pragma once
/// @file
/// Validity of a straight joint-space motion (spec sections 1 and 4): every configuration
/// q(t) = qa + t (qb - qa), t in [0, 1], passes the validity test without the goal-pose and
/// passage conditions. The proof is by sampling dense enough that no robot point moves more
/// than `max_move` between two checks, with the bound (as rrcheck uses)
///   |dp| <= sum_i |dq_i| lever_i,   lever_i = l_i + ... + l_n + radius
/// (the farthest any point distal to joint i can be from its axis).

#include "rrsim/kinematics/validity.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// Options of check_motion().
struct MotionOptions {
  double max_move = 1e-3;  ///< metres: the largest motion of any robot point between two checks
  bool meshes = true;      ///< check against the mesh obstacles themselves too (validity.hpp)
  /// metres above the scene's margin that every link keeps from the obstacles along the motion
  /// (proven as the margin is; 0: the margin alone)
  double clearance = 0.0;
};

/// What check_motion() found.
struct MotionCheck {
  bool valid = true;
  double invalid_t = 1.0;     ///< the first sampled t that failed (1 when valid)
  std::string problem{};      ///< that sample's first problem, empty when valid
  double min_clearance = 0.0; ///< smallest obstacle clearance over the samples checked, metres
  double min_clearance_t = 0.0; ///< the t at which it was measured (on segment min_segment of a path)
  double mesh_clearance = 0.0; ///< smallest clearance to the mesh obstacles themselves (+inf when none)
  int samples = 0;
};

/// The problem of a configuration whose least obstacle clearance (metres) is below the scene's
/// margin plus options.clearance, for a report.
std::string clearance_shortfall(const Scene& scene, double clearance, const MotionOptions& options);

/// lever_i of the bound above, one per joint (metres).
std::vector<double> motion_levers(const Chain& chain);

/// Bound on how far any robot point moves from qa to qb, metres.
double motion_bound(const std::vector<double>& levers, const Eigen::Ref<const Eigen::VectorXd>& qa,
                    const Eigen::Ref<const Eigen::VectorXd>& qb);

/// Checks the straight segment qa -> qb (radians) at t = k / N, k = 0..N, N = ceil(bound / max_move),
/// both ends included; stops at the first invalid sample.
MotionCheck check_motion(const Scene& scene, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& qa,
                         const Eigen::Ref<const Eigen::VectorXd>& qb, const MotionOptions& options = {});

}  // namespace rrsim
