// The inverse-kinematics benchmark of issue 3: rrsim's solver (auto, semi, newton) against
// the Newton baseline from the plain start, Newton with random restarts in a 5 ms budget
// (the TRAC-IK protocol), and, on pose-only goals, orocos KDL's LMA and NR_JL. Prints three
// tables (reference scenes, generated scenes, pose-only targets) and the targets with
// PASS / MISS beside the measured numbers.
//
//   rrsim_bench_ik [--scenes N] [--targets N] [--seed S] [--quick] [--fig11 DIR]
//                  [--profile paper14|pose [--count N]]
//
// Timing: wall clock (std::chrono::steady_clock) around each whole solve, on one core,
// nothing pinned. A reference scene is solved `repeats` times per method (200; 20 with
// --quick) and the median and 99th percentile taken; a generated scene or a pose target
// once per method. solve_ik's time includes everything it does (equations, workspaces,
// initial value, iteration, validity test); the Newton baseline's equations and workspaces
// are built before its clock starts (as a solver object built once would be), so the
// comparison favours the baseline. A success is a solution that passes the validity test
// (check_configuration: limits, clearance, self-clearance, sides of walls, passages, goal
// within the scene's tolerances, 1e-6 m / 1e-6 rad in every scene here).
//
// --fig11 DIR writes DIR/fig11_paper12.csv and DIR/fig11_paper14.csv (columns
// method,iteration,residual: the residual per iteration of the paper's pure sweeps, of Newton
// and of auto, all from the same analytic initial value; iteration 0 is that value) and
// prints the iterations and times of each, then exits.
//
// --profile paper14 solves paper14 (auto) --count times; --profile pose solves --count pose-only
// targets (drawn as in table 3); nothing else runs. For instruction counts, under callgrind:
//   valgrind --tool=callgrind --toggle-collect='rrsim::solve_ik*' rrsim_bench_ik --profile pose
// (only solve_ik's instructions are counted; divide by the count printed).

#include "bench_stats.hpp"
#ifdef RRSIM_HAVE_KDL
#include "kdl_peer.hpp"
#endif

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/newton_solver.hpp"
#include "rrsim/kinematics/scene_generator.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rrsim::bench::median;
using rrsim::bench::percentile;
using rrsim::bench::Tally;
using rrsim::bench::time_us;
using Clock = std::chrono::steady_clock;

constexpr double kRestartBudgetUs = 5000.0;
constexpr double kAllSolutionsBudgetUs = 3e6;  // per scene: fewer repeats when all solutions are slow

// The targets.
constexpr double kPaper14MedianUs = 20.0;
constexpr double kGeneratedSuccessPercent = 99.5;
constexpr double kSpeedupOverRestarts = 30.0;
constexpr double kSpeedupOverKdl = 30.0;
constexpr double kPoseSuccessPercent = 99.8;
constexpr double kAllSolutionsPaper14Us = 1000.0;

struct Options {
  int scenes = 1000;
  int targets = 10000;
  std::uint64_t seed = 1;
  int repeats = 200;
  bool quick = false;
  std::optional<std::filesystem::path> fig11;
  std::string profile;  ///< "paper14" or "pose": only that loop, for callgrind
  int count = 100;      ///< solves of the profile loop
};

/// Options from the command line (CLI11, as the rrsim command); --quick shrinks what is not given.
Options parse_options(CLI::App& app, int argc, char** argv) {
  Options o;
  std::string fig11;
  auto* scenes = app.add_option("--scenes", o.scenes, "generated scenes (default 1000)")->check(CLI::PositiveNumber);
  auto* targets = app.add_option("--targets", o.targets, "pose-only targets (default 10000)")->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "first seed (default 1)");
  app.add_flag("--quick", o.quick, "small counts for a smoke test");
  app.add_option("--fig11", fig11, "write fig11_paper12.csv and fig11_paper14.csv into this folder and stop");
  app.add_option("--profile", o.profile, "only solve paper14 (auto) or pose-only targets --count times, for profiling")
      ->check(CLI::IsMember({"paper14", "pose"}));
  app.add_option("--count", o.count, "solves of --profile (default 100)")->check(CLI::PositiveNumber);
  app.parse(argc, argv);
  if (!fig11.empty()) o.fig11 = fig11;
  if (o.quick) {
    if (scenes->count() == 0) o.scenes = 20;
    if (targets->count() == 0) o.targets = 200;
    o.repeats = 20;
  }
  return o;
}

/// What the benchmark saw go wrong inside the solver: exceptions, solutions reported valid that
/// the validity test rejects, failures without a reason. Printed at the end, not hidden.
struct Anomalies {
  std::vector<std::string> lines;
  void add(const std::string& line) {
    if (lines.size() < 50) lines.push_back(line);
  }
};

/// One solve by solve_ik().
struct IkRun {
  bool ok = false;
  double us = 0.0;
  int iterations = 0;
  int solutions = 0;
  int candidates = 0;
  std::string failure;
  std::string method;  ///< IkResult::method: which path answered
};

