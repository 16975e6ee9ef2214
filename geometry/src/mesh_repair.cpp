#include "rrsim/geometry/mesh_repair.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/exceptions.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rrsim {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

using Corner = std::array<double, 3>;
using CornerKey = std::array<Corner, 3>;

Corner corner(const Point& p) { return {p.x(), p.y(), p.z()}; }

// A triangle keyed by its corners in sorted order, with whether the given cyclic order is the
// even permutation of the sorted one: two triangles on the same corners agree in orientation
// exactly when their parities are equal.
std::pair<CornerKey, bool> oriented_key(Corner a, Corner b, Corner c) {
  CornerKey k{a, b, c};
  std::array<int, 3> idx{0, 1, 2};
  std::sort(idx.begin(), idx.end(), [&](int i, int j) { return k[i] < k[j]; });
  const CornerKey sorted{k[idx[0]], k[idx[1]], k[idx[2]]};
  // (0 1 2), (1 2 0), (2 0 1) are the even permutations.
  const bool even = (idx[0] == 0 && idx[1] == 1) || (idx[0] == 1 && idx[1] == 2) || (idx[0] == 2 && idx[1] == 0);
  return {sorted, even};
}

std::size_t remove_degenerate(const std::vector<Point>& points, std::vector<Polygon>& polygons) {
  const std::size_t before = polygons.size();
  polygons.erase(std::remove_if(polygons.begin(), polygons.end(),
                                [&](const Polygon& t) {
                                  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
                                         CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]);
                                }),
                 polygons.end());
  return before - polygons.size();
}

std::size_t count_non_manifold_edges(const std::vector<Polygon>& polygons) {
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (const Polygon& t : polygons)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      ++uses[std::minmax(a, b)];
    }
  return static_cast<std::size_t>(std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second > 2; }));
}

// Each closed component with a negative volume is reversed; when the whole mesh is closed CGAL
// decides the nesting (a void inside a solid faces inward) where it can.
void orient_outward(Mesh& mesh, MeshRepairReport& report) {
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
  report.components = PMP::connected_components(mesh, component);
  if (report.closed) {
    // CGAL requires a mesh free of self-intersections here and asserts on some that are not
    // (a folded mutant); such a mesh is oriented component by component as an open one is.
    try {
      PMP::orient_to_bound_a_volume(mesh);
      return;
    } catch (const CGAL::Failure_exception&) {
    }
  }
  std::vector<bool> has_border(report.components, false);
  std::vector<double> volume(report.components, 0.0);
  for (Mesh::Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) has_border[component[mesh.face(mesh.opposite(h))]] = true;
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<Point, 3> p;
    int k = 0;
    for (Mesh::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f))) p[k++] = mesh.point(v);
    volume[component[f]] += CGAL::scalar_product(p[0] - CGAL::ORIGIN, CGAL::cross_product(p[1] - CGAL::ORIGIN, p[2] - CGAL::ORIGIN));
  }
  std::vector<Mesh::Face_index> flip;
  for (Mesh::Face_index f : mesh.faces())
    if (!has_border[component[f]] && volume[component[f]] < 0.0) flip.push_back(f);
  if (!flip.empty()) PMP::reverse_face_orientations(flip, mesh);
}

}  // namespace

RepairedMesh repair_mesh(const TriangleMesh& soup) {
  std::vector<Point> points;
  points.reserve(soup.vertices.size());
  for (const Vec3& v : soup.vertices) {
    if (!v.allFinite()) throw std::invalid_argument("repair_mesh: a vertex is not finite");
    points.emplace_back(v.x(), v.y(), v.z());
  }
  std::vector<Polygon> polygons;
  polygons.reserve(soup.triangles.size());
  std::map<CornerKey, bool> given;  // the input orientation of each triangle, by its corners
  for (const auto& t : soup.triangles) {
    for (int c : t)
      if (c < 0 || static_cast<std::size_t>(c) >= points.size())
        throw std::invalid_argument("repair_mesh: vertex index " + std::to_string(c) + " out of range");
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
    const auto key = oriented_key(corner(points[t[0]]), corner(points[t[1]]), corner(points[t[2]]));
    given.emplace(key.first, key.second);
  }

  RepairedMesh out;
  MeshRepairReport& report = out.report;
  report.merged_vertices = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  report.degenerate_triangles = remove_degenerate(points, polygons);
  report.duplicate_triangles = PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  report.non_manifold_edges = count_non_manifold_edges(polygons);
  if (polygons.empty()) return out;

  const std::size_t points_before = points.size();
  PMP::orient_polygon_soup(points, polygons);
  report.non_manifold_vertices = points.size() - points_before;
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    // Not expected after orient_polygon_soup; the soup is handed on as it is rather than built.
    for (const Point& p : points) out.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
    for (const Polygon& t : polygons)
      out.mesh.triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
    report.components = 0;
    return out;
  }

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  report.border_edges = static_cast<std::size_t>(
      std::count_if(mesh.halfedges().begin(), mesh.halfedges().end(), [&](Mesh::Halfedge_index h) { return mesh.is_border(h); }));
  report.closed = report.border_edges == 0;
  orient_outward(mesh, report);

  std::map<Mesh::Vertex_index, int> index;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    index[v] = static_cast<int>(out.mesh.vertices.size());
    const Point& p = mesh.point(v);
    out.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<int, 3> t{};
    std::array<Corner, 3> c{};
    int k = 0;
    for (Mesh::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f))) {
      if (k == 3) break;
      t[k] = index[v];
      c[k++] = corner(mesh.point(v));
    }
    out.mesh.triangles.push_back(t);
    const auto key = oriented_key(c[0], c[1], c[2]);
    const auto it = given.find(key.first);
    if (it != given.end() && it->second != key.second) ++report.reoriented_triangles;
  }
  return out;
}

}  // namespace rrsim
