#pragma once
/// @file
/// Small statistics and timing helpers of the benchmark programs: percentiles of samples,
/// success tallies, wall-clock timing with std::chrono::steady_clock, and uniform random
/// configurations within a chain's limits.

#include "rrsim/kinematics/chain.hpp"

#include <chrono>
#include <cstddef>
#include <random>
#include <vector>

namespace rrsim::bench {

/// The value at `fraction` (0..1) of the sorted samples, nearest rank; 0 when empty.
double percentile(std::vector<double> values, double fraction);

/// Median of the samples (percentile 0.5); 0 when empty.
inline double median(const std::vector<double>& values) { return percentile(values, 0.5); }

/// Outcomes of one method over many solves: success count, time of every solve, time of
/// the successful ones, and iterations.
struct Tally {
  int runs = 0;
  int success = 0;
  std::vector<double> all_us;      ///< every solve, failures at the time they took
  std::vector<double> success_us;  ///< successful solves only: the time to a valid solution
  std::vector<double> iterations;  ///< every solve that reports them

  /// Records one solve; a negative iteration count is not recorded (a peer that does not report it).
  void add(bool ok, double microseconds, int iteration_count);
  /// Success rate in percent (0 when no runs).
  double success_percent() const;
};

/// Wall time of f() in microseconds, measured with std::chrono::steady_clock.
template <class F>
double time_us(F&& f) {
  const auto started = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
}

/// A configuration drawn uniformly within the chain's limits (53-bit draws written out, so that
/// a seed gives the same configurations with any standard library).
Eigen::VectorXd random_configuration(std::mt19937_64& rng, const Chain& chain);

}  // namespace rrsim::bench
