// MeshSurface: a CGAL AABB tree over the triangles; exact point and segment distances, and the
// inside test of a closed mesh by ray parity.

#include "rrsim/geometry/mesh_surface.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rrsim {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using CgalSegment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using Ray = Kernel::Ray_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using AabbTree = CGAL::AABB_tree<Traits>;

Point to_point(const Vec3& p) { return Point(p.x(), p.y(), p.z()); }

/// Squared distance between a segment and a triangle that do not intersect: the closest pair has
/// an endpoint of the segment or a point of a triangle edge (CGAL 5.5 has no Segment_3/Triangle_3
/// distance, so it is composed of the point/triangle and segment/segment ones).
double squared_distance_apart(const CgalSegment& s, const Triangle& t) {
  double best = std::min(CGAL::squared_distance(s.source(), t), CGAL::squared_distance(s.target(), t));
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, CGAL::squared_distance(s, CgalSegment(t.vertex(i), t.vertex((i + 1) % 3))));
  }
  return best;
}

/// Squared distance from a segment to a box, bounded from below (exact for points): the larger of
/// the box-to-segment-box distance and the distance from the midpoint less the half length.
double segment_box_lower_bound(const CgalSegment& s, const CGAL::Bbox_3& box) {
  const Point& a = s.source();
  const Point& b = s.target();
  double gap2 = 0.0;
  double mid2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min(a[i], b[i]);
    const double hi = std::max(a[i], b[i]);
    const double g = std::max({0.0, box.min(i) - hi, lo - box.max(i)});
    gap2 += g * g;
    const double m = 0.5 * (a[i] + b[i]);
    const double gm = std::max({0.0, box.min(i) - m, m - box.max(i)});
    mid2 += gm * gm;
  }
  const double half = 0.5 * std::sqrt(CGAL::to_double(s.squared_length()));
  const double from_mid = std::max(0.0, std::sqrt(mid2) - half);
  return std::max(gap2, from_mid * from_mid);
}

/// Traversal traits of the closest-triangle search for a segment: nodes nearer first, pruned
/// by the best squared distance found so far.
class SegmentClosest {
 public:
  using Priority = double;
  explicit SegmentClosest(double initial) : best_(initial) {}
  bool go_further() const { return best_ > 0.0; }
  void intersection(const CgalSegment& s, const Primitive& primitive) {
    const Triangle& t = primitive.datum();
    if (segment_box_lower_bound(s, t.bbox()) >= best_) return;
    if (CGAL::do_intersect(s, t)) {
      best_ = 0.0;
      return;
    }
    best_ = std::min(best_, squared_distance_apart(s, t));
  }
  template <typename Node>
  bool do_intersect(const CgalSegment& s, const Node& node) const {
    return segment_box_lower_bound(s, node.bbox()) < best_;
  }
  template <typename Node>
  std::pair<bool, Priority> do_intersect_with_priority(const CgalSegment& s, const Node& node) const {
    const double d = segment_box_lower_bound(s, node.bbox());
    return {d < best_, -d};
  }
  double best() const { return best_; }

 private:
  double best_;
};

/// Whether every undirected edge is shared by exactly two triangles running it in opposite
/// directions (a closed, consistently oriented surface).
bool closed_and_oriented(const TriangleMesh& mesh) {
  // Each edge as (lower index, higher index, direction bit): sorted, every edge must come
  // exactly twice, once each way.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      const int a = t[i];
      const int b = t[(i + 1) % 3];
      if (a == b) return false;
      const auto lo = static_cast<std::uint64_t>(std::min(a, b));
      const auto hi = static_cast<std::uint64_t>(std::max(a, b));
      edges.push_back((lo << 33) | (hi << 1) | (a < b ? 0u : 1u));
    }
  }
  if (edges.empty()) return false;
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size(); i += 2) {
    if (i + 1 >= edges.size() || (edges[i] | 1u) != edges[i + 1] || (edges[i] & 1u) != 0u) return false;
    if (i + 2 < edges.size() && (edges[i + 2] >> 1) == (edges[i] >> 1)) return false;  // a third face
  }
  return true;
}

}  // namespace

struct MeshSurface::Tree {
  std::vector<Triangle> triangles;
  AabbTree tree;
  bool closed = false;
  double diagonal = 0.0;
};

MeshSurface::MeshSurface(const TriangleMesh& mesh) : tree_(std::make_unique<Tree>()) {
  const int n = static_cast<int>(mesh.vertices.size());
  tree_->triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int index : t) {
      if (index < 0 || index >= n) {
        throw std::invalid_argument("MeshSurface: vertex index " + std::to_string(index) + " out of range [0, " +
                                    std::to_string(n) + ")");
      }
    }
    const Triangle triangle(to_point(mesh.vertices[t[0]]), to_point(mesh.vertices[t[1]]), to_point(mesh.vertices[t[2]]));
    if (!triangle.is_degenerate()) tree_->triangles.push_back(triangle);
  }
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();
  if (!tree_->triangles.empty()) {
    tree_->tree.accelerate_distance_queries();
    const CGAL::Bbox_3 box = tree_->tree.bbox();
    tree_->diagonal = std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
  }
  tree_->closed = closed_and_oriented(mesh);
}