IkRun run_ik(const rrsim::Scene& scene, const rrsim::IkOptions& options, rrsim::KinematicsWorkspace& ws,
             Anomalies& anomalies, const std::string& label, bool recheck) {
  IkRun run;
  rrsim::IkResult result;
  const std::string what = label + " " + rrsim::to_string(options.method) + (options.all ? " --all" : "");
  const auto started = Clock::now();
  try {
    result = rrsim::solve_ik(scene, options);
  } catch (const std::exception& e) {
    run.us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
    anomalies.add(what + ": solve_ik threw: " + e.what());
    run.failure = std::string("exception: ") + e.what();
    return run;
  }
  run.us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  run.iterations = result.iterations;
  run.candidates = result.candidates;
  run.solutions = static_cast<int>(result.solutions.size());
  run.ok = !result.solutions.empty();
  run.failure = result.failure;
  run.method = result.method;
  if (!run.ok && result.failure.empty()) anomalies.add(what + ": no solution and no failure reason");
  if (recheck) {
    // Outside the clock: every solution reported must pass the validity test again.
    for (std::size_t s = 0; s < result.solutions.size(); ++s) {
      const rrsim::ValidityReport report = rrsim::check_configuration(scene, ws, result.solutions[s].q);
      if (!report.valid) {
        anomalies.add(what + ": solution " + std::to_string(s) + " reported valid, but check_configuration says: " +
                      (report.problems.empty() ? std::string("invalid") : report.problems.front()));
        run.ok = false;
      }
    }
  }
  return run;
}

/// The Newton baseline for one scene: its equations and workspaces, built before any clock starts.
/// `scene` must outlive it (the equations point into its walls).
struct NewtonBaseline {
  explicit NewtonBaseline(const rrsim::Scene& s)
      : scene(s), equations(rrsim::make_equations(s)), workspace(s.robot, equations), kinematics(s.robot) {}

  const rrsim::Scene& scene;
  rrsim::ConstraintEquations equations;
  rrsim::NewtonWorkspace workspace;
  rrsim::KinematicsWorkspace kinematics;
};

/// One solve of the baseline: from the start only, or with random restarts inside the budget.
struct NewtonRun {
  bool ok = false;
  double us = 0.0;
  int iterations = 0;  ///< summed over all runs
  int restarts = 0;
};

/// solve_newton from q0, then check_configuration; with restarts (rng set), again from uniform
/// random configurations within the limits until a valid one or kRestartBudgetUs is used.
NewtonRun run_newton(NewtonBaseline& b, const Eigen::VectorXd& q0, const rrsim::NewtonOptions& options,
                     std::mt19937_64* rng, Anomalies& anomalies, const std::string& label) {
  NewtonRun run;
  const auto started = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double, std::micro>(Clock::now() - started).count(); };
  try {
    Eigen::VectorXd from = q0;
    for (;;) {
      const rrsim::SolveResult r = rrsim::solve_newton(b.scene.robot, b.equations, b.workspace, from, options);
      run.iterations += r.iterations;
      if (rrsim::check_configuration(b.scene, b.kinematics, r.q).valid) {
        run.ok = true;
        break;
      }
      if (rng == nullptr || elapsed() >= kRestartBudgetUs) break;
      from = rrsim::bench::random_configuration(*rng, b.scene.robot);
      ++run.restarts;
    }
  } catch (const std::exception& e) {
    anomalies.add(label + ": Newton baseline threw: " + e.what());
    run.ok = false;
  }
  run.us = elapsed();
  return run;
}

rrsim::NewtonOptions plain_newton_options() {
  // As IkMethod::newton runs it (same tolerance and iteration limit), only the start differs.
  rrsim::NewtonOptions o;
  const rrsim::IkOptions ik;
  o.tolerance = ik.tolerance;
  o.max_iterations = ik.max_iterations;
  return o;
}

rrsim::NewtonOptions restart_newton_options() {
  // Each restart with the baseline's own defaults (100 iterations).
  rrsim::NewtonOptions o;
  o.tolerance = rrsim::IkOptions{}.tolerance;
  return o;
}

Eigen::VectorXd start_of(const rrsim::Scene& scene) {
  return scene.start ? *scene.start : Eigen::VectorXd::Zero(scene.robot.dof());
}

rrsim::Scene load_sample(const std::string& name) {
  return rrsim::load_scene(std::filesystem::path(RRSIM_SOURCE_DIR) / "samples" / (name + ".yaml"));
}

const char* verdict(bool pass) { return pass ? "PASS" : "MISS"; }

