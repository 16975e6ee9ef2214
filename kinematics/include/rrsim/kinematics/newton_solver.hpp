#pragma once
/// @file
/// The Newton baseline: damped least squares on the stacked equations
/// (constraint_equations.hpp). Each iteration takes the minimum-norm step
///   dq = -J^T (J J^T + lambda^2 I)^(-1) r,   lambda^2 = damping * |r|^2,
/// so the damping vanishes near the solution (quadratic convergence) and keeps the step
/// bounded near singularities. The redundant joints then serve the secondary rows (the
/// passage links' centring, evaluate_centering()) in the primary rows' null space:
///   A = J_2 (I - J^T (J J^T + lambda^2 I)^(-1) J),  dq += -A^T (A A^T + mu I)^(-1) (c + J_2 dq).
/// The step is scaled so that no joint moves more than max_step, and the result is clamped to
/// the joint limits. All buffers live in the workspace: no allocation per iteration.

#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/solve_result.hpp"

#include <Eigen/Cholesky>

namespace rrsim {

/// Options of the Newton solver.
struct NewtonOptions {
  int max_iterations = 100;
  ConvergenceTolerance tolerance{};
  double damping = 1e-2;   ///< lambda^2 = damping |r|^2
  double max_step = 0.5;   ///< radians per joint per iteration (0.35 took one more iteration on paper14 and on the median generated scene)
  bool record_history = false;
  bool centre_passages = true;  ///< use the redundant joints for the secondary rows
  int extra_iterations = 8;     ///< after the primary rows converge, at most this many for the secondary
};

/// Preallocated buffers for one chain and one set of equations.
struct NewtonWorkspace {
  NewtonWorkspace(const Chain& chain, const ConstraintEquations& equations);

  KinematicsWorkspace kinematics;
  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd jacobian_transpose;  ///< J^T, its columns the rows of J (contiguous for J J^T)
  Eigen::MatrixXd normal_matrix;      ///< J J^T + lambda^2 I, then its Cholesky factor (upper triangle)
  Eigen::VectorXd multipliers;
  Eigen::VectorXd step;
  Eigen::VectorXd centring;           ///< secondary residual, one row per passage
  Eigen::MatrixXd centring_jacobian;
  Eigen::MatrixXd cross;              ///< (J J^T + lambda^2)^-1 J J2^T
  Eigen::MatrixXd projected;          ///< A, the secondary Jacobian in the primary null space
  Eigen::MatrixXd secondary_normal;   ///< A A^T + mu I, then its Cholesky factor
};

/// Largest metric and angular entries of a stacked residual (rows per constraint_equations.hpp).
void residual_norms(const ConstraintEquations& equations, const Eigen::Ref<const Eigen::VectorXd>& r,
                    double& position, double& orientation);

/// Runs damped Newton from q0.
SolveResult solve_newton(const Chain& chain, const ConstraintEquations& equations, NewtonWorkspace& ws,
                         const Eigen::Ref<const Eigen::VectorXd>& q0, const NewtonOptions& options = {});

}  // namespace rrsim
