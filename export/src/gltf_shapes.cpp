#include "gltf_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rrsim::gltf_detail {
namespace {

int add(TriangleMesh& m, const Vec3& p) {
  m.vertices.push_back(p);
  return static_cast<int>(m.vertices.size()) - 1;
}

// A convex polygon in the wall plane, counter-clockwise.
using Polygon2 = std::vector<Vec2>;

// The v interval [lo, hi] of a convex polygon over the open strip (x0, x1), as the two edges
// that bound it there (indices of their first corners); false when the polygon misses the strip.
struct Chain {
  int lower = -1;
  int upper = -1;
};

double edge_v(const Polygon2& p, int e, double x) {
  const Vec2& a = p[e];
  const Vec2& b = p[(e + 1) % p.size()];
  if (x == a.x()) return a.y();
  if (x == b.x()) return b.y();
  return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
}

bool chains_over(const Polygon2& p, double xm, Chain& c) {
  double lo = INFINITY, hi = -INFINITY;
  for (int e = 0; e < static_cast<int>(p.size()); ++e) {
    const Vec2& a = p[e];
    const Vec2& b = p[(e + 1) % p.size()];
    if ((a.x() < xm) == (b.x() < xm)) continue;
    const double v = edge_v(p, e, xm);
    if (v < lo) lo = v, c.lower = e;
    if (v > hi) hi = v, c.upper = e;
  }
  return c.lower >= 0 && c.upper >= 0 && c.lower != c.upper;
}

// The solid between the faces s = -h and s = +h over one cell of the wall plane.
class SlabBuilder {
 public:
  SlabBuilder(const Wall& w, TriangleMesh& out) : w_(w), out_(out), h_(w.thickness / 2) {}

  Vec3 at(const Vec2& uv, double s) const { return w_.center + uv.x() * w_.u + uv.y() * w_.v + s * w_.normal; }

  // Front (+normal) and back faces of a convex counter-clockwise polygon in (u, v) (u x v =
  // normal): two triangles for a quad, else a fan about its centroid, so that corners lying on
  // an edge (where a neighbouring strip has a vertex) are used and no T-junction remains.
  void face(const std::vector<Vec2>& polygon) {
    if (polygon.size() == 4) {
      tri({polygon[0], polygon[1], polygon[2]});
      tri({polygon[0], polygon[2], polygon[3]});
      return;
    }
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : polygon) c += p;
    c /= static_cast<double>(polygon.size());
    for (std::size_t k = 0; k < polygon.size(); ++k) tri({c, polygon[k], polygon[(k + 1) % polygon.size()]});
  }

  // The side face along the boundary edge a -> b of the solid's cross-section (solid on the left).
  void side(const Vec2& a, const Vec2& b) {
    if ((b - a).norm() <= 0.0) return;
    const int ap = add(out_, at(a, h_)), am = add(out_, at(a, -h_));
    const int bp = add(out_, at(b, h_)), bm = add(out_, at(b, -h_));
    out_.triangles.push_back({ap, am, bm});
    out_.triangles.push_back({ap, bm, bp});
  }

 private:
  void tri(const std::array<Vec2, 3>& p) {
    const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
    if (e1.x() * e2.y() - e1.y() * e2.x() <= 0.0) return;  // zero area
    const int f0 = add(out_, at(p[0], h_)), f1 = add(out_, at(p[1], h_)), f2 = add(out_, at(p[2], h_));
    out_.triangles.push_back({f0, f1, f2});
    const int b0 = add(out_, at(p[0], -h_)), b1 = add(out_, at(p[1], -h_)), b2 = add(out_, at(p[2], -h_));
    out_.triangles.push_back({b0, b2, b1});
  }

  const Wall& w_;
  TriangleMesh& out_;
  double h_;
};

// One piece of a wall between gaps: the rectangle [u0, u1] x [v0, v1] minus convex holes,
// cut into vertical strips at every corner of a hole; each strip is trapezoids between holes.
void piece(SlabBuilder& slab, double u0, double u1, double v0, double v1, const std::vector<Polygon2>& holes) {
  std::vector<double> xs{u0, u1};
  for (const Polygon2& h : holes)
    for (const Vec2& p : h) xs.push_back(std::clamp(p.x(), u0, u1));
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // Each hole's leftmost and rightmost corner (unique: corners at angles 0 and pi).
  std::vector<Vec2> leftmost, rightmost;
  for (const Polygon2& h : holes) {
    leftmost.push_back(*std::min_element(h.begin(), h.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); }));
    rightmost.push_back(*std::max_element(h.begin(), h.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); }));
  }
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double x0 = xs[k], x1 = xs[k + 1], xm = 0.5 * (x0 + x1);
    struct Span {
      double lo0, lo1, hi0, hi1;
    };
    std::vector<Span> spans;
    for (const Polygon2& h : holes) {
      Chain c;
      if (!chains_over(h, xm, c)) continue;
      spans.push_back({edge_v(h, c.lower, x0), edge_v(h, c.lower, x1), edge_v(h, c.upper, x0), edge_v(h, c.upper, x1)});
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.lo0 + a.lo1 < b.lo0 + b.lo1; });
    // Cells between consecutive holes: bottom from the previous hole's top (or v0), top at the
    // next hole's bottom (or v1).
    double b0 = v0, b1 = v0;
    for (std::size_t j = 0; j <= spans.size(); ++j) {
      const double t0 = j < spans.size() ? spans[j].lo0 : v1;
      const double t1 = j < spans.size() ? spans[j].lo1 : v1;
      const Vec2 bl(x0, b0), br(x1, b1), tr(x1, t1), tl(x0, t0);
      // Corners of holes that only touch this strip at its sides, where the cell must have a vertex.
      std::vector<Vec2> right, left;
      for (std::size_t h = 0; h < holes.size(); ++h) {
        if (leftmost[h].x() == x1 && leftmost[h].y() > b1 && leftmost[h].y() < t1) right.push_back(leftmost[h]);
        if (rightmost[h].x() == x0 && rightmost[h].y() > b0 && rightmost[h].y() < t0) left.push_back(rightmost[h]);
      }
      std::sort(right.begin(), right.end(), [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
      std::sort(left.begin(), left.end(), [](const Vec2& a, const Vec2& b) { return a.y() > b.y(); });
      std::vector<Vec2> cell{bl, br};
      cell.insert(cell.end(), right.begin(), right.end());
      cell.push_back(tr);
      cell.push_back(tl);
      cell.insert(cell.end(), left.begin(), left.end());
      slab.face(cell);
      slab.side(bl, br);
      slab.side(tr, tl);
      if (x0 == u0) slab.side(tl, bl);
      if (x1 == u1) slab.side(br, tr);
      if (j < spans.size()) b0 = spans[j].hi0, b1 = spans[j].hi1;
    }
  }
}

}  // namespace

