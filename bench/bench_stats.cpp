#include "bench_stats.hpp"

#include <algorithm>

namespace rrsim::bench {

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

void Tally::add(bool ok, double microseconds, int iteration_count) {
  ++runs;
  all_us.push_back(microseconds);
  if (iteration_count >= 0) iterations.push_back(static_cast<double>(iteration_count));
  if (ok) {
    ++success;
    success_us.push_back(microseconds);
  }
}

double Tally::success_percent() const { return runs > 0 ? 100.0 * success / runs : 0.0; }

Eigen::VectorXd random_configuration(std::mt19937_64& rng, const Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    q[i] = chain.limits[i].lower + unit * (chain.limits[i].upper - chain.limits[i].lower);
  }
  return q;
}

}  // namespace rrsim::bench
