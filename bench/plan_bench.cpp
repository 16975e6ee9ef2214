// The path-planning benchmark of issue 4: rrsim's planners (pull-back, also shortened; waypoints) against
// OMPL's RRTConnect and PRM (ompl_peer.hpp) on paper12, paper14 and six. Prints the rrsim
// table, the OMPL table, the speed-ups and the issue's targets with PASS / MISS.
//
//   rrsim_bench_plan [--ompl-seconds S] [--seeds N] [--repeats N] [--generated N] [--generated-seconds S]
//                    [--no-samples] [--quick] [--profile SCENE [--count N]]
//                    [--generated-seed S]... [--write-generated DIR] [--feed-check-all] [--ompl-generated N]
//
// rrsim: plan_path(scene) from the scene's start to its first IK solution, `repeats` times
// (5; 3 with --quick; no further runs once 5 s are spent), wall clock (std::chrono::steady_clock) around the whole call (IK of
// the goal included), median taken. The first path of each is checked again outside the
// clock: it starts at the scene's start and every segment passes check_motion() (no robot
// point moves more than 1 mm between checks) -- "proven".
// OMPL: from the same start to the goal configuration rrsim's IK found (solve_ik's first
// solution, the one plan_path plans to), seeds 1..N (10; 3 with --quick), each with a time
// limit (10 s; 2 s with --quick); a success is an exact solution whose every segment passes
// check_motion(), a path that fails it is a false success and counts as a failure. A planner's
// seeds stop early once 3 runs in a row time out (said in the output). Median time over the
// successes only. An adapter check follows: RRTConnect from the start to two early waypoints
// of rrsim's pull-back path (one straight valid segment away, and a tenth of the way along), so
// that zeros in the OMPL table are OMPL's and not the adapter's.
// Generated scenes: plan_path(scene) (pull-back, default options) once on each of the feasible
// scenes generate_feasible_scene(seed) gives for seeds 1..N (200; 50 with --quick; robots of 10 to
// 24 joints, --joints MIN MAX for others, up to the 40 and more of long snake arms), each with a
// time budget (--generated-seconds, 20 s); a success is status found, which plan_path gives
// only to a path that passes its own final motion proof (every segment by certify_motion, or
// 1 mm samples against the meshes themselves; the goal configuration valid); a path that fails
// it is a failure. Success rate, median and 99th
// percentile of the time over all runs (failures at the time they took), and the failures
// grouped by their reason (numbers masked as #). On each scene not planned, the feed check of its
// first wall (feed_check.hpp, 2-degree lattice from each goal the planner tries) says whether the
// joints before that wall can feed the arm back through it at all; the scenes it blocks (very
// probably without a path) are counted apart in a second line, the target's verdict counts all.
// --feed-check-all runs the check on the planned scenes too, where it must block none.
// OMPL on generated scenes (--ompl-generated N, default 10; 3 with --quick; none with --no-samples
// unless given): on the first N generated scenes, RRTConnect and PRM with seeds 1..min(--seeds, 3),
// the same time limit and check as above, from the scene's start to the goal configuration rrsim's
// path ends at (where rrsim found none, the first goal it tried); rrsim's time is that scene's one
// plan_path() call, its goal IK included. OMPL solves none of the sample scenes, so this is where
// the issue's speed-up target can be measured at all; the verdict is printed for these scenes.
// --profile SCENE (paper12, paper14, six, desk) plans that sample scene with the pull-back --count
// times (default 20) and prints the median time, waypoints and clearance; nothing else runs.
// For instruction counts, under callgrind:
//   valgrind --tool=callgrind --toggle-collect='rrsim::plan_path*' rrsim_bench_plan --profile paper14
// (only plan_path's instructions are counted, goal IK and final proof included; divide by the count).
// --generated-seed (repeatable) plans those seeds
// instead of 1..N; --write-generated writes each generated scene to DIR/seedS.yaml (to study one
// with `rrsim plan`).

#include <CLI/CLI.hpp>

#include "bench_stats.hpp"
#include "ompl_peer.hpp"

#include "rrsim/export/scene_writer.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/feed_check.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/path_planner.hpp"
#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/scene_generator.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rrsim::bench::median;
using Clock = std::chrono::steady_clock;

// The issue's targets.
constexpr double kPaper14PullBackMs = 20.0;
constexpr double kSpeedupOverOmpl = 100.0;
constexpr double kGeneratedSuccessPercent = 99.0;
constexpr double kRepeatBudgetMs = 5000.0;  // per scene and planner: fewer repeats when planning is slow

struct Options {
  double ompl_seconds = 10.0;
  int seeds = 10;
  int repeats = 5;
  int generated = 200;
  double generated_seconds = 20.0;
  bool samples = true;
  bool quick = false;
  std::string profile;  ///< a sample scene: only its pull-back loop, for profiling
  int count = 20;       ///< plans of the profile loop
  std::vector<int> generated_seeds;  ///< empty: 1..generated
  std::string write_generated;       ///< folder for the generated scenes' files; empty: none
  bool feed_check_all = false;       ///< the feed check on the planned generated scenes too
  double free_clearance = rrsim::PathOptions{}.free_clearance;  ///< of the generated scenes' plans
  rrsim::GeneratorOptions generator;  ///< of the generated scenes (--joints sets their range of joints)
  int ompl_generated = 10;            ///< OMPL also on the first this many generated scenes (0: none)
  int ompl_stop_after = 0;            ///< OMPL seeds of a planner stop after this many time-outs in a row (0: never)
};

