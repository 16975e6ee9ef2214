#include "rrsim/kinematics/pose_solver.hpp"

#include "dense_cholesky.hpp"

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

/// Steps below this (radians) turn the joints' cosines and sines by the Taylor series below.
constexpr double kSeriesStep = 0.75;

/// Exact cosines and sines of ws.q.
void set_cos_sin(int n, PoseWorkspace& ws) {
  for (int i = 0; i < n; ++i) {
    ws.cosines[i] = std::cos(ws.q[i]);
    ws.sines[i] = std::sin(ws.q[i]);
  }
}

/// Steps up to this (radians) take the short Taylor series below (to d^8 and d^7: truncation
/// below 6e-18), as most steps near convergence do; larger ones the long one.
constexpr double kShortSeriesStep = 0.05;

/// Moves ws.q by ws.step into the limits and turns the cosines and sines by the step d actually
/// taken: angle addition with cos d and sin d from their Taylor series to d^16 and d^15
/// (truncation below 2e-17 for |d| <= kSeriesStep; about a tenth of the library's time), or to
/// d^8 and d^7 when no joint moves more than kShortSeriesStep, then renormalised so that
/// round-off does not accumulate. Larger steps take the library's.
void advance(const Chain& chain, PoseWorkspace& ws) {
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800,
                   s13 = 1.0 / 6227020800, s15 = -1.0 / 1307674368000;
  constexpr double c2 = -0.5, c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800,
                   c12 = 1.0 / 479001600, c14 = -1.0 / 87178291200, c16 = 1.0 / 20922789888000;
  using Column = Eigen::Array<double, Eigen::Dynamic, 1, 0, 64, 1>;
  const int n = chain.dof();
  auto& d = ws.turn;
  double largest = 0.0;
  for (int i = 0; i < n; ++i) {
    const double before = ws.q[i];
    ws.q[i] = std::clamp(before + ws.step[i], chain.limits[i].lower, chain.limits[i].upper);
    d[i] = ws.q[i] - before;
    largest = std::max(largest, std::abs(d[i]));
  }
  const Column x2 = d * d;
  Column sd(n), cd(n);
  if (largest <= kShortSeriesStep) {
    sd = d * (1.0 + x2 * (s3 + x2 * (s5 + x2 * s7)));
    cd = 1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * c8)));
  } else {
    sd = d * (1.0 + x2 * (s3 + x2 * (s5 + x2 * (s7 + x2 * (s9 + x2 * (s11 + x2 * (s13 + x2 * s15)))))));
    cd = 1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * (c8 + x2 * (c10 + x2 * (c12 + x2 * (c14 + x2 * c16)))))));
  }
  const Column c = ws.cosines * cd - ws.sines * sd;
  const Column s = ws.sines * cd + ws.cosines * sd;
  const Column norm = 1.5 - 0.5 * (c * c + s * s);
  ws.cosines = c * norm;
  ws.sines = s * norm;
  if (largest > kSeriesStep) {
    for (int i = 0; i < n; ++i) {
      if (std::abs(d[i]) <= kSeriesStep) continue;
      ws.cosines[i] = std::cos(ws.q[i]);
      ws.sines[i] = std::sin(ws.q[i]);
    }
  }
}

/// The recursion of forward_kinematics() (the reference, which pose_solver_test compares with)
/// from the joints' cosines and sines, keeping only what the iteration needs: each joint's world
/// axis and origin and the tool frame. The frame's columns x, y, z stay in registers.
void chain_frames(const Chain& chain, PoseWorkspace& ws, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  Eigen::Vector3d x = chain.base.linear().col(0);
  Eigen::Vector3d y = chain.base.linear().col(1);
  Eigen::Vector3d z = chain.base.linear().col(2);
  p = chain.base.translation() + z * chain.lengths[0];
  for (int i = 0; i < chain.dof(); ++i) {
    const double c = ws.cosines[i];
    const double s = ws.sines[i];
    ws.origins.col(i) = p;
    // Rot(e_k, q) with (k, a, b) cyclic sends e_a to c e_a + s e_b and e_b to -s e_a + c e_b.
    switch (chain.axes[i]) {
      case JointAxis::x: {
        ws.axes.col(i) = x;
        const Eigen::Vector3d a = y;
        y = a * c + z * s;
        z = z * c - a * s;
        break;
      }
      case JointAxis::y: {
        ws.axes.col(i) = y;
        const Eigen::Vector3d a = z;
        z = a * c + x * s;
        x = x * c - a * s;
        break;
      }
      case JointAxis::z: {
        ws.axes.col(i) = z;
        const Eigen::Vector3d a = x;
        x = a * c + y * s;
        y = y * c - a * s;
        break;
      }
    }
    p += z * chain.lengths[i + 1];
  }
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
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
  A.setZero();
  Eigen::Matrix3d R;
  Eigen::Vector3d tip;
  set_cos_sin(n, ws);
  for (int iteration = 0;; ++iteration) {
    chain_frames(chain, ws, R, tip);
    e.template head<3>() = goal.position - tip;
    const double position_error = e.template head<3>().norm();
    double angle = 0.0;
    if constexpr (Rows == 6) {
      e.template tail<3>() = weight * rotation_log(*goal.rotation * R.transpose(), angle);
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
    // The tool Jacobian's columns [w x (tip - o); weight w] (jacobian.hpp), stored as the rows
    // of J^T so that each entry of J J^T is one contiguous dot product.
    auto& Jt = ws.jacobian_transpose;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d v = ws.axes.col(i).cross(tip - ws.origins.col(i));
      Jt(i, 0) = v.x();
      Jt(i, 1) = v.y();
      Jt(i, 2) = v.z();
      if constexpr (Rows == 6) {
        Jt(i, 3) = weight * ws.axes(0, i);
        Jt(i, 4) = weight * ws.axes(1, i);
        Jt(i, 5) = weight * ws.axes(2, i);
      }
    }
    for (int r = 0; r < Rows; ++r) {
      for (int c = 0; c <= r; ++c) A(c, r) = Jt.col(r).dot(Jt.col(c));  // the upper triangle (dense_cholesky.hpp)
    }
    A.diagonal().array() += options.damping * error * error + options.bias;
    Vector y = e;
    if (!detail::cholesky_factor(A)) {
      result.status = SolveStatus::singular;
      return;
    }
    detail::cholesky_solve(A, y);
    ws.step.noalias() = Jt.template leftCols<Rows>() * y;
    const double largest = ws.step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) ws.step *= options.max_step / largest;
    advance(chain, ws);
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
    : kinematics(chain),
      jacobian_transpose(chain.dof(), 6),
      axes(3, chain.dof()),
      origins(3, chain.dof()),
      cosines(chain.dof()),
      sines(chain.dof()),
      turn(chain.dof()),
      q(chain.dof()),
      step(chain.dof()) {
  if (chain.dof() > 64) throw std::invalid_argument("PoseWorkspace: the chain has more than 64 joints");
}

SolveResult solve_pose(const Chain& chain, const Goal& goal, const SolverSettings& settings, PoseWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q0, const PoseOptions& options) {
  const int n = chain.dof();
  if (q0.size() != n) {
    throw std::invalid_argument("solve_pose: q0 has " + std::to_string(q0.size()) + " values, chain has " +
                                std::to_string(n) + " joints");
  }
  if (ws.q.size() != n || ws.jacobian_transpose.rows() != n) {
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
