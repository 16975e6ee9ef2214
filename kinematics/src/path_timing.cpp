#include "rrsim/kinematics/path_timing.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rrsim {

double trapezoid_duration(double distance, const TimingLimits& limits) {
  const double d = std::abs(distance);
  const double v = limits.max_velocity, a = limits.max_acceleration;
  if (d >= v * v / a) return d / v + v / a;
  return 2.0 * std::sqrt(d / a);
}

std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints, const TimingLimits& limits) {
  if (!(limits.max_velocity > 0.0) || !std::isfinite(limits.max_velocity)) {
    throw std::invalid_argument("max velocity must be positive, got " + std::to_string(limits.max_velocity));
  }
  if (!(limits.max_acceleration > 0.0) || !std::isfinite(limits.max_acceleration)) {
    throw std::invalid_argument("max acceleration must be positive, got " + std::to_string(limits.max_acceleration));
  }
  std::vector<double> t;
  t.reserve(waypoints.size());
  if (waypoints.empty()) return t;
  t.push_back(0.0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    // Same limits for every joint: the joint with the longest travel sets the duration.
    const double travel = (waypoints[k] - waypoints[k - 1]).cwiseAbs().maxCoeff();
    t.push_back(t.back() + trapezoid_duration(travel, limits));
  }
  return t;
}

}  // namespace rrsim