void print_row(const char* scene, const char* method, const Tally& t, const std::string& notes) {
  char iterations[16] = "-";
  if (!t.iterations.empty()) std::snprintf(iterations, sizeof iterations, "%.0f", median(t.iterations));
  std::printf("%-8s %-34s %7.2f%% %10.1f %10.1f %10.1f %6s  %s\n", scene, method, t.success_percent(),
              median(t.all_us), percentile(t.all_us, 0.99), median(t.success_us), iterations, notes.c_str());
}

void print_header(const char* first) {
  std::printf("%-8s %-34s %8s %10s %10s %10s %6s  %s\n", first, "method", "success", "median us", "p99 us",
              "med ok us", "iter", "notes");
}

/// Ratio of the peer's median time to rrsim's, over all solves (failures at the time they took:
/// the budget for the restarts, as in the TRAC-IK protocol).
double speedup(const Tally& rrsim_tally, const Tally& peer) {
  return median(peer.all_us) / std::max(median(rrsim_tally.all_us), 1e-9);
}

/// The same ratio over successful solves only (each method's own successes).
double speedup_of_successes(const Tally& rrsim_tally, const Tally& peer) {
  return median(peer.success_us) / std::max(median(rrsim_tally.success_us), 1e-9);
}

/// The load average of the machine, to put the times in context (other processes share the cores).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

struct ReferenceNumbers {
  double paper14_auto_median = 0.0;
  double paper14_all_median = 0.0;
  bool paper14_auto_ok = false;
};

/// A failure reason with its numbers replaced by '#', to group failures by kind.
std::string reason_class(const std::string& failure) {
  std::string out;
  for (std::size_t i = 0; i < failure.size() && out.size() < 100;) {
    const bool number_start = std::isdigit(static_cast<unsigned char>(failure[i])) != 0 ||
                              (failure[i] == '-' && i + 1 < failure.size() &&
                               std::isdigit(static_cast<unsigned char>(failure[i + 1])) != 0);
    if (!number_start) {
      out += failure[i++];
      continue;
    }
    out += '#';
    ++i;
    while (i < failure.size() && (std::isdigit(static_cast<unsigned char>(failure[i])) != 0 || failure[i] == '.' ||
                                  ((failure[i] == 'e' || failure[i] == '-' || failure[i] == '+') && i + 1 < failure.size() &&
                                   std::isdigit(static_cast<unsigned char>(failure[i + 1])) != 0))) {
      ++i;
    }
  }
  return out;
}

void print_reasons(const char* title, const std::map<std::string, int>& reasons) {
  if (reasons.empty()) return;
  std::printf("%s\n", title);
  std::vector<std::pair<int, std::string>> sorted;
  for (const auto& [reason, count] : reasons) sorted.emplace_back(count, reason);
  std::sort(sorted.rbegin(), sorted.rend());
  for (const auto& [count, reason] : sorted) std::printf("  %5d  %s\n", count, reason.c_str());
}

// ---- 1. Reference scenes ------------------------------------------------------------------

