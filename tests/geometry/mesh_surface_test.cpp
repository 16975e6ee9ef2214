// MeshSurface against brute force over all triangles, with an exact segment/triangle distance
// written independently of CGAL (closest point on a triangle after Ericson, segment/segment from
// clearance.hpp, crossing by Moller-Trumbore).

#include "rrsim/geometry/mesh_surface.hpp"

#include "rrsim/geometry/clearance.hpp"

#include "mesh_files.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <random>

namespace rrsim {
namespace {


Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

bool crosses(const Segment& s, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = s.b - s.a, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-18) return false;
  const Vec3 q0 = s.a - a;
  const double u = q0.dot(h) / det;
  const Vec3 q = q0.cross(e1);
  const double v = d.dot(q) / det;
  const double t = e2.dot(q) / det;
  return u >= 0 && v >= 0 && u + v <= 1 && t >= 0 && t <= 1;
}

double brute_segment_distance(const TriangleMesh& mesh, const Segment& s) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    if (crosses(s, a, b, c)) return 0.0;
    best = std::min({best, (s.a - closest_on_triangle(s.a, a, b, c)).norm(), (s.b - closest_on_triangle(s.b, a, b, c)).norm()});
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      best = std::min(best, segment_segment_distance(s, Segment{p, q}).distance);
    }
  }
  return best;
}

double brute_point_distance(const TriangleMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    best = std::min(best, (p - closest_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])).norm());
  }
  return best;
}

TEST(MeshSurface, SegmentDistanceMatchesBruteForceOutside) {
  const TriangleMesh mesh = test::read_ascii_stl(test::kMeshFolder + "block_hole.stl", 0.001);
  const MeshSurface surface(mesh);
  ASSERT_TRUE(surface.closed());
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-0.03, 0.07);
  int touching = 0;
  int apart = 0;
  for (int i = 0; i < 400; ++i) {
    const Segment s{Vec3(coordinate(random), coordinate(random), coordinate(random)),
                    Vec3(coordinate(random), coordinate(random), coordinate(random))};
    const double expected = brute_segment_distance(mesh, s);
    const bool inside = surface.contains(s.a) && surface.contains(s.b) && expected > 0.0;
    if (inside) continue;  // wholly inside: 0 by definition, brute force gives the distance to the surface
    const double got = surface.distance(s);
    EXPECT_NEAR(got, expected, 1e-12) << "segment " << i;
    (expected == 0.0 ? touching : apart)++;
  }
  EXPECT_GT(touching, 50);
  EXPECT_GT(apart, 50);
}

TEST(MeshSurface, SegmentThroughTheHoleKeepsItsClearance) {
  const TriangleMesh mesh = test::read_ascii_stl(test::kMeshFolder + "block_hole.stl", 0.001);
  const MeshSurface surface(mesh);
  // The hole's axis: x through (y, z) = (20, 15) mm, radius 8 mm on a 48-gon.
  const Segment axis{Vec3(-0.01, 0.020, 0.015), Vec3(0.05, 0.020, 0.015)};
  EXPECT_NEAR(surface.distance(axis), brute_segment_distance(mesh, axis), 1e-12);
  EXPECT_NEAR(surface.distance(axis), 0.008 * std::cos(3.14159265358979 / 48), 5e-8);  // STL: 6 digits
}

TEST(MeshSurface, PointsInsideAreAtZeroAndOutsideMatchBruteForce) {
  const TriangleMesh mesh = test::read_ascii_stl(test::kMeshFolder + "sphere.stl", 0.001);
  const MeshSurface surface(mesh);
  ASSERT_TRUE(surface.closed());
  const Vec3 centre(0.010, 0.020, 0.030);
  EXPECT_TRUE(surface.contains(centre));
  EXPECT_EQ(surface.distance(centre), 0.0);
  EXPECT_NEAR(surface.surface_distance(centre), brute_point_distance(mesh, centre), 1e-12);
  EXPECT_EQ(surface.distance(Segment{centre, centre + Vec3(0.01, 0.0, 0.0)}), 0.0);  // wholly inside
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-0.04, 0.04);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p = centre + Vec3(coordinate(random), coordinate(random), coordinate(random));
    const double r = (p - centre).norm();
    if (std::abs(r - 0.025) < 1e-3) continue;  // the faceted surface lies within 0.25 mm of the sphere
    EXPECT_EQ(surface.contains(p), r < 0.025) << i;
    const double expected = r < 0.025 ? 0.0 : brute_point_distance(mesh, p);
    EXPECT_NEAR(surface.distance(p), expected, 1e-12) << i;
  }
}

TEST(MeshSurface, AnOpenMeshContainsNothing) {
  TriangleMesh mesh = test::read_ascii_stl(test::kMeshFolder + "sphere.stl", 0.001);
  mesh.triangles.pop_back();
  const MeshSurface surface(mesh);
  EXPECT_FALSE(surface.closed());
  EXPECT_FALSE(surface.contains(Vec3(0.010, 0.020, 0.030)));
  EXPECT_NEAR(surface.distance(Vec3(0.010, 0.020, 0.030)), 0.025, 3e-4);
}

TEST(MeshSurface, BadIndexThrows) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  mesh.triangles = {{0, 1, 3}};
  EXPECT_THROW(MeshSurface{mesh}, std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
