// How well a model fits its mesh: coverage (mesh points within the tolerance of the union of
// the primitives, by their exact signed distances) and the gap (one-sided Hausdorff distance
// from the model's surface to the mesh, through the mesh's AABB tree).

#include "mesh_model_parts.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/geometry/mesh_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

namespace rrsim::mesh_model {
namespace {

constexpr double kSampleSpacing = 1e-3;    // metres between mesh samples on a triangle...
constexpr int kMaxDivisions = 16;          // ...up to this many divisions of its longest edge...
constexpr double kSampleBudget = 400'000;  // ...fewer on a large mesh: about this many in all

/// A sphere holding a primitive: distances from it bound the primitive's from below.
struct Bound {
  Vec3 center;
  double radius;
};

Bound bound_of(const Obstacle& shape) {
  if (const auto* ball = std::get_if<Ball>(&shape)) return {ball->center, ball->radius};
  if (const auto* pillar = std::get_if<Pillar>(&shape)) {
    return {pillar->point, pillar->radius + 0.5 * pillar->length.value_or(std::numeric_limits<double>::infinity())};
  }
  const Wall& wall = std::get<Wall>(shape);
  return {wall.center, 0.5 * std::sqrt(wall.size.squaredNorm() + wall.thickness * wall.thickness)};
}

/// The primitives with their bounding spheres, so that far ones are skipped.
class Union {
 public:
  explicit Union(const std::vector<ModeledPrimitive>& primitives) : primitives_(primitives) {
    for (const ModeledPrimitive& p : primitives) bounds_.push_back(bound_of(p.shape));
  }

  /// Smallest signed distance from p to the union, stopping once within `enough`.
  double distance(const Vec3& p, double enough) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < primitives_.size(); ++i) {
      if ((p - bounds_[i].center).norm() - bounds_[i].radius >= best) continue;
      best = std::min(best, signed_distance(p, primitives_[i].shape));
      if (best <= enough) break;
    }
    return best;
  }

  /// Whether p lies deeper than `depth` inside primitive j.
  bool inside(const Vec3& p, std::size_t j, double depth) const {
    if ((p - bounds_[j].center).norm() > bounds_[j].radius) return false;
    return signed_distance(p, primitives_[j].shape) < -depth;
  }

 private:
  const std::vector<ModeledPrimitive>& primitives_;
  std::vector<Bound> bounds_;
};

/// Calls f on every sample point of the triangle: a barycentric grid fine enough for the spacing
/// (the vertices included) and the centroid.
template <typename F>
void for_triangle_samples(const Vec3& a, const Vec3& b, const Vec3& c, int max_divisions, F&& f) {
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  // Clamped as a double first: a huge triangle's count would not fit an int.
  const int k = static_cast<int>(std::clamp(std::ceil(longest / kSampleSpacing), 1.0, static_cast<double>(max_divisions)));
  for (int i = 0; i <= k; ++i) {
    for (int j = 0; i + j <= k; ++j) {
      if ((i == 0 && j == 0) || i == k || j == k) continue;  // the vertices: checked once each
      const double s = static_cast<double>(i) / k;
      const double t = static_cast<double>(j) / k;
      f(a + s * (b - a) + t * (c - a));
    }
  }
  f((a + b + c) / 3.0);
}

/// The finest grid per triangle that keeps the samples of the whole mesh within the budget.
int divisions_within_budget(const TriangleMesh& mesh) {
  return std::clamp(static_cast<int>(std::sqrt(2.0 * kSampleBudget / static_cast<double>(std::max<std::size_t>(1, mesh.triangles.size())))),
                    1, kMaxDivisions);
}

