#include "rrsim/kinematics/feed_check.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace rrsim {
namespace {

// Metres short of J(K+1) at which the crossing counts as there: on LK right next to J(K+1) the
// body crosses on L(K+1) instead, which the lattice does not place.
constexpr double kReach = 0.01;

bool inside_extent(const Wall& wall, const Vec3& x) {
  return std::abs(wall.u.dot(x - wall.center)) < 0.5 * wall.size.x() && std::abs(wall.v.dot(x - wall.center)) < 0.5 * wall.size.y();
}

/// Arc from J1 where links L1..L`last` first cross `wall`'s mid-plane inside its extent, going
/// from J1's side to the other (ws: FK done), with the link it happens on; arc -1 when they do not.
std::pair<double, int> crossing(const Wall& wall, const Chain& chain, const KinematicsWorkspace& ws, int last) {
  const double start_side = wall.normal.dot(ws.points[1] - wall.center);
  double arc = 0.0;
  for (int i = 1; i <= last; ++i) {
    const Vec3& a = ws.points[static_cast<std::size_t>(i)];
    const Vec3& b = ws.points[static_cast<std::size_t>(i) + 1];
    const double sa = wall.normal.dot(a - wall.center), sb = wall.normal.dot(b - wall.center);
    const double length = chain.lengths[static_cast<std::size_t>(i)];
    if ((start_side < 0.0 ? (sa < 0.0 && sb >= 0.0) : (sa > 0.0 && sb <= 0.0)) && sa != sb) {
      const double f = sa / (sa - sb);
      if (inside_extent(wall, a + f * (b - a))) return {arc + f * length, i};
    }
    arc += length;
  }
  return {-1.0, 0};
}

}  // namespace

