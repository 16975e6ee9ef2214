#include "rrsim/kinematics/path_blending.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace rrsim {
namespace {

constexpr double kSameTime = 1e-6;  // seconds: closer samples are one (no chord of round-off)
constexpr double kUnmeasured = std::numeric_limits<double>::infinity();  // a clearance no sample has set

/// How an inner waypoint is passed: at speed (times `speed` of the segments' fastest), or at rest.
struct CornerMode {
  bool stop = false;
  double speed = 1.0;
  int slowed = 0;  ///< halvings so far
};

/// One window of constant acceleration: from `start` for `width` seconds,
///   q(start + u) = point + velocity u + change u^2 / (2 width),
/// so that the velocity turns from `velocity` to `velocity + change`.
struct Window {
  double start = 0.0;
  double width = 0.0;
  Eigen::VectorXd point, velocity, change;
  std::size_t corner = 0;  ///< the waypoint it belongs to
  bool blend = false;      ///< a blend, off the path's segments (else a stop's or an end's, on a segment)
};

/// The path with consecutive equal waypoints passed as one.
std::vector<Eigen::VectorXd> distinct_waypoints(const std::vector<Eigen::VectorXd>& path) {
  std::vector<Eigen::VectorXd> distinct;
  for (const Eigen::VectorXd& q : path) {
    if (distinct.empty() || q != distinct.back()) distinct.push_back(q);
  }
  return distinct;
}

/// The timing of a path whose corners are passed as `modes` say (modes[0] and modes[m] are stops).
class CornerTiming {
 public:
  CornerTiming(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits) : path_(path) {
    const Eigen::Index dof = path.front().size();
    velocity_limit_.resize(dof);
    acceleration_limit_.resize(dof);
    for (Eigen::Index j = 0; j < dof; ++j) {
      velocity_limit_[j] = joint_velocity_limit(limits, j);
      acceleration_limit_[j] = joint_acceleration_limit(limits, j);
    }
  }

  /// Windows of the trajectory, in time order; empty when the segment times did not settle.
  std::vector<Window> windows(const std::vector<CornerMode>& modes) {
    if (!solve_segment_times(modes)) return {};
    const std::size_t m = path_.size() - 1;
    std::vector<Window> out;
    double depart = tau_out_[0];  // when segment 0's line is at q_0
    out.push_back(window(0.0, tau_out_[0], path_[0], zero(), velocity_[0], 0));
    for (std::size_t k = 1; k <= m; ++k) {
      const double arrive = depart + time_[k - 1];  // when segment k-1's line reaches q_k
      const Eigen::VectorXd& v_in = velocity_[k - 1];
      if (k < m && !modes[k].stop) {
        const double tau = tau_in_[k];
        out.push_back(window(arrive - tau, tau, path_[k] - tau * v_in, v_in, velocity_[k] - v_in, k));
        out.back().blend = true;
        depart = arrive;
        continue;
      }
      out.push_back(window(arrive - tau_in_[k], tau_in_[k], path_[k] - tau_in_[k] * v_in, v_in, -v_in, k));
      if (k == m) break;
      out.push_back(window(arrive + tau_in_[k], tau_out_[k], path_[k], zero(), velocity_[k], k));
      depart = arrive + tau_in_[k] + tau_out_[k];
    }
    return out;
  }

 private:
  Eigen::VectorXd zero() const { return Eigen::VectorXd::Zero(path_.front().size()); }

  static Window window(double start, double tau, const Eigen::VectorXd& point, const Eigen::VectorXd& velocity,
                       const Eigen::VectorXd& change, std::size_t corner) {
    return {start, 2.0 * tau, point, velocity, change, corner};
  }

  /// max_j |change_j| / (2 a_j): half the time the change takes at the acceleration limits.
  double half_time(const Eigen::VectorXd& change) const {
    return 0.5 * (change.array().abs() / acceleration_limit_.array()).maxCoeff();
  }

  /// Velocities and blend half-widths for the current segment times.
  void update_blends(const std::vector<CornerMode>& modes) {
    const std::size_t m = path_.size() - 1;
    for (std::size_t k = 0; k < m; ++k) velocity_[k] = (path_[k + 1] - path_[k]) / time_[k];
    tau_in_[0] = 0.0;
    tau_out_[0] = half_time(velocity_[0]);
    tau_in_[m] = half_time(velocity_[m - 1]);
    tau_out_[m] = 0.0;
    for (std::size_t k = 1; k < m; ++k) {
      if (modes[k].stop) {
        tau_in_[k] = half_time(velocity_[k - 1]);
        tau_out_[k] = half_time(velocity_[k]);
      } else {
        tau_in_[k] = tau_out_[k] = half_time(velocity_[k] - velocity_[k - 1]);
      }
    }
  }

