// The convex primitive candidates of a part: plain slab (its box), ball and pillar, each
// through the farthest vertex, so that they cover every triangle (convex solids covering the
// vertices of a triangle cover the triangle).

#include "mesh_model_parts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

namespace rrsim::mesh_model {
namespace {

constexpr double kMinimumHalf = 1e-6;  // a flat part still gets a slab of 2 micrometres

/// Extent of the box along a unit direction (twice the support of the half extents).
double extent_along(const Box& box, const Vec3& direction) {
  double e = 0.0;
  for (int i = 0; i < 3; ++i) e += std::abs(direction.dot(box.axes.col(i))) * std::max(box.half[i], kMinimumHalf);
  return 2.0 * e;
}

}  // namespace

double primitive_volume(const Obstacle& shape) {
  constexpr double pi = std::numbers::pi;
  if (const auto* ball = std::get_if<Ball>(&shape)) return 4.0 / 3.0 * pi * std::pow(ball->radius, 3);
  if (const auto* pillar = std::get_if<Pillar>(&shape)) {
    const double r = pillar->radius;
    return pi * r * r * pillar->length.value_or(0.0) + 4.0 / 3.0 * pi * r * r * r;
  }
  const Wall& wall = std::get<Wall>(shape);
  double area = wall.size.x() * wall.size.y();
  for (const Opening& o : wall.openings) {
    area -= o.type == OpeningType::hole ? pi * o.half_width * o.half_width : 2.0 * o.half_width * wall.size.y();
  }
  return std::max(0.0, area) * wall.thickness;
}

Wall box_wall(const Box& box) {
  int normal_axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (box.half[i] < box.half[normal_axis]) normal_axis = i;
  }
  const Vec3 normal = box.axes.col(normal_axis);
  const int a = (normal_axis + 1) % 3;
  const int b = (normal_axis + 2) % 3;
  // Up: the in-plane axis nearest world z for a standing wall, the longer one for a lying wall.
  int up_axis = box.half[a] >= box.half[b] ? a : b;
  if (std::abs(normal.z()) < 0.9) {
    up_axis = std::abs(box.axes(2, a)) >= std::abs(box.axes(2, b)) ? a : b;
  }
  const Vec3 up = box.axes.col(up_axis);
  Wall wall = make_wall(box.center, normal, up, 2.0 * std::max(box.half[normal_axis], kMinimumHalf), Vec2::Ones(), {});
  wall.size = Vec2(extent_along(box, wall.u), extent_along(box, wall.v));
  return wall;
}

Candidate fit_ball(const std::vector<Vec3>& points, const Box& box) {
  double r2 = 0.0;
  for (const Vec3& p : points) r2 = std::max(r2, (p - box.center).squaredNorm());
  Ball ball{box.center, std::sqrt(r2)};
  Candidate c;
  c.volume = primitive_volume(ball);
  c.primitives.push_back({ball, "ball"});
  return c;
}

Candidate fit_pillar(const std::vector<Vec3>& points, const Box& box, int axis) {
  Vec3 d = box.axes.col(axis);
  if (d[0] + d[1] + d[2] < 0.0) d = -d;  // either way round: the one pointing up or forward
  double r2 = 0.0;
  for (const Vec3& p : points) {
    const Vec3 q = p - box.center;
    r2 = std::max(r2, (q - q.dot(d) * d).squaredNorm());
  }
  Pillar pillar{box.center, d, std::sqrt(r2), 2.0 * box.half[axis]};
  Candidate c;
  c.volume = primitive_volume(pillar);
  c.primitives.push_back({pillar, "pillar"});
  return c;
}

}  // namespace rrsim::mesh_model