ReferenceNumbers reference_table(const Options& opt, Anomalies& anomalies) {
  ReferenceNumbers numbers;
  std::printf("\n== 1. Reference scenes, from the scene's start, %d solves each (median / p99 of all solves;\n"
              "      'med ok' = median time to a valid solution; iter = median iterations) ==\n",
              opt.repeats);
  print_header("scene");
  std::mt19937_64 rng(opt.seed ^ 0x5eedf00dULL);
  std::vector<std::string> ratio_lines;
  for (const std::string name : {"paper12", "paper14", "six"}) {
    const rrsim::Scene scene = load_sample(name);
    rrsim::KinematicsWorkspace ws(scene.robot);
    Tally semi_tally;
    Tally newton_tally;
    for (const rrsim::IkMethod method : {rrsim::IkMethod::automatic, rrsim::IkMethod::semi, rrsim::IkMethod::newton}) {
      rrsim::IkOptions options;
      options.method = method;
      Tally t;
      std::string failure;
      for (int r = 0; r < opt.repeats; ++r) {
        const IkRun run = run_ik(scene, options, ws, anomalies, name, r == 0);
        t.add(run.ok, run.us, run.iterations);
        if (!run.ok && failure.empty()) failure = run.failure;
      }
      const std::string label = std::string(rrsim::to_string(method)) + " (analytic initial value)";
      print_row(name.c_str(), label.c_str(), t, failure.empty() ? "" : "failed: " + failure);
      if (name == "paper14" && method == rrsim::IkMethod::automatic) {
        numbers.paper14_auto_median = median(t.all_us);
        numbers.paper14_auto_ok = t.success == t.runs;
      }
      if (method == rrsim::IkMethod::semi) semi_tally = t;
      if (method == rrsim::IkMethod::newton) newton_tally = t;
    }
    NewtonBaseline baseline(scene);
    const Eigen::VectorXd start = start_of(scene);
    Tally plain;
    for (int r = 0; r < opt.repeats; ++r) {
      const NewtonRun run = run_newton(baseline, start, plain_newton_options(), nullptr, anomalies, name);
      plain.add(run.ok, run.us, run.iterations);
    }
    print_row(name.c_str(), "Newton from the plain start", plain, "");
    Tally restarts;
    std::vector<double> restart_counts;
    for (int r = 0; r < opt.repeats; ++r) {
      const NewtonRun run = run_newton(baseline, start, restart_newton_options(), &rng, anomalies, name);
      restarts.add(run.ok, run.us, run.iterations);
      restart_counts.push_back(run.restarts);
    }
    char notes[96];
    std::snprintf(notes, sizeof notes, "median %.0f restarts", median(restart_counts));
    print_row(name.c_str(), "Newton + random restarts (5 ms)", restarts, notes);

    rrsim::IkOptions all_options;
    all_options.all = true;
    Tally all;
    int solutions = 0;
    int candidates = 0;
    double spent = 0.0;
    for (int r = 0; r < opt.repeats && (r < 10 || spent < kAllSolutionsBudgetUs); ++r) {
      const IkRun run = run_ik(scene, all_options, ws, anomalies, name, r == 0);
      all.add(run.ok, run.us, run.iterations);
      solutions = run.solutions;
      candidates = run.candidates;
      spent += run.us;
    }
    std::snprintf(notes, sizeof notes, "%d solutions of %d candidates, %d solves", solutions, candidates, all.runs);
    print_row(name.c_str(), "all solutions (auto --all)", all, notes);
    if (name == "paper14") numbers.paper14_all_median = median(all.all_us);

    char line[320];
    const double semi_us = median(semi_tally.all_us);
    const double newton_us = median(newton_tally.all_us);
    std::snprintf(line, sizeof line,
                  "%-8s semi %.0f sweeps %.1f us%s, newton %.0f iterations %.1f us%s: Newton/semi time = %.3g", name.c_str(),
                  median(semi_tally.iterations), semi_us, semi_tally.success == semi_tally.runs ? "" : " (failed)",
                  median(newton_tally.iterations), newton_us,
                  newton_tally.success == newton_tally.runs ? "" : " (failed)", newton_us / std::max(semi_us, 1e-9));
    ratio_lines.push_back(line);
  }
  std::printf("\nFig. 11 comparison from the same analytic initial value (the paper: semi about 1/10 of Newton's "
              "time, i.e. Newton/semi about 10):\n");
  for (const std::string& l : ratio_lines) std::printf("  %s\n", l.c_str());
  return numbers;
}

// ---- 2. Generated scenes ------------------------------------------------------------------

struct GeneratedNumbers {
  double auto_success = 0.0;
  double restarts_success = 0.0;
  double speedup_over_restarts = 0.0;
};

