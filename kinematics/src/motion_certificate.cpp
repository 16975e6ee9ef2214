#include "rrsim/kinematics/motion_certificate.hpp"

#include "rrsim/geometry/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One pair of the proof: link `first` against obstacle `obstacle`, or against link `second`.
struct Pair {
  int first = 0;
  int second = -1;           ///< -1: an obstacle pair
  std::size_t obstacle = 0;
  double due = 0.0;          ///< t at which it must be measured next
  double rate = 0.0;         ///< bound on how fast its distance can shrink, metres per unit t of the segment
  double budget = 0.0;       ///< its clearance above its bound when last measured, metres
};

}  // namespace

namespace {

/// The pairs of the proof (links from L1 on against every obstacle; every two non-adjacent links).
std::vector<Pair> proof_pairs(const Scene& scene) {
  const int links = scene.robot.dof() + 1;
  std::vector<Pair> pairs;
  for (int link = 1; link < links; ++link) {
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o) pairs.push_back({link, -1, o});
  }
  for (int i = 0; i < links; ++i) {
    for (int j = i + 2; j < links; ++j) pairs.push_back({i, j, 0});
  }
  return pairs;
}

/// Each pair's rate over the segment qa -> qb: for a link against an obstacle, rate_L; for two
/// links i < j, the rate of j relative to i, by the joints i + 1 .. j alone.
void set_rates(const Chain& chain, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, std::vector<Pair>& pairs) {
  auto rate = [&](int i, int j) {  // link j's motion relative to link i (i = 0: the base)
    double lever = chain.radius, sum = 0.0;
    for (int k = j; k > i; --k) {
      lever += chain.lengths[static_cast<std::size_t>(k)];
      sum += std::abs(qb[k - 1] - qa[k - 1]) * lever;
    }
    return sum;
  };
  for (Pair& p : pairs) p.rate = p.second < 0 ? rate(0, p.first) : rate(p.first, p.second);
}

bool within_limits(const Chain& chain, const Eigen::VectorXd& q, double slack) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointLimit& limit = chain.limits[static_cast<std::size_t>(i)];
    if (q[i] < limit.lower - slack || q[i] > limit.upper + slack) return false;
  }
  return true;
}

}  // namespace

void add_check(MotionCheck& total, const MotionCheck& part) {
  if (total.valid && !part.valid) {
    total.invalid_t = part.invalid_t;
    total.problem = part.problem;
  }
  total.valid = total.valid && part.valid;
  if (part.min_clearance < total.min_clearance) total.min_clearance_t = part.min_clearance_t;
  total.min_clearance = std::min(total.min_clearance, part.min_clearance);
  total.mesh_clearance = std::min(total.mesh_clearance, part.mesh_clearance);
  total.samples += part.samples;
}

