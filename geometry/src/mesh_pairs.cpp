// Two plain slabs side by side (two standing books): parallel boxes whose extents agree along
// two axes and are apart along the third by a space narrower than those extents become one wall
// whose gap is the space; the normal is the shorter of the two common axes, up the longer.

#include "mesh_model_parts.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace rrsim::mesh_model {
namespace {

constexpr double kParallel = 0.99996;  // cosine of 0.5 degree

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// Interval of a plain wall's box along a unit direction.
Interval along(const Wall& wall, const Vec3& d) {
  const double c = wall.center.dot(d);
  const double r = 0.5 * (wall.size.x() * std::abs(wall.u.dot(d)) + wall.size.y() * std::abs(wall.v.dot(d)) +
                          wall.thickness * std::abs(wall.normal.dot(d)));
  return {c - r, c + r};
}

bool parallel_frames(const Wall& a, const Wall& b) {
  for (const Vec3& axis : {a.u, a.v, a.normal}) {
    if (std::max({std::abs(axis.dot(b.u)), std::abs(axis.dot(b.v)), std::abs(axis.dot(b.normal))}) < kParallel) {
      return false;
    }
  }
  return true;
}

std::optional<Wall> merged(const Wall& a, const Wall& b) {
  if (!a.openings.empty() || !b.openings.empty() || !parallel_frames(a, b)) return std::nullopt;
  const Vec3 axes[3] = {a.u, a.v, a.normal};
  for (int s = 0; s < 3; ++s) {
    const Interval ia = along(a, axes[s]);
    const Interval ib = along(b, axes[s]);
    const Interval& first = ia.lo <= ib.lo ? ia : ib;
    const Interval& second = ia.lo <= ib.lo ? ib : ia;
    const double space = second.lo - first.hi;
    if (space <= 0.0) continue;
    const int p = (s + 1) % 3;
    const int q = (s + 2) % 3;
    Interval common[2];
    bool aligned = true;
    for (int k = 0; k < 2; ++k) {
      const Vec3& d = axes[k == 0 ? p : q];
      const Interval pa = along(a, d);
      const Interval pb = along(b, d);
      const double tolerance = 1e-4 + 0.01 * std::max(pa.hi - pa.lo, pb.hi - pb.lo);
      aligned = aligned && std::abs(pa.lo - pb.lo) <= tolerance && std::abs(pa.hi - pb.hi) <= tolerance;
      common[k] = {std::min(pa.lo, pb.lo), std::max(pa.hi, pb.hi)};
    }
    const double ep = common[0].hi - common[0].lo;
    const double eq = common[1].hi - common[1].lo;
    if (!aligned || space > std::min(ep, eq)) return std::nullopt;
    const bool p_is_normal = ep <= eq;
    const Vec3 normal = axes[p_is_normal ? p : q];
    const Vec3 up = axes[p_is_normal ? q : p];
    const Interval& in = common[p_is_normal ? 0 : 1];
    const Interval& iv = common[p_is_normal ? 1 : 0];
    const double cs = 0.5 * (first.lo + second.hi);
    const Vec3 center = cs * axes[s] + 0.5 * (in.lo + in.hi) * normal + 0.5 * (iv.lo + iv.hi) * up;
    Wall wall = make_wall(center, normal, up, in.hi - in.lo, Vec2(second.hi - first.lo, iv.hi - iv.lo), {});
    // The gap's centre across u: u is +-axes[s].
    const double space_centre = 0.5 * (first.hi + second.lo);
    wall.openings.push_back({OpeningType::gap, Vec2((space_centre - cs) * wall.u.dot(axes[s]), 0.0), 0.5 * space});
    return wall;
  }
  return std::nullopt;
}

}  // namespace

void merge_slab_pairs(std::vector<ModeledPrimitive>& primitives) {
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    const auto* a = std::get_if<Wall>(&primitives[i].shape);
    if (a == nullptr || primitives[i].role != "slab") continue;
    for (std::size_t j = i + 1; j < primitives.size(); ++j) {
      const auto* b = std::get_if<Wall>(&primitives[j].shape);
      if (b == nullptr || primitives[j].role != "slab") continue;
      if (auto wall = merged(*a, *b)) {
        primitives[i] = {std::move(*wall), "two slabs with a gap between"};
        primitives.erase(primitives.begin() + static_cast<std::ptrdiff_t>(j));
        break;
      }
    }
  }
}

}  // namespace rrsim::mesh_model
