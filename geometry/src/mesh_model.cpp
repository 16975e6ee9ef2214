// model_mesh: each connected component gets the tightest of its candidate models (plain slab,
// slab with openings along each box axis, ball, pillar along each axis), or is split when none
// fills it; side-by-side slabs are merged into walls with a gap; then the model is measured.

#include "rrsim/geometry/mesh_model.hpp"

#include "mesh_model_parts.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rrsim {
namespace {

constexpr double kGoodFill = 0.7;      // below this fraction of the model's volume, try a split...
constexpr double kSplitGain = 0.85;    // ...and take it when its volume is below this fraction
constexpr double kLooseBox = 0.5;      // a box this empty and...
constexpr double kPlanarShare = 0.5;   // ...this little of the area facing its axes: try CGAL's box,
constexpr std::size_t kOptimalBoxTriangles = 64;  // for a component this large,
constexpr int kOptimalBoxes = 1;                  // this many times per object (20 ms or more each)

void check_indices(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int index : t) {
      if (index < 0 || index >= n) {
        throw std::invalid_argument("model_mesh: vertex index " + std::to_string(index) + " out of range [0, " +
                                    std::to_string(n) + ")");
      }
    }
  }
  for (const Vec3& p : mesh.vertices) {
    if (!p.allFinite()) throw std::invalid_argument("model_mesh: a vertex is not finite");
  }
}

mesh_model::Candidate model_component(const TriangleMesh& component, const MeshSurface& surface,
                                      const MeshModelOptions& options, int& optimal_boxes_left) {
  using namespace mesh_model;
  // The box: cheap frames first (world, principal axes, the largest face groups); CGAL's optimal
  // box only for a part those leave loose and that has no dominant planar faces.
  std::vector<Vec3> normals;
  normals.reserve(component.triangles.size());
  for (const auto& t : component.triangles) {
    const Vec3& a = component.vertices[t[0]];
    normals.push_back((component.vertices[t[1]] - a).cross(component.vertices[t[2]] - a));
  }
  const FaceGroups groups = group_faces(normals);
  std::vector<double> area_of_group(groups.directions.size(), 0.0);
  for (std::size_t f = 0; f < normals.size(); ++f) {
    if (groups.group_of_face[f] >= 0) area_of_group[groups.group_of_face[f]] += normals[f].norm();
  }
  std::vector<Eigen::Matrix3d> frames;
  if (const auto axes = face_axes(groups, area_of_group)) frames.push_back(*axes);
  const double volume = enclosed_volume(component);
  Box box = oriented_box(component.vertices, frames);
  if (optimal_boxes_left > 0 && component.triangles.size() >= kOptimalBoxTriangles &&
      volume < kLooseBox * box.volume() && face_share(groups, area_of_group, box.axes) < kPlanarShare) {
    --optimal_boxes_left;
    box = oriented_box(component.vertices, frames, true);
  }
  Candidate best = cover_part(component.vertices, box);
  auto consider = [&](Candidate c) {
    if (c.volume < best.volume) best = std::move(c);
  };
  for (int axis = 0; axis < 3; ++axis) {
    if (auto slab = fit_slab(component, box, axis, surface, options)) consider(std::move(*slab));
  }
  if (volume < kGoodFill * best.volume) {
    Candidate parts = split_into_boxes(component, options);
    if (parts.volume < kSplitGain * best.volume) best = std::move(parts);
  }
  return best;
}

}  // namespace

MeshModel model_mesh(const TriangleMesh& mesh, const MeshModelOptions& options) {
  if (mesh.triangles.empty()) throw std::invalid_argument("model_mesh: the mesh has no triangle");
  if (!(options.coverage_tolerance >= 0.0)) throw std::invalid_argument("model_mesh: coverage_tolerance is negative or NaN");
  check_indices(mesh);
  const auto start = std::chrono::steady_clock::now();
  MeshModel model;
  Vec3 lo = mesh.vertices.front();
  Vec3 hi = lo;
  for (const Vec3& p : mesh.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Welding joins the copies of a vertex; it moves a vertex by less than a tenth of the tolerance.
  const double diagonal = std::max(1.0, (hi - lo).norm());
  const double weld = std::max(1e-12 * diagonal, std::min(1e-9 * diagonal, 0.1 * options.coverage_tolerance));
  const MeshSurface surface(mesh);
  std::vector<TriangleMesh> components = mesh_model::connected_components(mesh, weld);
  if (components.empty()) components.push_back(mesh);  // every triangle collapsed to a point: its points
  int optimal_boxes_left = options.optimal_boxes ? kOptimalBoxes : 0;
  for (const TriangleMesh& component : components) {
    for (auto& p : model_component(component, surface, options, optimal_boxes_left).primitives) {
      model.primitives.push_back(std::move(p));
    }
  }
  mesh_model::merge_slab_pairs(model.primitives);
  mesh_model::measure_model(mesh, surface, options, model);
  if (model.coverage < 1.0) {
    std::ostringstream text;
    text << "coverage " << model.coverage << ": a mesh point lies " << model.worst_outside << " m outside the model";
    model.warnings.push_back(text.str());
  }
  model.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return model;
}

}  // namespace rrsim