PathCertificate certify_path(const Scene& scene, KinematicsWorkspace& ws, const std::vector<Eigen::VectorXd>& path,
                             const MotionOptions& options) {
  PathCertificate certificate;
  MotionCheck& result = certificate.check;
  if (path.size() < 2) throw std::invalid_argument("certify_path: a path needs two waypoints");
  if (options.meshes && !scene.meshes.empty()) {
    // Against meshes the sampled check, segment by segment.
    result.min_clearance = result.mesh_clearance = kInf;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const double least = result.min_clearance;
      add_check(result, check_motion(scene, ws, path[k], path[k + 1], options));
      if (result.min_clearance < least) certificate.min_segment = k;
      if (!result.valid) {
        certificate.segment = k;
        return certificate;
      }
    }
    return certificate;
  }
  const Chain& chain = scene.robot;
  const ValidityOptions end_validity{.require_goal = false, .require_passages = false, .meshes = false};
  result.min_clearance = kInf;
  result.mesh_clearance = kInf;
  auto refuse = [&](std::size_t segment, double t, const std::string& problem) {
    result.valid = false;
    result.invalid_t = t;
    result.problem = problem;
    certificate.segment = segment;
    return certificate;
  };
  // The least clearance measured so far, and where.
  const auto measured = [&](double clearance, std::size_t segment, double t) {
    if (clearance >= result.min_clearance) return;
    result.min_clearance = clearance;
    result.min_clearance_t = t;
    certificate.min_segment = segment;
  };
  // Both ends in full (limits, every pair); the waypoints between within the limits (the box of
  // limits is convex); the motion between is proven pair by pair.
  for (const std::size_t k : {std::size_t{0}, path.size() - 1}) {
    const ValidityReport end = check_configuration(scene, ws, path[k], end_validity);
    ++result.samples;
    measured(end.min_clearance, k == 0 ? 0 : k - 1, k == 0 ? 0.0 : 1.0);
    if (!end.valid) {
      return refuse(k == 0 ? 0 : k - 1, k == 0 ? 0.0 : 1.0, end.problems.empty() ? "not valid" : end.problems.front());
    }
    if (end.min_clearance < scene.solver.margin + options.clearance) {
      return refuse(k == 0 ? 0 : k - 1, k == 0 ? 0.0 : 1.0, clearance_shortfall(scene, end.min_clearance, options));
    }
  }
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    if (within_limits(chain, path[k], end_validity.limit_slack)) continue;
    const ValidityReport report = check_configuration(scene, ws, path[k], end_validity);
    return refuse(k - 1, 1.0, report.problems.empty() ? "not valid" : report.problems.front());
  }
  std::vector<Pair> pairs = proof_pairs(scene);
  const double margin = scene.solver.margin + options.clearance;
  const double diameter = 2.0 * chain.radius;
  auto segment = [&](int link) { return Segment{ws.points[static_cast<std::size_t>(link)], ws.points[static_cast<std::size_t>(link) + 1]}; };
  Eigen::VectorXd q(path.front().size());
  bool first = true;  // the very first configuration: every pair is measured there
  // The pairs due within the segment, soonest first (a binary heap of their indices), and those
  // due at the configuration being measured, in index order (the order of the first failure's report).
  std::vector<std::uint32_t> pending, due_now;
  const auto later = [&](std::uint32_t a, std::uint32_t b) { return pairs[a].due > pairs[b].due; };
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::VectorXd& qa = path[k];
    const Eigen::VectorXd& qb = path[k + 1];
    set_rates(chain, qa, qb, pairs);
    // A pair's budget left from its last measurement is due at budget / rate on this segment.
    pending.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      Pair& p = pairs[i];
      p.due = first ? 0.0 : (p.rate > 0.0 ? p.budget / p.rate : kInf);
      if (p.due < 1.0) pending.push_back(static_cast<std::uint32_t>(i));
    }
    std::make_heap(pending.begin(), pending.end(), later);
    while (!pending.empty()) {
      const double t = pairs[pending.front()].due;
      due_now.clear();
      while (!pending.empty() && pairs[pending.front()].due <= t) {
        std::pop_heap(pending.begin(), pending.end(), later);
        due_now.push_back(pending.back());
        pending.pop_back();
      }
      std::sort(due_now.begin(), due_now.end());
      int last_link = 0;  // the frames up to the furthest link of the pairs due
      for (const std::uint32_t i : due_now) last_link = std::max({last_link, pairs[i].first, pairs[i].second});
      q = qa + t * (qb - qa);
      forward_kinematics_to(chain, ws, q, last_link);
      if (!first) ++result.samples;
      for (const std::uint32_t i : due_now) {
        Pair& p = pairs[i];
        double clearance = 0.0, bound = 0.0;
        if (p.second < 0) {
          clearance = signed_distance(segment(p.first), scene.obstacles[p.obstacle].shape).distance - chain.radius;
          bound = margin;
          measured(clearance, k, t);
        } else {
          clearance = segment_segment_distance(segment(p.first), segment(p.second)).distance - diameter;
        }
        // A pair within a tenth of max_move of its bound is not proven: the steps would vanish.
        const double budget = clearance - bound;
        if (budget < 0.1 * options.max_move && !(p.rate == 0.0 && budget >= 0.0)) {
          // The exact report of that configuration names the problem as the validity test does.
          const ValidityReport report = check_configuration(scene, ws, q, end_validity);
          const std::string who = p.second < 0 ? "L" + std::to_string(p.first) + " vs " + scene.obstacles[p.obstacle].name
                                               : "L" + std::to_string(p.first) + " and L" + std::to_string(p.second);
          return refuse(k, t, !report.problems.empty() ? report.problems.front()
                                                       : who + " come within " + std::to_string(budget) +
                                                             " m of their bound inside the motion: too close to prove it");
        }
        p.budget = budget;
        p.due = p.rate > 0.0 ? t + budget / p.rate : kInf;
        if (p.due < 1.0) {
          pending.push_back(i);
          std::push_heap(pending.begin(), pending.end(), later);
        }
      }
      first = false;
    }
    // What each pair has left at the segment's end: its budget less the motion since it was
    // measured (at t = due - budget / rate).
    for (Pair& p : pairs) {
      if (p.rate > 0.0) p.budget = p.rate * (p.due - 1.0);
    }
  }
  return certificate;
}

MotionCheck certify_motion(const Scene& scene, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& qa,
                           const Eigen::Ref<const Eigen::VectorXd>& qb, const MotionOptions& options) {
  return certify_path(scene, ws, {qa, qb}, options).check;
}

}  // namespace rrsim
