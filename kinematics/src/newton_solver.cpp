#include "rrsim/kinematics/newton_solver.hpp"

#include "dense_cholesky.hpp"

#include <algorithm>
#include <cmath>

namespace rrsim {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::converged: return "converged";
    case SolveStatus::max_iterations: return "max_iterations";
    case SolveStatus::diverged: return "diverged";
    case SolveStatus::singular: return "singular";
  }
  return "unknown";
}

NewtonWorkspace::NewtonWorkspace(const Chain& chain, const ConstraintEquations& equations)
    : kinematics(chain),
      residual(equations.rows()),
      jacobian(equations.rows(), chain.dof()),
      jacobian_transpose(chain.dof(), equations.rows()),
      normal_matrix(equations.rows(), equations.rows()),
      multipliers(equations.rows()),
      step(chain.dof()),
      centring(static_cast<Eigen::Index>(equations.passages.size())),
      centring_jacobian(static_cast<Eigen::Index>(equations.passages.size()), chain.dof()),
      cross(equations.rows(), static_cast<Eigen::Index>(equations.passages.size())),
      projected(static_cast<Eigen::Index>(equations.passages.size()), chain.dof()),
      secondary_normal(static_cast<Eigen::Index>(equations.passages.size()),
                       static_cast<Eigen::Index>(equations.passages.size())) {}

void residual_norms(const ConstraintEquations& equations, const Eigen::Ref<const Eigen::VectorXd>& r,
                    double& position, double& orientation) {
  position = 0.0;
  orientation = 0.0;
  int row = 0;
  if (equations.position) {
    position = r.segment<3>(row).norm();
    row += 3;
  }
  if (equations.orientation) {
    orientation = r.segment<3>(row).norm();
    row += 3;
  }
  for (const PassageEquations& p : equations.passages) {
    // Thick passages put their direction rows last; every other row is in metres.
    const int metric_rows = !p.point_rows                          ? 0
                            : p.model == PassageModel::thick_hole ? 2
                            : p.model == PassageModel::thick_gap  ? 1
                                                                  : p.rows();
    position = std::max(position, r.segment(row, metric_rows).norm());
    if (metric_rows < p.rows()) orientation = std::max(orientation, r.segment(row + metric_rows, p.rows() - metric_rows).norm());
    row += p.rows();
  }
  for (std::size_t c = 0; c < equations.contacts.size(); ++c) position = std::max(position, std::abs(r[row++]));
}

SolveResult solve_newton(const Chain& chain, const ConstraintEquations& equations, NewtonWorkspace& ws,
                         const Eigen::Ref<const Eigen::VectorXd>& q0, const NewtonOptions& options) {
  SolveResult result;
  result.q = q0;
  const int n = chain.dof();
  const bool secondary = options.centre_passages && !equations.passages.empty();
  int extra = 0;
  for (int iteration = 0;; ++iteration) {
    forward_kinematics(chain, ws.kinematics, result.q);
    evaluate_residual(equations, ws.kinematics, ws.residual);
    residual_norms(equations, ws.residual, result.position_residual, result.orientation_residual);
    if (options.record_history) result.history.push_back(std::max(result.position_residual, result.orientation_residual));
    result.iterations = iteration;
    if (!std::isfinite(result.position_residual) || !std::isfinite(result.orientation_residual)) {
      result.status = SolveStatus::diverged;
      return result;
    }
    const bool primary_done = result.position_residual <= options.tolerance.position &&
                              result.orientation_residual <= options.tolerance.orientation;
    if (secondary) evaluate_centering(equations, chain, ws.kinematics, ws.centring, ws.centring_jacobian);
    if (primary_done && (!secondary || ws.centring.cwiseAbs().maxCoeff() <= options.tolerance.position ||
                         extra++ >= options.extra_iterations)) {
      result.status = SolveStatus::converged;
      return result;
    }
    if (iteration == options.max_iterations) {
      result.status = primary_done ? SolveStatus::converged : SolveStatus::max_iterations;
      return result;
    }
    evaluate_jacobian(equations, chain, ws.kinematics, ws.jacobian);
    // The upper triangle of J J^T + lambda^2 I as dot products of J's rows, made contiguous in a
    // transposed copy (the blocked GEMM took 5 times as many instructions here), then factored in
    // place (dense_cholesky.hpp).
    const Eigen::Index m = ws.jacobian.rows();
    ws.jacobian_transpose = ws.jacobian.transpose();
    auto& N = ws.normal_matrix;
    for (Eigen::Index c = 0; c < m; ++c) {
      for (Eigen::Index r = c; r < m; ++r) N(c, r) = ws.jacobian_transpose.col(r).dot(ws.jacobian_transpose.col(c));
    }
    N.diagonal().array() += options.damping * ws.residual.squaredNorm() + 1e-14;
    if (!detail::cholesky_factor(N)) {
      result.status = SolveStatus::singular;
      return result;
    }
    ws.multipliers = ws.residual;
    detail::cholesky_solve(N, ws.multipliers);
    ws.step.noalias() = -ws.jacobian_transpose.lazyProduct(ws.multipliers);
    // Only once the primary rows hold: before, the damped null space is too rough a guide and the
    // secondary steps would slow the primary's quadratic convergence.
    if (secondary && primary_done && ws.centring.cwiseAbs().maxCoeff() > 0.0) {
      // A = J2 - (J2 J^T) (J J^T + lambda^2)^-1 J: the secondary rows seen through the null space,
      // computed as J2 - Y^T J with Y = (J J^T + lambda^2)^-1 (J J2^T), a few columns only.
      ws.cross.noalias() = ws.jacobian.lazyProduct(ws.centring_jacobian.transpose());
      detail::cholesky_solve(N, ws.cross);
      ws.projected = ws.centring_jacobian;
      ws.projected.noalias() -= ws.cross.transpose().lazyProduct(ws.jacobian);
      ws.centring.noalias() += ws.centring_jacobian * ws.step;
      ws.secondary_normal.noalias() = ws.projected.lazyProduct(ws.projected.transpose());
      ws.secondary_normal.diagonal().array() += 1e-6;
      if (detail::cholesky_factor(ws.secondary_normal)) {
        detail::cholesky_solve(ws.secondary_normal, ws.centring);
        ws.step.noalias() -= ws.projected.transpose() * ws.centring;
      }
    }
    const double largest = ws.step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) ws.step *= options.max_step / largest;
    result.q += ws.step;
    for (int i = 0; i < n; ++i) result.q[i] = std::clamp(result.q[i], chain.limits[i].lower, chain.limits[i].upper);
  }
}

}  // namespace rrsim
