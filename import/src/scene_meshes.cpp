#include "scene_meshes.hpp"

#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_file_model.hpp"

#include <algorithm>

namespace rrsim::detail {
namespace {

bool name_taken(const Scene& scene, const std::string& name) {
  const auto same = [&](const auto& obstacle) { return obstacle.name == name; };
  return std::any_of(scene.obstacles.begin(), scene.obstacles.end(), same) ||
         std::any_of(scene.meshes.begin(), scene.meshes.end(), same);
}

void model_one(Scene& scene, MeshObstacle& mesh) {
  MeshImportOptions options;
  options.scale = mesh.scale;
  options.pose = mesh.pose;
  MeshFileModel file = model_mesh_file(mesh.file, options);
  mesh.model = MeshModelSummary{};
  mesh.model.coverage = 1.0;
  mesh.model.seconds = file.seconds;
  mesh.model.warnings = std::move(file.warnings);
  double covered = 0.0;  // coverage of the whole file: the objects' fractions weighted by triangles
  for (ObjectModel& object : file.objects) {
    covered += object.model.coverage * static_cast<double>(object.triangles);
    mesh.model.worst_outside = std::max(mesh.model.worst_outside, object.model.worst_outside);
    mesh.model.hausdorff_gap = std::max(mesh.model.hausdorff_gap, object.model.hausdorff_gap);
    for (const std::string& warning : object.model.warnings) mesh.model.warnings.push_back(object.name + ": " + warning);
    for (std::size_t k = 0; k < object.model.primitives.size(); ++k) {
      const std::string name = mesh.name + "." + object.primitive_names[k];
      if (name_taken(scene, name)) {
        throw InputError(scene.source, 0, "obstacles",
                         "the model of mesh '" + mesh.name + "' makes a primitive '" + name +
                             "', a name another obstacle already has; rename that obstacle");
      }
      mesh.primitives.push_back(scene.obstacles.size());
      scene.obstacles.push_back({name, std::move(object.model.primitives[k].shape)});
    }
  }
  if (!file.mesh.triangles.empty()) mesh.model.coverage = covered / static_cast<double>(file.mesh.triangles.size());
  mesh.surface = std::make_shared<const MeshSurface>(file.mesh);
  mesh.mesh = std::make_shared<const TriangleMesh>(std::move(file.mesh));
}

}  // namespace

void model_scene_meshes(Scene& scene) {
  for (MeshObstacle& mesh : scene.meshes) model_one(scene, mesh);
}

}  // namespace rrsim::detail
