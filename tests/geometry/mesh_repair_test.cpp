// Repair of triangle soups: what is merged, removed, split and turned, counted exactly on
// small soups built from boxes; closed solids come out with a positive signed volume.

#include "rrsim/geometry/mesh_repair.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace rrsim {
namespace {

// The box [lo, hi], its 12 triangles counter-clockwise seen from outside, vertices not shared
// with any other box (offset into `m`).
void add_box(TriangleMesh& m, const Vec3& lo, const Vec3& hi, bool inward = false) {
  const int base = static_cast<int>(m.vertices.size());
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
  const int t[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : t) m.triangles.push_back({base + f[0], base + (inward ? f[2] : f[1]), base + (inward ? f[1] : f[2])});
}

double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

// Every corner of every triangle its own vertex, as an STL soup has them.
TriangleMesh unshared(const TriangleMesh& m) {
  TriangleMesh out;
  for (const auto& t : m.triangles) {
    const int b = static_cast<int>(out.vertices.size());
    for (int c : t) out.vertices.push_back(m.vertices[c]);
    out.triangles.push_back({b, b + 1, b + 2});
  }
  return out;
}

TEST(MeshRepair, SoupOfACubeIsMergedAndClosed) {
  TriangleMesh cube;
  add_box(cube, Vec3(0, 0, 0), Vec3(1, 2, 3));
  const RepairedMesh r = repair_mesh(unshared(cube));
  EXPECT_EQ(r.report.merged_vertices, 36u - 8u);
  EXPECT_EQ(r.mesh.vertices.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_EQ(r.report.border_edges, 0u);
  EXPECT_EQ(r.report.components, 1u);
  EXPECT_EQ(r.report.reoriented_triangles, 0u);
  EXPECT_NEAR(signed_volume(r.mesh), 6.0, 1e-12);
}

TEST(MeshRepair, InsideOutComponentIsTurnedAndTheOtherKept) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  add_box(m, Vec3(3, 0, 0), Vec3(5, 1, 1), /*inward=*/true);
  const RepairedMesh r = repair_mesh(m);
  EXPECT_EQ(r.report.components, 2u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_EQ(r.report.reoriented_triangles, 12u);
  EXPECT_NEAR(signed_volume(r.mesh), 1.0 + 2.0, 1e-12);
}

// A box in a box with both facing out: the whole mesh is closed, CGAL orients the inner one as
// a void, so the volume is the shell's.
TEST(MeshRepair, NestedBoxesBoundAShell) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(4, 4, 4));
  add_box(m, Vec3(1, 1, 1), Vec3(2, 2, 2));
  const RepairedMesh r = repair_mesh(m);
  EXPECT_TRUE(r.report.closed);
  EXPECT_EQ(r.report.reoriented_triangles, 12u);
  EXPECT_NEAR(signed_volume(r.mesh), 64.0 - 1.0, 1e-12);
}

TEST(MeshRepair, OpenBoxCountsItsBorder) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the top
  const RepairedMesh r = repair_mesh(m);
  EXPECT_FALSE(r.report.closed);
  EXPECT_EQ(r.report.border_edges, 4u);
  EXPECT_EQ(r.mesh.triangles.size(), 10u);
}

TEST(MeshRepair, DegenerateAndDuplicateTrianglesAreRemoved) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  m.vertices.emplace_back(0.5, 0, 0);                   // on the edge from vertex 0 to 1
  m.triangles.push_back({0, 8, 1});                      // collinear
  m.triangles.push_back({0, 0, 1});                      // repeated corner
  m.triangles.push_back(m.triangles[5]);                 // same corners, same order
  m.triangles.push_back({m.triangles[6][0], m.triangles[6][2], m.triangles[6][1]});  // reversed copy
  const RepairedMesh r = repair_mesh(m);
  EXPECT_EQ(r.report.degenerate_triangles, 2u);
  EXPECT_EQ(r.report.duplicate_triangles, 2u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
  EXPECT_EQ(r.mesh.vertices.size(), 8u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_NEAR(signed_volume(r.mesh), 1.0, 1e-12);
}

// Three boxes sharing one edge line: each shared edge has four triangles on it.
TEST(MeshRepair, EdgeSharedByFourTrianglesIsNonManifold) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  add_box(m, Vec3(1, 1, 0), Vec3(2, 2, 1));
  const RepairedMesh r = repair_mesh(unshared(m));
  EXPECT_EQ(r.report.non_manifold_edges, 1u);  // x = y = 1, z in [0, 1]
  EXPECT_GT(r.report.non_manifold_vertices, 0u);
  EXPECT_EQ(r.mesh.triangles.size(), 24u);
  EXPECT_NEAR(signed_volume(r.mesh), 2.0, 1e-12);
}

TEST(MeshRepair, BoxesTouchingAtACornerAreSplitThere) {
  TriangleMesh m;
  add_box(m, Vec3(0, 0, 0), Vec3(1, 1, 1));
  add_box(m, Vec3(1, 1, 1), Vec3(2, 2, 2));
  const RepairedMesh r = repair_mesh(unshared(m));
  EXPECT_EQ(r.report.non_manifold_edges, 0u);
  EXPECT_EQ(r.report.non_manifold_vertices, 1u);
  EXPECT_EQ(r.mesh.vertices.size(), 16u);
  EXPECT_TRUE(r.report.closed);
  EXPECT_NEAR(signed_volume(r.mesh), 2.0, 1e-12);
}

TEST(MeshRepair, EmptyAndAllDegenerateSoupsGiveAnEmptyMesh) {
  EXPECT_TRUE(repair_mesh(TriangleMesh{}).mesh.triangles.empty());
  TriangleMesh line;
  line.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  line.triangles = {{0, 1, 2}};
  const RepairedMesh r = repair_mesh(line);
  EXPECT_TRUE(r.mesh.triangles.empty());
  EXPECT_EQ(r.report.degenerate_triangles, 1u);
}

TEST(MeshRepair, BadIndexOrCoordinateIsRefused) {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  m.triangles = {{0, 1, 3}};
  EXPECT_THROW(repair_mesh(m), std::invalid_argument);
  m.triangles = {{0, 1, 2}};
  m.vertices[1].x() = std::nan("");
  EXPECT_THROW(repair_mesh(m), std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