  /// Each segment's time: the least within every joint's velocity limit (over the speed of the
  /// slower of its corners), raised where the windows at its two ends would overlap. Raising T by
  /// the geometric mean of T and what the windows need solves a lone segment in one step (the
  /// windows' need falls as 1 / T) and never lowers a time, so velocities only fall. False when
  /// some windows still overlap after many passes (with every corner a stop the segments are
  /// independent, and one pass settles them).
  bool solve_segment_times(const std::vector<CornerMode>& modes) {
    const std::size_t m = path_.size() - 1;
    time_.assign(m, 0.0);
    velocity_.assign(m, Eigen::VectorXd());
    tau_in_.assign(m + 1, 0.0);
    tau_out_.assign(m + 1, 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      const double least = ((path_[k + 1] - path_[k]).array().abs() / velocity_limit_.array()).maxCoeff();
      time_[k] = least / std::min(modes[k].speed, modes[k + 1].speed);
    }
    constexpr int kMaxPasses = 2000;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      update_blends(modes);
      bool overlap = false;
      for (std::size_t k = 0; k < m; ++k) {
        const double need = tau_out_[k] + tau_in_[k + 1];
        if (need <= time_[k] * (1.0 + 1e-9)) continue;
        overlap = true;
        time_[k] = std::max(std::sqrt(time_[k] * need), time_[k] * (1.0 + 1e-6));
      }
      if (!overlap) return true;
    }
    return false;
  }

  const std::vector<Eigen::VectorXd>& path_;
  Eigen::ArrayXd velocity_limit_, acceleration_limit_;
  std::vector<double> time_;
  std::vector<Eigen::VectorXd> velocity_;
  std::vector<double> tau_in_, tau_out_;
};

/// A sample of the trajectory, and the blend the chord into it belongs to.
struct Sample {
  double t = 0.0;
  Eigen::VectorXd q;
  int blend = -1;  ///< the corner whose blend the chord from the previous sample is part of; -1: on a segment
};

/// The windows sampled at `period` (at least two chords each; a constant-velocity stretch between
/// two windows is the one chord between them). Samples less than kSameTime apart are one.
std::vector<Sample> sample_windows(const std::vector<Window>& windows, double period) {
  std::vector<Sample> samples;
  for (const Window& w : windows) {
    const int chords = w.width > 0.0 ? std::max(2, static_cast<int>(std::ceil(w.width / period))) : 0;
    for (int i = 0; i <= chords; ++i) {
      const double u = chords == 0 ? 0.0 : w.width * i / chords;
      Eigen::VectorXd q = w.point + u * w.velocity;
      if (w.width > 0.0) q += (u * u / (2.0 * w.width)) * w.change;
      const double t = w.start + u;
      // The chord from a window's first sample back is a constant-velocity stretch on a segment.
      const int blend = w.blend && i > 0 ? static_cast<int>(w.corner) : -1;
      if (!samples.empty() && t <= samples.back().t + kSameTime) {
        // The later sample (a window's own start: a stop's exact waypoint) stands for both; the
        // chord into it is a blend's where either is, so that it is proven. Its time and
        // displacement stay the trajectory's, so its mean velocity stays exact.
        if (samples.size() > 1) {
          samples.back().t = t;
          samples.back().q = std::move(q);
          if (blend >= 0) samples.back().blend = blend;
        }
        continue;
      }
      samples.push_back({t, std::move(q), blend});
    }
  }
  return samples;
}

/// Proofs of runs of samples already made, by their exact configurations.
class RunProofs {
 public:
  explicit RunProofs(const PolylineProof& prove) : prove_(prove) {}

  const PathCertificate& operator()(const std::vector<Eigen::VectorXd>& run) {
    std::string key = key_of(run);
    const auto found = known_.find(key);
    if (found != known_.end()) return found->second;
    PathCertificate proof;
    if (prove_) proof = prove_(run);
    return known_.emplace(std::move(key), std::move(proof)).first->second;
  }

  /// The proof of `run` made already; null when it has not been proven.
  const PathCertificate* known(const std::vector<Eigen::VectorXd>& run) const {
    const auto found = known_.find(key_of(run));
    return found == known_.end() ? nullptr : &found->second;
  }

