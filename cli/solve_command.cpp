#include "solve_command.hpp"

#include "output_file.hpp"

#include "render_command.hpp"
#include "timeout_option.hpp"

#include "rrsim/export/atomic_file.hpp"
#include "rrsim/export/solutions_json.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <filesystem>
#include <iostream>
#include <map>

namespace rrsim::cli {
namespace {

struct SolveOptions {
  std::string scene;
  std::string json;
  std::string render;
  IkMethod method = IkMethod::automatic;
  bool all = false;
  double timeout = 0.0;  ///< seconds; 0: unlimited
};

int run_solve(const SolveOptions& options) {
  const Scene scene = load_scene(options.scene);
  if (!scene.goal) throw InputError(scene.source, 0, "goal", "solve needs a goal");
  IkOptions ik;
  ik.method = options.method;
  ik.all = options.all;
  ik.deadline = deadline_after(options.timeout);
  const IkResult result = solve_ik(scene, ik);
  if (result.expired) {
    std::cerr << "rrsim: " << budget_exhausted(scene.source.string(), options.timeout, result.failure) << "\n";
    return 1;
  }
  // A failed solve leaves an existing --json file as it was (the failure goes to stderr).
  if (!options.json.empty() && !result.solutions.empty()) write_output(options.json, solutions_json(scene, result));
  if (!options.render.empty()) render_solve_pictures(scene, result, options.method, options.render);
  std::cout << solutions_summary(scene, result);
  if (result.solutions.empty()) {
    std::cerr << "rrsim: " << scene.source.string() << ": no solution: " << result.failure << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* solve = app.add_subcommand("solve", "Inverse kinematics: joint angles that reach the goal through the passages");
  solve->add_option("scene", options->scene, "rrsim-scene/1 file")->required();
  solve->add_flag("--all", options->all, "all solutions (every branch combination), sorted by clearance");
  const std::map<std::string, IkMethod> methods{
      {"auto", IkMethod::automatic}, {"semi", IkMethod::semi}, {"newton", IkMethod::newton}};
  solve->add_option("--method", options->method, "auto (default), semi (the paper's sweeps) or newton")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case));
  solve->add_option("--json", options->json, "write rrsim-solutions/1 to this file");
  solve->add_option("--render", options->render, "write scene.png and convergence.png into this folder");
  add_timeout_option(*solve, options->timeout);
  solve->callback([options, &exit_code] { exit_code = run_solve(*options); });
}

}  // namespace rrsim::cli
