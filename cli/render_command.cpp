#include "render_command.hpp"

#include "output_file.hpp"

#include "rrsim/export/render_convergence.hpp"
#include "rrsim/export/render_path.hpp"
#include "rrsim/export/render_scene.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/result_files.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <iostream>

namespace rrsim::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string solutions;
  std::string path;
  std::string views = "front,top,side,oblique";
  std::string out = "render";
};

void say(const std::filesystem::path& file) { std::cout << "wrote " << file.string() << "\n"; }

int run_render(const RenderOptions& options) {
  const Scene scene = load_scene(options.scene);
  std::vector<View> views;
  try {
    views = parse_views(options.views);
  } catch (const std::invalid_argument& error) {
    throw InputError("", 0, "--view", error.what());
  }
  Eigen::VectorXd q = scene.start.value_or(Eigen::VectorXd::Zero(scene.robot.dof()));
  ConfigurationNotes notes;
  notes.source = scene.start ? "start configuration" : "all joints at zero (the scene has no start)";
  if (!options.solutions.empty()) {
    const SolutionsFile solutions = read_solutions_file(options.solutions, scene.robot.dof());
    if (solutions.solutions.empty()) {
      notes.source = "start configuration (the solutions file has no solution)";
    } else {
      q = solutions.solutions.front().q;
      notes.source = "solution 1 of " + std::to_string(solutions.solutions.size());
      notes.method = solutions.method.empty() ? "unknown" : solutions.method;
      notes.iterations = solutions.solutions.front().iterations ? solutions.solutions.front().iterations : solutions.iterations;
      notes.solve_us = solutions.solve_us;
    }
  }
  const std::filesystem::path dir = prepare_output_folder(options.out, "--out");
  write_png(dir / "scene.png", render_scene_sheet(scene, q, notes, views).image);
  say(dir / "scene.png");
  if (!options.path.empty()) {
    const PathFile file = read_path_file(options.path, scene.robot.dof());
    PathPicture path;
    path.t = file.t;
    path.q = file.q;
    for (const PathFileEvent& e : file.events) path.events.push_back({e.index, e.text});
    // One view for the sequence: the oblique one when asked for, else the first.
    const View view = std::find(views.begin(), views.end(), View::oblique) != views.end() ? View::oblique : views.front();
    write_png(dir / "path_sheet.png", render_path_sheet(scene, path, view).image);
    say(dir / "path_sheet.png");
    const PathVideo video = write_path_video(scene, path, view, dir / "path");
    std::cout << "wrote " << video.file.string() << " (" << video.codec << ", " << video.frames << " frames)\n";
  }
  return 0;
}

ConvergenceCurve curve_of(const Scene& scene, IkMethod method, const char* name, Rgb colour) {
  IkOptions options;
  options.method = method;
  options.record_history = true;
  const IkResult result = solve_ik(scene, options);
  ConvergenceCurve curve;
  curve.method = name;
  curve.residuals = result.history;
  curve.converged = !result.solutions.empty();
  curve.solve_us = result.solve_us;
  curve.colour = colour;
  return curve;
}

}  // namespace

void render_solve_pictures(const Scene& scene, const IkResult& result, IkMethod method, const std::filesystem::path& dir) {
  prepare_output_folder(dir, "--render");
  ConfigurationNotes notes;
  Eigen::VectorXd q = scene.start.value_or(Eigen::VectorXd::Zero(scene.robot.dof()));
  if (!result.solutions.empty()) {
    q = result.solutions.front().q;
    notes.source = "solution 1 of " + std::to_string(result.solutions.size());
    notes.method = result.method;
    notes.iterations = result.solutions.front().iterations;
    notes.solve_us = result.solve_us;
  } else {
    notes.source = "start configuration (no solution: " + result.failure + ")";
  }
  write_png(dir / "scene.png",
            render_scene_sheet(scene, q, notes, {View::front, View::top, View::side, View::oblique}).image);
  say(dir / "scene.png");
  const RenderStyle style;
  std::vector<ConvergenceCurve> curves{curve_of(scene, IkMethod::semi, "semi-analytic (the paper's sweeps)", style.semi_curve),
                                       curve_of(scene, IkMethod::newton, "Newton (damped least squares)", style.newton_curve)};
  if (method == IkMethod::automatic) {
    curves.push_back(curve_of(scene, IkMethod::automatic, "auto (Newton, sweeps as fallback)", style.other_curve));
  }
  const IkOptions defaults;
  write_png(dir / "convergence.png",
            render_convergence_plot(scene.name + ": convergence from the same analytic initial value", curves,
                                    defaults.tolerance.position, style)
                .image);
  say(dir / "convergence.png");
}

void add_render_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand("render", "Pictures: projection sheet of a configuration, path sequence and video");
  render->add_option("scene", options->scene, "rrsim-scene/1 file")->required();
  render->add_option("--solutions", options->solutions, "rrsim-solutions/1 file: draw its first solution");
  render->add_option("--path", options->path, "rrsim-path/1 file: also path_sheet.png and a video");
  render->add_option("--view", options->views, "comma-separated views: front,top,side,oblique (default all four)");
  render->add_option("--out", options->out, "output folder (default ./render)");
  render->callback([options, &exit_code] { exit_code = run_render(*options); });
}

}  // namespace rrsim::cli
