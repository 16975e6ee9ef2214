#include "rrsim/kinematics/newton_solver.hpp"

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
      normal_matrix(equations.rows(), equations.rows()),
      multipliers(equations.rows()),
      step(chain.dof()),
      factor(equations.rows()) {}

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
    const int metric_rows = p.model == PassageModel::thick_hole ? 2 : (p.model == PassageModel::thick_gap ? 1 : p.rows());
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
    if (result.position_residual <= options.tolerance.position &&
        result.orientation_residual <= options.tolerance.orientation) {
      result.status = SolveStatus::converged;
      return result;
    }
    if (iteration == options.max_iterations) {
      result.status = SolveStatus::max_iterations;
      return result;
    }
    evaluate_jacobian(equations, chain, ws.kinematics, ws.jacobian);
    ws.normal_matrix.noalias() = ws.jacobian * ws.jacobian.transpose();
    ws.normal_matrix.diagonal().array() += options.damping * ws.residual.squaredNorm() + 1e-14;
    ws.factor.compute(ws.normal_matrix);
    if (ws.factor.info() != Eigen::Success) {
      result.status = SolveStatus::singular;
      return result;
    }
    ws.multipliers = ws.factor.solve(ws.residual);
    ws.step.noalias() = -ws.jacobian.transpose() * ws.multipliers;
    const double largest = ws.step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) ws.step *= options.max_step / largest;
    result.q += ws.step;
    for (int i = 0; i < n; ++i) result.q[i] = std::clamp(result.q[i], chain.limits[i].lower, chain.limits[i].upper);
  }
}

}  // namespace rrsim