GeneratedNumbers generated_table(const Options& opt, Anomalies& anomalies) {
  GeneratedNumbers numbers;
  std::printf("\n== 2. Generated feasible scenes: %d scenes, generate_feasible_scene(seed %llu + k), each solved once "
              "per method from its start ==\n",
              opt.scenes, static_cast<unsigned long long>(opt.seed));
  Tally auto_t, semi_t, newton_t, plain_t, restarts_t;
  std::vector<double> restart_counts;
  std::vector<double> paired_ratio;  // restarts' time / auto's, on scenes both solved
  std::vector<double> hard_ratio;    // the same, on the scenes where Newton from the plain start fails
  std::vector<double> hard_auto_us, hard_restarts_us;  // every solve of those scenes
  std::vector<std::string> auto_failures;
  std::map<std::string, int> auto_reasons;
  std::map<int, int> dofs;
  int generated = 0;
  int walls = 0;
  int rounds = 0;
  std::mt19937_64 rng(opt.seed ^ 0xbadc0ffeeULL);
  bool auto_ok = false;
  double auto_us = 0.0;
  double generation_s = 0.0;
  const auto started = Clock::now();
  for (int k = 0; k < opt.scenes; ++k) {
    const std::uint64_t seed = opt.seed + static_cast<std::uint64_t>(k);
    const std::string label = "generated seed " + std::to_string(seed);
    std::optional<rrsim::GeneratedScene> gen;
    generation_s += 1e-6 * time_us([&] {
      try {
        gen = rrsim::generate_feasible_scene(seed);
      } catch (const std::exception& e) {
        anomalies.add(label + ": generate_feasible_scene threw: " + e.what());
      }
    });
    if (!gen) continue;
    const rrsim::Scene& scene = gen->scene;
    ++generated;
    ++dofs[scene.robot.dof()];
    walls += static_cast<int>(scene.passages.size());
    rounds += static_cast<int>(scene.obstacles.size() - scene.passages.size());
    rrsim::KinematicsWorkspace ws(scene.robot);
    // The generator's promise: the configuration the scene was built around is a valid solution.
    const rrsim::ValidityReport made = rrsim::check_configuration(scene, ws, gen->q_made_from);
    if (!made.valid) {
      anomalies.add(label + ": q_made_from is not valid: " + (made.problems.empty() ? "" : made.problems.front()));
    }
    for (const rrsim::IkMethod method : {rrsim::IkMethod::automatic, rrsim::IkMethod::semi, rrsim::IkMethod::newton}) {
      rrsim::IkOptions options;
      options.method = method;
      const IkRun run = run_ik(scene, options, ws, anomalies, label, true);
      Tally& t = method == rrsim::IkMethod::automatic ? auto_t : method == rrsim::IkMethod::semi ? semi_t : newton_t;
      t.add(run.ok, run.us, run.iterations);
      if (method == rrsim::IkMethod::automatic) {
        auto_ok = run.ok;
        auto_us = run.us;
      }
      if (method == rrsim::IkMethod::automatic && !run.ok) {
        ++auto_reasons[reason_class(run.failure)];
        auto_failures.push_back("seed " + std::to_string(seed) + " (" + std::to_string(scene.robot.dof()) +
                                " joints, " + std::to_string(scene.obstacles.size()) + " obstacles): " + run.failure);
      }
    }
    NewtonBaseline baseline(scene);
    const Eigen::VectorXd start = start_of(scene);
    const NewtonRun plain = run_newton(baseline, start, plain_newton_options(), nullptr, anomalies, label);
    plain_t.add(plain.ok, plain.us, plain.iterations);
    const NewtonRun restarts = run_newton(baseline, start, restart_newton_options(), &rng, anomalies, label);
    restarts_t.add(restarts.ok, restarts.us, restarts.iterations);
    restart_counts.push_back(restarts.restarts);
    if (auto_ok && restarts.ok) paired_ratio.push_back(restarts.us / std::max(auto_us, 1e-9));
    if (!plain.ok) {
      if (auto_ok && restarts.ok) hard_ratio.push_back(restarts.us / std::max(auto_us, 1e-9));
      hard_auto_us.push_back(auto_us);
      hard_restarts_us.push_back(restarts.us);
    }
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - started).count();
  std::printf("%d scenes generated (%.2f s), %.2f walls and %.2f balls/pillars per scene; joints:", generated,
              generation_s, generated ? static_cast<double>(walls) / generated : 0.0,
              generated ? static_cast<double>(rounds) / generated : 0.0);
  for (const auto& [n, count] : dofs) std::printf(" %d:%d", n, count);
  std::printf("\n");
  print_header("");
  print_row("", "auto", auto_t, "");
  print_row("", "semi", semi_t, "");
  print_row("", "newton (analytic initial value)", newton_t, "");
  print_row("", "Newton from the plain start", plain_t, "");
  char notes[64];
  std::snprintf(notes, sizeof notes, "median %.0f restarts", median(restart_counts));
  print_row("", "Newton + random restarts (5 ms)", restarts_t, notes);
  numbers.auto_success = auto_t.success_percent();
  numbers.restarts_success = restarts_t.success_percent();
  numbers.speedup_over_restarts = speedup(auto_t, restarts_t);
  std::printf("auto vs Newton with random restarts: median time %.1f us vs %.1f us over all solves (failures at "
              "the time they took): %.1fx faster; success %.2f%% vs %.2f%% (Newton from the plain start %.2f%%)\n",
              median(auto_t.all_us), median(restarts_t.all_us), numbers.speedup_over_restarts, numbers.auto_success,
              numbers.restarts_success, plain_t.success_percent());
  std::printf("  beside it: medians of each one's successes %.1f us vs %.1f us (%.1fx); on the %zu scenes both solved, "
              "median of the per-scene time ratio %.1fx\n",
              median(auto_t.success_us), median(restarts_t.success_us), speedup_of_successes(auto_t, restarts_t),
              paired_ratio.size(), median(paired_ratio));
  auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  std::printf("  mean time over all solves %.1f us vs %.1f us (%.1fx); on the %zu scenes where Newton from the plain "
              "start fails: median %.1f us vs %.1f us (%.1fx), per-scene ratio where both solve %.1fx (%zu scenes)\n",
              mean(auto_t.all_us), mean(restarts_t.all_us), mean(restarts_t.all_us) / std::max(mean(auto_t.all_us), 1e-9),
              hard_auto_us.size(), median(hard_auto_us), median(hard_restarts_us),
              median(hard_restarts_us) / std::max(median(hard_auto_us), 1e-9), median(hard_ratio), hard_ratio.size());
  if (!auto_failures.empty()) {
    std::printf("auto failed on %zu scenes; the first of them:\n", auto_failures.size());
    for (std::size_t i = 0; i < std::min<std::size_t>(auto_failures.size(), 12); ++i) {
      std::printf("  %s\n", auto_failures[i].c_str());
    }
    print_reasons("auto failures by reason (numbers as #):", auto_reasons);
  }
  std::printf("(section 2 took %.1f s)\n", total_s);
  return numbers;
}

// ---- 3. Pose-only targets -----------------------------------------------------------------

