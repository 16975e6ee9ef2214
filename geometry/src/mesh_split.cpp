// Covering a part that no single primitive fits: cut it by a plane normal to one of its box
// axes where the summed volume of the two halves' boxes is smallest, recursively, and cover each
// final part by its smallest convex primitive (box, pillar or ball through its farthest point).
//
// A part is kept as convex polygons (clipped triangles) plus the segments where earlier cuts
// crossed them (the boundary of the caps), so that the convex hull of a part's points holds the
// part as a solid, not only its surface: every primitive covering those points covers the part.

#include "mesh_model_parts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rrsim::mesh_model {
namespace {

using Polygon = std::vector<Vec3>;  // convex polygon, or a segment (2 points)

constexpr int kMaxDepth = 6;
constexpr int kCandidatesPerAxis = 32;
constexpr double kWorthwhile = 0.8;  // a cut must bring the boxes' volume below this fraction

/// Twice the area times the unit normal of a convex polygon (zero for a segment).
Vec3 area_normal(const Polygon& polygon) {
  Vec3 a = Vec3::Zero();
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) a += (polygon[i] - polygon[0]).cross(polygon[i + 1] - polygon[0]);
  return a;
}

/// Which side of the plane {x : x . n = c} a polygon is on: -1 below, +1 above, 0 across. A face
/// lying in the plane goes to the side of the solid behind it (its normal points outwards); a
/// segment lying in it (the edge of a cap) is across, so both sides keep it.
int side_of(const Polygon& polygon, const Vec3& n, double c) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec3& p : polygon) {
    lo = std::min(lo, p.dot(n) - c);
    hi = std::max(hi, p.dot(n) - c);
  }
  if (lo == 0.0 && hi == 0.0) {
    if (polygon.size() < 3) return 0;
    return area_normal(polygon).dot(n) > 0.0 ? -1 : 1;
  }
  if (hi <= 0.0) return -1;
  if (lo >= 0.0) return 1;
  return 0;
}

struct Halves {
  std::vector<Polygon> below;
  std::vector<Polygon> above;
};

/// Splits the polygons by the plane {x : x . n = c}; the crossing segments go to both halves.
Halves cut(const std::vector<Polygon>& part, const Vec3& n, double c) {
  Halves out;
  for (const Polygon& polygon : part) {
    const int side = side_of(polygon, n, c);
    if (side < 0) {
      out.below.push_back(polygon);
      continue;
    }
    if (side > 0) {
      out.above.push_back(polygon);
      continue;
    }
    Polygon below;
    Polygon above;
    Polygon crossing;
    const std::size_t m = polygon.size();
    const std::size_t edges = m == 2 ? 1 : m;
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3& p = polygon[i];
      const double dp = p.dot(n) - c;
      if (dp <= 0.0) below.push_back(p);
      if (dp >= 0.0) above.push_back(p);
      if (dp == 0.0) crossing.push_back(p);
      if (i >= edges) continue;
      const Vec3& q = polygon[(i + 1) % m];
      const double dq = q.dot(n) - c;
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
        const Vec3 x = p + dp / (dp - dq) * (q - p);
        crossing.push_back(x);
        below.push_back(x);
        above.push_back(x);
      }
    }
    // The crossing points of a segment land after both ends; order does not matter for boxes,
    // and convexity holds for the polygons (each half of a convex polygon in vertex order).
    if (m == 2 && crossing.size() != 1) {  // a segment in the plane: on both sides
      below = polygon;
      above = polygon;
    } else if (m == 2) {
      below = {polygon[0].dot(n) <= c ? polygon[0] : polygon[1], crossing.front()};
      above = {polygon[0].dot(n) > c ? polygon[0] : polygon[1], crossing.front()};
    }
    out.below.push_back(std::move(below));
    out.above.push_back(std::move(above));
    if (m > 2 && crossing.size() >= 2) {
      out.below.push_back(crossing);
      out.above.push_back(crossing);
    }
  }
  return out;
}

std::vector<Vec3> points_of(const std::vector<Polygon>& part) {
  std::vector<Vec3> points;
  for (const Polygon& polygon : part) points.insert(points.end(), polygon.begin(), polygon.end());
  return points;
}

/// Polygons that the costs of the cuts are estimated from: all of a small part, an even
/// subsample of a large one (the costs only rank the cuts; the final boxes use every polygon).
std::vector<Polygon> cost_sample(const std::vector<Polygon>& part) {
  constexpr std::size_t kEnough = 1000;
  if (part.size() <= kEnough) return part;
  std::vector<Polygon> sample;
  const std::size_t stride = (part.size() + kEnough - 1) / kEnough;
  for (std::size_t i = 0; i < part.size(); i += stride) sample.push_back(part[i]);
  return sample;
}

/// Volume of the box, with the axes `frame`, of the polygons on one side of the cut
/// {x : x . n = c}, without building the halves: vertices on that side and crossing points.
double side_box_volume(const std::vector<Polygon>& part, const Vec3& n, double c, bool below,
                       const Eigen::Matrix3d& frame) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  auto add = [&](const Vec3& p) {
    const Vec3 local = frame.transpose() * p;
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  };
  for (const Polygon& polygon : part) {
    const int side = side_of(polygon, n, c);
    if (side != 0) {
      if ((side < 0) == below) {
        for (const Vec3& p : polygon) add(p);
      }
      continue;
    }
    const std::size_t m = polygon.size();
    const std::size_t edges = m == 2 ? 1 : m;
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3& p = polygon[i];
      const double dp = p.dot(n) - c;
      if ((below && dp <= 0.0) || (!below && dp >= 0.0)) add(p);
      if (i >= edges) continue;
      const Vec3& q = polygon[(i + 1) % m];
      const double dq = q.dot(n) - c;
      if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) add(p + dp / (dp - dq) * (q - p));
    }
  }
  if (!(hi.array() >= lo.array()).all()) return 0.0;
  const Vec3 e = hi - lo;
  return e.x() * e.y() * e.z();
}

