#include "rrsim/kinematics/tool_orientation_hold.hpp"

#include "rrsim/kinematics/analytic/position_orientation.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rrsim {
namespace {

/// The angle equal to `angle` modulo 2 pi that is nearest to `near` within `limit`, if any.
std::optional<double> nearest_equivalent(double angle, double near, const JointLimit& limit) {
  const double turn = 2.0 * M_PI;
  const double base = angle + turn * std::round((near - angle) / turn);
  std::optional<double> best;
  for (const double candidate : {base, base - turn, base + turn}) {
    if (candidate < limit.lower || candidate > limit.upper) continue;
    if (!best || std::abs(candidate - near) < std::abs(*best - near)) best = candidate;
  }
  return best;
}

/// The wrist settings of `q` that give the tool `rotation`, within the limits, nearest to
/// `previous`'s wrist first.
std::vector<Eigen::VectorXd> oriented_candidates(const Chain& chain, KinematicsWorkspace& ws, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& previous, const Eigen::Matrix3d& rotation) {
  const int first = chain.dof() - 3;
  forward_kinematics(chain, ws, q);
  std::vector<Eigen::VectorXd> candidates;
  for (const analytic::WristSolution& branch : analytic::wrist_orientation(ws, first, rotation)) {
    Eigen::VectorXd candidate = q;
    bool within = true;
    for (int i = 0; i < 3 && within; ++i) {
      const int joint = first + i;
      const std::optional<double> angle = nearest_equivalent(q[joint] + branch.delta[static_cast<std::size_t>(i)],
                                                             previous[joint], chain.limits[static_cast<std::size_t>(joint)]);
      within = angle.has_value();
      if (within) candidate[joint] = *angle;
    }
    if (within) candidates.push_back(std::move(candidate));
  }
  const auto wrist_distance = [&](const Eigen::VectorXd& c) { return (c.tail<3>() - previous.tail<3>()).norm(); };
  std::sort(candidates.begin(), candidates.end(),
            [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return wrist_distance(a) < wrist_distance(b); });
  return candidates;
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

OrientationHold hold_tool_orientation(const Scene& scene, std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::Matrix3d& rotation, const OrientationHoldOptions& options) {
  const MotionOptions& motion = options.motion;
  OrientationHold hold;
  hold.held.assign(waypoints.size(), false);
  hold.planned_deviation.assign(waypoints.size(), 0.0);
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    hold.planned_deviation[k] = rotation_angle(tool_pose(scene.robot, waypoints[k]).linear(), rotation);
  }
  hold.deviation = hold.planned_deviation;
  if (waypoints.size() < 3) return hold;
  hold.inner_count = static_cast<int>(waypoints.size()) - 2;
  const Chain& chain = scene.robot;
  if (chain.dof() < 4) return hold;
  KinematicsWorkspace ws(chain);
  const auto clearance = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const MotionCheck check = certify_motion(scene, ws, a, b, motion);
    return check.valid ? check.min_clearance : -std::numeric_limits<double>::infinity();
  };
  // A changed waypoint with the clearance of its segment to the next one (as planned).
  struct Change {
    Eigen::VectorXd q;
    double outgoing = 0.0;
  };
  // The segment into waypoint k as it stands (its predecessor already decided).
  double incoming = clearance(waypoints[0], waypoints[1]);
  for (std::size_t k = 1; k + 1 < waypoints.size(); ++k) {
    // The change may not bring the robot closer to the obstacles than the planned motion, or
    // than keep_clearance when that is less.
    const double outgoing = clearance(waypoints[k], waypoints[k + 1]);
    const double floor = std::min({incoming, outgoing, options.keep_clearance});
    // The first wrist setting for `target` whose two segments keep that, if any.
    const auto acceptable = [&](const Eigen::Matrix3d& target) -> std::optional<Change> {
      for (Eigen::VectorXd& candidate : oriented_candidates(chain, ws, waypoints[k], waypoints[k - 1], target)) {
        if (!(clearance(waypoints[k - 1], candidate) >= floor)) continue;
        const double next = clearance(candidate, waypoints[k + 1]);
        if (next >= floor) return Change{std::move(candidate), next};
      }
      return std::nullopt;
    };
    std::optional<Change> changed = acceptable(rotation);
    hold.held[k] = changed.has_value();
    if (!changed) {
      // Turned towards it as far as the obstacles allow: bisection on the fraction of the turn
      // from the planned rotation (fraction 0, valid) to the held one (fraction 1, refused).
      const Eigen::Quaterniond from(tool_pose(chain, waypoints[k]).linear()), to(rotation);
      double lower = 0.0, upper = 1.0;
      for (int i = 0; i < options.bisections; ++i) {
        const double middle = 0.5 * (lower + upper);
        if (std::optional<Change> partial = acceptable(from.slerp(middle, to).toRotationMatrix())) {
          lower = middle;
          changed = std::move(partial);
        } else {
          upper = middle;
        }
      }
    }
    if (changed) waypoints[k] = std::move(changed->q);
    incoming = changed ? changed->outgoing : outgoing;
    hold.held_count += hold.held[k];
    hold.deviation[k] = rotation_angle(tool_pose(chain, waypoints[k]).linear(), rotation);
  }
  return hold;
}

}  // namespace rrsim