/// Options from the command line (CLI11, as the rrsim command); --quick shrinks what is not given.
Options parse_options(CLI::App& app, int argc, char** argv) {
  Options o;
  auto* seconds = app.add_option("--ompl-seconds", o.ompl_seconds, "time limit of one OMPL run (default 10)")
                      ->check(CLI::PositiveNumber);
  auto* seeds = app.add_option("--seeds", o.seeds, "OMPL runs per planner (default 10)")->check(CLI::PositiveNumber);
  auto* repeats = app.add_option("--repeats", o.repeats, "rrsim runs per planner (default 5)")->check(CLI::PositiveNumber);
  auto* generated = app.add_option("--generated", o.generated, "generated scenes planned, seeds 1..N (default 200; 0: none)")
                       ->check(CLI::NonNegativeNumber);
  app.add_option("--generated-seconds", o.generated_seconds, "time budget of one generated scene (default 20)")
      ->check(CLI::PositiveNumber);
  bool no_samples = false;
  app.add_flag("--no-samples", no_samples, "skip the sample scenes and OMPL (only the generated scenes)");
  auto* ompl_generated =
      app.add_option("--ompl-generated", o.ompl_generated,
                     "OMPL RRTConnect and PRM also on the first N generated scenes, seeds 1..min(--seeds, 3) each "
                     "(default 10; 3 with --quick; 0: none; none with --no-samples unless given)")
          ->check(CLI::NonNegativeNumber);
  auto* stop_after =
      app.add_option("--ompl-stop-after", o.ompl_stop_after,
                     "stop a planner's OMPL seeds on a scene after this many time-outs in a row (default 0: run "
                     "every seed, as the issue's protocol asks; 3 with --quick)")
          ->check(CLI::NonNegativeNumber);
  app.add_flag("--quick", o.quick, "2 s, 3 seeds, 3 repeats, 50 generated scenes, OMPL stopped after 3 time-outs in a row");
  app.add_option("--profile", o.profile, "only plan this sample scene (pull-back) --count times, for profiling")
      ->check(CLI::IsMember({"paper12", "paper14", "six", "desk"}));
  app.add_option("--count", o.count, "plans of --profile (default 20)")->check(CLI::PositiveNumber);
  app.add_option("--generated-seed", o.generated_seeds, "plan this generated seed (repeatable) instead of 1..N")
      ->check(CLI::PositiveNumber);
  app.add_option("--write-generated", o.write_generated, "write each generated scene to DIR/seedS.yaml");
  app.add_flag("--feed-check-all", o.feed_check_all,
               "run the feed check of the first wall on the planned generated scenes too (it should block none)");
  app.add_option("--free-clearance", o.free_clearance,
                 "PathOptions::free_clearance of the generated scenes' plans, metres (default 0.002; 0: "
                 "validity alone, the paths as planned: no room kept while straightening, no waypoint pushed)")
      ->check(CLI::Range(0.0, 1.0));
  std::vector<int> joints;
  app.add_option("--joints", joints,
                 "MIN MAX: the generated robots' joints, each count in MIN..MAX equally likely (default 10 24; "
                 "8 to 64)")
      ->expected(2)
      ->check(CLI::Range(8, 64));
  app.parse(argc, argv);
  if (!joints.empty()) {
    if (joints[0] > joints[1]) throw CLI::ValidationError("--joints", "MIN must not exceed MAX");
    o.generator.min_joints = joints[0];
    o.generator.max_joints = joints[1];
  }
  if (!o.generated_seeds.empty()) o.generated = static_cast<int>(o.generated_seeds.size());
  o.samples = !no_samples;
  if (o.quick && generated->count() == 0) o.generated = 50;
  if (ompl_generated->count() == 0) o.ompl_generated = no_samples ? 0 : o.quick ? 3 : o.ompl_generated;
  if (o.quick) {
    if (seconds->count() == 0) o.ompl_seconds = 2.0;
    if (seeds->count() == 0) o.seeds = 3;
    if (repeats->count() == 0) o.repeats = 3;
    if (stop_after->count() == 0) o.ompl_stop_after = 3;
  }
  return o;
}

rrsim::Scene load_sample(const std::string& name) {
  return rrsim::load_scene(std::filesystem::path(RRSIM_SOURCE_DIR) / "samples" / (name + ".yaml"));
}

const char* verdict(bool pass) { return pass ? "PASS" : "MISS"; }

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

/// rrsim's planner on one scene: the first result, whether its path is proven, the median time.
struct RrsimRow {
  bool ran = false;       ///< plan_path returned (did not throw)
  bool found = false;     ///< status found
  bool proven = false;    ///< found, and the independent recheck passes
  double median_ms = 0.0;
  int runs = 0;
  rrsim::PathResult result;
  std::string note;
  bool success() const { return found && proven; }
};

/// Starts at the scene's start and every segment passes check_motion (1 mm); empty when so.
std::string recheck(const rrsim::Scene& scene, const std::vector<Eigen::VectorXd>& waypoints) {
  if (waypoints.empty()) return "no waypoints";
  if (!scene.start || (waypoints.front() - *scene.start).norm() > 1e-9) return "path does not begin at the start";
  rrsim::KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const rrsim::MotionCheck check = rrsim::check_motion(scene, ws, waypoints[k], waypoints[k + 1]);
    if (!check.valid) return "segment " + std::to_string(k) + " fails check_motion: " + check.problem;
  }
  return {};
}