 private:
  static std::string key_of(const std::vector<Eigen::VectorXd>& run) {
    std::string key;
    for (const Eigen::VectorXd& q : run) {
      key.append(reinterpret_cast<const char*>(q.data()), static_cast<std::size_t>(q.size()) * sizeof(double));
    }
    return key;
  }

  const PolylineProof& prove_;
  std::unordered_map<std::string, PathCertificate> known_;
};

/// Passes corner k slower, or (after options.slower_tries halvings) at rest. False when it is
/// the path's first or last waypoint or a stop already: nothing is left to demote.
bool demote(std::vector<CornerMode>& modes, std::size_t k, const BlendOptions& options) {
  CornerMode& mode = modes[k];
  if (mode.stop) return false;
  if (mode.slowed < options.slower_tries) {
    ++mode.slowed;
    mode.speed *= 0.5;
  } else {
    mode.stop = true;
    mode.speed = 1.0;
  }
  return true;
}

}  // namespace

BlendedTrajectory blend_corners(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                                const PolylineProof& prove, const BlendOptions& options) {
  if (path.empty()) throw std::invalid_argument("blend_corners: an empty path");
  require_timing_limits(limits, path.front().size());
  if (!(options.sample_period > 0.0) || !std::isfinite(options.sample_period)) {
    throw std::invalid_argument("blend_corners: the sample period must be positive");
  }
  BlendedTrajectory result;
  const std::vector<Eigen::VectorXd> distinct = distinct_waypoints(path);
  if (distinct.size() == 1) {
    result.waypoints = {distinct.front()};
    result.t = {0.0};
    return result;
  }
  const std::size_t m = distinct.size() - 1;
  std::vector<CornerMode> modes(m + 1);
  modes.front().stop = modes.back().stop = true;
  CornerTiming timing(distinct, limits);
  RunProofs proven(prove);
  std::vector<Sample> samples;
  bool past_deadline = false;
  for (;;) {
    std::vector<Window> windows = timing.windows(modes);
    if (windows.empty()) {
      for (CornerMode& mode : modes) mode = {.stop = true};
      windows = timing.windows(modes);
      if (windows.empty()) {
        result.proven = false;
        return result;
      }
    }
    samples = sample_windows(windows, options.sample_period);
    samples.front().q = distinct.front();
    samples.back().q = distinct.back();
    // Each blend's chords, proven as one polyline; every other chord lies on a segment of the
    // path, whose own proof holds for it.
    // After the deadline no proof is begun: a blend proven by then (the same samples) is kept,
    // and every other corner becomes a stop, whose samples lie on the path's segments.
    std::vector<std::size_t> failed, late;
    result.proof = MotionCheck{};
    result.proof.min_clearance = result.proof.mesh_clearance = kUnmeasured;
    for (std::size_t begin = 0; begin + 1 < samples.size();) {
      const int blend = samples[begin + 1].blend;
      std::size_t end = begin + 1;
      while (end + 1 < samples.size() && samples[end + 1].blend == blend) ++end;
      if (blend >= 0) {
        std::vector<Eigen::VectorXd> run;
        for (std::size_t i = begin; i <= end; ++i) run.push_back(samples[i].q);
        past_deadline = past_deadline || options.deadline.expired();
        const PathCertificate* proof = past_deadline ? proven.known(run) : &proven(run);
        if (proof != nullptr) add_check(result.proof, proof->check);
        if (proof == nullptr || (past_deadline && !proof->check.valid)) {
          late.push_back(static_cast<std::size_t>(blend));
        } else if (!proof->check.valid) {
          failed.push_back(static_cast<std::size_t>(blend));
        }
      }
      begin = end;
    }
    if (failed.empty() && late.empty()) break;
    for (const std::size_t k : late) modes[k] = {.stop = true};
    result.expired = result.expired || !late.empty();
    std::sort(failed.begin(), failed.end());
    failed.erase(std::unique(failed.begin(), failed.end()), failed.end());
    bool demoted = !late.empty();
    for (const std::size_t k : failed) demoted = demote(modes, k, options) || demoted;
    if (!demoted) {
      result.proven = false;
      break;
    }
  }
  for (Sample& s : samples) {
    result.t.push_back(s.t);
    result.waypoints.push_back(std::move(s.q));
  }
  result.corners = static_cast<int>(m) - 1;
  for (std::size_t k = 1; k < m; ++k) {
    result.stops += modes[k].stop ? 1 : 0;
    result.slowed += !modes[k].stop && modes[k].slowed > 0 ? 1 : 0;
  }
  return result;
}

}  // namespace rrsim
