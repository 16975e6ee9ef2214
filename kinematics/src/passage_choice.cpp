#include "rrsim/kinematics/passage_choice.hpp"

#include <algorithm>
#include <limits>
#include <variant>

namespace rrsim {

std::vector<Passage> choose_passages(const Scene& scene) {
  if (!scene.passages.empty() || !scene.goal) return scene.passages;
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  const Vec3 base = chain.base.translation();
  const Vec3& goal = scene.goal->position;

  struct Crossing {
    std::size_t obstacle;
    double along;  // where the straight way base -> goal crosses the wall's plane, in [0, 1]
    Vec3 centre;
    double thickness;
  };
  std::vector<Crossing> crossings;
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const auto* wall = std::get_if<Wall>(&scene.obstacles[k].shape);
    if (wall == nullptr || wall->openings.empty()) continue;
    const double s_base = wall_coordinates(*wall, base).z();
    const double s_goal = wall_coordinates(*wall, goal).z();
    if (s_base * s_goal >= 0.0) continue;  // base and goal on one side: nothing to thread
    const double along = s_base / (s_base - s_goal);
    const Vec3 crossing = base + along * (goal - base);
    // The opening nearest to where the straight way crosses.
    Vec3 centre = wall->center;
    double best = std::numeric_limits<double>::infinity();
    for (const Opening& o : wall->openings) {
      const Vec3 c = wall->center + o.at.x() * wall->u + (o.type == OpeningType::hole ? o.at.y() : 0.0) * wall->v;
      Vec3 nearest = c;
      if (o.type == OpeningType::gap) nearest = c + wall->v * wall->v.dot(crossing - c);
      if ((nearest - crossing).norm() < best) {
        best = (nearest - crossing).norm();
        centre = nearest;
      }
    }
    crossings.push_back({k, along, centre, wall->thickness});
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.along < b.along; });

  // Arc lengths: of the chain from J1 to the wrist (the last three joints orient the tool) and of
  // the polyline J1 -> openings -> goal.
  const int last_link = std::max(1, n - 3);
  std::vector<double> link_start(n + 2, 0.0);
  for (int i = 1; i <= n; ++i) link_start[i + 1] = link_start[i] + chain.lengths[i];
  const double chain_arc = link_start[last_link + 1];
  Vec3 previous = base + chain.base.linear().col(2) * chain.lengths[0];
  std::vector<double> polyline(crossings.size());
  double total = 0.0;
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    total += (crossings[k].centre - previous).norm();
    polyline[k] = total;
    previous = crossings[k].centre;
  }
  total += (goal - previous).norm();

  std::vector<Passage> passages;
  int earliest = 1;
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const double sigma = polyline[k] / total * chain_arc;
    int link = earliest;
    while (link < last_link && link_start[link + 1] <= sigma) ++link;
    link = std::max(link, earliest);
    // A thick wall needs a link that spans it with room for the joints at both ends.
    while (link < last_link && chain.lengths[link] < crossings[k].thickness + 2.0 * chain.radius) ++link;
    if (link > last_link) break;
    passages.push_back({crossings[k].obstacle, link});
    earliest = link + 3;
  }
  return passages;
}

std::string describe_passages(const Scene& scene, const std::vector<Passage>& passages) {
  std::string text;
  for (const Passage& p : passages) {
    text += (text.empty() ? "" : ", ") + scene.obstacles[p.obstacle].name + " by L" + std::to_string(p.link);
  }
  return text;
}

}  // namespace rrsim