RrsimRow run_rrsim(const rrsim::Scene& scene, const rrsim::PathOptions& options, int repeats) {
  RrsimRow row;
  std::vector<double> ms;
  double spent_ms = 0.0;
  for (int r = 0; r < repeats && (r == 0 || spent_ms < kRepeatBudgetMs); ++r) {
    rrsim::PathResult result;
    const auto started = Clock::now();
    try {
      result = rrsim::plan_path(scene, options);
    } catch (const std::exception& e) {
      row.note = std::string("plan_path threw: ") + e.what();
      return row;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - started).count());
    spent_ms += ms.back();
    if (r == 0) row.result = std::move(result);
  }
  row.ran = true;
  row.runs = static_cast<int>(ms.size());
  row.median_ms = median(ms);
  row.found = row.result.status == rrsim::PathStatus::found;
  if (!row.found) {
    row.note = "not found: " + row.result.failure;
    return row;
  }
  const std::string problem = recheck(scene, row.result.waypoints);
  row.proven = problem.empty();
  if (!row.proven) row.note = "reported found, but " + problem;
  if (row.proven && row.result.planned_waypoints > 0) {
    char blended[160];
    std::snprintf(blended, sizeof blended, "blended: %d planned waypoints, stops at %d of %d corners, %.2f ms of it",
                  row.result.planned_waypoints, row.result.stops, row.result.corners, row.result.blend_us / 1000.0);
    row.note = blended;
  }
  return row;
}

/// OMPL's planner over the seeds on one scene.
struct OmplRow {
  int runs = 0;
  int success = 0;
  int false_success = 0;
  int timeouts = 0;
  bool stopped_early = false;
  std::vector<double> success_s;
  double resolution = 0.0;
  std::string note;
};

OmplRow run_ompl(const rrsim::Scene& scene, const Eigen::VectorXd& goal, rrsim::bench::OmplPlanner planner,
                 const Options& opt) {
  OmplRow row;
  int in_a_row = 0;
  for (int seed = 1; seed <= opt.seeds; ++seed) {
    rrsim::bench::OmplOptions options;
    options.planner = planner;
    options.seconds = opt.ompl_seconds;
    options.seed = static_cast<std::uint32_t>(seed);
    rrsim::bench::OmplRun run;
    try {
      run = rrsim::bench::plan_with_ompl(scene, *scene.start, goal, options);
    } catch (const std::exception& e) {
      row.note = std::string("OMPL threw: ") + e.what();
      break;
    }
    ++row.runs;
    row.resolution = run.resolution;
    if (run.success()) {
      ++row.success;
      row.success_s.push_back(run.seconds);
      in_a_row = 0;
    } else if (run.false_success()) {
      ++row.false_success;
      if (row.note.empty()) row.note = "false success (seed " + std::to_string(seed) + "): " + run.problem;
      in_a_row = 0;
    } else {
      ++row.timeouts;
      if (opt.ompl_stop_after > 0 && ++in_a_row >= opt.ompl_stop_after && seed < opt.seeds) {
        row.stopped_early = true;
        break;
      }
    }
    std::fflush(stdout);
  }
  return row;
}

struct SceneNumbers {
  std::string name;
  RrsimRow pull_back;
  RrsimRow stopping;  ///< the pull-back's planned waypoints themselves (no blended trajectory)
  RrsimRow waypoints;
  bool have_goal = false;
  OmplRow rrt_connect;
  OmplRow prm;
};

void print_rrsim_row(const std::string& scene, const char* method, const RrsimRow& r) {
  if (!r.ran) {
    std::printf("%-8s %-10s %-7s %10s %4s %5s %9s %9s %9s %7s  %s\n", scene.c_str(), method, "no", "-", "-", "-", "-",
                "-", "-", "-", r.note.c_str());
    return;
  }
  std::printf("%-8s %-10s %-7s %10.2f %4d %5zu %9.3f %9.3f %9.2f %7.2f  %s\n", scene.c_str(), method,
              r.success() ? "yes" : (r.found ? "FALSE" : "no"), r.median_ms, r.runs, r.result.waypoints.size(),
              r.result.joint_length, r.result.tool_length, r.result.min_clearance * 1e3,
              r.result.t.empty() ? 0.0 : r.result.t.back(), r.note.c_str());
}

void print_ompl_row(const std::string& scene, const char* planner, const OmplRow& r, const Options& opt) {
  char median_text[32] = "-";
  if (!r.success_s.empty()) std::snprintf(median_text, sizeof median_text, "%.3f", median(r.success_s));
  std::string notes = r.note;
  if (r.stopped_early) {
    if (!notes.empty()) notes += "; ";
    notes += "stopped after " + std::to_string(opt.ompl_stop_after) + " time-outs in a row (" + std::to_string(r.runs) +
             " of " + std::to_string(opt.seeds) + " seeds run)";
  }
  std::printf("%-8s %-10s %4d/%-3d %8s %6d %6d %10.3g  %s\n", scene.c_str(), planner, r.success, r.runs, median_text,
              r.false_success, r.timeouts, r.resolution, notes.c_str());
}

