#include "export_command.hpp"

#include "output_file.hpp"

#include "rrsim/export/urdf_export.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <iostream>

namespace rrsim::cli {
namespace {

struct ExportOptions {
  std::string scene;
  std::string urdf;
};

int run_export(const ExportOptions& options) {
  const Scene scene = load_scene(options.scene);
  write_output(options.urdf, chain_to_urdf(scene.robot, scene.name));
  std::cout << "wrote " << options.urdf << " (" << scene.robot.dof() << " revolute joints)\n";
  return 0;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Write the scene's robot in another format");
  command->add_option("scene", options->scene, "rrsim-scene/1 file")->required();
  command->add_option("--urdf", options->urdf, "write the robot as URDF to this file")->required();
  command->callback([options, &exit_code] { exit_code = run_export(*options); });
}

}  // namespace rrsim::cli
