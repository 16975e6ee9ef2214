#pragma once
/// @file
/// The semi-analytic method (the paper's section III): every block of a SweepPlan is
/// solved in closed form by its own joints with the others fixed (analytic/), and the
/// blocks are swept base to tip until every residual is below tolerance. The sweep is a
/// fixed-point map q -> G(q); Anderson mixing over the last few sweeps accelerates its
/// linear convergence. The first sweep may be told which branch each block takes (to
/// enumerate all solutions); later sweeps take the branch nearest the current angles.

#include "rrsim/kinematics/newton_solver.hpp"
#include "rrsim/kinematics/sweep_plan.hpp"

#include <vector>

namespace rrsim {

/// Options of the sweeps.
struct SweepOptions {
  int max_sweeps = 200;
  ConvergenceTolerance tolerance;
  int anderson_depth = 4;  ///< 0: plain sweeps, as in the paper
  bool record_history = false;
  /// Branch index per block for the first sweep (empty or -1: the nearest branch).
  std::vector<int> first_branches;
};

/// Preallocated buffers of the sweeps.
struct SweepWorkspace {
  SweepWorkspace(const Chain& chain, const ConstraintEquations& equations, int anderson_depth = 4);

  KinematicsWorkspace kinematics;
  Eigen::VectorXd residual;
  Eigen::VectorXd swept;
  Eigen::MatrixXd delta_g, delta_f;  ///< Anderson history: differences of G(q) and of G(q) - q
  Eigen::VectorXd last_g, last_f, step, gamma;
  Eigen::MatrixXd normal;
};

/// What one sweep did: how many blocks found no branch, and the first of them.
struct SweepReport {
  int blocks_without_branch = 0;
  int first_failed_block = -1;
};

/// One sweep in place: each block in order, FK before each. `branches` (may be empty)
/// forces a branch index per block; otherwise the branch with the smallest largest increment.
SweepReport sweep_once(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan,
                       KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, const std::vector<int>& branches);

/// Number of branches block `b` offers at q (for enumerating all solutions).
int branch_count(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan, std::size_t b,
                 KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Sweeps from q0 until converged. The result's history holds the max residual per sweep.
SolveResult solve_semi_analytic(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan,
                                SweepWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q0,
                                const SweepOptions& options = {});

}  // namespace rrsim
