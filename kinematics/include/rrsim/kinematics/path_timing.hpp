#pragma once
/// @file
/// Time stamps for a joint-space path under per-joint velocity and acceleration limits.
/// Each segment is a trapezoidal (or, when short, triangular) velocity profile of the
/// joint with the longest travel, the other joints scaled to it so that all start and stop
/// together and the motion stays on the straight segment; the robot stops at each waypoint.
/// For a travel D under limits v, a:  T = D / v + v / a when D >= v^2 / a, else T = 2 sqrt(D / a).

#include <Eigen/Core>

#include <vector>

namespace rrsim {

/// Per-joint limits of the time parameterisation.
struct TimingLimits {
  double max_velocity = 1.0;      ///< rad/s, every joint
  double max_acceleration = 2.0;  ///< rad/s^2, every joint
};

/// Duration of a rest-to-rest trapezoidal move of `distance` radians, seconds.
double trapezoid_duration(double distance, const TimingLimits& limits);

/// t of every waypoint, t[0] = 0, non-decreasing. Throws std::invalid_argument for limits
/// that are not positive and finite.
std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints, const TimingLimits& limits = {});

}  // namespace rrsim
