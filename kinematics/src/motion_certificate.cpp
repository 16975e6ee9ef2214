#include "rrsim/kinematics/motion_certificate.hpp"

#include "rrsim/geometry/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
  double rate = 0.0;         ///< bound on how fast its distance can shrink, metres per unit t
};

}  // namespace

MotionCheck certify_motion(const Scene& scene, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& qa,
                           const Eigen::Ref<const Eigen::VectorXd>& qb, const MotionOptions& options) {
  if (options.meshes && !scene.meshes.empty()) return check_motion(scene, ws, qa, qb, options);
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  const int links = n + 1;
  const ValidityOptions end_validity{.require_goal = false, .require_passages = false, .meshes = false};
  MotionCheck result;
  result.min_clearance = kInf;
  result.mesh_clearance = kInf;
  // Both ends in full (limits, every pair); the motion between is proven pair by pair.
  for (const double t : {0.0, 1.0}) {
    const ValidityReport end = check_configuration(scene, ws, t == 0.0 ? qa : qb, end_validity);
    ++result.samples;
    result.min_clearance = std::min(result.min_clearance, end.min_clearance);
    if (!end.valid) {
      result.valid = false;
      result.invalid_t = t;
      result.problem = end.problems.empty() ? "not valid" : end.problems.front();
      return result;
    }
  }
  // rate_L for every link: the bound on its motion per unit t.
  std::vector<double> rate(static_cast<std::size_t>(links), 0.0);
  for (int link = 1; link < links; ++link) {
    double lever = chain.radius, sum = 0.0;
    for (int j = link; j >= 1; --j) {
      lever += chain.lengths[static_cast<std::size_t>(j)];
      sum += std::abs(qb[j - 1] - qa[j - 1]) * lever;
    }
    rate[static_cast<std::size_t>(link)] = sum;
  }
  // Two links i < j move relative to each other only by the joints between them, i + 1 .. j.
  auto relative_rate = [&](int i, int j) {
    double lever = chain.radius, sum = 0.0;
    for (int k = j; k > i; --k) {
      lever += chain.lengths[static_cast<std::size_t>(k)];
      sum += std::abs(qb[k - 1] - qa[k - 1]) * lever;
    }
    return sum;
  };
  std::vector<Pair> pairs;
  for (int link = 1; link < links; ++link) {
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o) pairs.push_back({link, -1, o, 0.0, rate[static_cast<std::size_t>(link)]});
  }
  for (int i = 0; i < links; ++i) {
    for (int j = i + 2; j < links; ++j) {
      pairs.push_back({i, j, 0, 0.0, relative_rate(i, j)});
    }
  }
  const double margin = scene.solver.margin;
  const double diameter = 2.0 * chain.radius;
  auto segment = [&](int link) { return Segment{ws.points[static_cast<std::size_t>(link)], ws.points[static_cast<std::size_t>(link) + 1]}; };
  Eigen::VectorXd q(qa.size());
  double t = 0.0;
  double next_due = 0.0;  // the least due of every pair, found while they are measured
  bool first = true;
  while (true) {
    if (!first) {
      t = next_due;
      if (t >= 1.0) return result;  // every pair is proven up to the end, which was checked in full
    }
    next_due = kInf;
    q = qa + t * (qb - qa);
    forward_kinematics(chain, ws, q);
    if (!first) ++result.samples;
    for (Pair& p : pairs) {
      if (p.due > t) {
        next_due = std::min(next_due, p.due);
        continue;
      }
      double clearance = 0.0, bound = 0.0;
      if (p.second < 0) {
        clearance = signed_distance(segment(p.first), scene.obstacles[p.obstacle].shape).distance - chain.radius;
        bound = margin;
        result.min_clearance = std::min(result.min_clearance, clearance);
      } else {
        clearance = segment_segment_distance(segment(p.first), segment(p.second)).distance - diameter;
      }
      // A pair within a tenth of max_move of its bound is not proven: the steps would vanish.
      const double budget = clearance - bound;
      if (budget < 0.1 * options.max_move && !(p.rate == 0.0 && budget >= 0.0)) {
        // The exact report of that configuration names the problem as the validity test does.
        const ValidityReport report = check_configuration(scene, ws, q, end_validity);
        result.valid = false;
        result.invalid_t = t;
        const std::string who = p.second < 0 ? "L" + std::to_string(p.first) + " vs " + scene.obstacles[p.obstacle].name
                                             : "L" + std::to_string(p.first) + " and L" + std::to_string(p.second);
        result.problem = !report.problems.empty() ? report.problems.front()
                                                  : who + " come within " + std::to_string(budget) +
                                                        " m of their bound inside the motion: too close to prove it";
        return result;
      }
      p.due = p.rate > 0.0 ? t + budget / p.rate : kInf;
      next_due = std::min(next_due, p.due);
    }
    first = false;
  }
}

}  // namespace rrsim