MeshSurface::~MeshSurface() = default;
MeshSurface::MeshSurface(MeshSurface&&) noexcept = default;
MeshSurface& MeshSurface::operator=(MeshSurface&&) noexcept = default;

bool MeshSurface::closed() const { return tree_->closed; }

bool MeshSurface::contains(const Vec3& p_W) const {
  if (!tree_->closed || tree_->triangles.empty()) return false;
  const CGAL::Bbox_3 box = tree_->tree.bbox();
  for (int i = 0; i < 3; ++i) {
    if (p_W[i] < box.min(i) || p_W[i] > box.max(i)) return false;
  }
  // Parity of the crossings of a ray; a ray that meets an edge or a vertex (a crossing near
  // a triangle's boundary) is ambiguous and another direction is tried.
  static constexpr std::array<std::array<double, 3>, 6> kDirections{{{0.5773, 0.5774, 0.5775},
                                                                     {-0.3141, 0.8523, 0.4183},
                                                                     {0.7071, -0.2236, -0.6708},
                                                                     {-0.6124, -0.5345, 0.5828},
                                                                     {0.1357, 0.2468, -0.9592},
                                                                     {0.9211, 0.3090, 0.2367}}};
  const Point p = to_point(p_W);
  int votes_inside = 0;
  int votes = 0;
  for (const auto& d : kDirections) {
    const Ray ray(p, Kernel::Vector_3(d[0], d[1], d[2]));
    std::vector<AabbTree::Primitive_id> hits;
    tree_->tree.all_intersected_primitives(ray, std::back_inserter(hits));
    bool ambiguous = false;
    int crossings = 0;
    for (const auto& id : hits) {
      const Triangle& t = *id;
      // Barycentric coordinates of the crossing, from the signed volumes of the ray with the edges.
      const Kernel::Vector_3 dir = ray.to_vector();
      const Kernel::Vector_3 e1 = t.vertex(1) - t.vertex(0);
      const Kernel::Vector_3 e2 = t.vertex(2) - t.vertex(0);
      const Kernel::Vector_3 h = CGAL::cross_product(dir, e2);
      const double det = e1 * h;
      const double scale = std::sqrt(e1.squared_length() * h.squared_length());
      if (std::abs(det) <= 1e-12 * scale) {
        ambiguous = true;
        break;
      }
      const Kernel::Vector_3 s = p - t.vertex(0);
      const double bu = (s * h) / det;
      const Kernel::Vector_3 q = CGAL::cross_product(s, e1);
      const double bv = (dir * q) / det;
      const double bw = 1.0 - bu - bv;
      constexpr double kEdge = 1e-9;
      if (bu < kEdge || bv < kEdge || bw < kEdge) {
        ambiguous = true;
        break;
      }
      ++crossings;
    }
    if (ambiguous) continue;
    ++votes;
    if (crossings % 2 == 1) ++votes_inside;
    if (votes == 3) break;
  }
  return votes > 0 && 2 * votes_inside > votes;
}

double MeshSurface::distance(const Vec3& p_W) const {
  if (tree_->triangles.empty()) return std::numeric_limits<double>::infinity();
  if (contains(p_W)) return 0.0;
  return std::sqrt(tree_->tree.squared_distance(to_point(p_W)));
}

double MeshSurface::surface_distance(const Vec3& p_W) const {
  if (tree_->triangles.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(tree_->tree.squared_distance(to_point(p_W)));
}

double MeshSurface::distance(const Segment& s_W) const {
  if (tree_->triangles.empty()) return std::numeric_limits<double>::infinity();
  const CgalSegment s(to_point(s_W.a), to_point(s_W.b));
  if (s.is_degenerate()) return distance(s_W.a);
  if (tree_->tree.do_intersect(s)) return 0.0;
  if (contains(s_W.a)) return 0.0;  // not crossing the surface: wholly inside or wholly outside
  // An upper bound from the nearest triangle to the midpoint, then the exact search below it.
  const Point mid = CGAL::midpoint(s.source(), s.target());
  const Triangle& near = *tree_->tree.closest_point_and_primitive(mid).second;
  SegmentClosest traits(squared_distance_apart(s, near) * (1.0 + 1e-12) + 1e-300);
  tree_->tree.traversal_with_priority(s, traits);
  return std::sqrt(traits.best());
}

}  // namespace rrsim
