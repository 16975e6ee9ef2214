#include "goal_repair.hpp"

#include "least_motion.hpp"

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/newton_solver.hpp"
#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rrsim::detail {
namespace {

constexpr double kNear = 0.01;         // rows for what is nearer than this to its target, metres
constexpr double kMaxPointMove = 0.01; // metres of robot motion per step at most (motion_bound())
constexpr double kAcross = 0.002;      // a passage's link ends this far on either side of its mid-plane

/// The inequality rows of one step: rows * dq >= lower.
struct FaultRows {
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> lower;
  double worst = 0.0;  // the largest fault: how far a row's value is short of its target

  void add(const Eigen::RowVectorXd& row, double short_by) {
    rows.push_back(row);
    lower.push_back(short_by);
    worst = std::max(worst, short_by);
  }
};

/// The rows at ws (filled by FK): obstacles and link pairs near or below `target`, and each
/// passage's link ends on their sides of the wall.
FaultRows fault_rows(const Scene& scene, const KinematicsWorkspace& ws, double target) {
  const Chain& chain = scene.robot;
  Eigen::MatrixXd jacobian(6, chain.dof());
  FaultRows out;
  for (const ClearanceRow& row : clearance_rows(scene, ws, target + kNear)) out.add(row.rate, target - row.clearance);
  for (const Passage& passage : scene.passages) {
    const auto* wall = std::get_if<Wall>(&scene.obstacles[passage.obstacle].shape);
    if (wall == nullptr) continue;
    const Vec3 base = ws.points[0];
    const double base_side = (base - wall->center).dot(wall->normal) < 0.0 ? -1.0 : 1.0;
    const Vec3 toward_base = base_side * wall->normal;
    const Vec3 a = ws.points[static_cast<std::size_t>(passage.link)];
    const Vec3 b = ws.points[static_cast<std::size_t>(passage.link) + 1];
    // Heights on the base's side of the mid-plane: the proximal end's should be at least kAcross,
    // the distal end's at most -kAcross.
    const double height_a = (a - wall->center).dot(toward_base), height_b = (b - wall->center).dot(toward_base);
    if (passage.link > 0) out.add(rate_along(chain, ws, passage.link, a, toward_base, jacobian), kAcross - height_a);
    out.add(rate_along(chain, ws, passage.link, b, -toward_base, jacobian), kAcross + height_b);
  }
  return out;
}

}  // namespace

std::optional<GoalRepair> repair_on_goal(const Scene& scene, const ConstraintEquations& pose,
                                         const Eigen::VectorXd& q_in, int max_steps) {
  if (pose.rows() == 0) return std::nullopt;  // no goal to keep
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  const double target = std::max(scene.solver.margin, 0.0) + 0.25 * chain.radius;
  const std::vector<double> levers = motion_levers(chain);
  KinematicsWorkspace ws(chain);
  // At the configuration in ws: the fault rows, the pose rows and error, and the merit (the
  // largest fault, or the pose error where that is larger).
  struct State {
    FaultRows faults;
    Eigen::VectorXd error;
    Eigen::MatrixXd J;
    double merit = 0.0;
  };
  const auto evaluate = [&]() {
    State state{fault_rows(scene, ws, target), Eigen::VectorXd(pose.rows()), Eigen::MatrixXd(pose.rows(), n), 0.0};
    evaluate_residual(pose, ws, state.error);
    evaluate_jacobian(pose, chain, ws, state.J);
    state.merit = std::max(state.faults.worst, state.error.lpNorm<Eigen::Infinity>());
    return state;
  };
  // Once valid, Newton on the pose alone takes its error from the tolerance down to the solver's
  // (1e-9), as its other answers have it, where that stays valid.
  const auto polish = [&](const Eigen::VectorXd& v, int steps) {
    NewtonWorkspace newton(chain, pose);
    NewtonOptions options;
    options.max_iterations = 10;
    const SolveResult polished = solve_newton(chain, pose, newton, v, options);
    if (!check_configuration(scene, ws, polished.q).valid) return GoalRepair{v, steps};
    return GoalRepair{polished.q, steps + polished.iterations};
  };
  Eigen::VectorXd q = q_in;
  int step = 0;
  for (; step < max_steps; ++step) {
    if (check_configuration(scene, ws, q).valid) return polish(q, step);  // leaves ws at q
    const State now = evaluate();
    // dq = correction + null * z: the correction cancels the pose error (least norm), the null
    // space keeps the pose; z is the least motion in it that meets the fault rows.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(now.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd correction = -svd.solve(now.error);
    const Eigen::MatrixXd null = svd.matrixV().rightCols(n - svd.rank());
    Eigen::VectorXd dq = correction;
    if (!now.faults.rows.empty() && null.cols() > 0) {
      Eigen::MatrixXd rows(static_cast<Eigen::Index>(now.faults.rows.size()), n);
      Eigen::VectorXd lower(rows.rows());
      for (std::size_t r = 0; r < now.faults.rows.size(); ++r) {
        rows.row(static_cast<Eigen::Index>(r)) = now.faults.rows[r];
        lower[static_cast<Eigen::Index>(r)] = now.faults.lower[r];
      }
      lower -= rows * correction;
      Eigen::VectorXd z;
      least_motion_meeting(rows * null, lower, z);  // where not all can be met, as near as it gets
      dq += null * z;
    }
    const double reach = motion_bound(levers, Eigen::VectorXd::Zero(n), dq);
    if (!std::isfinite(reach) || reach == 0.0) return std::nullopt;
    if (reach > kMaxPointMove) dq *= kMaxPointMove / reach;
    bool improved = false;
    for (int halving = 0; halving < 4 && !improved; ++halving, dq *= 0.5) {
      Eigen::VectorXd trial = q + dq;
      for (int i = 0; i < n; ++i) {
        const JointLimit& limit = chain.limits[static_cast<std::size_t>(i)];
        trial[i] = std::clamp(trial[i], limit.lower, limit.upper);
      }
      forward_kinematics(chain, ws, trial);
      if (evaluate().merit < now.merit - 1e-9) {
        q = trial;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return check_configuration(scene, ws, q).valid ? std::optional<GoalRepair>(polish(q, step)) : std::nullopt;
}

}  // namespace rrsim::detail
