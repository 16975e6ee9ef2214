#include "rrsim/kinematics/path_events.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/path_validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <variant>

namespace rrsim {
namespace {

/// The first link that crosses the wall's mid-plane within its extent (so through an opening, on a
/// valid path), or -1; sides, when given: each point's signed distance to the mid-plane (wall_sides()).
int threading_link(const Wall& wall, const KinematicsWorkspace& ws, std::span<const double> sides = {}) {
  const MidPlaneCrossing crossing = first_mid_plane_crossing(wall, ws.points, CrossingSense::either, sides);
  return crossing.found ? static_cast<int>(crossing.segment) : -1;
}

/// Into sides[o]: each point's signed distance to wall o's mid-plane (other obstacles: none).
void wall_sides(const Scene& scene, const KinematicsWorkspace& ws, std::vector<std::vector<double>>& sides) {
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape);
    if (!wall) continue;
    sides[o].resize(ws.points.size());
    for (std::size_t i = 0; i < ws.points.size(); ++i) sides[o][i] = wall->normal.dot(ws.points[i] - wall->center);
  }
}

/// The least distance of a point from a wall's mid-plane (sides: wall_sides()); +inf without walls,
/// NaN when a side is.
double nearest_plane(const Scene& scene, const std::vector<std::vector<double>>& sides) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    if (!std::holds_alternative<Wall>(scene.obstacles[o].shape)) continue;
    for (const double s : sides[o]) {
      if (std::isnan(s)) return s;
      nearest = std::min(nearest, std::abs(s));
    }
  }
  return nearest;
}

/// Whether path_events() can find no event at any sample while every robot point stays within
/// `move` of where it is in ws (sides: wall_sides() of ws; threading: the threading links so far):
/// no point is within `move` of a wall's mid-plane (so none changes sides, and the links crossing
/// it stay the same), and the point where each of them crosses it stays on its side of the wall's
/// extent. For a link a -> b crossing at a + f (b - a), f = |sa| / (|sa| + |sb|), the points moving
/// at most m change f by at most m / (|sa| + |sb| - 2 m), so the crossing moves at most
/// 3 m + |b - a| m / (|sa| + |sb| - 2 m). Then the threading links stay as they are in ws.
bool no_event_within(const Scene& scene, const KinematicsWorkspace& ws, const std::vector<std::vector<double>>& sides,
                     const std::vector<int>& threading, double move) {
  constexpr double kSlack = 1e-9;  // metres, far above the rounding of the samples and the sides
  const double m = move + kSlack;
  if (!(nearest_plane(scene, sides) > m)) return false;
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape);
    if (!wall) continue;
    const std::vector<double>& side = sides[o];
    for (std::size_t i = 0; i + 1 < ws.points.size(); ++i) {
      const double sa = side[i], sb = side[i + 1];
      if ((sa < 0.0) == (sb < 0.0)) continue;
      const Vec3 ab = ws.points[i + 1] - ws.points[i];
      const Vec3 c = wall_coordinates(*wall, ws.points[i] + (sa / (sa - sb)) * ab);
      const double shift = 3.0 * m + m * ab.norm() / (std::abs(sa) + std::abs(sb) - 2.0 * m) + kSlack;
      const double dx = wall->size.x() / 2 - std::abs(c.x()), dy = wall->size.y() / 2 - std::abs(c.y());
      const bool inside = dx >= 0.0 && dy >= 0.0;
      if (inside ? (dx <= shift || dy <= shift) : (dx >= -shift && dy >= -shift)) return false;
    }
    if (threading_link(*wall, ws, side) != threading[o]) return false;
  }
  return true;
}

}  // namespace

std::vector<PathEvent> path_events(const Scene& scene, const std::vector<Eigen::VectorXd>& waypoints) {
  std::vector<PathEvent> events;
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  // Crossings are found on the motion itself, sampled so that no robot point moves more than
  // 5 mm between samples (path_validity.hpp's bound), not on the straight line between waypoints.
  constexpr double kSampleMove = 5e-3;
  const std::vector<double> levers = motion_levers(chain);
  KinematicsWorkspace before(chain), after(chain);
  std::vector<int> threading(scene.obstacles.size(), -1);
  if (!waypoints.empty()) {
    forward_kinematics(chain, before, waypoints.front());
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
      if (const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape)) threading[o] = threading_link(*wall, before);
    }
  }
  // The points' sides of each wall at the samples before and after, computed once per sample.
  std::vector<std::vector<double>> sides_before(scene.obstacles.size()), sides_after(scene.obstacles.size());
  Eigen::VectorXd q(chain.dof());
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::VectorXd& qa = waypoints[k - 1];
    const Eigen::VectorXd& qb = waypoints[k];
    const int steps = std::max(1, static_cast<int>(std::ceil(motion_bound(levers, qa, qb) / kSampleMove)));
    forward_kinematics(chain, before, qa);
    wall_sides(scene, before, sides_before);
    const double step_move = motion_bound(levers, qa, qb) / steps;
    int step = 0;
    while (step < steps) {
      // A run of samples that provably finds nothing (no_event_within()) is skipped to its end.
      int run = steps - step;
      const double clear = nearest_plane(scene, sides_before);
      if (step_move > 0.0 && clear / step_move < run) run = static_cast<int>(clear / step_move);
      while (run > 1 && !no_event_within(scene, before, sides_before, threading, run * step_move)) run /= 2;
      if (run > 1) {
        step += run;
        q.noalias() = qa + (static_cast<double>(step) / steps) * (qb - qa);
        forward_kinematics(chain, before, q);
        wall_sides(scene, before, sides_before);
        continue;
      }
      ++step;
      q.noalias() = qa + (static_cast<double>(step) / steps) * (qb - qa);
      forward_kinematics(chain, after, q);
      wall_sides(scene, after, sides_after);
      for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
        const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape);
        if (!wall) continue;
        const std::string& name = scene.obstacles[o].name;
        bool joint_crossed = false;
        for (int i = 2; i <= n + 1; ++i) {
          const Vec3& a = before.points[static_cast<std::size_t>(i)];
          const Vec3& b = after.points[static_cast<std::size_t>(i)];
          const double sa = sides_before[o][static_cast<std::size_t>(i)], sb = sides_after[o][static_cast<std::size_t>(i)];
          if ((sa < 0.0) == (sb < 0.0)) continue;
          if (!inside_extent(*wall, a + (sa / (sa - sb)) * (b - a))) continue;
          joint_crossed = true;
          events.push_back({k, (i == n + 1 ? std::string("tool") : "J" + std::to_string(i)) + " passed through " + name});
        }
        // A link can also slide into or out of an opening across the wall's edge (a gap is open
        // at its ends): the threading link changes with no joint passing through.
        const int now = threading_link(*wall, after, sides_after[o]);
        if (now != threading[o] && !joint_crossed) {
          events.push_back({k, now >= 0 ? "L" + std::to_string(now) + " entered " + name + " across its edge"
                                        : "L" + std::to_string(threading[o]) + " left " + name + " across its edge"});
        }
        threading[o] = now;
      }
      std::swap(before, after);
      std::swap(sides_before, sides_after);
    }
  }
  return events;
}


}  // namespace rrsim
