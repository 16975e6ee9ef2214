#pragma once
/// @file
/// OMPL as a peer of rrsim's path planners (issue 4): RRTConnect or PRM in joint space, with
/// rrsim's own validity test as OMPL's state checker. OMPL's types stay in ompl_peer.cpp.
///
/// - Space: R^n, bounds = the chain's joint limits, Euclidean distance.
/// - State validity: check_configuration(scene, ws, q, {.require_goal = false,
///   .require_passages = false}), the condition every configuration of a path must meet.
/// - Motion check: OMPL's DiscreteMotionValidator samples a segment every
///   fraction * maxExtent of joint-space (L2) distance, maxExtent = |upper - lower|_2 (the
///   space's diagonal). Any robot point moves at most sum_i |dq_i| lever_i <= |dq|_2 |lever|_2
///   (path_validity.hpp's bound, then Cauchy-Schwarz), so the largest motion of a joint-space
///   step as long as the diagonal is maxExtent |lever|_2, and
///     fraction = max_move / (maxExtent |lever|_2)
///   keeps every robot point within max_move (1 mm) between two checks in every direction.
/// - Every path OMPL returns is checked again, segment by segment, with rrsim's check_motion()
///   (1 mm); a path it rejects is a false success, counted as a failure.

#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace rrsim::bench {

/// Which OMPL planner runs.
enum class OmplPlanner { rrt_connect, prm };

/// "RRTConnect" or "PRM".
const char* to_string(OmplPlanner planner);

/// Options of plan_with_ompl().
struct OmplOptions {
  OmplPlanner planner = OmplPlanner::rrt_connect;
  double seconds = 10.0;     ///< wall-time limit of OMPL's solve()
  std::uint32_t seed = 1;    ///< ompl::RNG::setSeed (0 is replaced by 1, as OMPL does)
  double max_move = 1e-3;    ///< metres a robot point may move between two motion checks
};

/// One OMPL run and the independent check of its path.
struct OmplRun {
  bool solved = false;          ///< OMPL reported an exact solution within the time limit
  bool verified = false;        ///< every segment of that path passes check_motion()
  double seconds = 0.0;         ///< wall time of solve() (setup included)
  double resolution = 0.0;      ///< the motion-check fraction set in OMPL
  std::vector<Eigen::VectorXd> path;  ///< radians, start first, goal last (as OMPL returned it)
  std::string problem;          ///< why verification failed, empty otherwise
  /// A success: solved and verified.
  bool success() const { return solved && verified; }
  /// OMPL claimed a path that rrsim's motion check rejects.
  bool false_success() const { return solved && !verified; }
};

/// The motion-check fraction of the file comment for the scene's chain and max_move.
double ompl_resolution(const Chain& chain, double max_move);

/// Plans from `start` to `goal` (radians, both valid) with OMPL, then verifies the path.
/// Throws std::invalid_argument when the sizes do not match the chain.
OmplRun plan_with_ompl(const Scene& scene, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                       const OmplOptions& options);

}  // namespace rrsim::bench
