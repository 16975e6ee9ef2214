#include "plan_command.hpp"

#include "configuration_argument.hpp"
#include "output_file.hpp"
#include "timeout_option.hpp"

#include "rrsim/export/atomic_file.hpp"
#include "rrsim/export/path_files.hpp"
#include "rrsim/export/render_path.hpp"
#include "rrsim/export/render_scene.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/feed_check.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/path_events.hpp"
#include "rrsim/kinematics/path_timing.hpp"
#include "rrsim/kinematics/progress.hpp"

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>

namespace rrsim::cli {
namespace {

struct PlanOptions {
  std::string scene;
  std::string json;
  std::string csv;
  std::string render;
  PathMethod method = PathMethod::pull_back;
  double step = PathOptions{}.step;
  double free_clearance = PathOptions{}.free_clearance;  ///< metres, PathOptions::free_clearance
  double max_velocity = 0.0;      ///< rad/s for every joint; 0: the scene's solver.velocity (default 1 rad/s)
  double max_acceleration = 0.0;  ///< rad/s^2 for every joint; 0: the scene's solver.acceleration (default 2)
  std::uint64_t seed = 1;
  double timeout = 0.0;  ///< seconds; 0: unlimited
  std::string hold_orientation;  ///< goal, start or R,P,Y in degrees; empty: none
  double hold_wrist_rate = PathOptions{}.hold_wrist_turn_per_metre;  ///< rad per metre of the wrist's path; 0: no limit
  std::string pull_joint;        ///< J (1..n) or auto: the joint that pulls the arm back first; empty: none (the slide alone)
  double pull_step_deg = PathOptions{}.pull_joint_step * 180.0 / M_PI;
  bool feed_check = false;       ///< where no path is found: the feed check of the first wall (feed_check.hpp)
  bool shorten = false;          ///< PathOptions::shorten = Shortening::always
  bool no_shorten = false;       ///< PathOptions::shorten = Shortening::never
  bool stop_at_waypoints = false;  ///< !PathOptions::blend
  double sample_period = BlendOptions{}.sample_period;  ///< seconds, BlendOptions::sample_period
  double blend_clearance = PathOptions{}.blend_clearance_share;  ///< PathOptions::blend_clearance_share
};

/// The tool rotation `--hold-orientation` names: the goal's, the start's, or roll,pitch,yaw in degrees.
Eigen::Matrix3d held_rotation(const Scene& scene, const std::string& choice) {
  if (choice == "goal") {
    if (!scene.goal->rotation) {
      throw InputError(scene.source, 0, "goal.rpy", "--hold-orientation goal needs a goal with an orientation (rpy)");
    }
    return *scene.goal->rotation;
  }
  if (choice == "start") return tool_pose(scene.robot, *scene.start).linear();
  // Otherwise roll,pitch,yaw in degrees (parse_degrees names the option when it is not that).
  return rpy_to_rotation(parse_degrees(choice, 3, "--hold-orientation (goal, start or roll,pitch,yaw)"));
}

/// The joint `--pull-joint` names: J in 1..n, or auto (-1, PathOptions::pull_joint).
int pulling_joint(const Scene& scene, const std::string& choice) {
  if (choice == "auto") return -1;
  int joint = 0;
  const auto [end, error] = std::from_chars(choice.data(), choice.data() + choice.size(), joint);
  if (error != std::errc() || end != choice.data() + choice.size() || joint < 1 || joint > scene.robot.dof()) {
    throw InputError(scene.source, 0, "robot.joints",
                     "--pull-joint " + choice + " is not auto or a joint of the robot (J1..J" + std::to_string(scene.robot.dof()) + ")");
  }
  return joint;
}

void render_path(const Scene& scene, const PathResult& path, const std::filesystem::path& dir) {
  prepare_output_folder(dir, "--render");
  PathPicture picture;
  picture.t = path.t;
  picture.q = path.waypoints;
  for (const PathEvent& e : path.events) picture.events.push_back({e.index, e.text});
  write_png(dir / "path_sheet.png", render_path_sheet(scene, picture, View::oblique).image);
  std::cout << "wrote " << (dir / "path_sheet.png").string() << "\n";
  const PathVideo video = write_path_video(scene, picture, View::oblique, dir / "path");
  std::cout << "wrote " << video.file.string() << " (" << video.codec << ", " << video.frames << " frames)\n";
}

/// `--render` where no path is found: stuck.png, the configuration where the method stopped on the
/// goal the message describes (PathResult::stuck_retraction), with why under it; and
/// stuck_sheet.png and stuck.mp4 (or .avi), the way back from that goal to there as a sequence
/// with its events and as a video.
void render_stuck(const Scene& scene, const PathResult& path, const std::filesystem::path& dir) {
  if (path.stuck_retraction.empty()) {
    std::cerr << "rrsim plan: --render: nothing drawn (no way back from a goal to show)\n";
    return;
  }
  prepare_output_folder(dir, "--render");
  ConfigurationNotes notes;
  const std::size_t steps = path.stuck_retraction.size() - 1;
  const bool pull_back = path.method == to_string(PathMethod::pull_back);
  notes.source = std::string("where the ") + method_phrase(pull_back ? PathMethod::pull_back : PathMethod::waypoints) +
                 " stopped, " +
                 std::to_string(steps) + (pull_back ? " proven" : " checked") + " step" + (steps == 1 ? "" : "s") +
                 " back from the goal";
  notes.remarks.push_back(path.stuck_reason);
  const std::filesystem::path file = dir / "stuck.png";
  write_png(file, render_scene_sheet(scene, path.stuck_retraction.back(), notes,
                                     {View::front, View::top, View::side, View::oblique})
                      .image);
  std::cout << "wrote " << file.string() << "\n";
  if (path.stuck_retraction.size() < 2) return;
  PathPicture way;
  way.q = path.stuck_retraction;
  way.t = time_parameterise(way.q, scene.solver.timing);
  for (const PathEvent& e : path_events(scene, way.q)) way.events.push_back({e.index, e.text});
  way.first_caption = "goal";
  way.last_caption = "where it stopped";
  way.name = "the way back from the goal";
  const std::filesystem::path sequence = dir / "stuck_sheet.png";
  write_png(sequence, render_path_sheet(scene, way, View::oblique).image);
  std::cout << "wrote " << sequence.string() << "\n";
  const PathVideo video = write_path_video(scene, way, View::oblique, dir / "stuck");
  std::cout << "wrote " << video.file.string() << " (" << video.codec << ", " << video.frames << " frames)\n";
}

/// `--feed-check`: whether the joints before the first wall can feed the arm back through it, from
/// the goals the planner tries (feed_check.hpp, its default 2-degree lattice).
std::string first_wall_feed(const Scene& scene, const PathOptions& plan) {
  std::vector<Eigen::VectorXd> goals;
  for (const PathGoal& goal : path_goals(scene, plan).goals) goals.push_back(goal.q);
  std::cerr << "rrsim plan: feed check of the first wall (a 2-degree lattice of the joints before it)\n";
  const FeedCheckOptions check;
  return describe(scene, check_first_wall_feed(scene, goals, check), check);
}

int run_plan(const PlanOptions& options) {
  const Scene scene = load_scene(options.scene);
  if (!scene.start) throw InputError(scene.source, 0, "start", "plan needs a start configuration (start: {q: [...]})");
  if (!scene.goal) throw InputError(scene.source, 0, "goal", "plan needs a goal");
  PathOptions plan;
  plan.method = options.method;
  plan.step = options.step;
  plan.free_clearance = options.free_clearance;
  plan.seed = options.seed;
  plan.timing = scene.solver.timing;
  if (options.max_velocity > 0.0) {
    plan.timing.max_velocity = options.max_velocity;
    plan.timing.velocity.clear();
  }
  if (options.max_acceleration > 0.0) {
    plan.timing.max_acceleration = options.max_acceleration;
    plan.timing.acceleration.clear();
  }
  plan.progress = at_most_every(std::chrono::seconds(1), [](const std::string& what) { std::cerr << "rrsim plan: " << what << "\n"; });
  plan.deadline = deadline_after(options.timeout);
  if (!options.hold_orientation.empty()) plan.hold_orientation = held_rotation(scene, options.hold_orientation);
  plan.hold_wrist_turn_per_metre = options.hold_wrist_rate;
  if (options.shorten) plan.shorten = Shortening::always;
  if (options.no_shorten) plan.shorten = Shortening::never;
  plan.blend = !options.stop_at_waypoints;
  plan.blending.sample_period = options.sample_period;
  plan.blend_clearance_share = options.blend_clearance;
  if (!options.pull_joint.empty()) {
    if (options.method != PathMethod::pull_back) {
      throw InputError("command line", 0, "--pull-joint", "a pulling joint needs --method pull-back");
    }
    plan.pull_joint = pulling_joint(scene, options.pull_joint);
    plan.pull_joint_step = options.pull_step_deg * M_PI / 180.0;
  }
  PathResult path;
  try {
    path = plan_path(scene, plan);
  } catch (const std::invalid_argument& error) {
    throw InputError(scene.source, 0, "start", error.what());
  }
  if (path.status == PathStatus::expired) {
    std::cerr << "rrsim: " << budget_exhausted(scene.source.string(), options.timeout, path.failure) << "\n";
    return 1;
  }
  std::cout << path_summary(scene, path);
  if (path.status != PathStatus::found) {
    std::string why = path.failure;
    if (options.feed_check) why += "; feed check: " + first_wall_feed(scene, plan);
    std::cerr << "rrsim: " << scene.source.string() << ": no path: " << why << "\n";
    if (!options.render.empty()) render_stuck(scene, path, options.render);
    return 1;
  }
  if (!options.json.empty()) write_output(options.json, path_json(scene, path));
  if (!options.csv.empty()) write_output(options.csv, path_csv(path));
  if (!options.render.empty()) render_path(scene, path, options.render);
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* plan = app.add_subcommand("plan", "Path from the scene's start to a goal solution, valid everywhere on the way");
  plan->add_option("scene", options->scene, "rrsim-scene/1 file (with a start)")->required();
  const std::map<std::string, PathMethod> methods{{"pull-back", PathMethod::pull_back},
                                                  {"waypoints", PathMethod::waypoints}};
  plan->add_option("--method", options->method,
                   "pull-back (default: the arm retreats along its own body from the goal) or waypoints "
                   "(middle configurations, subdivided where a segment is not valid)")
      ->transform(CLI::CheckedTransformer(methods, CLI::ignore_case));
  plan->add_option("--json", options->json, "write rrsim-path/1 to this file");
  plan->add_option("--csv", options->csv, "write t,q1..qn (seconds, radians) to this file");
  plan->add_option("--render", options->render,
                   "write path_sheet.png and a video into this folder; where no path is found, stuck.png: the "
                   "configuration where the pull-back (or the middle configurations) stopped on the goal the "
                   "message describes, with why, and stuck_sheet.png and a video (stuck.mp4 or stuck.avi): the way "
                   "back from that goal to there");
  plan->add_option("--step", options->step, "metres of retraction per pull-back step (default 0.015)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--free-clearance", options->free_clearance,
                   "metres above the scene's margin the arm keeps from the obstacles where it has that room: "
                   "proven as it straightens from the retracted configuration towards the start, and any "
                   "planned waypoint that keeps less is pushed off the obstacles where that raises the path's "
                   "clearance, and where the path comes closest at or near its goal, the goal solved again with "
                   "more room is tried (default 0.002; 0: validity alone, the path as planned)")
      ->check(CLI::Range(0.0, 1.0));
  plan->add_option("--pull-joint", options->pull_joint,
                   "joint J (before the first wall) that pulls the arm back first, as in the paper, or auto (each one "
                   "before the first wall pulls in turn; the one that retracts the arm furthest is taken): it turns step by step while the rest of the arm "
                   "follows, until turning it retracts the arm no more; then the slide goes on (default: no single "
                   "joint, every joint before the first wall feeds the slide)");
  plan->add_option("--pull-step", options->pull_step_deg, "degrees the pulling joint turns per step (default 1)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--max-velocity", options->max_velocity, "rad/s of every joint for the time stamps (default: the scene's solver.velocity in deg/s, "
                   "else 1 rad/s)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--max-acceleration", options->max_acceleration,
                   "rad/s^2 of every joint for the time stamps (default: the scene's solver.acceleration in "
                   "deg/s^2, else 2 rad/s^2; the blends at the corners and the stops keep it)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--hold-orientation", options->hold_orientation,
                   "the tool rotation the wrist holds along the path where the obstacles allow it: goal, start, "
                   "or roll,pitch,yaw in degrees (default: none, the wrist moves as planned)");
  plan->add_option("--hold-wrist-rate", options->hold_wrist_rate,
                   "with --hold-orientation: radians a wrist joint may turn over a segment per metre the wrist "
                   "moves, as it ramps into and out of the held rotation (default 20; 0: no limit, the wrist may "
                   "turn all the way within one segment)")
      ->check(CLI::Range(0.0, 1000.0));
  plan->add_flag("--feed-check", options->feed_check,
                 "where no path is found, also check whether the joints before the first wall can feed the arm "
                 "back through it at all (a search over a 2-degree lattice of their angles from each goal the "
                 "planner tries until one feeds; it may take tens of seconds to minutes): blocked from every one, "
                 "the arm very probably cannot come back out, though a lattice can miss a narrow way, more so "
                 "with many joints before the wall");
  CLI::Option* shorten =
      plan->add_flag("--shorten", options->shorten,
                     "after planning, replace runs of waypoints by straight segments proven to keep the path's own "
                     "least clearance: fewer stops, a shorter path and duration (paper14: 78 -> 16 waypoints, 33 -> "
                     "14 s), for some tens of milliseconds of proofs; without it, every path but the pull-back's "
                     "along the body's track is shortened (those by least motion and by the middle configurations "
                     "wander, and are shortened for a small part of what they took to plan)");
  plan->add_flag("--no-shorten", options->no_shorten,
                 "shorten no path, not even those by least motion or by the middle configurations")
      ->excludes(shorten);
  plan->add_flag("--stop-at-waypoints", options->stop_at_waypoints,
                 "write the planned waypoints themselves, timed to stop at each (a trapezoidal profile per "
                 "segment), instead of the default trajectory that passes the corners at speed (constant-"
                 "acceleration blends, written as samples every chord between which is proven; paper14: 33 -> "
                 "10 s)");
  plan->add_option("--sample-period", options->sample_period,
                   "seconds between the samples written inside a blend or a stop (default 0.02; a constant-velocity "
                   "stretch is one chord whatever the period)")
      ->check(CLI::Range(0.001, 1.0));
  plan->add_option("--blend-clearance", options->blend_clearance,
                   "the share of the planned path's clearance above the margin (up to that share of the free "
                   "clearance) each blend keeps; a blend that cuts its corner closer is passed slower, or stopped "
                   "at (default 0.8; 0: the margin alone, 1: all of it)")
      ->check(CLI::Range(0.0, 1.0));
  plan->add_option("--seed", options->seed, "seed of the random middle configurations (default 1)");
  add_timeout_option(*plan, options->timeout);
  plan->callback([options, &exit_code] { exit_code = run_plan(*options); });
}

}  // namespace rrsim::cli
