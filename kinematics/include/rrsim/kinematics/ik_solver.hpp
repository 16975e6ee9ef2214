#pragma once
/// @file
/// Inverse kinematics under obstacle restraint, from a scene: the analytic initial value
/// (backbone.hpp), the joint assignment (sweep_plan.hpp), the iteration (semi-analytic
/// sweeps, Newton, or both), and the one validity test for every candidate.
///
/// A candidate that converges but touches an obstacle or itself is converged again with that
/// contact as a one-sided equation (up to four rounds). When no candidate is valid, the next
/// initial value is tried: the start itself, then the backbone bulged the other ways; then all
/// of them again with thick passages relaxed to the thin model (the link's line through the
/// opening's centre, for openings with play). When none converges, the candidate nearest to
/// converging is converged on the goal pose alone (passage rows dropped: through the centres they
/// can overconstrain a robot with no redundancy to spare) and kept when it is valid. With `all`, every combination of the blocks'
/// first branches is converged, the valid ones kept, duplicates removed (1e-3 rad in every
/// joint) and sorted by clearance, largest first.

#include "rrsim/kinematics/deadline.hpp"
#include "rrsim/kinematics/semi_analytic_solver.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// Which iteration runs from the analytic initial value.
enum class IkMethod {
  automatic,  ///< Newton from the analytic initial value; two sweeps first to pick branches (--all) or when it fails
  semi,       ///< the paper's pure sweeps until converged
  newton,     ///< Newton alone (damped least squares) from the same initial value
};

/// Name as the command spells it: "auto", "semi", "newton".
const char* to_string(IkMethod method);

/// Options of solve_ik().
struct IkOptions {
  IkMethod method = IkMethod::automatic;
  bool all = false;             ///< enumerate all branch combinations
  int max_candidates = 64;      ///< with `all`, at most this many combinations
  ConvergenceTolerance tolerance{};
  int max_iterations = 200;
  bool record_history = false;  ///< keep the residual per iteration of the first candidate
  Deadline deadline{};          ///< checked before each candidate; on expiry the solve stops (IkResult::expired)
};

/// One valid solution.
struct IkSolution {
  Eigen::VectorXd q;
  ValidityReport report;
  std::string branch;  ///< the first-sweep branch of each block, e.g. "position 2, orientation 1"
  int iterations = 0;
};

/// Everything solve_ik() found.
struct IkResult {
  std::vector<IkSolution> solutions;  ///< valid, distinct, sorted by clearance (largest first)
  std::string plan;                   ///< which joints synthesise which constraint
  std::string passages;               ///< the passages chosen automatically, when the scene has none
  std::string method;                 ///< "semi-analytic", "newton", "semi-analytic+newton", "pose-newton"
  int iterations = 0;                 ///< of the first candidate
  int candidates = 0;                 ///< candidates converged and tested
  double solve_us = 0.0;              ///< wall time of the solve alone
  std::vector<double> history;        ///< residual per iteration of the first candidate (when recorded)
  std::string failure;                ///< when no solution: which constraint and the best residual
  bool expired = false;               ///< the deadline passed: stopped early, `failure` says where
  Eigen::VectorXd initial;            ///< the analytic initial value
};

/// Solves the scene's goal and passages from its start (zeros when it has none). Without
/// declared passages, those of choose_passages() (passage_choice.hpp) are used and reported.
/// Without obstacles, meshes or passages (method auto, not `all`), the pose-only solver
/// (pose_solver.hpp) is tried first; the path above runs only when it finds no valid solution.
IkResult solve_ik(const Scene& scene, const IkOptions& options = {});

}  // namespace rrsim