TriangleMesh capsule_mesh(double radius, double length, const Tessellation& t) {
  TriangleMesh m;
  const int n = std::max(3, t.slices), s = std::max(1, t.rings);
  const int south = add(m, Vec3(0, 0, -radius));
  // Rings from the south pole up: s in the lower hemisphere (the last one the equator at z = 0),
  // then s in the upper one (the first the equator at z = length).
  std::vector<int> ring_start;
  for (int half = 0; half < 2; ++half)
    for (int k = 0; k < s; ++k) {
      const double phi = half == 0 ? -M_PI / 2 + (k + 1) * (M_PI / 2) / s : k * (M_PI / 2) / s;
      const double z = radius * std::sin(phi) + (half == 0 ? 0.0 : length);
      ring_start.push_back(static_cast<int>(m.vertices.size()));
      for (int j = 0; j < n; ++j) {
        const double a = 2 * M_PI * j / n;
        m.vertices.emplace_back(radius * std::cos(phi) * std::cos(a), radius * std::cos(phi) * std::sin(a), z);
      }
    }
  const int north = add(m, Vec3(0, 0, length + radius));
  for (int j = 0; j < n; ++j) m.triangles.push_back({south, ring_start.front() + (j + 1) % n, ring_start.front() + j});
  for (std::size_t r = 0; r + 1 < ring_start.size(); ++r) {
    if (length <= 0.0 && static_cast<int>(r) == s - 1) continue;  // the two equators coincide
    const int a = ring_start[r], b = ring_start[r + 1];
    for (int j = 0; j < n; ++j) {
      const int j1 = (j + 1) % n;
      m.triangles.push_back({a + j, a + j1, b + j1});
      m.triangles.push_back({a + j, b + j1, b + j});
    }
  }
  for (int j = 0; j < n; ++j) m.triangles.push_back({north, ring_start.back() + j, ring_start.back() + (j + 1) % n});
  return m;
}

TriangleMesh wall_mesh(const Wall& wall, const Tessellation& t) {
  TriangleMesh out;
  SlabBuilder slab(wall, out);
  const double w2 = wall.size.x() / 2, h2 = wall.size.y() / 2;
  // Pieces between the gaps, left to right.
  std::vector<std::pair<double, double>> cuts;
  for (const Opening& o : wall.openings)
    if (o.type == OpeningType::gap) cuts.emplace_back(o.at.x() - o.half_width, o.at.x() + o.half_width);
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> pieces;
  double left = -w2;
  for (const auto& [a, b] : cuts) {
    if (a > left) pieces.emplace_back(left, std::min(a, w2));
    left = std::max(left, b);
  }
  if (left < w2) pieces.emplace_back(left, w2);

  const int n = std::max(3, t.slices);
  for (const auto& [u0, u1] : pieces) {
    std::vector<Polygon2> holes;
    for (const Opening& o : wall.openings) {
      if (o.type != OpeningType::hole || o.at.x() <= u0 || o.at.x() >= u1) continue;
      // Circumscribed, with a corner at angle 0 and pi so no edge is vertical; kept inside the piece.
      const double room = std::min({o.at.x() - u0, u1 - o.at.x(), o.at.y() + h2, h2 - o.at.y()});
      const double r = std::min(o.half_width / std::cos(M_PI / n), room);
      Polygon2 p;
      // Mirror-symmetric about the hole's u axis, so corners above and below share their u
      // exactly and no strip of rounding width appears.
      for (int k = 0; k < n; ++k) {
        const int m = std::min(k, n - k);
        const double du = r * std::cos(2 * M_PI * m / n), dv = r * std::sin(2 * M_PI * m / n);
        p.emplace_back(o.at.x() + du, o.at.y() + (k <= n / 2 ? dv : -dv));
      }
      holes.push_back(std::move(p));
    }
    piece(slab, u0, u1, -h2, h2, holes);
  }
  return out;
}

}  // namespace rrsim::gltf_detail
