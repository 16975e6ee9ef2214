#include "rrsim/kinematics/pose_solver.hpp"

#include "rrsim/kinematics/jacobian.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rrsim {
namespace {

/// log of a rotation matrix as a rotation vector (angle times unit axis); `angle` in [0, pi].
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& M, double& angle) {
  const Eigen::Vector3d s(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));  // 2 sin(angle) axis
  const double sine = 0.5 * s.norm();
  const double cosine = 0.5 * (M.trace() - 1.0);
  angle = std::atan2(sine, cosine);
  if (cosine > -0.9) return (sine > 1e-12 ? 0.5 * angle / sine : 0.5) * s;
  // Near pi the skew part vanishes: the axis from the symmetric part, (1 - cos) a a^T.
  const Eigen::Matrix3d B = 0.5 * (M + M.transpose()) - cosine * Eigen::Matrix3d::Identity();
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Eigen::Vector3d axis = B.col(k) / std::sqrt(std::max(B(k, k) * (1.0 - cosine), 1e-300));
  if (axis.dot(s) < 0.0) axis = -axis;
  return angle * axis;
}

/// 2^-53-resolution uniform numbers from splitmix64: cheap to seed, deterministic.
double next_unit(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void clamp_to_limits(const Chain& chain, Eigen::VectorXd& q) {
  for (int i = 0; i < chain.dof(); ++i) q[i] = std::clamp(q[i], chain.limits[i].lower, chain.limits[i].upper);
}

/// The iteration on `Rows` rows (3: position only, 6: pose); fills `result` but its q.
template <int Rows>
void iterate(const Chain& chain, const Goal& goal, const SolverSettings& settings, PoseWorkspace& ws,
             const PoseOptions& options, SolveResult& result) {
  using Square = Eigen::Matrix<double, Rows, Rows>;
  using Vector = Eigen::Matrix<double, Rows, 1>;
  const int n = chain.dof();
  const double weight = settings.orientation_tolerance > 0.0 ? settings.position_tolerance / settings.orientation_tolerance : 1.0;
  const double position_target = options.accuracy * settings.position_tolerance;
  const double angle_target = options.accuracy * settings.orientation_tolerance;
  double reference = std::numeric_limits<double>::infinity();  // error at the last halving
  int reference_iteration = 0;
  Vector e;
  Square A;
  for (int iteration = 0;; ++iteration) {
    forward_kinematics(chain, ws.kinematics, ws.q);
    const Eigen::Isometry3d& tool = ws.kinematics.tool;
    e.template head<3>() = goal.position - tool.translation();
    const double position_error = e.template head<3>().norm();
    double angle = 0.0;
    if constexpr (Rows == 6) {
      e.template tail<3>() = weight * rotation_log(*goal.rotation * tool.linear().transpose(), angle);
    }
    result.iterations = iteration;
    result.position_residual = position_error;
    result.orientation_residual = angle;
    if (position_error <= position_target && angle <= angle_target) {
      result.status = SolveStatus::converged;
      return;
    }
    const double error = e.norm();
    if (error < 0.5 * reference) {
      reference = error;
      reference_iteration = iteration;
    } else if (iteration - reference_iteration >= options.stall_iterations) {
      result.status = SolveStatus::diverged;
      return;
    }
    if (iteration >= options.max_iterations) {
      result.status = SolveStatus::max_iterations;
      return;
    }
    tool_jacobian(chain, ws.kinematics, ws.jacobian);
    if constexpr (Rows == 6) ws.jacobian.template bottomRows<3>() *= weight;
    // J J^T as a sum of fixed-size outer products of the columns.
    A.setZero();
    for (int i = 0; i < n; ++i) {
      const Vector c = ws.jacobian.col(i).template head<Rows>();
      A.noalias() += c * c.transpose();
    }
    A.diagonal().array() += options.damping * error * error + options.bias;
    const Eigen::LLT<Square, Eigen::Lower> factor(A);
    if (factor.info() != Eigen::Success) {
      result.status = SolveStatus::singular;
      return;
    }
    const Vector y = factor.solve(e);
    ws.step.noalias() = ws.jacobian.template topRows<Rows>().transpose() * y;
    const double largest = ws.step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) ws.step *= options.max_step / largest;
    ws.q += ws.step;
    clamp_to_limits(chain, ws.q);
  }
}

std::string format_errors(double position, double angle) {
  std::ostringstream out;
  out.precision(3);
  out << position << " m, " << angle << " rad";
  return out.str();
}

}  // namespace

PoseWorkspace::PoseWorkspace(const Chain& chain)
    : kinematics(chain), jacobian(6, chain.dof()), q(chain.dof()), step(chain.dof()) {
  if (chain.dof() > 64) throw std::invalid_argument("PoseWorkspace: the chain has more than 64 joints");
}

SolveResult solve_pose(const Chain& chain, const Goal& goal, const SolverSettings& settings, PoseWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q0, const PoseOptions& options) {
  const int n = chain.dof();
  if (q0.size() != n) {
    throw std::invalid_argument("solve_pose: q0 has " + std::to_string(q0.size()) + " values, chain has " +
                                std::to_string(n) + " joints");
  }
  if (ws.q.size() != n || ws.jacobian.cols() != n) {
    throw std::invalid_argument("solve_pose: workspace was sized for " + std::to_string(ws.q.size()) +
                                " joints, chain has " + std::to_string(n));
  }
  SolveResult result;
  ws.q = q0;
  clamp_to_limits(chain, ws.q);
  if (goal.rotation) {
    iterate<6>(chain, goal, settings, ws, options, result);
  } else {
    iterate<3>(chain, goal, settings, ws, options, result);
  }
  result.q = ws.q;
  return result;
}

bool pose_only(const Scene& scene) {
  return scene.goal && scene.obstacles.empty() && scene.meshes.empty() && scene.passages.empty();
}

PoseSolution solve_pose_scene(const Scene& scene, PoseWorkspace& ws, const PoseOptions& options) {
  PoseSolution out;
  if (!scene.goal) {
    out.failure = "the scene has no goal";
    return out;
  }
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  Eigen::VectorXd q0 = scene.start ? *scene.start : Eigen::VectorXd::Zero(n);
  std::uint64_t state = options.seed;
  double best_position = std::numeric_limits<double>::infinity();
  double best_angle = best_position;
  std::string invalid;
  for (int start = 0; start <= options.restarts; ++start) {
    if (start > 0) {
      for (int i = 0; i < n; ++i) {
        q0[i] = chain.limits[i].lower + next_unit(state) * (chain.limits[i].upper - chain.limits[i].lower);
      }
    }
    SolveResult r = solve_pose(chain, *scene.goal, scene.solver, ws, q0, options);
    ++out.starts;
    out.iterations += r.iterations;
    out.q = std::move(r.q);
    if (r.status != SolveStatus::converged) {
      if (r.position_residual + r.orientation_residual < best_position + best_angle) {
        best_position = r.position_residual;
        best_angle = r.orientation_residual;
      }
      continue;
    }
    out.report = check_configuration(scene, ws.kinematics, out.q);
    if (out.report.valid) {
      out.solved = true;
      return out;
    }
    if (invalid.empty()) invalid = out.report.problems.front();
  }
  out.failure = "the goal pose could not be met from " + std::to_string(out.starts) + " starts (pose-only solver)";
  if (!invalid.empty()) out.failure += "; converged, but not valid: " + invalid;
  if (best_position < std::numeric_limits<double>::infinity()) {
    out.failure += "; best error " + format_errors(best_position, best_angle);
  }
  return out;
}

}  // namespace rrsim
