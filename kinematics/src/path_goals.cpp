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
  // that hugs an obstacle may leave the arm no room to come back). Where none is, the failure
  // reported is the goal's that the method came back furthest from (PathResult::stuck_retraction).
  // A path found that keeps less than the free clearance, closest at or near its goal (which no
  // push moves: goal_is_closest()), is kept while the next levels' goals are tried for one that
  // plans with more clearance: the first that does replaces it.
  PathGoals goals;
  std::size_t tried = 0, described = 0;
  bool stop = false;
  for (const double extra : goal_levels(options)) {
    if (stop) break;
    const bool found = result.status == PathStatus::found;
    if (!add_goals(scene, options, extra, goals)) {
      if (found) break;
      if (goals.expired) {
        result.status = PathStatus::expired;
        result.failure = goals.failure;
      } else if (goals.goals.empty()) {
        result.status = PathStatus::no_goal;
        result.failure = "no goal solution: " + goals.failure;
      }
      break;
    }
    for (; tried < goals.goals.size() && !stop; ++tried) {
      PathResult attempt = plan_path(scene, goals.goals[tried].q, options);
      attempt.goal_extra_clearance = goals.goals[tried].extra_clearance;
      if (found) {
        stop = attempt.status == PathStatus::expired;
        if (attempt.status == PathStatus::found && attempt.min_clearance > result.min_clearance) {
          attempt.replaced_path_clearance = result.min_clearance;
          result = std::move(attempt);
          described = tried;
          stop = true;
        }
        continue;
      }
      stop = attempt.status == PathStatus::found || attempt.status == PathStatus::expired;
      if (tried == 0 || stop || came_back_further(attempt, result)) {
        result = std::move(attempt);
        described = tried;
      }
      if (result.status == PathStatus::found && goal_is_closest(scene, result, options)) {
        stop = false;
        tried = goals.goals.size() - 1;  // on to the next level's goals
      }
    }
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
