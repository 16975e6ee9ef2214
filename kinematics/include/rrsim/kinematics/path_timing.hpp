#pragma once
/// @file
/// Time stamps for a joint-space path under per-joint velocity and acceleration limits.
/// Each segment q(t) = q_a + s(t) (q_b - q_a) follows one trapezoidal (or, when short,
/// triangular) profile s: 0 -> 1, so that all joints start and stop together and the motion
/// stays on the straight segment; the robot stops at each waypoint. Joint j, travelling D_j,
/// needs s' <= v_j / D_j and s'' <= a_j / D_j, so s runs under V = min_j v_j / D_j and
/// A = min_j a_j / D_j (the slowest joint for each limit; with equal limits, the joint with the
/// longest travel). For a travel D under limits v, a:
///   T = D / v + v / a when D >= v^2 / a, else T = 2 sqrt(D / a).

#include <Eigen/Core>

#include <vector>

namespace rrsim {

/// Per-joint limits of the time parameterisation.
struct TimingLimits {
  double max_velocity = 1.0;           ///< rad/s, every joint without its own
  double max_acceleration = 2.0;       ///< rad/s^2, every joint without its own
  std::vector<double> velocity{};      ///< rad/s per joint (scene solver.velocity); empty: max_velocity
  std::vector<double> acceleration{};  ///< rad/s^2 per joint (scene solver.acceleration); empty: max_acceleration
};

/// Throws std::invalid_argument for limits that are not positive and finite, or per-joint lists
/// whose length is not `dof`.
void require_timing_limits(const TimingLimits& limits, Eigen::Index dof);

/// Joint j's velocity limit (its own when the list has one, else the common one), rad/s.
double joint_velocity_limit(const TimingLimits& limits, Eigen::Index j);
/// Joint j's acceleration limit, rad/s^2.
double joint_acceleration_limit(const TimingLimits& limits, Eigen::Index j);

/// Duration of a rest-to-rest trapezoidal move of `distance` radians, seconds.
double trapezoid_duration(double distance, const TimingLimits& limits);

/// t of every waypoint, t[0] = 0, non-decreasing. Throws std::invalid_argument for limits
/// that are not positive and finite, or per-joint lists whose length is not the waypoints' size.
std::vector<double> time_parameterise(const std::vector<Eigen::VectorXd>& waypoints, const TimingLimits& limits = {});

}  // namespace rrsim