/// Points on the surface of a primitive (some may lie inside openings or other primitives:
/// the caller keeps those on the union's boundary).
std::vector<Vec3> surface_samples(const Obstacle& shape) {
  constexpr double pi = std::numbers::pi;
  std::vector<Vec3> out;
  auto sphere_points = [&](const Vec3& c, double r, int n, const Vec3& pole, bool half) {
    // Fibonacci points, optionally on the half towards `pole`.
    const Vec3 e1 = pole.unitOrthogonal();
    const Vec3 e2 = pole.cross(e1);
    const double golden = pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = half ? 1.0 - (i + 0.5) / n : 1.0 - 2.0 * (i + 0.5) / n;
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden * i;
      out.push_back(c + r * (z * pole + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2));
    }
    out.push_back(c + r * pole);
  };
  if (const auto* ball = std::get_if<Ball>(&shape)) {
    sphere_points(ball->center, ball->radius, 200, Vec3::UnitZ(), false);
    out.push_back(ball->center - ball->radius * Vec3::UnitZ());
  } else if (const auto* pillar = std::get_if<Pillar>(&shape)) {
    const double half = 0.5 * pillar->length.value_or(0.0);
    const Vec3& d = pillar->direction;
    const Vec3 e1 = d.unitOrthogonal();
    const Vec3 e2 = d.cross(e1);
    for (int i = 0; i <= 8; ++i) {
      const Vec3 c = pillar->point + (-half + 2.0 * half * i / 8.0) * d;
      for (int j = 0; j < 16; ++j) {
        const double phi = 2.0 * pi * j / 16.0;
        out.push_back(c + pillar->radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
      }
    }
    sphere_points(pillar->point + half * d, pillar->radius, 60, d, true);
    sphere_points(pillar->point - half * d, pillar->radius, 60, -d, true);
  } else {
    const Wall& wall = std::get<Wall>(shape);
    const double hw = 0.5 * wall.size.x();
    const double hh = 0.5 * wall.size.y();
    const double ht = 0.5 * wall.thickness;
    auto at = [&](double u, double v, double s) { return Vec3(wall.center + u * wall.u + v * wall.v + s * wall.normal); };
    constexpr int n = 12;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double a = -1.0 + 2.0 * i / n;
        const double b = -1.0 + 2.0 * j / n;
        for (const double sign : {-1.0, 1.0}) {
          out.push_back(at(a * hw, b * hh, sign * ht));  // the two faces
          out.push_back(at(sign * hw, a * hh, b * ht));  // the sides across u
          out.push_back(at(a * hw, sign * hh, b * ht));  // the sides across v
        }
      }
    }
    for (const Opening& o : wall.openings) {
      for (int i = 0; i <= 4; ++i) {
        const double s = -ht + wall.thickness * i / 4.0;
        if (o.type == OpeningType::hole) {
          for (int j = 0; j < 24; ++j) {
            const double phi = 2.0 * pi * j / 24.0;
            out.push_back(at(o.at.x() + o.half_width * std::cos(phi), o.at.y() + o.half_width * std::sin(phi), s));
          }
        } else {
          for (int j = 0; j <= n; ++j) {
            const double v = -hh + wall.size.y() * j / n;
            out.push_back(at(o.at.x() - o.half_width, v, s));
            out.push_back(at(o.at.x() + o.half_width, v, s));
          }
        }
      }
    }
  }
  return out;
}

}  // namespace

bool covers_vertices(const TriangleMesh& mesh, const std::vector<ModeledPrimitive>& primitives, double tolerance) {
  // The same points as the coverage below, so that a model accepted here reports coverage 1.
  const Union solids(primitives);
  for (const Vec3& p : mesh.vertices) {
    if (solids.distance(p, tolerance) > tolerance) return false;
  }
  bool covered = true;
  const int max_divisions = divisions_within_budget(mesh);
  for (const auto& t : mesh.triangles) {
    for_triangle_samples(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], max_divisions,
                         [&](const Vec3& p) { covered = covered && solids.distance(p, tolerance) <= tolerance; });
    if (!covered) return false;
  }
  return true;
}

void measure_model(const TriangleMesh& mesh, const MeshSurface& surface, const MeshModelOptions& options,
                   MeshModel& model) {
  const double tolerance = options.coverage_tolerance;
  std::size_t samples = 0;
  std::size_t covered = 0;
  double worst = 0.0;
  const Union solids(model.primitives);
  auto check = [&](const Vec3& p) {
    ++samples;
    const double d = solids.distance(p, tolerance);
    if (d <= tolerance) {
      ++covered;
    } else {
      worst = std::max(worst, d);
    }
  };
  std::vector<char> used(mesh.vertices.size(), 0);  // the points of the mesh: those of its triangles
  for (const auto& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (used[i]) check(mesh.vertices[i]);
  }
  const int max_divisions = divisions_within_budget(mesh);
  for (const auto& t : mesh.triangles) {
    for_triangle_samples(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], max_divisions, check);
  }
  model.coverage = samples > 0 ? static_cast<double>(covered) / static_cast<double>(samples) : 0.0;
  model.worst_outside = worst;

  // The gap: points of the union's boundary (on one primitive's surface and not strictly inside
  // another), their distance to the mesh, 0 inside a closed mesh.
  double gap = 0.0;
  for (std::size_t i = 0; i < model.primitives.size(); ++i) {
    for (const Vec3& p : surface_samples(model.primitives[i].shape)) {
      const double own = signed_distance(p, model.primitives[i].shape);
      if (std::abs(own) > 1e-9) continue;  // in an opening: not on this solid's surface
      bool hidden = false;
      for (std::size_t j = 0; j < model.primitives.size() && !hidden; ++j) {
        hidden = j != i && solids.inside(p, j, 1e-9);
      }
      if (hidden) continue;
      double d = surface.surface_distance(p);
      if (!std::isfinite(d)) {  // no triangle with an area: the distance to the nearest vertex
        for (const Vec3& q : mesh.vertices) d = std::min(d, (p - q).norm());
      }
      if (d > gap && !surface.contains(p)) gap = d;
    }
  }
  model.hausdorff_gap = gap;
}

}  // namespace rrsim::mesh_model
