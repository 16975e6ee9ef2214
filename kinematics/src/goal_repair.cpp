#include "goal_repair.hpp"

#include "least_motion.hpp"

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/jacobian.hpp"
#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rrsim::detail {
namespace {

constexpr double kNear = 0.01;         // rows for what is nearer than this to its target, metres
constexpr double kMaxPointMove = 0.01; // metres of robot motion per step at most (motion_bound())
constexpr double kAcross = 0.002;      // a passage's link ends this far on either side of its mid-plane

/// Linear rows of the tool pose's error at ws (position, then rotation where the goal has one)
/// and the error itself, to be driven to zero.
void pose_rows(const Scene& scene, const KinematicsWorkspace& ws, Eigen::MatrixXd& J, Eigen::VectorXd& error) {
  const Chain& chain = scene.robot;
  Eigen::MatrixXd full(6, chain.dof());
  tool_jacobian(chain, ws, full);
  const bool rotation = scene.goal->rotation.has_value();
  J = full.topRows(rotation ? 6 : 3);
  error.resize(rotation ? 6 : 3);
  error.head<3>() = ws.tool.translation() - scene.goal->position;
  if (rotation) {
    // The world rotation w that carries the tool's orientation R to the goal's: exp(w) R = R_goal.
    const Eigen::AngleAxisd turn(*scene.goal->rotation * ws.tool.rotation().transpose());
    error.tail<3>() = -turn.angle() * turn.axis();
  }
}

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

std::optional<Eigen::VectorXd> repair_on_goal(const Scene& scene, const Eigen::VectorXd& q_in, int max_steps) {
  if (!scene.goal) return std::nullopt;
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  const double target = std::max(scene.solver.margin, 0.0) + 0.25 * chain.radius;
  const std::vector<double> levers = motion_levers(chain);
  KinematicsWorkspace ws(chain);
  Eigen::VectorXd q = q_in;
  const auto clamp_limits = [&](Eigen::VectorXd& v) {
    for (int i = 0; i < n; ++i) {
      const JointLimit& limit = chain.limits[static_cast<std::size_t>(i)];
      v[i] = std::clamp(v[i], limit.lower, limit.upper);
    }
  };
  // The merit of a configuration: its largest fault, or its pose error where that is larger.
  const auto merit = [&](const Eigen::VectorXd& v, FaultRows* rows, Eigen::MatrixXd* J, Eigen::VectorXd* error) {
    forward_kinematics(chain, ws, v);
    FaultRows found = fault_rows(scene, ws, target);
    Eigen::MatrixXd pose_J;
    Eigen::VectorXd pose_error;
    pose_rows(scene, ws, pose_J, pose_error);
    const double value = std::max(found.worst, pose_error.lpNorm<Eigen::Infinity>());
    if (rows != nullptr) *rows = std::move(found);
    if (J != nullptr) *J = pose_J;
    if (error != nullptr) *error = pose_error;
    return value;
  };
  // Once valid, Gauss-Newton steps on the pose alone take its error from the tolerance down to
  // round-off, as the solver's other answers have it, while the configuration stays valid.
  const auto polish = [&](Eigen::VectorXd v) {
    for (int step = 0; step < 5; ++step) {
      forward_kinematics(chain, ws, v);
      Eigen::MatrixXd pose_J;
      Eigen::VectorXd pose_error;
      pose_rows(scene, ws, pose_J, pose_error);
      if (pose_error.lpNorm<Eigen::Infinity>() < 1e-12) break;
      Eigen::VectorXd trial = v - pose_J.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(pose_error);
      clamp_limits(trial);
      const ValidityReport report = check_configuration(scene, ws, trial);
      if (!report.valid || std::max(report.position_error, report.orientation_error) >= pose_error.lpNorm<Eigen::Infinity>()) break;
      v = trial;
    }
    return v;
  };
  for (int step = 0; step < max_steps; ++step) {
    if (check_configuration(scene, ws, q).valid) return polish(q);
    FaultRows faults;
    Eigen::MatrixXd pose_J;
    Eigen::VectorXd pose_error;
    const double now = merit(q, &faults, &pose_J, &pose_error);
    // dq = correction + null * z: the correction cancels the pose error (least norm), the null
    // space keeps the pose; z is the least motion in it that meets the fault rows.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(pose_J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd correction = -svd.solve(pose_error);
    const Eigen::Index rank = svd.rank();
    const Eigen::MatrixXd null = svd.matrixV().rightCols(n - rank);
    Eigen::VectorXd dq = correction;
    if (!faults.rows.empty() && null.cols() > 0) {
      Eigen::MatrixXd rows(static_cast<Eigen::Index>(faults.rows.size()), n);
      Eigen::VectorXd lower(rows.rows());
      for (std::size_t r = 0; r < faults.rows.size(); ++r) {
        rows.row(static_cast<Eigen::Index>(r)) = faults.rows[r];
        lower[static_cast<Eigen::Index>(r)] = faults.lower[r];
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
      clamp_limits(trial);
      if (merit(trial, nullptr, nullptr, nullptr) < now - 1e-9) {
        q = trial;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return check_configuration(scene, ws, q).valid ? std::optional<Eigen::VectorXd>(polish(q)) : std::nullopt;
}

}  // namespace rrsim::detail
