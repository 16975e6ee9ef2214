// Checks the KDL peer on paper14: KDL's forward kinematics equals rrsim's on random
// configurations (to 1e-12), then both KDL solvers, from zeros, on random reachable targets
// (the tool poses of random configurations within the limits), with success verified by
// rrsim's forward kinematics. Prints success rates and times; exit status 1 when FK disagrees.
//
//   rrsim_kdl_peer_check [TARGETS]    (default 200; fixed seed)

#include "kdl_peer.hpp"

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr std::uint64_t kSeed = 20070314;
constexpr int kFkConfigurations = 1000;
constexpr double kFkTolerance = 1e-12;

/// A configuration drawn uniformly within the chain's limits (53-bit draws written out, so that
/// the seed gives the same targets with any standard library).
Eigen::VectorXd random_configuration(std::mt19937_64& rng, const rrsim::Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    q[i] = chain.limits[i].lower + unit * (chain.limits[i].upper - chain.limits[i].lower);
  }
  return q;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

struct Tally {
  int success = 0;
  int kdl_claimed = 0;       // KDL's return code said success
  int claimed_rejected = 0;  // ... but rrsim's FK (or the limits) disagreed
  int within_limits = 0;
  std::vector<double> all_us;
  std::vector<double> success_us;

  void add(const rrsim::bench::PeerResult& result) {
    const bool claimed = result.kdl_status >= 0;
    success += result.success ? 1 : 0;
    kdl_claimed += claimed ? 1 : 0;
    claimed_rejected += claimed && !result.success ? 1 : 0;
    within_limits += result.within_limits ? 1 : 0;
    all_us.push_back(result.microseconds);
    if (result.success) success_us.push_back(result.microseconds);
  }

  void print(const char* name, int targets) const {
    std::printf("%-6s success %6.2f%% (%d/%d)  median %8.1f us  p99 %8.1f us  median of successes %8.1f us"
                "  | KDL said ok %d, of which rejected %d; within limits %d\n",
                name, 100.0 * success / targets, success, targets, percentile(all_us, 0.5), percentile(all_us, 0.99),
                percentile(success_us, 0.5), kdl_claimed, claimed_rejected, within_limits);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int targets = argc > 1 ? std::atoi(argv[1]) : 200;
  if (targets <= 0) {
    std::fprintf(stderr, "usage: rrsim_kdl_peer_check [TARGETS > 0]\n");
    return 2;
  }
  const rrsim::Scene scene = rrsim::load_scene(RRSIM_SOURCE_DIR "/samples/paper14.yaml");
  const rrsim::Chain& chain = scene.robot;
  rrsim::bench::KdlPeer peer(chain);
  // NR_JL as the issue names it, eps 1e-6 on each error component, for comparison.
  rrsim::bench::PeerSettings per_component;
  per_component.nr_jl_eps = 1e-6;
  rrsim::bench::KdlPeer peer_per_component(chain, per_component);
  rrsim::KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(kSeed);

  double worst_fk = 0.0;
  for (int k = 0; k < kFkConfigurations; ++k) {
    const Eigen::VectorXd q = random_configuration(rng, chain);
    rrsim::forward_kinematics(chain, ws, q);
    const Eigen::Isometry3d kdl = peer.forward_kinematics(q);
    worst_fk = std::max(worst_fk, (kdl.matrix() - ws.tool.matrix()).cwiseAbs().maxCoeff());
  }
  std::printf("paper14 (%d joints): KDL FK vs rrsim FK on %d random configurations: max difference %.3g (bound %.0e) %s\n",
              chain.dof(), kFkConfigurations, worst_fk, kFkTolerance, worst_fk <= kFkTolerance ? "OK" : "FAIL");

  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(chain.dof());
  Tally lma;
  Tally nr_jl;
  Tally nr_jl_per_component;
  for (int k = 0; k < targets; ++k) {
    rrsim::forward_kinematics(chain, ws, random_configuration(rng, chain));
    const Eigen::Isometry3d goal = ws.tool;
    lma.add(peer.solve_lma(goal, zeros));
    nr_jl.add(peer.solve_nr_jl(goal, zeros));
    nr_jl_per_component.add(peer_per_component.solve_nr_jl(goal, zeros));
  }
  std::printf("%d random reachable targets from zeros, tolerance 1e-6 m / 1e-6 rad (verified by rrsim FK):\n", targets);
  lma.print("LMA", targets);
  nr_jl.print("NR_JL", targets);
  nr_jl_per_component.print("NR_JL'", targets);
  std::printf("(NR_JL: eps 1e-6/sqrt(3) per error component, so that its stop implies the tolerance; NR_JL': eps 1e-6)\n");
  std::printf("(LMA ignores joint limits: its success does not require them; NR_JL's does)\n");
  return worst_fk <= kFkTolerance ? 0 : 1;
}
