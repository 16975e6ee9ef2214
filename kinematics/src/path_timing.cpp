#include "rrsim/kinematics/path_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rrsim {
namespace {

void require_positive(double value, const std::string& what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(what + " must be positive, got " + std::to_string(value));
  }
}

/// The limit of joint j: its own when the list has one, else the common one.
double joint_limit(const std::vector<double>& own, double common, Eigen::Index j) {
  return own.empty() ? common : own[static_cast<std::size_t>(j)];
}

void require_limits(const std::vector<double>& own, double common, Eigen::Index dof, const std::string& what) {
  require_positive(common, "max " + what);
  if (own.empty()) return;
  if (static_cast<Eigen::Index>(own.size()) != dof) {
    throw std::invalid_argument(std::to_string(own.size()) + " joint " + what + " limits for " + std::to_string(dof) +
                                " joints");
  }
  for (std::size_t j = 0; j < own.size(); ++j) require_positive(own[j], "J" + std::to_string(j + 1) + " " + what);
}

}  // namespace

void require_timing_limits(const TimingLimits& limits, Eigen::Index dof) {
  require_limits(limits.velocity, limits.max_velocity, dof, "velocity");
  require_limits(limits.acceleration, limits.max_acceleration, dof, "acceleration");
}

double joint_velocity_limit(const TimingLimits& limits, Eigen::Index j) {
  return joint_limit(limits.velocity, limits.max_velocity, j);
}

double joint_acceleration_limit(const TimingLimits& limits, Eigen::Index j) {
  return joint_limit(limits.acceleration, limits.max_acceleration, j);
}

double trapezoid_duration(double distance, const TimingLimits& limits) {
  const double d = std::abs(distance);
  const double v = limits.max_velocity, a = limits.max_acceleration;
  if (d >= v * v / a) return d / v + v / a;
  return 2.0 * std::sqrt(d / a);
}

std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints, const TimingLimits& limits) {
  const Eigen::Index dof = waypoints.empty() ? 0 : waypoints.front().size();
  require_timing_limits(limits, dof);
  std::vector<double> t;
  t.reserve(waypoints.size());
  if (waypoints.empty()) return t;
  t.push_back(0.0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    // The profile s: 0 -> 1 under the tightest of each joint's limits divided by its travel.
    TimingLimits unit;
    unit.max_velocity = unit.max_acceleration = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < dof; ++j) {
      const double travel = std::abs(waypoints[k][j] - waypoints[k - 1][j]);
      if (travel == 0.0) continue;
      unit.max_velocity = std::min(unit.max_velocity, joint_velocity_limit(limits, j) / travel);
      unit.max_acceleration = std::min(unit.max_acceleration, joint_acceleration_limit(limits, j) / travel);
    }
    t.push_back(t.back() + (std::isinf(unit.max_velocity) ? 0.0 : trapezoid_duration(1.0, unit)));
  }
  return t;
}

}  // namespace rrsim