struct PoseNumbers {
  double rrsim_success = 0.0;
  double speedup_lma = 0.0;
  double speedup_nr_jl = 0.0;
  bool have_kdl = false;
};

/// The pose-only scene of table 3 (the paper14 chain without obstacles, from zeros).
rrsim::Scene pose_scene() {
  rrsim::Scene scene = load_sample("paper14");
  scene.name = "paper14-pose";
  scene.obstacles.clear();
  scene.meshes.clear();
  scene.passages.clear();
  scene.start = Eigen::VectorXd::Zero(scene.robot.dof());
  scene.goal = rrsim::Goal{};
  scene.goal->rotation = Eigen::Matrix3d::Identity();
  return scene;
}

PoseNumbers pose_table(const Options& opt, Anomalies& anomalies) {
  PoseNumbers numbers;
  rrsim::Scene scene = pose_scene();
  const rrsim::Chain& chain = scene.robot;
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(chain.dof());
  std::printf("\n== 3. Pose-only targets on the paper14 chain (%d joints, no obstacles): %d targets = FK of uniform "
              "random configurations within the limits, tolerance %.0e m / %.0e rad, from zeros ==\n",
              chain.dof(), opt.targets, scene.solver.position_tolerance, scene.solver.orientation_tolerance);
  rrsim::KinematicsWorkspace ws(chain);
  NewtonBaseline baseline(scene);
#ifdef RRSIM_HAVE_KDL
  rrsim::bench::PeerSettings settings;
  settings.position_tolerance = scene.solver.position_tolerance;
  settings.orientation_tolerance = scene.solver.orientation_tolerance;
  rrsim::bench::KdlPeer peer(chain, settings);
  Tally lma_t, nr_jl_t;
  int lma_outside_limits = 0;
  int lma_valid = 0;    // successes that also pass rrsim's validity test (limits, self-collision)
  int nr_jl_valid = 0;
#endif
  Tally rrsim_t, newton_t;
  std::map<std::string, int> reasons;
  std::map<std::string, int> methods;  // which path of solve_ik answered
  int targets_self_colliding = 0;
  std::mt19937_64 rng(opt.seed ^ 0x9e3779b97f4a7c15ULL);
  rrsim::IkOptions options;
  for (int k = 0; k < opt.targets; ++k) {
    // A target is the tool pose of a configuration that is itself valid (within limits and free of
    // self-collision), so that every target has a valid solution; the draws rejected are counted.
    Eigen::VectorXd q_target;
    for (;;) {
      q_target = rrsim::bench::random_configuration(rng, chain);
      rrsim::forward_kinematics(chain, ws, q_target);
      scene.goal->position = ws.tool.translation();
      scene.goal->rotation = ws.tool.rotation();
      if (rrsim::check_configuration(scene, ws, q_target).valid) break;
      ++targets_self_colliding;
    }
    rrsim::forward_kinematics(chain, ws, q_target);
    const Eigen::Isometry3d goal = ws.tool;
    const std::string label = "pose target " + std::to_string(k);
    const IkRun run = run_ik(scene, options, ws, anomalies, label, true);
    rrsim_t.add(run.ok, run.us, run.iterations);
    if (!run.ok) ++reasons[reason_class(run.failure)];
    ++methods[run.ok ? run.method : "(no solution)"];
    baseline.equations.goal_position = goal.translation();
    baseline.equations.goal_rotation = goal.rotation();
    const NewtonRun newton = run_newton(baseline, zeros, plain_newton_options(), nullptr, anomalies, label);
    newton_t.add(newton.ok, newton.us, newton.iterations);
#ifdef RRSIM_HAVE_KDL
    const rrsim::bench::PeerResult lma = peer.solve_lma(goal, zeros);
    lma_t.add(lma.success, lma.microseconds, -1);
    lma_outside_limits += lma.success && !lma.within_limits ? 1 : 0;
    lma_valid += lma.success && rrsim::check_configuration(scene, ws, lma.q).valid ? 1 : 0;
    const rrsim::bench::PeerResult nr_jl = peer.solve_nr_jl(goal, zeros);
    nr_jl_t.add(nr_jl.success, nr_jl.microseconds, -1);
    nr_jl_valid += nr_jl.success && rrsim::check_configuration(scene, ws, nr_jl.q).valid ? 1 : 0;
#endif
  }
  print_header("");
  print_row("", "rrsim auto", rrsim_t, "valid: limits, no self-collision");
  print_row("", "rrsim Newton baseline from zeros", newton_t, "valid as for auto");
  numbers.rrsim_success = rrsim_t.success_percent();
  std::printf("rrsim auto answered by:");
  for (const auto& [method, count] : methods) std::printf(" %s %d;", method.c_str(), count);
  std::printf("\n");
#ifdef RRSIM_HAVE_KDL
  numbers.have_kdl = true;
  char notes[96];
  std::snprintf(notes, sizeof notes, "%d successes outside the limits; %.2f%% valid as for rrsim", lma_outside_limits,
                100.0 * lma_valid / opt.targets);
  print_row("", "KDL LMA (eps 1e-6, equal weights)", lma_t, notes);
  std::snprintf(notes, sizeof notes, "success within limits; %.2f%% valid as for rrsim", 100.0 * nr_jl_valid / opt.targets);
  print_row("", "KDL NR_JL (eps 1e-6/sqrt 3, limits)", nr_jl_t, notes);
  numbers.speedup_lma = speedup(rrsim_t, lma_t);
  numbers.speedup_nr_jl = speedup(rrsim_t, nr_jl_t);
  std::printf("KDL/rrsim median time over all solves: LMA %.1fx, NR_JL %.1fx (medians of successes: LMA %.1fx, "
              "NR_JL %.1fx)\n",
              numbers.speedup_lma, numbers.speedup_nr_jl, speedup_of_successes(rrsim_t, lma_t),
              speedup_of_successes(rrsim_t, nr_jl_t));
  std::printf("Newton baseline vs KDL LMA: median %.1f us vs %.1f us (%.2fx), success %.2f%% vs %.2f%% "
              "(issue: within 2x of LMA's time and success)\n",
              median(newton_t.all_us), median(lma_t.all_us),
              median(newton_t.all_us) / std::max(median(lma_t.all_us), 1e-9), newton_t.success_percent(),
              lma_t.success_percent());
#else
  std::printf("KDL peers not built (liborocos-kdl-dev not found): no LMA / NR_JL columns\n");
#endif
  std::printf("targets drawn from valid configurations only: %d self-colliding draws rejected for %d targets\n",
              targets_self_colliding, opt.targets);
  print_reasons("rrsim auto failures by reason (numbers as #):", reasons);
  return numbers;
}

