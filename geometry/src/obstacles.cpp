/// @file
/// Wall frames, wall coordinates and the elementary type of each obstacle.

#include "rrsim/geometry/obstacles.hpp"

#include "rrsim/geometry/number_text.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace rrsim {
namespace {

// Below this sine between up and the normal the projected up has no reliable direction.
constexpr double kParallelSine = 1e-9;

// Messages show the exact value that was given.
constexpr int kAllDigits = 17;

}  // namespace

Wall make_wall(const Vec3& center, const Vec3& normal, const std::optional<Vec3>& up_hint,
               double thickness, const Vec2& size, std::vector<Opening> openings, WallModel model) {
  const double normal_length = normal.norm();
  if (!std::isfinite(normal_length) || normal_length == 0.0) {
    throw std::invalid_argument("make_wall: the normal must be finite and non-zero, got " +
                                format_vector(normal, kAllDigits));
  }
  if (!std::isfinite(thickness) || thickness < 0.0) {
    throw std::invalid_argument("make_wall: the thickness must be finite and >= 0 m, got " +
                                format_number(thickness, kAllDigits));
  }
  if (!size.allFinite() || !(size.x() > 0.0 && size.y() > 0.0)) {
    throw std::invalid_argument("make_wall: the size must be finite and > 0 m, got " +
                                format_vector(size, kAllDigits));
  }
  if (!center.allFinite()) {
    throw std::invalid_argument("make_wall: the center must be finite, got " +
                                format_vector(center, kAllDigits));
  }
  const Vec3 n = normal / normal_length;
  const Vec3 up = up_hint ? *up_hint : (std::abs(n.z()) >= 0.9 ? Vec3::UnitX() : Vec3::UnitZ());
  const double up_length = up.norm();
  if (!std::isfinite(up_length) || up_length == 0.0) {
    throw std::invalid_argument("make_wall: the up direction must be finite and non-zero, got " +
                                format_vector(up, kAllDigits));
  }
  const Vec3 in_plane = up / up_length - n * (up.dot(n) / up_length);
  const double sine = in_plane.norm();
  if (sine <= kParallelSine) {
    throw std::invalid_argument("make_wall: the up direction " + format_vector(up, kAllDigits) +
                                " is parallel to the normal " + format_vector(normal, kAllDigits));
  }
  // Projecting once more removes the normal component that cancellation leaves in a steep up.
  const Vec3 v = in_plane / sine;
  Wall wall;
  wall.center = center;
  wall.normal = n;
  wall.v = (v - n * v.dot(n)).normalized();
  wall.u = wall.v.cross(n);
  wall.thickness = thickness;
  wall.size = size;
  wall.openings = std::move(openings);
  wall.model = model;
  return wall;
}

Vec3 wall_coordinates(const Wall& wall, const Vec3& p_W) {
  const Vec3 r = p_W - wall.center;
  return {wall.u.dot(r), wall.v.dot(r), wall.normal.dot(r)};
}

std::size_t nearest_opening(const Wall& wall, const Vec3& p_W) {
  const Vec3 c = wall_coordinates(wall, p_W);
  std::size_t best = wall.openings.size();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < wall.openings.size(); ++k) {
    const Opening& o = wall.openings[k];
    const double distance = o.type == OpeningType::gap ? std::abs(c.x() - o.at.x()) : (c.head<2>() - o.at).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = k;
    }
  }
  return best;
}

bool inside_extent(const Wall& wall, const Vec3& p_W) {
  const Vec3 c = wall_coordinates(wall, p_W);
  return std::abs(c.x()) <= wall.size.x() / 2 && std::abs(c.y()) <= wall.size.y() / 2;
}

MidPlaneCrossing first_mid_plane_crossing(const Wall& wall, std::span<const Vec3> points, CrossingSense sense,
                                          std::span<const double> heights) {
  const auto height = [&](std::size_t i) { return heights.empty() ? wall.normal.dot(points[i] - wall.center) : heights[i]; };
  MidPlaneCrossing crossing;
  if (points.empty()) return crossing;
  const bool start_below = height(0) < 0.0;
  double ha = height(0);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double hb = height(i + 1);
    const bool below_a = ha < 0.0;
    if (below_a != (hb < 0.0) && (sense == CrossingSense::either || below_a == start_below)) {
      const double f = ha / (ha - hb);
      const Vec3 x = points[i] + f * (points[i + 1] - points[i]);
      if (inside_extent(wall, x)) {
        crossing.found = true;
        crossing.segment = i;
        crossing.fraction = f;
        crossing.height_a = ha;
        crossing.height_b = hb;
        crossing.point = x;
        return crossing;
      }
    }
    ha = hb;
  }
  return crossing;
}

bool is_thick(const Wall& wall, const Opening& opening, double link_radius) {
  switch (wall.model) {
    case WallModel::thin:
      return false;
    case WallModel::thick:
      return true;
    case WallModel::automatic:
      break;
  }
  // A link through the opening tilts at most atan(2 (half_width - link_radius) / thickness).
  return wall.thickness > 2.0 * (opening.half_width - link_radius);
}

ElementaryType elementary_type(const Obstacle& obstacle, double link_radius, std::size_t opening) {
  if (std::holds_alternative<Ball>(obstacle)) return ElementaryType::ball;
  if (std::holds_alternative<Pillar>(obstacle)) return ElementaryType::pillar;
  const Wall& wall = std::get<Wall>(obstacle);
  if (opening >= wall.openings.size()) {
    throw std::out_of_range("elementary_type: opening index " + std::to_string(opening) +
                            " out of range for a wall with " +
                            std::to_string(wall.openings.size()) + " openings");
  }
  const Opening& o = wall.openings[opening];
  const bool thick = is_thick(wall, o, link_radius);
  if (o.type == OpeningType::hole)
    return thick ? ElementaryType::thick_hole : ElementaryType::thin_hole;
  return thick ? ElementaryType::thick_gap : ElementaryType::thin_gap;
}

const char* to_string(ElementaryType type) {
  switch (type) {
    case ElementaryType::ball:
      return "ball";
    case ElementaryType::pillar:
      return "pillar";
    case ElementaryType::thin_gap:
      return "thin_gap";
    case ElementaryType::thick_gap:
      return "thick_gap";
    case ElementaryType::thin_hole:
      return "thin_hole";
    case ElementaryType::thick_hole:
      return "thick_hole";
  }
  return "unknown";
}

}  // namespace rrsim
