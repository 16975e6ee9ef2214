#pragma once
/// @file
/// A trajectory through a joint-space path's waypoints that does not stop at each of them:
/// straight segments at constant velocity joined by constant-acceleration blends (linear
/// segments with parabolic blends), under the per-joint limits of path_timing.hpp.
///
/// Segment k, from waypoint k to k + 1, is run at v_k = (q_(k+1) - q_k) / T_k along its line
/// l_k(t). At an inner waypoint k passed at speed the velocity turns from v_(k-1) to v_k over
/// [t_k - tau_k, t_k + tau_k], t_k the time l_(k-1) reaches q_k:
///   q(t) = l_(k-1)(t) + (v_k - v_(k-1)) (t - t_k + tau_k)^2 / (4 tau_k),
///   tau_k = max_j |v_kj - v_(k-1)j| / (2 a_j),
/// which joins l_(k-1) and l_k with their velocities and keeps every joint's acceleration within
/// its limit; velocities within the blend lie between v_(k-1) and v_k. The blend cuts the corner
/// (it does not pass through q_k). At a stop (the first and last waypoints, and a corner whose
/// blend is not proven) the robot slows to rest at q_k along l_(k-1) and starts again along
/// l_k, each over 2 tau with v = 0 on the other side: on the segments themselves. T_k is the
/// least time within every joint's velocity limit, raised until the blends at its two ends do
/// not overlap (tau at k + tau at k + 1 <= T_k); a corner whose blend failed its proof is passed
/// slower (both its segments at half, then a quarter of their speed: T doubled, then quadrupled),
/// since a blend's deviation from the corner grows with the square of the speed, and after that it
/// is a stop. Once the deadline has passed no proof is begun: a corner whose blend (the same
/// samples) was proven by then keeps it, and every other becomes a stop.
///
/// The trajectory is handed out as samples: the waypoints of a path (spec section 4) between
/// which the robot moves linearly, each with its time. Each blend or stop window is sampled at
/// the sample period (at least two chords); a constant-velocity stretch between windows is one
/// straight chord on its segment. The mean velocity over a chord is the trajectory's velocity at
/// the chord's midpoint, so the samples' finite differences keep the velocity and acceleration
/// limits too. Every chord off the path's own segments -- a blend's -- is proven (`prove`, each
/// blend's chords as one polyline); every other chord lies on a segment of the path, so the path's
/// own proof holds for it. A corner whose blend fails is demoted as above and the samples made
/// again.

#include "rrsim/kinematics/deadline.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_timing.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace rrsim {

/// Options of blend_corners().
struct BlendOptions {
  double sample_period = 0.02;  ///< seconds between samples within a blend or stop window
  int slower_tries = 2;         ///< halvings of a corner's speed before it becomes a stop
  Deadline deadline{};          ///< checked before each blend's proof; after it no proof is begun, and the corners not proven by then are stops (plan_path() sets it to PathOptions::deadline)
};

/// A sampled trajectory: the path's new waypoints and their times.
struct BlendedTrajectory {
  std::vector<Eigen::VectorXd> waypoints;  ///< samples; the first is the path's first waypoint, the last its last
  std::vector<double> t;                   ///< seconds, t[0] = 0, increasing
  int corners = 0;                         ///< inner waypoints of the path
  int stops = 0;                           ///< of those, where the robot stops
  int slowed = 0;                          ///< of those passed at speed, how many at a reduced speed
  bool proven = true;                      ///< every blend passed its proof (else the samples are of no use)
  bool expired = false;                    ///< the deadline passed: the corners whose blends were not proven by then are stops
  /// The blends' proofs together: valid when every blend's is, their least clearances, the
  /// configurations measured (the chords on the path's segments are not in it).
  MotionCheck proof;
};

/// Proves or refutes the motion along a polyline of configurations (at least two, the robot moving
/// linearly between consecutive ones), as certify_path() does.
using PolylineProof = std::function<PathCertificate(const std::vector<Eigen::VectorXd>&)>;

/// The trajectory above through `path` (at least one waypoint; consecutive equal waypoints are
/// passed as one), whose segments are taken as proven. Each blend's chords are proven as one
/// polyline by `prove` (null: every blend counts as proven, the timing alone). Throws
/// std::invalid_argument as time_parameterise() does for bad limits.
BlendedTrajectory blend_corners(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                                const PolylineProof& prove, const BlendOptions& options = {});

}  // namespace rrsim