/// The generated-scene section: success rate, times, failures grouped by reason.
struct GeneratedNumbers {
  int runs = 0;
  int success = 0;
  int blocked = 0;  ///< failures whose first wall the feed check blocks (feed_check.hpp)
  int gave_up = 0;  ///< failures on which it gave up (neither verdict within its nodes)
  int planned_checked = 0, planned_blocked = 0;  ///< with --feed-check-all: planned scenes checked, and blocked (wrongly)
  int blended = 0;                    ///< planned scenes whose time stamps are a blended trajectory
  int corners = 0, stops = 0, slowed = 0;  ///< over the planned scenes: inner waypoints, stops there, slowed ones
  std::vector<double> before_push_mm;  ///< of the planned paths whose waypoints were pushed: their least clearance as planned
  double median_ms = 0.0;
  double p99_ms = 0.0;
};

/// A failure's reason with its numbers masked, so that alike failures group together (without
/// which goal it describes).
/// The first 12 items joined by `comma`, then `comma` and "..." where there are more.
std::string first_twelve(const std::vector<std::string>& items, const std::string& comma = ",") {
  std::string list;
  for (std::size_t k = 0; k < items.size() && k < 12; ++k) list += (k ? comma : "") + items[k];
  return items.size() > 12 ? list + comma + "..." : list;
}

std::vector<std::string> as_text(const std::vector<int>& seeds) {
  std::vector<std::string> text;
  for (const int seed : seeds) text.push_back(std::to_string(seed));
  return text;
}

std::string reason_key(const std::string& failure) {
  std::string key = failure.substr(0, failure.find(rrsim::kGoalsTried));
  static const std::regex number(R"([-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)");
  return std::regex_replace(key, number, "#");
}

/// The feed check of a generated scene's first wall (feed_check.hpp, its default 2-degree
/// lattice) from each goal the planner tries (path_goals()) until one feeds: the line to print, and
/// whether the lattice blocks it from every goal.
struct FeedLine {
  std::string text;
  bool blocked = false;
  bool gave_up = false;  ///< neither verdict within the lattice's nodes
};

FeedLine check_feed(int seed, const rrsim::Scene& scene) {
  std::vector<Eigen::VectorXd> goals;
  for (const rrsim::PathGoal& goal : rrsim::path_goals(scene).goals) goals.push_back(goal.q);
  const rrsim::FeedCheckOptions options;
  const auto started = Clock::now();
  const rrsim::FeedCheck check = rrsim::check_first_wall_feed(scene, goals, options);
  char took[32];
  std::snprintf(took, sizeof took, " [%.1f s]", std::chrono::duration<double>(Clock::now() - started).count());
  const std::string head = "seed " + std::to_string(seed) + ": ";
  return {head + rrsim::describe(scene, check, options) + took, check.verdict == rrsim::FeedCheck::Verdict::blocked,
          check.verdict == rrsim::FeedCheck::Verdict::gave_up};
}

/// "seed (0.12 mm)" for a planned path that keeps less than 1 mm, with ", the start's own" (or
/// the goal's) where the start (or the goal solution) itself keeps no more: no path can do better.
std::string close_path_item(int seed, const rrsim::Scene& scene, const rrsim::PathResult& path) {
  rrsim::KinematicsWorkspace ws(scene.robot);
  const rrsim::ValidityOptions free{.require_goal = false, .require_passages = false};
  const double start = rrsim::check_configuration(scene, ws, path.waypoints.front(), free).min_clearance;
  const double goal = rrsim::check_configuration(scene, ws, path.waypoints.back(), free).min_clearance;
  const char* where = path.min_clearance >= start - 1e-6 ? ", the start's own"
                      : path.min_clearance >= goal - 1e-6 ? ", the goal's own"
                                                           : "";
  char item[64];
  std::snprintf(item, sizeof item, "%d (%.2f mm%s)", seed, path.min_clearance * 1e3, where);
  return item;
}

/// OMPL beside rrsim on one generated scene: from its start to the goal rrsim's path ends at (or,
/// where rrsim found none, the first goal it tried), so that the speed-up is measured where OMPL
/// can succeed at all, which it does on none of the sample scenes. OMPL is given that goal; rrsim's
/// time includes solving it.
struct GeneratedOmpl {
  int seed = 0;
  int joints = 0;
  std::size_t walls = 0;
  double rrsim_ms = 0.0;
  bool rrsim_found = false;
  bool have_goal = false;
  OmplRow rrt_connect, prm;
};

GeneratedOmpl run_generated_ompl(int seed, const rrsim::Scene& scene, const rrsim::PathResult& result, double rrsim_ms,
                                 const Options& opt) {
  GeneratedOmpl out;
  out.seed = seed;
  out.joints = scene.robot.dof();
  out.walls = static_cast<std::size_t>(std::count_if(scene.obstacles.begin(), scene.obstacles.end(), [](const auto& o) {
    return std::holds_alternative<rrsim::Wall>(o.shape);
  }));
  out.rrsim_ms = rrsim_ms;
  out.rrsim_found = result.status == rrsim::PathStatus::found;
  Eigen::VectorXd goal;
  if (out.rrsim_found) {
    goal = result.waypoints.back();
  } else {
    const rrsim::PathGoals goals = rrsim::path_goals(scene);
    if (goals.goals.empty()) return out;
    goal = goals.goals.front().q;
  }
  out.have_goal = true;
  Options few = opt;
  few.seeds = std::min(opt.seeds, 3);
  out.rrt_connect = run_ompl(scene, goal, rrsim::bench::OmplPlanner::rrt_connect, few);
  out.prm = run_ompl(scene, goal, rrsim::bench::OmplPlanner::prm, few);
  return out;
}