// ---- Fig. 11 ------------------------------------------------------------------------------

int fig11(const Options& opt, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  Anomalies anomalies;
  for (const std::string name : {"paper12", "paper14"}) {
    const rrsim::Scene scene = load_sample(name);
    const std::filesystem::path file = dir / ("fig11_" + name + ".csv");
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    out << "method,iteration,residual\n";
    out.precision(17);
    rrsim::KinematicsWorkspace ws(scene.robot);
    std::string summary = name + ":";
    double semi_us = 0.0;
    double newton_us = 0.0;
    for (const rrsim::IkMethod method : {rrsim::IkMethod::semi, rrsim::IkMethod::newton, rrsim::IkMethod::automatic}) {
      rrsim::IkOptions options;
      options.method = method;
      options.record_history = true;
      const rrsim::IkResult recorded = rrsim::solve_ik(scene, options);
      for (std::size_t i = 0; i < recorded.history.size(); ++i) {
        out << rrsim::to_string(method) << ',' << i << ',' << recorded.history[i] << '\n';
      }
      // Timed without the history.
      options.record_history = false;
      std::vector<double> us;
      bool ok = true;
      for (int r = 0; r < opt.repeats; ++r) {
        const IkRun run = run_ik(scene, options, ws, anomalies, name, r == 0);
        us.push_back(run.us);
        ok = ok && run.ok;
      }
      char part[160];
      std::snprintf(part, sizeof part, " %s %d iterations, median %.1f us%s;", rrsim::to_string(method),
                    recorded.iterations, median(us), ok ? "" : " (NOT VALID)");
      summary += part;
      if (method == rrsim::IkMethod::semi) semi_us = median(us);
      if (method == rrsim::IkMethod::newton) newton_us = median(us);
    }
    std::printf("%s Newton/semi time = %.3g (the paper: about 10, semi taking a tenth of Newton's time): %s\n",
                summary.c_str(), newton_us / std::max(semi_us, 1e-9),
                newton_us >= 8.0 * semi_us ? "holds" : "does not hold here");
    std::printf("  wrote %s\n", file.string().c_str());
  }
  for (const std::string& line : anomalies.lines) std::printf("ANOMALY %s\n", line.c_str());
  return anomalies.lines.empty() ? 0 : 1;
}

// ---- Profile loop -------------------------------------------------------------------------