/// The box volume of one side of a cut: the smaller of the box in the parent's axes and the box
/// in the axes of the side's own largest face groups (a tilted part gets its own frame).
double side_cost(const std::vector<Polygon>& part, const std::vector<double>& areas, const FaceGroups& groups,
                 const Vec3& n, double c, bool below, const Eigen::Matrix3d& parent) {
  double cost = side_box_volume(part, n, c, below, parent);
  std::vector<double> area_of_group(groups.directions.size(), 0.0);
  for (std::size_t f = 0; f < part.size(); ++f) {
    const int g = groups.group_of_face[f];
    if (g < 0) continue;
    const int side = side_of(part[f], n, c);
    if (side == 0 || (side < 0) == below) area_of_group[g] += areas[f];
  }
  if (const auto axes = face_axes(groups, area_of_group)) cost = std::min(cost, side_box_volume(part, n, c, below, *axes));
  return cost;
}


void split(const std::vector<Polygon>& part, int depth, Candidate& out) {
  const std::vector<Vec3> points = points_of(part);
  std::vector<Vec3> normals(part.size());
  std::vector<double> areas(part.size());
  for (std::size_t f = 0; f < part.size(); ++f) {
    normals[f] = area_normal(part[f]);
    areas[f] = normals[f].norm();
  }
  const FaceGroups groups = group_faces(normals);
  std::vector<Eigen::Matrix3d> extra;
  {
    std::vector<double> area_of_group(groups.directions.size(), 0.0);
    for (std::size_t f = 0; f < part.size(); ++f) {
      if (groups.group_of_face[f] >= 0) area_of_group[groups.group_of_face[f]] += areas[f];
    }
    if (const auto axes = face_axes(groups, area_of_group)) extra.push_back(*axes);
  }
  const Box box = oriented_box(points, extra);
  if (depth < kMaxDepth && part.size() >= 2) {
    const std::vector<Polygon> sample = cost_sample(part);
    std::vector<double> sample_areas;
    std::vector<Vec3> sample_normals;
    for (const Polygon& polygon : sample) {
      sample_normals.push_back(area_normal(polygon));
      sample_areas.push_back(sample_normals.back().norm());
    }
    const FaceGroups sample_groups = group_faces(sample_normals);
    double best_cost = kWorthwhile * box.volume();
    int best_axis = -1;
    double best_c = 0.0;
    const Vec3 centre_local = box.axes.transpose() * box.center;
    const int candidates = kCandidatesPerAxis;
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 n = box.axes.col(axis);
      // Where to cut: at the planes of the vertices when they are few (the faces of a part made
      // of boxes), else at even steps.
      const double lo = centre_local[axis] - box.half[axis];
      const double hi = centre_local[axis] + box.half[axis];
      const double eps = 1e-9 * std::max(1.0, hi - lo);
      std::vector<double> positions;
      for (const Polygon& polygon : sample) {
        for (const Vec3& p : polygon) positions.push_back(p.dot(n));
      }
      std::sort(positions.begin(), positions.end());
      positions.erase(std::unique(positions.begin(), positions.end(), [&](double a, double b) { return b - a < eps; }),
                      positions.end());
      positions.erase(std::remove_if(positions.begin(), positions.end(), [&](double c) { return c < lo + eps || c > hi - eps; }),
                      positions.end());
      if (positions.size() > 2 * static_cast<std::size_t>(candidates)) {
        positions.clear();
        for (int k = 1; k < candidates; ++k) positions.push_back(lo + (hi - lo) * k / candidates);
      }
      for (const double c : positions) {
        const double cost = side_cost(sample, sample_areas, sample_groups, n, c, true, box.axes) +
                            side_cost(sample, sample_areas, sample_groups, n, c, false, box.axes);
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_c = c;
        }
      }
    }
    if (best_axis >= 0) {
      const Halves halves = cut(part, box.axes.col(best_axis), best_c);
      if (!halves.below.empty() && !halves.above.empty()) {
        split(halves.below, depth + 1, out);
        split(halves.above, depth + 1, out);
        return;
      }
    }
  }
  Candidate c = cover_part(points, box);  // box already tried the part's face frame
  out.volume += c.volume;
  for (auto& p : c.primitives) {
    p.role = "part " + std::to_string(out.primitives.size() + 1) + " of a split: " + p.role;
    out.primitives.push_back(std::move(p));
  }
}

}  // namespace

Candidate cover_part(const std::vector<Vec3>& points, const Box& box) {
  Candidate best;
  const Wall wall = box_wall(box);
  best.volume = primitive_volume(wall);
  best.primitives.push_back({wall, "slab"});
  auto consider = [&](Candidate c) {
    if (c.volume < best.volume) best = std::move(c);
  };
  consider(fit_ball(points, box));
  for (int axis = 0; axis < 3; ++axis) consider(fit_pillar(points, box, axis));
  return best;
}

Candidate split_into_boxes(const TriangleMesh& mesh, const MeshModelOptions& /*options*/) {
  std::vector<Polygon> part;
  part.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) part.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
  Candidate out;
  split(part, 0, out);
  return out;
}

}  // namespace rrsim::mesh_model