/// The OMPL lines of the generated section and the speed-up target on them: at least
/// kSpeedupOverOmpl times OMPL's median where OMPL succeeds, success where it does not.
void print_generated_ompl(const std::vector<GeneratedOmpl>& rows, const Options& opt) {
  if (rows.empty()) return;
  std::printf("  OMPL on the first %zu of them (from the start to the goal rrsim's path ends at, seeds 1..%d, %.3g s "
              "each; rrsim's time includes solving that goal):\n",
              rows.size(), std::min(opt.seeds, 3), opt.ompl_seconds);
  bool pass = true;
  int ompl_solved = 0;
  std::vector<double> speedups;
  std::vector<std::string> rrsim_failed, too_slow;
  for (const GeneratedOmpl& r : rows) {
    if (!r.rrsim_found) rrsim_failed.push_back(std::to_string(r.seed));
    std::string line = "seed " + std::to_string(r.seed) + " (" + std::to_string(r.joints) + " joints, " +
                       std::to_string(r.walls) + (r.walls == 1 ? " wall" : " walls") + "): rrsim ";
    char text[160];
    std::snprintf(text, sizeof text, "%.1f ms %s", r.rrsim_ms, r.rrsim_found ? "planned" : "FAILED");
    line += text;
    if (!r.have_goal) {
      std::printf("    %s; no goal for OMPL\n", line.c_str());
      continue;
    }
    for (const auto& [name, row] : {std::pair<const char*, const OmplRow*>{"RRTConnect", &r.rrt_connect},
                                    std::pair<const char*, const OmplRow*>{"PRM", &r.prm}}) {
      if (row->success > 0) {
        const double ompl_ms = median(row->success_s) * 1e3;
        const double speedup = ompl_ms / std::max(r.rrsim_ms, 1e-9);
        ++ompl_solved;
        speedups.push_back(speedup);
        pass = pass && r.rrsim_found && speedup >= kSpeedupOverOmpl;
        if (speedup < kSpeedupOverOmpl) too_slow.push_back(std::to_string(r.seed) + " " + name);
        std::snprintf(text, sizeof text, "; %s %d/%d, median %.1f ms: %.3gx", name, row->success, row->runs, ompl_ms,
                      speedup);
      } else {
        pass = pass && r.rrsim_found;
        std::snprintf(text, sizeof text, "; %s 0/%d%s", name, row->runs,
                      row->false_success > 0 ? " (false successes)" : "");
      }
      line += text;
    }
    std::printf("    %s\n", line.c_str());
  }
  if (speedups.empty()) {
    std::printf("  OMPL solved none of them\n");
  } else {
    std::printf("  where OMPL succeeded (%d planner-scene pairs): rrsim %.3gx to %.3gx faster, median %.3gx\n",
                ompl_solved, *std::min_element(speedups.begin(), speedups.end()),
                *std::max_element(speedups.begin(), speedups.end()), median(speedups));
  }
  std::string why;
  if (!rrsim_failed.empty()) why += "; rrsim failed seeds " + first_twelve(rrsim_failed);
  if (!too_slow.empty()) why += "; under the ratio: " + first_twelve(too_slow, ", ");
  std::printf("  target: >= %.0fx faster than OMPL's median where OMPL succeeds, success where it does not (these "
              "scenes): %s%s\n",
              kSpeedupOverOmpl, verdict(pass), why.c_str());
}

