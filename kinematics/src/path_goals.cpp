#include "rrsim/kinematics/path_planner.hpp"

#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

namespace rrsim {
namespace {

/// The goal levels of path_goals(): the scene's own margin (0), then each extra clearance.
std::vector<double> goal_levels(const PathOptions& options) {
  std::vector<double> levels{0.0};
  levels.insert(levels.end(), options.extra_goal_clearances.begin(), options.extra_goal_clearances.end());
  return levels;
}

/// Appends to `goals` the goal solutions of `scene` solved keeping `extra` more clearance than its
/// margin that it does not hold yet. False when the IK ran out of time or, at the scene's own
/// margin, found none (goals.expired and goals.failure say so).
bool add_goals(const Scene& scene, const PathOptions& options, double extra, PathGoals& goals) {
  IkOptions ik_options;
  ik_options.all = true;
  ik_options.deadline = options.deadline;
  Scene roomier;
  if (extra > 0.0) {
    roomier = scene;
    roomier.solver.margin += extra;
  }
  if (extra > 0.0 && options.progress) {
    std::ostringstream what;
    what << "solving the goal again keeping " << extra * 1000.0 << " mm more clearance";
    options.progress(what.str());
  }
  const IkResult ik = solve_ik(extra > 0.0 ? roomier : scene, ik_options);
  if (ik.expired) {
    goals.expired = true;
    goals.failure = ik.failure;
    return false;
  }
  for (const IkSolution& solution : ik.solutions) {
    const bool held = std::any_of(goals.goals.begin(), goals.goals.end(), [&](const PathGoal& goal) {
      return (goal.q - solution.q).cwiseAbs().maxCoeff() < 1e-6;
    });
    if (!held) goals.goals.push_back({solution.q, extra});
  }
  if (extra == 0.0) {
    goals.own = goals.goals.size();
    if (goals.own == 0) goals.failure = ik.failure;
  }
  return !goals.goals.empty();
}

/// Goal i (0-based) of path_goals() as the progress lines name it: "goal 3 (6 mm more room), first
/// attempt".
std::string goal_name(std::size_t i, double extra_clearance, bool first_attempt) {
  std::ostringstream name;
  name << "goal " << i + 1;
  if (extra_clearance > 0.0) name << " (" << extra_clearance * 1000.0 << " mm more room)";
  if (first_attempt) name << ", first attempt";
  return name.str();
}

/// Whether the path found keeps less than the free clearance and its goal, which the pushes do not
/// move, is (within a quarter of the free clearance) its closest point.
bool goal_is_closest(const Scene& scene, const PathResult& path, const PathOptions& options) {
  const double want = scene.solver.margin + options.free_clearance;
  if (options.free_clearance <= 0.0 || path.min_clearance >= want || path.waypoints.empty()) return false;
  KinematicsWorkspace ws(scene.robot);
  const ValidityOptions plain{.require_goal = false, .require_passages = false, .meshes = false};
  const double goal = check_configuration(scene, ws, path.waypoints.back(), plain).min_clearance;
  return goal < want && goal <= path.min_clearance + 0.25 * options.free_clearance;
}

}  // namespace

PathGoals path_goals(const Scene& scene, const PathOptions& options) {
  PathGoals goals;
  for (const double extra : goal_levels(options)) {
    if (!add_goals(scene, options, extra, goals)) break;
  }
  return goals;
}

PathResult plan_path(const Scene& scene, const PathOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (!scene.start) throw std::invalid_argument("the scene has no start configuration");
  if (!scene.goal) throw std::invalid_argument("the scene has no goal");
  PathResult result;
  result.method = to_string(options.method);
  // The goals of path_goals(), each level solved only where no goal before it is reached (a goal
  // that hugs an obstacle may leave the arm no room to come back). The pull-back goes over them
  // twice: first its first attempt on each (cheap, and where it plans at all mostly enough), then,
  // where none plans, its retries and the middle configurations on each (a second or more per
  // goal on a long arm: generated seed 141 of 25..40 joints fails its own goals and those with 6
  // and 10 mm of room by every attempt, 10 to 15 s each, and plans from the first with 15 mm by
  // its first). Where no goal is reached, the failure reported is the goal's that the method came
  // back furthest from (PathResult::stuck_retraction). A path found that keeps less than the free
  // clearance, closest at or near its goal (which no push moves: goal_is_closest()), is kept while
  // the next levels' goals are tried for one that plans with more clearance: the first that does
  // replaces it.
  const std::vector<double> levels = goal_levels(options);
  PathGoals goals;
  std::vector<std::size_t> level_of;  // of each goal, its index in `levels`
  std::size_t solved_levels = 0;
  bool unsolvable = false;  // a level's IK ran out of time, or the scene's own found no goal
  // Makes goal i available, solving the levels up to it; false when there is no goal i.
  const auto have_goal = [&](std::size_t i) {
    while (i >= goals.goals.size() && !unsolvable && solved_levels < levels.size()) {
      unsolvable = !add_goals(scene, options, levels[solved_levels], goals);
      level_of.resize(goals.goals.size(), solved_levels);
      ++solved_levels;
    }
    return i < goals.goals.size();
  };
  const bool two_passes = options.method == PathMethod::pull_back && (options.retry || options.fallback_to_waypoints);
  PathOptions first_only = options;
  first_only.retry = false;
  first_only.fallback_to_waypoints = false;
  std::vector<PathResult> firsts;  // of the first pass, each goal's first attempt
  // Goal i planned: by its first attempt alone, or in full (after its first attempt where the first
  // pass made it).
  const auto attempt_on = [&](std::size_t i, bool first_attempt) {
    PathOptions on_goal = first_attempt ? first_only : options;
    on_goal.progress = within(options.progress, goal_name(i, goals.goals[i].extra_clearance, first_attempt));
    PathResult attempt = first_attempt      ? plan_path(scene, goals.goals[i].q, on_goal)
                         : i < firsts.size() ? plan_path_after_first(scene, goals.goals[i].q, on_goal, std::move(firsts[i]))
                                             : plan_path(scene, goals.goals[i].q, on_goal);
    attempt.goal_extra_clearance = goals.goals[i].extra_clearance;
    return attempt;
  };
  std::size_t tried = 0, described = 0;
  bool stop = false;
  for (int pass = two_passes ? 0 : 1; pass < 2 && !stop; ++pass) {
    // The second pass's attempts include the first's: its failures are the ones to report.
    for (std::size_t i = 0; !stop && have_goal(i); ++i) {
      PathResult attempt = attempt_on(i, pass == 0);
      stop = attempt.status == PathStatus::found || attempt.status == PathStatus::expired;
      if (pass == 0 && !stop) firsts.push_back(attempt);  // the first pass goes on only past stuck goals
      if (i == 0 || stop || came_back_further(attempt, result)) {
        result = std::move(attempt);
        described = i;
      }
      tried = std::max(tried, i + 1);
    }
  }
  if (result.status == PathStatus::found && goal_is_closest(scene, result, options)) {
    // On to the next levels' goals, each in full, for a path that keeps more.
    const std::size_t found_level = level_of[described];
    for (std::size_t i = described + 1; have_goal(i); ++i) {
      if (level_of[i] == found_level) continue;
      PathResult attempt = attempt_on(i, false);
      tried = std::max(tried, i + 1);
      if (attempt.status == PathStatus::expired) break;
      if (attempt.status == PathStatus::found && attempt.min_clearance > result.min_clearance) {
        attempt.replaced_path_clearance = result.min_clearance;
        result = std::move(attempt);
        described = i;
        break;
      }
    }
  }
  if (tried == 0) {
    if (goals.expired) {
      result.status = PathStatus::expired;
      result.failure = goals.failure;
    } else {
      result.status = PathStatus::no_goal;
      result.failure = "no goal solution: " + goals.failure;
    }
  } else if (result.status != PathStatus::found && goals.expired) {
    // The budget ran out solving the next level's goals, after paths were tried from the goals
    // before it: still a part of planning the path.
    result.status = PathStatus::expired;
    result.failure = "planning the path (no path from the " + std::to_string(tried) + (tried == 1 ? " goal" : " goals") +
                     " tried; then, solving goals that keep more clearance: " + goals.failure + ")";
  }
  if (result.status == PathStatus::stuck && goals.own > 0) {
    std::ostringstream why;
    why << kGoalsTried;
    if (tried == 1) {
      why << "the scene's one goal solution";
    } else {
      why << "goal " << described + 1 << " of the " << tried << " tried";
      why << ", the one the " << method_phrase(options.method)
          << " came back furthest from";
      why << ": the scene's " << goals.own << " goal solution" << (goals.own > 1 ? "s" : "");
      if (tried > goals.own) {
        why << " and " << tried - goals.own << " more solved again keeping";
        for (std::size_t k = 0; k < options.extra_goal_clearances.size(); ++k) {
          why << (k == 0 ? " " : k + 1 == options.extra_goal_clearances.size() ? " or " : ", ")
              << 1000.0 * options.extra_goal_clearances[k];
        }
        why << " mm more clearance";
      }
    }
    why << "; none connected)";
    result.failure += why.str();
  }
  result.plan_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  return result;
}


}  // namespace rrsim
