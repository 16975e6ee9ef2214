#include "rrsim/kinematics/tool_orientation_hold.hpp"

#include "rrsim/kinematics/analytic/position_orientation.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

/// Radians: the largest turn of a wrist joint from `a` to `b`.
double wrist_step(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a.tail<3>() - b.tail<3>()).cwiseAbs().maxCoeff();
}

}  // namespace

OrientationHold hold_tool_orientation(const Scene& scene, std::vector<Eigen::VectorXd>& waypoints,
                                      const Eigen::Matrix3d& rotation, const OrientationHoldOptions& options) {
  const Chain& chain = scene.robot;
  const std::size_t count = waypoints.size();
  OrientationHold hold;
  hold.held.assign(count, false);
  hold.planned_deviation.assign(count, 0.0);
  hold.fraction.assign(count, 0.0);
  for (std::size_t k = 0; k < count; ++k) {
    hold.planned_deviation[k] = rotation_angle(tool_pose(chain, waypoints[k]).linear(), rotation);
  }
  hold.deviation = hold.planned_deviation;
  for (const std::size_t end : {std::size_t{0}, count - 1}) {
    if (count > 0 && hold.planned_deviation[end] < 1e-9) hold.fraction[end] = 1.0;
  }
  if (chain.dof() >= 4) {
    for (std::size_t k = 1; k < count; ++k) {
      hold.planned_wrist_step = std::max(hold.planned_wrist_step, wrist_step(waypoints[k - 1], waypoints[k]));
    }
  }
  hold.wrist_step = hold.planned_wrist_step;
  if (count < 3) return hold;
  hold.inner_count = static_cast<int>(count) - 2;
  if (chain.dof() < 4) return hold;
  const std::size_t last = count - 1;
  const std::vector<Eigen::VectorXd> planned = waypoints;
  KinematicsWorkspace ws(chain);

  // Proofs are asked again and again across passes: each segment is certified once.
  std::map<std::vector<double>, double> proven;
  const auto clearance = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    std::vector<double> key(a.data(), a.data() + a.size());
    key.insert(key.end(), b.data(), b.data() + b.size());
    const auto [at, fresh] = proven.try_emplace(std::move(key), 0.0);
    if (fresh) {
      const MotionCheck check = certify_motion(scene, ws, a, b, options.motion);
      at->second = check.valid ? check.min_clearance : -std::numeric_limits<double>::infinity();
    }
    return at->second;
  };

  // Per waypoint: the wrist that gives the tool the chosen rotation, one branch along the whole
  // path (each the setting nearest to its neighbour's, from the end that has the rotation, else
  // from the planned wrist after the start); none where the joint limits allow none, nor at an
  // end without the rotation.
  std::vector<std::optional<Eigen::VectorXd>> held_wrist(count);
  if (hold.fraction.front() == 1.0) held_wrist.front() = planned.front();
  if (hold.fraction.back() == 1.0) held_wrist.back() = planned.back();
  const bool from_goal = hold.fraction.back() == 1.0 && hold.fraction.front() != 1.0;
  Eigen::VectorXd reference = from_goal ? planned.back() : hold.fraction.front() == 1.0 ? planned.front() : planned[1];
  for (std::size_t i = 1; i < last; ++i) {
    const std::size_t k = from_goal ? last - i : i;
    std::vector<Eigen::VectorXd> settings = oriented_candidates(chain, ws, planned[k], reference, rotation);
    if (settings.empty()) continue;
    held_wrist[k] = std::move(settings.front());
    reference = *held_wrist[k];
  }
  // How far a wrist joint turns from its planned setting to the held one (0 where none).
  std::vector<double> spread(count, 0.0);
  for (std::size_t k = 1; k < last; ++k) {
    if (held_wrist[k]) spread[k] = wrist_step(*held_wrist[k], planned[k]);
  }
  const int n = chain.dof();
  std::vector<Vec3> wrist_point(count);
  for (std::size_t k = 0; k < count; ++k) {
    forward_kinematics(chain, ws, planned[k]);
    wrist_point[k] = ws.points[static_cast<std::size_t>(n - 2)];
  }
  // Per segment s (from waypoint s - 1 to s): the wrist's limit, the clearance to keep, and the
  // change of fraction allowed (the limit over the turn the wrist needs to give the chosen rotation).
  const double rate = options.max_wrist_turn_per_metre;
  const double unlimited = std::numeric_limits<double>::infinity();
  std::vector<double> bound(count, unlimited), floor(count, options.keep_clearance), slope(count, unlimited);
  for (std::size_t s = 1; s < count; ++s) {
    const double planned_clearance = clearance(planned[s - 1], planned[s]);
    if (planned_clearance > -unlimited) floor[s] = std::min(planned_clearance, options.keep_clearance);
    if (rate <= 0.0) continue;
    const double length = (wrist_point[s] - wrist_point[s - 1]).norm();
    bound[s] = std::max(wrist_step(planned[s - 1], planned[s]), rate * length);
    // Between fractions f' and f the wrist turns by at most the larger of the planned and the
    // held step, plus |f - f'| times the turn from the planned to the held setting (an end
    // without a held setting stays at 0).
    const double held_step = held_wrist[s - 1] && held_wrist[s] ? wrist_step(*held_wrist[s - 1], *held_wrist[s]) : 0.0;
    const double room = bound[s] - std::max(wrist_step(planned[s - 1], planned[s]), held_step);
    const double turn = std::max(spread[s - 1], spread[s]);
    if (turn > 0.0) slope[s] = std::max(0.0, room) / turn;
  }
  // A segment passes when unchanged, or proven with the clearance and within the wrist's limit.
  const auto passes = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::size_t s) {
    if (a == planned[s - 1] && b == planned[s]) return true;
    return wrist_step(a, b) <= bound[s] && clearance(a, b) >= floor[s];
  };

  std::vector<Eigen::VectorXd> current = planned;
  std::vector<double> fraction = hold.fraction;
  std::vector<double> cap(count, 1.0);
  cap.front() = fraction.front();
  cap.back() = fraction.back();
  for (int pass = 1;; ++pass) {
    hold.passes = pass;
    for (std::size_t k = last - 1; k >= 1; --k) cap[k] = std::min(cap[k], cap[k + 1] + slope[k + 1]);
    // After the last pass of bisection a waypoint short of its fraction keeps its planned wrist.
    const bool final_passes = pass >= options.passes;
    std::vector<double> lowered = cap;
    bool settled = true;
    for (std::size_t k = 1; k < last; ++k) {
      const double target = std::min(cap[k], fraction[k - 1] + slope[k]);
      const double least = std::min(target, std::max(0.0, fraction[k - 1] - slope[k]));
      // Waypoint k at fraction f, if its segment from its predecessor (and to the goal) passes.
      const auto accepted = [&](double f) -> std::optional<Eigen::VectorXd> {
        if (f == 0.0) {
          if (passes(current[k - 1], planned[k], k)) return planned[k];
          return std::nullopt;
        }
        if (!held_wrist[k]) return std::nullopt;
        // The wrist joints the fraction f of the way from the planned setting to the held one.
        Eigen::VectorXd q = *held_wrist[k];
        if (f < 1.0) {
          q.tail<3>() = (1.0 - f) * planned[k].tail<3>() + f * held_wrist[k]->tail<3>();
          // Never turned away from the chosen rotation.
          if (rotation_angle(tool_pose(chain, q).linear(), rotation) > hold.planned_deviation[k]) return std::nullopt;
        }
        if (passes(current[k - 1], q, k) && (k + 1 < last || passes(q, planned[last], last))) return q;
        return std::nullopt;
      };
      double reached = target;
      std::optional<Eigen::VectorXd> q = accepted(target);
      if (!q && least < target) {
        // Turned as far as the obstacles and the wrist's limit allow, no lower than the slope
        // from the predecessor allows.
        double lower = least, upper = target;
        for (int i = 0; i < options.bisections; ++i) {
          const double middle = 0.5 * (lower + upper);
          if (std::optional<Eigen::VectorXd> partial = accepted(middle)) {
            lower = reached = middle;
            q = std::move(partial);
          } else {
            upper = middle;
          }
        }
        if (!q && (q = accepted(least))) reached = least;
      }
      if (!q) {
        // Nothing near the predecessor passes: it has to come down.
        settled = false;
        lowered[k - 1] = final_passes ? 0.0 : 0.5 * fraction[k - 1];
        current[k] = planned[k];
        fraction[k] = 0.0;
        continue;
      }
      if (reached < target) {
        settled = false;
        lowered[k] = final_passes ? 0.0 : reached;
      }
      current[k] = std::move(*q);
      fraction[k] = reached;
    }
    if (settled) break;
    for (std::size_t k = 1; k < last; ++k) cap[k] = std::min(cap[k], lowered[k]);
  }

  waypoints = current;
  hold.fraction = fraction;
  hold.wrist_step = 0.0;
  for (std::size_t k = 1; k < count; ++k) {
    hold.wrist_step = std::max(hold.wrist_step, wrist_step(waypoints[k - 1], waypoints[k]));
    const double length = (wrist_point[k] - wrist_point[k - 1]).norm();
    if (length <= 0.0) continue;
    hold.wrist_rate = std::max(hold.wrist_rate, wrist_step(waypoints[k - 1], waypoints[k]) / length);
    hold.planned_wrist_rate = std::max(hold.planned_wrist_rate, wrist_step(planned[k - 1], planned[k]) / length);
  }
  for (std::size_t k = 1; k < last; ++k) {
    hold.held[k] = fraction[k] == 1.0;
    hold.held_count += hold.held[k];
    hold.deviation[k] = rotation_angle(tool_pose(chain, waypoints[k]).linear(), rotation);
  }
  return hold;
}

}  // namespace rrsim