GeneratedNumbers run_generated(const Options& opt) {
  GeneratedNumbers numbers;
  std::vector<std::string> feed_checks;
  std::vector<double> ms, blend_ms, clearance_mm, joint_length;
  std::map<std::string, std::vector<int>> failures;
  std::map<int, std::vector<int>> planned_by;  ///< PathResult::attempt -> the seeds it planned
  std::multimap<double, std::string> under_1mm;  ///< least clearance (mm) under 1 mm -> "seed (mm[, where])"
  std::vector<GeneratedOmpl> ompl_rows;
  const auto section_started = Clock::now();
  std::vector<int> planned_seeds = opt.generated_seeds;
  for (int seed = 1; opt.generated_seeds.empty() && seed <= opt.generated; ++seed) planned_seeds.push_back(seed);
  for (const int seed : planned_seeds) {
    std::string failure;
    double took_ms = 0.0;
    try {
      const rrsim::GeneratedScene generated = rrsim::generate_feasible_scene(static_cast<std::uint64_t>(seed), opt.generator);
      if (!opt.write_generated.empty()) {
        std::filesystem::create_directories(opt.write_generated);
        rrsim::write_scene(std::filesystem::path(opt.write_generated) / ("seed" + std::to_string(seed) + ".yaml"),
                           generated.scene);
      }
      rrsim::PathOptions options;
      options.deadline = rrsim::Deadline::after(opt.generated_seconds);
      options.free_clearance = opt.free_clearance;
      const auto started = Clock::now();
      const rrsim::PathResult result = rrsim::plan_path(generated.scene, options);
      took_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
      if (static_cast<int>(ompl_rows.size()) < opt.ompl_generated) {
        ompl_rows.push_back(run_generated_ompl(seed, generated.scene, result, took_ms, opt));
      }
      if (result.status == rrsim::PathStatus::found) {
        ++numbers.success;
        planned_by[result.attempt].push_back(seed);
        numbers.blended += result.planned_waypoints > 0 ? 1 : 0;
        numbers.corners += result.corners;
        numbers.stops += result.stops;
        numbers.slowed += result.slowed_corners;
        blend_ms.push_back(result.blend_us / 1000.0);
        clearance_mm.push_back(result.min_clearance * 1e3);
        if (clearance_mm.back() < 1.0) {
          under_1mm.emplace(clearance_mm.back(), close_path_item(seed, generated.scene, result));
        }
        joint_length.push_back(result.joint_length);
        if (result.clearance_pushed > 0) numbers.before_push_mm.push_back(result.clearance_before_push * 1e3);
        if (opt.feed_check_all) {
          const FeedLine feed = check_feed(seed, generated.scene);
          ++numbers.planned_checked;
          if (feed.blocked) {
            ++numbers.planned_blocked;
            feed_checks.push_back(feed.text + " (planned: the check is wrong here)");
          }
        }
      } else {
        failure = result.status == rrsim::PathStatus::expired ? "time budget exhausted: " + result.failure : result.failure;
        const FeedLine feed = check_feed(seed, generated.scene);
        if (feed.blocked) ++numbers.blocked;
        if (feed.gave_up) ++numbers.gave_up;
        feed_checks.push_back(feed.text);
      }
    } catch (const std::exception& e) {
      failure = std::string("threw: ") + e.what();
    }
    ++numbers.runs;
    ms.push_back(took_ms);
    if (!failure.empty()) failures[reason_key(failure)].push_back(seed);
    if (numbers.runs % 10 == 0) {
      std::printf("  ... %d scenes, %d planned, %.0f s\n", numbers.runs, numbers.success,
                  std::chrono::duration<double>(Clock::now() - section_started).count());
      std::fflush(stdout);
    }
  }
  numbers.median_ms = median(ms);
  numbers.p99_ms = rrsim::bench::percentile(ms, 0.99);
  std::printf("  planned %d of %d (%.1f%%), time per scene (IK included, failures too): median %.1f ms, 99th percentile %.1f ms\n",
              numbers.success, numbers.runs, numbers.runs ? 100.0 * numbers.success / numbers.runs : 0.0, numbers.median_ms,
              numbers.p99_ms);
  std::printf("  time stamps of the planned ones: %d blended; the robot stops at %d of their %d corners and slows for "
              "%d; the blended trajectory takes a median %.2f ms\n",
              numbers.blended, numbers.stops, numbers.corners, numbers.slowed, median(blend_ms));
  if (!clearance_mm.empty()) {
    std::vector<std::string> items;
    for (const auto& [mm, item] : under_1mm) items.push_back(item);
    const std::string close = items.empty() ? "" :  " [seeds " + first_twelve(items, ", ") + "]";
    std::printf("  their least clearance: median %.2f mm, 10th percentile %.2f mm, lowest %.3f mm, %zu under 1 mm%s; "
                "joint-space length: median %.2f rad\n",
                median(clearance_mm), rrsim::bench::percentile(clearance_mm, 0.10),
                *std::min_element(clearance_mm.begin(), clearance_mm.end()), under_1mm.size(), close.c_str(),
                median(joint_length));
  }
  if (!numbers.before_push_mm.empty()) {
    const std::vector<double>& before = numbers.before_push_mm;
    std::printf("  waypoints pushed off the obstacles on %zu of them (PathResult::clearance_pushed); as planned those "
                "kept a median %.2f mm, lowest %.3f mm, %td under 1 mm\n",
                before.size(), median(before), *std::min_element(before.begin(), before.end()),
                std::count_if(before.begin(), before.end(), [](double c) { return c < 1.0; }));
  }
  std::printf("  the attempt on its goal that planned each (PathResult::attempt):");
  for (const auto& [attempt, seeds] : planned_by) {
    const std::string list = attempt > 0 && !seeds.empty() ? " [seeds " + first_twelve(as_text(seeds)) + "]" : "";
    std::printf(" %s %zu%s;", attempt == 0 ? "first" : ("#" + std::to_string(attempt)).c_str(), seeds.size(), list.c_str());
  }
  std::printf("\n");
  std::vector<std::pair<std::string, std::vector<int>>> grouped(failures.begin(), failures.end());
  std::sort(grouped.begin(), grouped.end(), [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  for (const auto& [reason, seeds] : grouped) {
    std::printf("  %3zu x %s [seeds %s]\n", seeds.size(), reason.c_str(), first_twelve(as_text(seeds)).c_str());
  }
  if (opt.feed_check_all) {
    std::printf("  feed check on the planned scenes: %d of %d blocked (a path was found there, so each would be a false "
                "verdict)\n", numbers.planned_blocked, numbers.planned_checked);
  }
  if (!feed_checks.empty()) {
    std::printf("  feed check of the first wall where no path was found (feed_check.hpp, from each goal the planner tries):\n");
    for (const std::string& line : feed_checks) std::printf("    %s\n", line.c_str());
  }
  print_generated_ompl(ompl_rows, opt);
  return numbers;
}

/// The --profile loop: plans one sample scene `count` times; 0 when every plan found a path.
int run_profile(const Options& opt) {
  const rrsim::Scene scene = load_sample(opt.profile);
  std::vector<double> ms;
  rrsim::PathResult result;
  int found = 0;
  for (int r = 0; r < opt.count; ++r) {
    const auto started = Clock::now();
    result = rrsim::plan_path(scene);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - started).count());
    if (result.status == rrsim::PathStatus::found) ++found;
  }
  std::printf("%s pull-back: %d of %d found, median %.2f ms, %zu waypoints, min clearance %.2f mm, %d motion samples%s%s\n",
              opt.profile.c_str(), found, opt.count, median(ms), result.waypoints.size(), result.min_clearance * 1e3,
              result.motion_samples, result.failure.empty() ? "" : ": ", result.failure.c_str());
  return found == opt.count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rrsim_bench_plan: rrsim's planners against OMPL RRTConnect and PRM"};
  Options opt;
  try {
    opt = parse_options(app, argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!opt.profile.empty()) return run_profile(opt);
  std::printf("rrsim path-planning benchmark (issue 4)%s: rrsim %d runs per planner (median), OMPL seeds 1..%d, "
              "%.3g s per run\nload average at start: %s\n",
              opt.quick ? " --quick" : "", opt.repeats, opt.seeds, opt.ompl_seconds, load_average().c_str());

  if (opt.samples) {
    std::vector<SceneNumbers> scenes;
    std::printf("\n== 1. rrsim plan_path (time: wall clock of the whole call, IK included, median; proven = every "
                "segment\n      passes check_motion at 1 mm; length: joint space rad, tool tip m; clearance mm; duration s of\n"
                "      the time stamps; pull-back: the default, its time stamps a blended trajectory written as samples;\n"
                "      stopping: the same planned waypoints themselves, stopping at each (--stop-at-waypoints);\n"
                "      shortened: the pull-back with --shorten) ==\n");
    std::printf("%-8s %-10s %-7s %10s %4s %5s %9s %9s %9s %7s  %s\n", "scene", "method", "proven", "median ms", "runs",
                "wpts", "joint rad", "tool m", "clear mm", "dur s", "notes");
    std::vector<rrsim::Scene> loaded;
    for (const std::string name : {"paper12", "paper14", "six"}) {
      loaded.push_back(load_sample(name));
      const rrsim::Scene& scene = loaded.back();
      SceneNumbers numbers;
      numbers.name = name;
      rrsim::PathOptions options;
      numbers.pull_back = run_rrsim(scene, options, opt.repeats);
      print_rrsim_row(name, "pull-back", numbers.pull_back);
      // The planned waypoints themselves, stopping at each (--stop-at-waypoints).
      options.blend = false;
      numbers.stopping = run_rrsim(scene, options, opt.repeats);
      print_rrsim_row(name, "stopping", numbers.stopping);
      options.blend = true;
      // The same shortened (PathOptions::shorten): fewer stops for the proofs it costs.
      options.shorten = rrsim::Shortening::always;
      print_rrsim_row(name, "shortened", run_rrsim(scene, options, opt.repeats));
      options.shorten = rrsim::PathOptions{}.shorten;
      // The paper's pulling joint, chosen automatically (--pull-joint auto), for comparison.
      options.pull_joint = -1;
      const RrsimRow pulled = run_rrsim(scene, options, opt.repeats);
      print_rrsim_row(name, "pull-joint", pulled);
      if (pulled.found) {
        std::printf("%-8s %-10s J%d pulled %.3f m (%s)\n", "", "", pulled.result.pull_joint,
                    pulled.result.pull_joint_retraction, pulled.result.pull_joint_stop.c_str());
      }
      options = {};
      options.method = rrsim::PathMethod::waypoints;
      numbers.waypoints = run_rrsim(scene, options, opt.repeats);
      print_rrsim_row(name, "waypoints", numbers.waypoints);
      std::fflush(stdout);
      scenes.push_back(std::move(numbers));
    }

    std::printf("\n== 2. OMPL 1.5 from the start to rrsim's IK goal (success = exact path that check_motion accepts,\n"
                "      successes/runs; median s over successes; false = paths check_motion rejects; resolution =\n"
                "      motion-check fraction of the space's diagonal) ==\n");
    std::printf("%-8s %-10s %8s %8s %6s %6s %10s  %s\n", "scene", "planner", "success", "median s", "false", "t-out",
                "resolution", "notes");
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      const rrsim::Scene& scene = loaded[s];
      SceneNumbers& numbers = scenes[s];
      std::optional<Eigen::VectorXd> goal;
      std::string why;
      try {
        const rrsim::IkResult ik = rrsim::solve_ik(scene);
        if (!ik.solutions.empty()) goal = ik.solutions.front().q;
        else why = "rrsim's IK found no goal: " + ik.failure;
      } catch (const std::exception& e) {
        why = std::string("solve_ik threw: ") + e.what();
      }
      if (!scene.start) why = "scene has no start";
      if (!goal || !scene.start) {
        std::printf("%-8s %-10s skipped: %s\n", numbers.name.c_str(), "OMPL", why.c_str());
        continue;
      }
      numbers.have_goal = true;
      numbers.rrt_connect = run_ompl(scene, *goal, rrsim::bench::OmplPlanner::rrt_connect, opt);
      print_ompl_row(numbers.name, "RRTConnect", numbers.rrt_connect, opt);
      std::fflush(stdout);
      numbers.prm = run_ompl(scene, *goal, rrsim::bench::OmplPlanner::prm, opt);
      print_ompl_row(numbers.name, "PRM", numbers.prm, opt);
      std::fflush(stdout);
    }

    // The adapter on easy problems, so that the zeros above are OMPL's and not the adapter's: from
    // the start to the pull-back path's second waypoint (one straight valid segment away) and to
    // its waypoint a tenth of the way along.
    std::printf("\nadapter check: RRTConnect, seed 1, %.3g s, from the start to waypoints of rrsim's pull-back path\n",
                opt.ompl_seconds);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      const std::vector<Eigen::VectorXd>& path = scenes[s].pull_back.result.waypoints;
      if (!scenes[s].pull_back.success() || path.size() < 2) continue;
      for (const std::size_t index : {std::size_t{1}, std::max<std::size_t>(2, path.size() / 10)}) {
        rrsim::bench::OmplOptions options;
        options.seconds = opt.ompl_seconds;
        const rrsim::bench::OmplRun run = rrsim::bench::plan_with_ompl(loaded[s], path.front(), path[index], options);
        std::printf("  %-8s to waypoint %zu of %zu: %s in %.3f s, %zu states%s%s\n", scenes[s].name.c_str(), index,
                    path.size(), run.success() ? "solved and verified" : (run.solved ? "FALSE success" : "not solved"),
                    run.seconds, run.path.size(), run.problem.empty() ? "" : ": ", run.problem.c_str());
        std::fflush(stdout);
      }
    }

    std::printf("\n== 3. Speed-up: OMPL median time of successes / rrsim pull-back median time ==\n");
    bool speed_pass = true;
    std::vector<std::string> speed_lines;
    for (const SceneNumbers& n : scenes) {
      for (const auto& [planner, row] : {std::pair<const char*, const OmplRow*>{"RRTConnect", &n.rrt_connect},
                                         std::pair<const char*, const OmplRow*>{"PRM", &n.prm}}) {
        char line[320];
        bool pass = false;
        if (!n.have_goal) {
          std::snprintf(line, sizeof line, "%-8s %-10s no OMPL run (no goal)", n.name.c_str(), planner);
        } else if (row->success > 0) {
          const double ompl_ms = median(row->success_s) * 1e3;
          const double ratio = n.pull_back.median_ms / std::max(ompl_ms, 1e-12);
          pass = n.pull_back.success() && 1.0 / ratio >= kSpeedupOverOmpl;
          std::snprintf(line, sizeof line,
                        "%-8s %-10s rrsim %.2f ms / OMPL %.1f ms = %.3g, i.e. %.3gx faster%s: %s (>= %.0fx)",
                        n.name.c_str(), planner, n.pull_back.median_ms, ompl_ms, ratio, 1.0 / ratio,
                        n.pull_back.success() ? "" : " (rrsim failed)", verdict(pass), kSpeedupOverOmpl);
        } else {
          pass = n.pull_back.success();
          std::snprintf(line, sizeof line, "%-8s %-10s OMPL 0 successes in %d runs; rrsim pull-back %s: %s (success where OMPL fails)",
                        n.name.c_str(), planner, row->runs, n.pull_back.success() ? "succeeds" : "fails", verdict(pass));
        }
        if (n.have_goal) speed_pass = speed_pass && pass;
        std::printf("  %s\n", line);
      }
    }

    std::printf("\n== Targets of issue 4 ==\n");
    const SceneNumbers& paper14 = scenes[1];
    // The path as planned (its waypoints, each segment proven), and the default output, which also
    // samples the blended trajectory and proves every chord of it.
    for (const auto& [row, what] : {std::pair{&paper14.stopping, "as planned"},
                                    std::pair{&paper14.pull_back, "with the blended trajectory proven too (default)"}}) {
      const bool p14 = row->success() && row->median_ms < kPaper14PullBackMs;
      std::printf("  paper14 pull-back path, validity proven, < %.0f ms, %s: %s %.2f ms: %s\n", kPaper14PullBackMs, what,
                  row->success() ? "proven," : "NOT proven,", row->median_ms, verdict(p14));
    }
    std::printf("  >= %.0fx faster than OMPL's median where OMPL succeeds, success where it does not: %s\n",
                kSpeedupOverOmpl, verdict(speed_pass));
  }
  if (opt.generated > 0) {
    const std::string seeds = opt.generated_seeds.empty() ? "seeds 1.." + std::to_string(opt.generated)
                                                          : std::to_string(opt.generated) + (opt.generated == 1 ? " seed given" : " seeds given");
    std::printf("\n== 4. Generated feasible scenes with a start, %s, %d to %d joints, pull-back, %.3g s budget each, "
                "free clearance %.3g mm ==\n",
                seeds.c_str(), opt.generator.min_joints, opt.generator.max_joints, opt.generated_seconds,
                1e3 * opt.free_clearance);
    std::fflush(stdout);
    const GeneratedNumbers generated = run_generated(opt);
    const double percent = generated.runs ? 100.0 * generated.success / generated.runs : 0.0;
    std::printf("  target: success on >= %.0f%% of generated feasible scenes with a start: %.1f%% of %d: %s\n",
                kGeneratedSuccessPercent, percent, generated.runs, verdict(percent >= kGeneratedSuccessPercent));
    // The generator makes scenes with a valid goal, not with a path: a scene whose first wall its
    // proximal joints cannot feed very probably has none. Evidence only (a lattice), so the
    // target's verdict above counts every scene.
    const int rest = generated.runs - generated.blocked;
    std::printf("  without the %d scene(s) whose first wall the lattice blocks (probably no path; evidence, not "
                "proof): %d of %d planned (%.1f%%)",
                generated.blocked, generated.success, rest, rest ? 100.0 * generated.success / rest : 0.0);
    const int unplanned = rest - generated.success;
    if (unplanned > 0)
      std::printf("; of the %d not planned among them the lattice gave up on %d and feeds %d", unplanned,
                  generated.gave_up, unplanned - generated.gave_up);
    std::printf("\n");
  }
  std::printf("load average at end: %s\n", load_average().c_str());
  return 0;
}