FeedCheck check_first_wall_feed(const Scene& scene, const Eigen::VectorXd& goal, const FeedCheckOptions& options) {
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  FeedCheck check;
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, goal);
  // The first wall along the goal's body.
  double first = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape);
    if (!wall) continue;
    const auto [arc, link] = crossing(*wall, chain, ws, n);
    if (arc >= 0.0 && arc < first) first = arc, check.wall = o, check.link = link;
  }
  if (!std::isfinite(first)) return check;
  const Wall& wall = std::get<Wall>(scene.obstacles[check.wall].shape);
  const int K = std::min(n, check.link + 1);
  check.joints = K;
  check.goal_arc = first;
  check.furthest_arc = first;
  for (int i = 1; i <= K; ++i) check.needed_arc += chain.lengths[static_cast<std::size_t>(i)];

  // Mixed-radix node ids: joint j's index runs over lo[j]..hi[j] steps from the goal's angle.
  std::vector<long> lo(static_cast<std::size_t>(K)), width(static_cast<std::size_t>(K)), radix(static_cast<std::size_t>(K));
  long stride = 1;
  for (int j = 0; j < K; ++j) {
    const JointLimit& limit = chain.limits[static_cast<std::size_t>(j)];
    const std::size_t js = static_cast<std::size_t>(j);
    lo[js] = -static_cast<long>(std::floor((goal[j] - limit.lower) / options.step + 1e-9));
    width[js] = static_cast<long>(std::floor((limit.upper - goal[j]) / options.step + 1e-9)) - lo[js] + 1;
    radix[js] = stride;
    stride *= width[js];
  }
  const auto index = [&](long id, int j) { return (id / radix[static_cast<std::size_t>(j)]) % width[static_cast<std::size_t>(j)]; };
  Eigen::VectorXd q = goal;
  const double keep = chain.radius + options.clearance;
  // The crossing arc at a node, or -1 where the node does not count.
  const auto node_arc = [&](long id) {
    for (int j = 0; j < K; ++j) q[j] = goal[j] + static_cast<double>(index(id, j) + lo[static_cast<std::size_t>(j)]) * options.step;
    forward_kinematics(chain, ws, q);
    std::vector<Segment> links;
    for (int i = 1; i <= K; ++i) links.push_back({ws.points[static_cast<std::size_t>(i)], ws.points[static_cast<std::size_t>(i) + 1]});
    for (const Segment& link : links) {
      for (const NamedObstacle& o : scene.obstacles) {
        if (!keeps_distance(link, o.shape, keep)) return -1.0;
      }
    }
    for (std::size_t a = 0; a < links.size(); ++a) {
      for (std::size_t b = a + 2; b < links.size(); ++b) {
        if (segment_segment_distance(links[a], links[b]).distance < 2.0 * chain.radius + options.clearance) return -1.0;
      }
    }
    // L0 (base to J1) against the links beyond it, as the validity test does.
    const Segment base{ws.points[0], ws.points[1]};
    for (std::size_t b = 1; b < links.size(); ++b) {
      if (segment_segment_distance(base, links[b]).distance < 2.0 * chain.radius + options.clearance) return -1.0;
    }
    return crossing(wall, chain, ws, K).first;
  };

  long goal_id = 0;
  for (int j = 0; j < K; ++j) goal_id += -lo[static_cast<std::size_t>(j)] * radix[static_cast<std::size_t>(j)];
  std::unordered_map<long, bool> seen;
  std::priority_queue<std::pair<double, long>> open;  // furthest crossing first
  const double goal_node_arc = node_arc(goal_id);
  check.nodes = 1;
  seen.emplace(goal_id, true);
  if (goal_node_arc < 0.0) {  // the goal itself keeps no `clearance`: nothing to walk from
    check.verdict = FeedCheck::Verdict::blocked;
    return check;
  }
  open.push({goal_node_arc, goal_id});
  while (!open.empty()) {
    const auto [arc, id] = open.top();
    open.pop();
    check.furthest_arc = std::max(check.furthest_arc, arc);
    if (arc >= check.needed_arc - kReach) {
      check.verdict = FeedCheck::Verdict::feeds;
      return check;
    }
    for (int j = 0; j < K; ++j) {
      const long at = index(id, j);
      for (const long move : {-1L, 1L}) {
        if (at + move < 0 || at + move >= width[static_cast<std::size_t>(j)]) continue;
        const long next = id + move * radix[static_cast<std::size_t>(j)];
        if (!seen.emplace(next, true).second) continue;
        if (++check.nodes > options.max_nodes) {
          check.verdict = FeedCheck::Verdict::gave_up;
          return check;
        }
        const double next_arc = node_arc(next);
        if (next_arc >= 0.0) open.push({next_arc, next});
      }
    }
  }
  check.verdict = FeedCheck::Verdict::blocked;
  return check;
}

std::string describe(const Scene& scene, const FeedCheck& check, const FeedCheckOptions& options) {
  if (check.verdict == FeedCheck::Verdict::no_wall) return "the goal threads no wall";
  std::ostringstream out;
  out.precision(3);
  out << scene.obstacles[check.wall].name << " (threaded by L" << check.link << " at the goal, " << check.goal_arc
      << " m from J1): on a " << options.step * 180.0 / M_PI << "-degree lattice of J1..J" << check.joints;
  switch (check.verdict) {
    case FeedCheck::Verdict::feeds:
      out << " the crossing reaches J" << check.joints + 1 << " (" << check.needed_arc << " m): those joints can feed it";
      break;
    case FeedCheck::Verdict::blocked:
      out << " the crossing gets no further than " << check.furthest_arc << " m, short of J" << check.joints + 1 << " at "
          << check.needed_arc << " m: the arm very probably cannot be fed back through it";
      break;
    case FeedCheck::Verdict::gave_up:
      out << " the search gave up after " << check.nodes << " nodes with the crossing at " << check.furthest_arc << " m";
      break;
    case FeedCheck::Verdict::no_wall:
      break;
  }
  out << " (" << check.nodes << " nodes)";
  return out.str();
}

}  // namespace rrsim
