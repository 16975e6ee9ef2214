#include "rrsim/kinematics/feed_check.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <span>
#include <sstream>
#include <unordered_set>
#include <utility>
#include <vector>

namespace rrsim {
namespace {

// Metres short of J(K+1) at which the crossing counts as there: on LK right next to J(K+1) the
// body crosses on L(K+1) instead, which the lattice does not place.
constexpr double kReach = 0.01;

/// Arc from J1 where links L1..L`last` first cross `wall`'s mid-plane inside its extent, going
/// from J1's side to the other (ws: FK done), with the link it happens on; arc -1 when they do not.
std::pair<double, int> crossing(const Wall& wall, const Chain& chain, const KinematicsWorkspace& ws, int last) {
  const std::span<const Vec3> body = std::span<const Vec3>(ws.points).subspan(1, static_cast<std::size_t>(last) + 1);
  const MidPlaneCrossing crossing = first_mid_plane_crossing(wall, body, CrossingSense::away_from_start);
  if (!crossing.found) return {-1.0, 0};
  const int link = static_cast<int>(crossing.segment) + 1;
  return {chain.arc_to(link, crossing.fraction), link};
}

}  // namespace

namespace {

/// The lattice search at options.step alone (check_first_wall_feed() looks again finer).
FeedCheck lattice_feed(const Scene& scene, const Eigen::VectorXd& goal, const FeedCheckOptions& options) {
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  FeedCheck check;
  check.step = options.step;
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

  // A node: each joint's steps from the goal's angle, within its limits; the nodes seen are kept
  // in one arena, K steps each, and named by their index in it.
  std::vector<std::int16_t> arena;
  const auto steps_of = [&](std::uint32_t id) { return arena.data() + static_cast<std::size_t>(id) * static_cast<std::size_t>(K); };
  const auto node_hash = [&](std::uint32_t id) {
    std::size_t h = 1469598103934665603ull;
    const std::int16_t* steps = steps_of(id);
    for (int j = 0; j < K; ++j) h = (h ^ static_cast<std::size_t>(static_cast<std::uint16_t>(steps[j]))) * 1099511628211ull;
    return h;
  };
  const auto node_equal = [&](std::uint32_t a, std::uint32_t b) { return std::equal(steps_of(a), steps_of(a) + K, steps_of(b)); };
  std::unordered_set<std::uint32_t, decltype(node_hash), decltype(node_equal)> seen(1024, node_hash, node_equal);
  std::vector<std::uint32_t> parent;  // of each node, the one it was reached from (the goal's: itself)
  // Adds the node whose steps end the arena, reached from node `from`, unless it has been seen:
  // then they are dropped.
  const auto add_last = [&](std::uint32_t from) {
    const auto id = static_cast<std::uint32_t>(arena.size() / static_cast<std::size_t>(K) - 1);
    if (seen.insert(id).second) {
      parent.push_back(from);
      return true;
    }
    arena.resize(arena.size() - static_cast<std::size_t>(K));
    return false;
  };
  std::vector<int> lowest(static_cast<std::size_t>(K)), highest(static_cast<std::size_t>(K));
  for (int j = 0; j < K; ++j) {
    const JointLimit& limit = chain.limits[static_cast<std::size_t>(j)];
    lowest[static_cast<std::size_t>(j)] = -static_cast<int>(std::floor((goal[j] - limit.lower) / options.step + 1e-9));
    highest[static_cast<std::size_t>(j)] = static_cast<int>(std::floor((limit.upper - goal[j]) / options.step + 1e-9));
    // Steps are stored in 16 bits: a lattice finer than 2 pi / 32767 is cut to that many steps.
    lowest[static_cast<std::size_t>(j)] = std::max(lowest[static_cast<std::size_t>(j)], -32767);
    highest[static_cast<std::size_t>(j)] = std::min(highest[static_cast<std::size_t>(j)], 32767);
  }
  Eigen::VectorXd q = goal;
  const double keep = chain.radius + options.clearance;
  std::vector<Segment> links(static_cast<std::size_t>(K));
  // The crossing arc at a node, or -1 where the node does not count.
  const auto node_arc = [&](std::uint32_t id) {
    const std::int16_t* steps = steps_of(id);
    for (int j = 0; j < K; ++j) q[j] = goal[j] + steps[j] * options.step;
    forward_kinematics(chain, ws, q);
    for (int i = 1; i <= K; ++i) links[static_cast<std::size_t>(i) - 1] = {ws.points[static_cast<std::size_t>(i)], ws.points[static_cast<std::size_t>(i) + 1]};
    for (const Segment& link : links) {
      for (const NamedObstacle& o : scene.obstacles) {
        if (!keeps_distance(link, o.shape, keep)) return -1.0;
      }
    }
    // Non-adjacent pairs of L0..LK, as the validity test takes them (L0 does not move).
    const Segment base{ws.points[0], ws.points[1]};
    for (std::size_t a = 0; a < links.size(); ++a) {
      if (a >= 1 && segment_segment_distance(base, links[a]).distance < 2.0 * chain.radius + options.clearance) return -1.0;
      for (std::size_t b = a + 2; b < links.size(); ++b) {
        if (segment_segment_distance(links[a], links[b]).distance < 2.0 * chain.radius + options.clearance) return -1.0;
      }
    }
    // Clear of everything and not crossing the wall inside its extent on L1..LK: the crossing has
    // gone past J(K+1), or the body has left the wall by an open end of a gap: out either way.
    const double arc = crossing(wall, chain, ws, K).first;
    return arc < 0.0 ? std::numeric_limits<double>::infinity() : arc;
  };

  // Furthest crossing first; between equal crossings, the node whose steps come last in
  // lexicographic order (a fixed order, so the search and its node count are reproducible).
  using Entry = std::pair<double, std::uint32_t>;
  const auto before = [&](const Entry& a, const Entry& b) {
    if (a.first != b.first) return a.first < b.first;
    return std::lexicographical_compare(steps_of(a.second), steps_of(a.second) + K, steps_of(b.second), steps_of(b.second) + K);
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(before)> open(before);
  arena.assign(static_cast<std::size_t>(K), 0);  // the goal's node
  add_last(0);
  const double goal_node_arc = node_arc(0);
  check.nodes = 1;
  if (goal_node_arc < 0.0) {  // the goal itself keeps no `clearance`: nothing to walk from
    check.verdict = FeedCheck::Verdict::blocked;
    return check;
  }
  open.push({goal_node_arc, 0});
  while (!open.empty()) {
    const auto [arc, id] = open.top();
    open.pop();
    check.furthest_arc = std::max(check.furthest_arc, std::min(arc, check.needed_arc));
    if (arc >= check.needed_arc - kReach) {
      check.verdict = FeedCheck::Verdict::feeds;
      for (std::uint32_t node = id;; node = parent[node]) {
        Eigen::VectorXd angles(K);
        for (int j = 0; j < K; ++j) angles[j] = goal[j] + steps_of(node)[j] * options.step;
        check.path.push_back(std::move(angles));
        if (node == 0) break;
      }
      std::reverse(check.path.begin(), check.path.end());
      return check;
    }
    for (int j = 0; j < K; ++j) {
      const std::size_t js = static_cast<std::size_t>(j);
      for (const int move : {-1, 1}) {
        const int moved = steps_of(id)[j] + move;
        if (moved < lowest[js] || moved > highest[js]) continue;
        const std::size_t from = static_cast<std::size_t>(id) * static_cast<std::size_t>(K);
        arena.resize(arena.size() + static_cast<std::size_t>(K));
        std::copy_n(arena.begin() + static_cast<std::ptrdiff_t>(from), K, arena.end() - K);
        arena[arena.size() - static_cast<std::size_t>(K) + js] = static_cast<std::int16_t>(moved);
        if (!add_last(id)) continue;
        if (++check.nodes > options.max_nodes) {
          check.verdict = FeedCheck::Verdict::gave_up;
          return check;
        }
        const auto next = static_cast<std::uint32_t>(arena.size() / static_cast<std::size_t>(K) - 1);
        const double next_arc = node_arc(next);
        if (next_arc >= 0.0) open.push({next_arc, next});
      }
    }
  }
  check.verdict = FeedCheck::Verdict::blocked;
  return check;
}

}  // namespace

FeedCheck check_first_wall_feed(const Scene& scene, const Eigen::VectorXd& goal, const FeedCheckOptions& options) {
  FeedCheck check = lattice_feed(scene, goal, options);
  if (check.verdict != FeedCheck::Verdict::blocked || options.refine_nodes <= 0) return check;
  FeedCheckOptions finer = options;
  finer.step = options.step / 2.0;
  finer.max_nodes = options.refine_nodes;
  FeedCheck fine = lattice_feed(scene, goal, finer);
  fine.nodes += check.nodes;
  if (fine.verdict == FeedCheck::Verdict::feeds) {
    fine.finer = FeedCheck::Verdict::feeds;
    return fine;
  }
  check.finer = fine.verdict;
  check.nodes = fine.nodes;
  return check;
}

FeedCheck check_first_wall_feed(const Scene& scene, const std::vector<Eigen::VectorXd>& goals,
                                const FeedCheckOptions& options) {
  FeedCheck first;
  first.goals = 0;
  long nodes = 0;
  for (std::size_t k = 0; k < goals.size(); ++k) {
    FeedCheck check = check_first_wall_feed(scene, goals[k], options);
    nodes += check.nodes;
    check.nodes = nodes;
    check.goals = static_cast<int>(k) + 1;
    check.goal = static_cast<int>(k);
    if (check.verdict != FeedCheck::Verdict::blocked) return check;
    if (k == 0) first = check;
    first.goals = check.goals;
    first.nodes = nodes;
  }
  return first;
}

std::string describe(const Scene& scene, const FeedCheck& check, const FeedCheckOptions& options) {
  if (check.goals == 0) return "no goal to check from";
  if (check.verdict == FeedCheck::Verdict::no_wall) return "the goal threads no wall";
  std::ostringstream out;
  out.precision(3);
  out << scene.obstacles[check.wall].name << " (threaded by L" << check.link << " at the goal, " << check.goal_arc
      << " m from J1): on a " << check.step * 180.0 / M_PI << "-degree lattice of J1..J" << check.joints;
  switch (check.verdict) {
    case FeedCheck::Verdict::feeds:
      out << " the crossing reaches J" << check.joints + 1 << " (" << check.needed_arc << " m): those joints can feed it";
      break;
    case FeedCheck::Verdict::blocked:
      out << " the crossing gets no further than " << check.furthest_arc << " m, short of J" << check.joints + 1 << " at "
          << check.needed_arc << " m: no way found to feed the arm back through it";
      break;
    case FeedCheck::Verdict::gave_up:
      out << " the search gave up after " << check.nodes << " nodes with the crossing at " << check.furthest_arc << " m";
      break;
    case FeedCheck::Verdict::no_wall:
      break;
  }
  out << " (" << check.nodes << " nodes";
  if (check.finer == FeedCheck::Verdict::feeds) out << "; the " << 2.0 * check.step * 180.0 / M_PI << "-degree lattice was blocked";
  if (check.finer == FeedCheck::Verdict::blocked) out << "; the " << 0.5 * check.step * 180.0 / M_PI << "-degree lattice agrees";
  if (check.finer == FeedCheck::Verdict::gave_up) {
    out << "; nor on the " << 0.5 * check.step * 180.0 / M_PI << "-degree lattice in its first " << options.refine_nodes << " nodes";
  }
  out << ")";
  if (check.verdict == FeedCheck::Verdict::blocked && check.goals > 1) {
    if (check.goals == 2) {
      out << "; the same from the other goal the planner tries";
    } else {
      out << "; the same from each of the other " << check.goals - 1 << " goals the planner tries";
    }
  } else if (check.goal > 0) {
    out << ", from goal " << check.goal + 1 << " of those the planner tries (blocked from the ones before)";
  }
  return out.str();
}

}  // namespace rrsim
