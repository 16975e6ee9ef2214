#include "check_command.hpp"

#include "configuration_argument.hpp"
#include "rrsim/export/check_report.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <iostream>

namespace rrsim::cli {

void add_check_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check = app.add_subcommand("check", "Validate a scene and, with --q, one configuration");
  check->add_option("scene", options->scene, "rrsim-scene/1 file (YAML or JSON)")->required();
  check->add_option("--q", options->q_degrees,
                    "configuration in degrees, comma separated (one value per joint)");
  check->add_flag("--json", options->json, "print a JSON report instead of text");
  check->callback([options, &exit_code] { exit_code = run_check(*options); });
}

int run_check(const CheckOptions& options) {
  const Scene scene = load_scene(options.scene);
  CheckResult result;
  result.scene = &scene;
  KinematicsWorkspace ws(scene.robot);
  if (scene.start) result.start = check_configuration(scene, ws, *scene.start, {.require_goal = false, .require_passages = false});
  if (!options.q_degrees.empty()) {
    result.q = parse_degrees(options.q_degrees, scene.robot.dof(), "--q");
    result.configuration = check_configuration(scene, ws, *result.q);
  }
  std::cout << (options.json ? check_report_json(result) : check_report_text(result));
  return result.configuration && !result.configuration->valid ? 1 : 0;
}

}  // namespace rrsim::cli
