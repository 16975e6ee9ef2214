#pragma once
/// @file
/// orocos KDL as the peer of rrsim's pose-only inverse kinematics in the benchmarks (issue 3):
/// an rrsim Chain as a KDL::Chain, and KDL's ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL
/// configured for the benchmark's tolerance. KDL's types stay inside kdl_peer.cpp.
///
/// The KDL chain is the base pose X_WB as a fixed segment, L0 as a fixed translation Tz(l0),
/// then for each joint a segment Rot{X,Y,Z}(q_i) Tz(l_i): the same product as rrsim's
/// forward kinematics, T = X_WB Tz(l0) prod_i( Rot(axis_i, q_i) Tz(l_i) ).
///
/// A result counts as a success only when rrsim's own forward kinematics of the returned q
/// is within the tolerance of the goal (and, for NR_JL, q within the chain's limits); KDL's
/// return code alone is not trusted.

#include "rrsim/kinematics/chain.hpp"

#include <memory>

namespace rrsim::bench {

/// Tolerances and iteration limits of both KDL solvers.
struct PeerSettings {
  double position_tolerance = 1e-6;     ///< metres, for the success check
  double orientation_tolerance = 1e-6;  ///< radians, for the success check
  /// LMA's stopping tolerance, on the norm of the weighted 6-vector error (weights all 1).
  double lma_eps = 1e-6;
  /// NR_JL's stopping tolerance, on each of the 6 error components (KDL::Equal): 1e-6 / sqrt(3)
  /// makes its own stop imply 1e-6 for the norms the success check tests; with 1e-6 a tenth of
  /// its stops on paper14 miss the tolerance by a factor of up to sqrt(3).
  double nr_jl_eps = 1e-6 / 1.7320508075688772;
  int max_iterations = 500;             ///< of either solver
};

/// One KDL solve.
struct PeerResult {
  bool success = false;          ///< verified by rrsim's FK (and limits for NR_JL), see the file comment
  Eigen::VectorXd q;             ///< radians, as KDL returned it
  double microseconds = 0.0;     ///< wall time of KDL's CartToJnt alone
  bool within_limits = false;    ///< q within the chain's limits (LMA ignores them)
  int kdl_status = 0;            ///< KDL's return code (0 or a positive value: KDL reported success)
  double position_error = 0.0;   ///< metres, rrsim's FK of q against the goal
  double orientation_error = 0.0;  ///< radians
};

/// KDL's LMA and NR_JL solvers for one chain, allocated once.
class KdlPeer {
 public:
  /// Builds the KDL chain and both solvers. LMA: equal weights (L all ones), lma_eps, max_iterations;
  /// NR_JL: ChainFkSolverPos_recursive, ChainIkSolverVel_pinv (KDL's defaults), the chain's limits,
  /// nr_jl_eps, max_iterations.
  explicit KdlPeer(const Chain& chain, const PeerSettings& settings = {});
  ~KdlPeer();
  KdlPeer(const KdlPeer&) = delete;
  KdlPeer& operator=(const KdlPeer&) = delete;
  KdlPeer(KdlPeer&&) noexcept;
  KdlPeer& operator=(KdlPeer&&) noexcept;

  /// Levenberg-Marquardt from q0 (radians) to the tool pose X_WT `goal`.
  PeerResult solve_lma(const Eigen::Isometry3d& goal, const Eigen::VectorXd& q0);
  /// Newton-Raphson with joint limits from q0 (radians) to the tool pose X_WT `goal`.
  PeerResult solve_nr_jl(const Eigen::Isometry3d& goal, const Eigen::VectorXd& q0);
  /// KDL's forward kinematics of the tool frame at q (radians), for checking the adapter.
  Eigen::Isometry3d forward_kinematics(const Eigen::VectorXd& q);

 private:
  struct Solvers;
  std::unique_ptr<Solvers> solvers_;
};

}  // namespace rrsim::bench
