#include "export_command.hpp"

#include "output_file.hpp"

#include "rrsim/export/gltf_export.hpp"
#include "rrsim/export/urdf_export.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_import.hpp"
#include "rrsim/import/result_files.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <iostream>
#include <memory>

namespace rrsim::cli {
namespace {

struct ExportOptions {
  std::string scene;
  std::string urdf;
  std::string gltf;
  std::string solutions;
  std::string path;
};

// Mesh obstacles the loader left without triangles are read here (relative to the scene file).
void load_missing_meshes(Scene& scene) {
  for (MeshObstacle& m : scene.meshes) {
    if (m.mesh) continue;
    std::filesystem::path file = m.file;
    if (file.is_relative() && !scene.source.empty()) file = scene.source.parent_path() / file;
    MeshImportOptions import_options;
    import_options.scale = m.scale;
    import_options.pose = m.pose;
    auto all = std::make_shared<TriangleMesh>();
    for (const MeshObject& o : import_mesh(file, import_options).objects) {
      const int base = static_cast<int>(all->vertices.size());
      all->vertices.insert(all->vertices.end(), o.mesh.vertices.begin(), o.mesh.vertices.end());
      for (const auto& t : o.mesh.triangles) all->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    m.mesh = std::move(all);
  }
}

// The configuration shown: the first solution, the path's first waypoint, the start, or zero.
GltfExportOptions gltf_content(const Scene& scene, const ExportOptions& options) {
  GltfExportOptions out;
  const int n = scene.robot.dof();
  out.q = scene.start ? *scene.start : Eigen::VectorXd::Zero(n);
  if (!options.solutions.empty()) {
    const SolutionsFile file = read_solutions_file(options.solutions, n);
    if (file.solutions.empty()) throw InputError(options.solutions, 0, "solutions", "no solution to show");
    out.q = file.solutions.front().q;
  }
  if (!options.path.empty()) {
    const PathFile file = read_path_file(options.path, n);
    out.q = file.q.front();
    out.motion = GltfMotion{file.t, file.q};
  }
  return out;
}

int run_export(const ExportOptions& options) {
  Scene scene = load_scene(options.scene);
  if (!options.urdf.empty()) {
    write_output(options.urdf, chain_to_urdf(scene.robot, scene.name));
    std::cout << "wrote " << options.urdf << " (" << scene.robot.dof() << " revolute joints)\n";
  }
  if (!options.gltf.empty()) {
    const GltfExportOptions content = gltf_content(scene, options);
    load_missing_meshes(scene);
    for (const ExportedFile& f : scene_to_gltf(scene, content, options.gltf)) write_output(f.path.string(), f.bytes);
    std::cout << "wrote " << options.gltf << " (" << scene.robot.dof() << " joint nodes, " << scene.obstacles.size()
              << " obstacles, " << scene.meshes.size() << " meshes"
              << (content.motion ? ", animation of " + std::to_string(content.motion->t.size()) + " waypoints" : "")
              << ")\n";
  }
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export", "Write the scene's robot as URDF, or the whole scene as glTF 2.0 (at a solution, or animated along a path)");
  command->add_option("scene", options->scene, "rrsim-scene/1 file")->required();
  CLI::Option* urdf = command->add_option("--urdf", options->urdf, "write the robot as URDF to this file");
  CLI::Option* gltf = command->add_option(
      "--gltf", options->gltf,
      "write the scene as glTF 2.0 to this file: .glb one binary file, .gltf JSON with a .bin beside it; "
      "z up in rrsim becomes glTF's y up");
  CLI::Option* solutions = command->add_option(
      "--solutions", options->solutions, "rrsim-solutions/1 file: the glTF shows its first solution (default: the start, or zero)");
  CLI::Option* path = command->add_option(
      "--path", options->path, "rrsim-path/1 file: the glTF animates it (rotation keys per joint at its time stamps)");
  solutions->excludes(path);
  solutions->needs(gltf);
  path->needs(gltf);
  command->callback([options, &exit_code, urdf, gltf] {
    if (urdf->count() == 0 && gltf->count() == 0) throw CLI::RequiredError("--urdf or --gltf");
    exit_code = run_export(*options);
  });
}

}  // namespace rrsim::cli