/// --profile: `count` solves of one kind, with success, median time and mean iterations printed.
int profile(const Options& opt) {
  const bool pose = opt.profile == "pose";
  rrsim::Scene scene = pose ? pose_scene() : load_sample("paper14");
  rrsim::KinematicsWorkspace ws(scene.robot);
  std::mt19937_64 rng(opt.seed ^ 0x9e3779b97f4a7c15ULL);
  Anomalies anomalies;
  Tally t;
  for (int k = 0; k < opt.count; ++k) {
    if (pose) {
      for (;;) {
        const Eigen::VectorXd q_target = rrsim::bench::random_configuration(rng, scene.robot);
        rrsim::forward_kinematics(scene.robot, ws, q_target);
        scene.goal->position = ws.tool.translation();
        scene.goal->rotation = ws.tool.rotation();
        if (rrsim::check_configuration(scene, ws, q_target).valid) break;
      }
    }
    const IkRun run = run_ik(scene, rrsim::IkOptions{}, ws, anomalies, opt.profile, true);
    t.add(run.ok, run.us, run.iterations);
  }
  double iterations = 0.0;
  for (double i : t.iterations) iterations += i;
  std::printf("profile %s: %d solves, success %.2f%%, median %.2f us, p99 %.2f us, mean iterations %.2f\n",
              opt.profile.c_str(), t.runs, t.success_percent(), median(t.all_us), percentile(t.all_us, 0.99),
              t.runs ? iterations / t.runs : 0.0);
  for (const std::string& line : anomalies.lines) std::printf("ANOMALY %s\n", line.c_str());
  return anomalies.lines.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rrsim_bench_ik: inverse kinematics against Newton with restarts and KDL"};
  Options opt;
  try {
    opt = parse_options(app, argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (opt.fig11) return fig11(opt, *opt.fig11);
    if (!opt.profile.empty()) return profile(opt);
    std::printf("rrsim inverse-kinematics benchmark: seed %llu, %d generated scenes, %d pose targets, %d repeats per "
                "reference solve%s\n",
                static_cast<unsigned long long>(opt.seed), opt.scenes, opt.targets, opt.repeats,
                opt.quick ? " (--quick)" : "");
#ifndef NDEBUG
    std::printf("WARNING: assertions are on (not a Release build): the times are not representative\n");
#endif
    std::printf("wall clock (steady_clock) around each solve, one thread, nothing pinned; success = passes "
                "check_configuration; load average %s\n",
                load_average().c_str());
    const auto started = Clock::now();
    Anomalies anomalies;
    const ReferenceNumbers ref = reference_table(opt, anomalies);
    const GeneratedNumbers gen = generated_table(opt, anomalies);
    const PoseNumbers pose = pose_table(opt, anomalies);

    std::printf("\n== Targets of issue 3 ==\n");
    std::printf("%-62s %-22s %s\n", "target", "measured", "");
    char measured[64];
    std::snprintf(measured, sizeof measured, "%.1f us%s", ref.paper14_auto_median, ref.paper14_auto_ok ? "" : " (invalid)");
    std::printf("%-62s %-22s %s\n", "paper14 auto median to a valid solution < 20 us", measured,
                verdict(ref.paper14_auto_ok && ref.paper14_auto_median < kPaper14MedianUs));
    std::snprintf(measured, sizeof measured, "%.2f%%", gen.auto_success);
    std::printf("%-62s %-22s %s\n", "generated scenes: auto success >= 99.5%", measured,
                verdict(gen.auto_success >= kGeneratedSuccessPercent));
    std::snprintf(measured, sizeof measured, "%.1fx, %.2f%% vs %.2f%%", gen.speedup_over_restarts, gen.auto_success,
                  gen.restarts_success);
    std::printf("%-62s %-22s %s\n", "generated: >= 30x faster than Newton+restarts, higher success", measured,
                verdict(gen.speedup_over_restarts >= kSpeedupOverRestarts && gen.auto_success > gen.restarts_success));
    if (pose.have_kdl) {
      std::snprintf(measured, sizeof measured, "LMA %.1fx, NR_JL %.1fx", pose.speedup_lma, pose.speedup_nr_jl);
      std::printf("%-62s %-22s %s\n", "pose-only: >= 30x faster than KDL LMA and NR_JL", measured,
                  verdict(pose.speedup_lma >= kSpeedupOverKdl && pose.speedup_nr_jl >= kSpeedupOverKdl));
    } else {
      std::printf("%-62s %-22s %s\n", "pose-only: >= 30x faster than KDL LMA and NR_JL", "KDL not built", "-");
    }
    std::snprintf(measured, sizeof measured, "%.2f%%", pose.rrsim_success);
    std::printf("%-62s %-22s %s\n", "pose-only: success >= 99.8% (limits kept)", measured,
                verdict(pose.rrsim_success >= kPoseSuccessPercent));
    std::snprintf(measured, sizeof measured, "%.1f us", ref.paper14_all_median);
    std::printf("%-62s %-22s %s\n", "all solutions of paper14 < 1 ms", measured,
                verdict(ref.paper14_all_median < kAllSolutionsPaper14Us));

    if (!anomalies.lines.empty()) {
      std::printf("\n== Solver anomalies (%zu%s) ==\n", anomalies.lines.size(), anomalies.lines.size() >= 50 ? "+" : "");
      for (const std::string& line : anomalies.lines) std::printf("ANOMALY %s\n", line.c_str());
    }
    std::printf("\ntotal %.1f s; load average %s\n", std::chrono::duration<double>(Clock::now() - started).count(),
                load_average().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rrsim_bench_ik: %s\n", e.what());
    return 1;
  }
}
