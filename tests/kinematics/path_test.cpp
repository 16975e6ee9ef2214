// Path generation on the reference scenes: the path starts exactly at the start, ends at a
// valid goal configuration, every segment is proven valid, and every wall is passed through;
// plus the pieces: the motion check, the time stamps and the path files.

#include "rrsim/export/path_files.hpp"
#include "rrsim/import/result_files.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/middle_configurations.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_planner.hpp"
#include "rrsim/kinematics/path_shortcut.hpp"
#include "rrsim/kinematics/scene_generator.hpp"
#include "rrsim/kinematics/tree_connect.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <variant>

namespace rrsim {
namespace {

Scene load_sample(const char* name) {
  return load_scene(std::string(RRSIM_SOURCE_DIR) + "/samples/" + name + ".yaml");
}

/// Every goal solution of `scene` (solve_ik with `all`, at most `candidates` combinations).
IkResult goal_solutions(const Scene& scene, int candidates = IkOptions{}.max_candidates) {
  IkOptions ik;
  ik.all = true;
  ik.max_candidates = candidates;
  return solve_ik(scene, ik);
}

/// Plans with `options` and checks the path; returns it (empty when planning failed).
PathResult expect_valid_path(const Scene& scene, const PathOptions& options) {
  const PathResult path = plan_path(scene, options);
  EXPECT_EQ(path.status, PathStatus::found) << path.failure;
  EXPECT_GE(path.waypoints.size(), 2u);
  if (path.status != PathStatus::found || path.waypoints.size() < 2) return {};
  EXPECT_EQ(path.waypoints.front(), *scene.start);
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport goal = check_configuration(scene, ws, path.waypoints.back());
  EXPECT_TRUE(goal.valid) << (goal.problems.empty() ? "" : goal.problems.front());
  double min_clearance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << " at t " << check.invalid_t << ": " << check.problem;
    min_clearance = std::min(min_clearance, check.min_clearance);
  }
  // The planner proves its segments pair by pair (motion_certificate.hpp): its smallest measured
  // clearance cannot be below the true minimum, which the 1 mm samples above miss by at most half
  // a millimetre (a link moves at most 0.5 mm to the nearest sample).
  EXPECT_GE(path.min_clearance, min_clearance - 0.5e-3);
  EXPECT_GE(path.min_clearance, scene.solver.margin);
  EXPECT_EQ(path.t.size(), path.waypoints.size());
  if (path.t.size() != path.waypoints.size()) return path;
  EXPECT_EQ(path.t.front(), 0.0);
  for (std::size_t k = 1; k < path.t.size(); ++k) EXPECT_GE(path.t[k], path.t[k - 1]);
  for (const NamedObstacle& o : scene.obstacles) {
    if (!std::holds_alternative<Wall>(o.shape)) continue;
    const bool passed = std::any_of(path.events.begin(), path.events.end(), [&](const PathEvent& e) {
      return e.text.ends_with("passed through " + o.name);
    });
    EXPECT_TRUE(passed) << "no event for " << o.name;
  }
  for (const PathEvent& e : path.events) EXPECT_LT(e.index, path.waypoints.size());
  return path;
}

void expect_valid_path(const Scene& scene, PathMethod method) {
  PathOptions options;
  options.method = method;
  expect_valid_path(scene, options);
}

void expect_valid_path(const char* name, PathMethod method) {
  SCOPED_TRACE(name);
  expect_valid_path(load_sample(name), method);
}

TEST(PathPlanner, PullBackOnPaper12) { expect_valid_path("paper12", PathMethod::pull_back); }
TEST(PathPlanner, PullBackOnPaper14) { expect_valid_path("paper14", PathMethod::pull_back); }
TEST(PathPlanner, MiddleConfigurationsOnPaper12) { expect_valid_path("paper12", PathMethod::waypoints); }
TEST(PathPlanner, MiddleConfigurationsOnPaper14) { expect_valid_path("paper14", PathMethod::waypoints); }

// A few generated feasible scenes (fixed seeds; rrsim_bench_plan --generated runs 200): each
// gets a path that the 1 mm samples confirm, and every wall it threads has its event. On seed 91
// the straight connection to the start meets a local minimum (L3 held under pillar1): the random
// trees go around it.
TEST(PathPlanner, PullBackOnGeneratedScenes) {
  for (const std::uint64_t seed : {4u, 18u, 22u, 28u, 91u}) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    const GeneratedScene generated = generate_feasible_scene(seed);
    ASSERT_TRUE(generated.scene.start.has_value());
    expect_valid_path(generated.scene, PathMethod::pull_back);
  }
}

// The paper's pulling joint: on paper12, J3 (before wall1) turns step by step while the rest of
// the arm follows. Its steps are the waypoints just before the goal: in each, J3 turns the same
// way by at most the step. Then the slide brings the arm out, and the path is valid. (The planned
// waypoints themselves, not blended.)
TEST(PathPlanner, PullingJointDrivesTheFirstPartOfTheRetraction) {
  const Scene scene = load_sample("paper12");
  PathOptions options;
  options.blend = false;
  options.pull_joint = 3;
  const PathResult path = expect_valid_path(scene, options);
  ASSERT_EQ(path.pull_joint, 3);
  EXPECT_GT(path.pull_joint_retraction, 0.1) << path.pull_joint_stop;
  ASSERT_GE(path.pull_joint_steps, 10);
  ASSERT_LT(static_cast<std::size_t>(path.pull_joint_steps), path.waypoints.size());
  const std::size_t goal = path.waypoints.size() - 1;
  double sign = 0.0;
  for (std::size_t k = goal - static_cast<std::size_t>(path.pull_joint_steps); k < goal; ++k) {
    // In retraction order, from waypoint k + 1 to k.
    const double turn = path.waypoints[k][2] - path.waypoints[k + 1][2];
    EXPECT_LE(std::abs(turn), options.pull_joint_step + 1e-12) << "step into waypoint " << k;
    EXPECT_GT(std::abs(turn), 0.0) << "step into waypoint " << k;
    if (sign == 0.0) sign = turn > 0.0 ? 1.0 : -1.0;
    EXPECT_GT(sign * turn, 0.0) << "J3 turned back at waypoint " << k;
  }
}

// Chosen automatically: a joint before wall1 that pulls, with exactly the path that naming it gives.
TEST(PathPlanner, PullingJointChosenAutomaticallyIsOneBeforeTheFirstWall) {
  const Scene scene = load_sample("paper12");
  PathOptions options;
  options.pull_joint = -1;
  const PathResult path = expect_valid_path(scene, options);
  ASSERT_GT(path.pull_joint, 0) << path.pull_joint_stop;
  EXPECT_GT(path.pull_joint_retraction, 0.0);
  KinematicsWorkspace ws(scene.robot);
  forward_kinematics(scene.robot, ws, path.waypoints.back());
  const Wall& wall1 = std::get<Wall>(scene.obstacles.front().shape);
  const auto side = [&](int point) { return wall1.normal.dot(ws.points[static_cast<std::size_t>(point)] - wall1.center); };
  EXPECT_EQ(side(path.pull_joint) > 0.0, side(1) > 0.0) << "J" << path.pull_joint << " is beyond wall1 at the goal";
  options.pull_joint = path.pull_joint;
  EXPECT_EQ(plan_path(scene, options).waypoints, path.waypoints);
}

// Chosen automatically, the joint is the one that pulls furthest: on paper14 the first turn of J2
// gains the most, but J6 pulls further in the end (0.139 m against 0.086 m). No joint before the
// first wall, named, pulls further than the one chosen.
TEST(PathPlanner, PullingJointChosenAutomaticallyPullsFurthest) {
  const Scene scene = load_sample("paper14");
  PathOptions options;
  options.pull_joint = -1;
  const PathResult chosen = plan_path(scene, options);
  ASSERT_EQ(chosen.status, PathStatus::found) << chosen.failure;
  ASSERT_GT(chosen.pull_joint, 0) << chosen.pull_joint_stop;
  int compared = 0;
  for (int j = 1; j <= scene.robot.dof(); ++j) {
    options.pull_joint = j;
    const PathResult named = plan_path(scene, options);
    if (named.pull_joint_stop == "it is not before the first wall") break;
    ++compared;
    EXPECT_LE(named.pull_joint_retraction, chosen.pull_joint_retraction) << "J" << j << " pulls further than J" << chosen.pull_joint;
  }
  EXPECT_GE(compared, 2);
}

// A joint beyond the first wall cannot pull: the planner says so and plans as it does by default.
TEST(PathPlanner, JointBeyondTheFirstWallDoesNotPull) {
  const Scene scene = load_sample("paper12");
  PathOptions options;
  options.pull_joint = 12;
  const PathResult path = plan_path(scene, options);
  const PathResult by_default = plan_path(scene);
  ASSERT_EQ(path.status, PathStatus::found) << path.failure;
  EXPECT_EQ(path.pull_joint_stop, "it is not before the first wall");
  EXPECT_EQ(path.pull_joint_retraction, 0.0);
  EXPECT_EQ(path.pull_joint_steps, 0);
  EXPECT_EQ(path.waypoints, by_default.waypoints);
}

// A wall near the base, threaded by L4, that J1..J4 alone cannot feed: the pull-back gets through
// only when the openings outweigh the body's track (the retries from the sixth on), so that the body
// beyond the wall bends aside. Seeds 74 (a thick hole) and 130 (a thin gap, two more walls).
TEST(PathPlanner, PullBackThroughAWallNearTheBase) {
  for (const std::uint64_t seed : {74u, 130u}) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    const GeneratedScene generated = generate_feasible_scene(seed);
    ASSERT_TRUE(generated.scene.start.has_value());
    PathOptions options;
    options.fallback_to_waypoints = false;
    const PathResult path = expect_valid_path(generated.scene, options);
    EXPECT_EQ(path.method, "pull-back");
  }
}

// Generated seeds with a thick hole by the base (threaded by L4 in 809, 727, 405 and 1310, by L5
// in 230) and a second thick hole, gap or a thin hole beyond: every attempt before the last three
// retries (the openings first, twice max_lag allowed, a ninth of the step; PathResult::attempt 8
// to 10) is stuck, and one of those feeds it through; the path is proven as every other. (Seed
// 711, chosen with them, is planned by attempt 6 since the straightening keeps free clearance:
// that attempt came back through every wall before and found no connection to the start.)
/// Plans generated seed `seed` by the pull-back alone (no middle configurations) and checks the
/// path, and that attempt first..last of its goal found it.
PathResult expect_pulled_back_by(const Scene& scene, int first, int last) {
  PathOptions options;
  options.fallback_to_waypoints = false;
  const PathResult path = expect_valid_path(scene, options);
  EXPECT_EQ(path.method, "pull-back");
  EXPECT_GE(path.attempt, first);
  EXPECT_LE(path.attempt, last);
  return path;
}

PathResult expect_pulled_back_by(std::uint64_t seed, int first, int last) {
  return expect_pulled_back_by(generate_feasible_scene(seed).scene, first, last);
}

TEST(PathPlanner, PullBackLetsTheBodyLagFurtherWhereNothingElsePasses) {
  for (const std::uint64_t seed : {809u, 727u, 405u, 230u, 1310u}) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    expect_pulled_back_by(seed, 8, 10);
  }
}

// Goals with room (PathOptions::extra_goal_clearances): on generated seeds 308 (a thin hole, a
// thick gap) and 334 (a thin and a thick hole, a pillar by the base) no attempt that follows the
// body's track comes back from the scene's own goal solutions, which keep the margin and little
// more (the retries by least motion do, so they are left out here); the same pose solved again
// keeping more clearance is planned, by the pull-back, and its goal has that clearance.
TEST(PathPlanner, GoalSolvedAgainWithRoomWhereTheScenesOwnLeaveNone) {
  for (const std::uint64_t seed : {308u, 334u}) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    const Scene scene = generate_feasible_scene(seed).scene;
    PathOptions track_only;
    track_only.retry_by_least_motion = false;
    PathOptions own_only = track_only;
    own_only.extra_goal_clearances.clear();
    const PathResult own = plan_path(scene, own_only);
    EXPECT_EQ(own.status, PathStatus::stuck);
    EXPECT_EQ(own.failure.find("more solved again"), std::string::npos) << own.failure;
    const PathResult path = expect_valid_path(scene, track_only);
    if (path.waypoints.empty()) continue;
    EXPECT_EQ(path.method, "pull-back");
    EXPECT_GT(path.goal_extra_clearance, 0.0);
    KinematicsWorkspace ws(scene.robot);
    const ValidityReport goal = check_configuration(scene, ws, path.waypoints.back());
    EXPECT_GE(goal.min_clearance, scene.solver.margin + path.goal_extra_clearance - 1e-9);
  }
}

// Where the pull-back is stuck (six; its first goal, no retries, no middle configurations), the
// result keeps the retraction it proved (rrsim plan --render draws its end, stuck.png): from the
// goal solution by proven segments to a valid configuration that has come back from the goal. A
// path found keeps none.
TEST(PathPlanner, StuckPullBackKeepsTheRetractionItProved) {
  PathOptions first_only;
  first_only.retry = false;
  first_only.fallback_to_waypoints = false;
  first_only.extra_goal_clearances.clear();
  const Scene scene = load_sample("six");
  const PathResult stuck = plan_path(scene, first_only);
  ASSERT_EQ(stuck.status, PathStatus::stuck);
  EXPECT_EQ(stuck.failure.rfind("pull-back stuck after ", 0), 0u) << stuck.failure;
  EXPECT_EQ(stuck.failure.rfind(stuck.stuck_reason, 0), 0u) << stuck.stuck_reason;  // the failure's own start
  ASSERT_GE(stuck.stuck_retraction.size(), 2u);
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport goal = check_configuration(scene, ws, stuck.stuck_retraction.front());
  EXPECT_TRUE(goal.valid) << (goal.problems.empty() ? "" : goal.problems.front());
  for (std::size_t k = 0; k + 1 < stuck.stuck_retraction.size(); ++k) {
    const MotionCheck check = certify_motion(scene, ws, stuck.stuck_retraction[k], stuck.stuck_retraction[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
  }
  const ValidityReport where =
      check_configuration(scene, ws, stuck.stuck_retraction.back(), {.require_goal = false, .require_passages = false});
  EXPECT_TRUE(where.valid) << (where.problems.empty() ? "" : where.problems.front());
  EXPECT_GT((tool_pose(scene.robot, stuck.stuck_retraction.back()).translation() - scene.goal->position).norm(), 0.01);

  const PathResult found = plan_path(load_sample("paper14"), first_only);
  ASSERT_EQ(found.status, PathStatus::found) << found.failure;
  EXPECT_TRUE(found.stuck_retraction.empty());
}

// One line a period reaches the user, however many planners share the callback: the first a
// whole period after it was made, then none until the next period is over.
TEST(Progress, AtMostEveryPassesOneLineAPeriodSharedByItsCopies) {
  std::vector<std::string> lines;
  const ProgressReport report = at_most_every(std::chrono::milliseconds(300), [&](const std::string& what) { lines.push_back(what); });
  const ProgressReport copy = report;
  report("too early");
  EXPECT_TRUE(lines.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(350));
  copy("after a period");
  report("too early again");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines.front(), "after a period");
  EXPECT_FALSE(at_most_every(std::chrono::seconds(1), {}));
}

TEST(Progress, WithinNamesThePartOfTheWork) {
  std::vector<std::string> lines;
  const ProgressReport report = within(within([&](const std::string& what) { lines.push_back(what); }, "goal 2"), "retry 4 of 13");
  report("sliding back, 120 steps");
  EXPECT_EQ(lines, std::vector<std::string>{"goal 2: retry 4 of 13: sliding back, 120 steps"});
  EXPECT_FALSE(within({}, "goal 1"));
}

// plan_path() over the scene's goals names the goal and the attempt in each line: paper14 plans
// on the first attempt on its first goal.
TEST(Progress, PlanLinesNameTheGoalAndTheAttempt) {
  std::vector<std::string> lines;
  PathOptions options;
  options.progress = [&](const std::string& what) { lines.push_back(what); };
  const PathResult path = plan_path(load_sample("paper14"), options);
  ASSERT_EQ(path.status, PathStatus::found) << path.failure;
  ASSERT_FALSE(lines.empty());
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("goal 1, first attempt: ", 0), 0u) << line;
}

/// "pull-back stuck after X m of retraction ...": X.
double stuck_after(const std::string& failure) {
  const std::string lead = "pull-back stuck after ";
  return failure.rfind(lead, 0) == 0 ? std::stod(failure.substr(lead.size())) : -1.0;
}

// With its retries, the pull-back stuck on a goal reports the attempt that came back furthest
// (six's first goal: none of them gets out): its retraction is no shorter than the first
// attempt's, the message names it and says how far, as the kept retraction does.
TEST(PathPlanner, StuckPullBackReportsTheAttemptThatCameBackFurthest) {
  const Scene scene = load_sample("six");
  const IkResult goals = goal_solutions(scene);
  ASSERT_FALSE(goals.solutions.empty()) << goals.failure;
  PathOptions options;
  options.fallback_to_waypoints = false;
  PathOptions first_only = options;
  first_only.retry = false;
  const PathResult first = plan_path(scene, goals.solutions.front().q, first_only);
  std::vector<std::string> lines;  // every progress line (the planner throttles none)
  options.progress = [&](const std::string& what) { lines.push_back(what); };
  const PathResult furthest = plan_path(scene, goals.solutions.front().q, options);
  // Each retry's lines name it.
  for (const std::string retry : {"retry 1 of 13: ", "retry 13 of 13: "}) {
    EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [&](const std::string& line) { return line.rfind(retry, 0) == 0; }))
        << "no line begins with " << retry;
  }
  ASSERT_EQ(first.status, PathStatus::stuck);
  ASSERT_EQ(furthest.status, PathStatus::stuck);
  EXPECT_GE(furthest.stuck_retraction_length, first.stuck_retraction_length);
  EXPECT_GT(first.stuck_retraction_length, 0.0);
  EXPECT_NEAR(stuck_after(first.failure), first.stuck_retraction_length, 1e-3 * first.stuck_retraction_length);
  EXPECT_NEAR(stuck_after(furthest.failure), furthest.stuck_retraction_length, 1e-3 * furthest.stuck_retraction_length);
  const std::string which = furthest.attempt == 0 ? "the first" : "retry " + std::to_string(furthest.attempt);
  EXPECT_NE(furthest.failure.find("(the furthest of the pull-back's 14 attempts on this goal: " + which + ")"),
            std::string::npos)
      << furthest.failure;
  EXPECT_EQ(first.failure.find("the furthest"), std::string::npos) << first.failure;
  EXPECT_EQ(furthest.failure.rfind(furthest.stuck_reason, 0), 0u) << furthest.stuck_reason;
  EXPECT_NE(furthest.stuck_reason.find("the furthest of the pull-back's 14 attempts"), std::string::npos);
  ASSERT_FALSE(furthest.stuck_retraction.empty());
  EXPECT_EQ(furthest.stuck_retraction.front(), goals.solutions.front().q);

  // The middle configurations keep their way back from the goal too: checked segments (1 mm
  // samples, as they check them) from the goal to where they stopped, the tool some way back.
  PathOptions middle;
  middle.method = PathMethod::waypoints;
  const PathResult back = plan_path(scene, goals.solutions.front().q, middle);
  ASSERT_EQ(back.status, PathStatus::stuck);
  ASSERT_GE(back.stuck_retraction.size(), 2u) << back.failure;
  EXPECT_EQ(back.stuck_retraction.front(), goals.solutions.front().q);
  EXPECT_GT(back.stuck_retraction_length, 0.0);
  EXPECT_EQ(back.stuck_reason.rfind("back from the goal: ", 0), 0u) << back.stuck_reason;
  EXPECT_NE(back.failure.find(back.stuck_reason), std::string::npos) << back.failure;
  KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < back.stuck_retraction.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, back.stuck_retraction[k], back.stuck_retraction[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
  }
  const double tool_back =
      (tool_pose(scene.robot, back.stuck_retraction.back()).translation() - scene.goal->position).norm();
  EXPECT_GT(tool_back, 0.01);
  // The route is no shorter than the straight way; a middle configuration keeps the tool within
  // the IK tolerance of its route point.
  EXPECT_LE(tool_back, back.stuck_retraction_length + MiddleConfigurationOptions{}.ik_tolerance);
}

// Generated seeds 1023, 1355 and 1807 (a thin hole threaded by L4 near the base, a hole or gap
// beyond; 10 to 16 joints): every attempt that follows the body's track gets stuck, lagging in the
// wall by the base, and so do the middle configurations. The least-motion retraction (the last two
// retries, PathResult::attempt 11 and 12) feeds the body back out of every wall while it keeps its
// clearance, and the path is proven as every other; by default it is shortened. On six's first
// goal the least motion alone is stuck (L5 against the pillar, L4 against the thin hole's rim); it
// says how far it fed, and keeps the retraction it proved.
TEST(PathPlanner, LeastMotionRetractionFeedsTheBodyWhereNoTrackIsFollowed) {
  for (const std::uint64_t seed : {1023u, 1355u, 1807u}) {
    SCOPED_TRACE("generated seed " + std::to_string(seed));
    const PathResult path = expect_pulled_back_by(seed, 11, 12);
    EXPECT_EQ(path.retraction, Retraction::least_motion);
    EXPECT_GT(path.shortened_from, 0);
    PathOptions track_only;
    track_only.fallback_to_waypoints = false;
    track_only.retry_by_least_motion = false;
    EXPECT_EQ(plan_path(generate_feasible_scene(seed).scene, track_only).status, PathStatus::stuck);
  }
  const Scene six = load_sample("six");
  const IkResult goals = goal_solutions(six);
  ASSERT_FALSE(goals.solutions.empty()) << goals.failure;
  PathOptions least_motion;
  least_motion.retraction = Retraction::least_motion;
  least_motion.retry = false;
  least_motion.fallback_to_waypoints = false;
  const PathResult stuck = plan_path(six, goals.solutions.front().q, least_motion);
  ASSERT_EQ(stuck.status, PathStatus::stuck);
  EXPECT_NE(stuck.failure.find(" m of retraction by least motion, the body still through thin_hole"), std::string::npos)
      << stuck.failure;
  EXPECT_NEAR(stuck_after(stuck.failure), stuck.stuck_retraction_length, 1e-3 * stuck.stuck_retraction_length + 1e-6);
  ASSERT_GE(stuck.stuck_retraction.size(), 2u);
  EXPECT_EQ(stuck.stuck_retraction.front(), goals.solutions.front().q);
  KinematicsWorkspace ws(six.robot);
  for (std::size_t k = 0; k + 1 < stuck.stuck_retraction.size(); ++k) {
    const MotionCheck check = check_motion(six, ws, stuck.stuck_retraction[k + 1], stuck.stuck_retraction[k]);
    ASSERT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
  }
}

// By default a path by least motion is shortened: on generated seed 1023, stopping at each
// waypoint (so that the clearance compared is the paths' own, not the blends'), planned
// unshortened (Shortening::never) the same attempt has more than twice the waypoints, a longer
// joint-space path and a longer duration, and no more clearance. (Release suite only:
// scripts/sanitize.sh leaves it out; the test above runs the same code there.)
TEST(PathPlanner, LeastMotionPathIsShortenedByDefault) {
  const Scene scene = generate_feasible_scene(1023).scene;
  PathOptions stopping;
  stopping.fallback_to_waypoints = false;
  stopping.blend = false;
  const PathResult shortened = expect_valid_path(scene, stopping);
  EXPECT_EQ(shortened.retraction, Retraction::least_motion);
  stopping.shorten = Shortening::never;
  const PathResult planned = expect_valid_path(scene, stopping);
  EXPECT_EQ(planned.attempt, shortened.attempt);
  EXPECT_EQ(planned.shortened_from, 0);
  EXPECT_EQ(shortened.shortened_from, static_cast<int>(planned.waypoints.size()));
  EXPECT_GT(planned.waypoints.size(), 2 * shortened.waypoints.size());
  EXPECT_GT(planned.joint_length, shortened.joint_length);
  EXPECT_GT(planned.t.back(), shortened.t.back());
  EXPECT_LE(planned.min_clearance, shortened.min_clearance);
}

// The steered least motion (the last retry): on generated long-arm seed 156 (25 to 40 joints) the
// least motion alone is stuck from both goals after 3 cm, no motion feeding the body back through
// wall1 by the base; with the joints before wall1 steered along the feed check's way through it,
// the body comes out of every wall.
TEST(PathPlanner, SteeredLeastMotionLeadsOutWhereTheLeastMotionAloneIsStuck) {
  GeneratorOptions long_arms;
  long_arms.min_joints = 25;
  long_arms.max_joints = 40;
  const Scene scene = generate_feasible_scene(156, long_arms).scene;
  EXPECT_EQ(expect_pulled_back_by(scene, 13, 13).retraction, Retraction::steered_least_motion);
  const IkResult goals = goal_solutions(scene);
  ASSERT_FALSE(goals.solutions.empty()) << goals.failure;
  for (const IkSolution& goal : goals.solutions) {
    for (const double later_feed : {1.0, 0.0}) {
      PathOptions alone;
      alone.retraction = Retraction::least_motion;
      alone.later_feed = later_feed;
      alone.retry = false;
      alone.fallback_to_waypoints = false;
      const PathResult stuck = plan_path(scene, goal.q, alone);
      EXPECT_EQ(stuck.status, PathStatus::stuck);
      EXPECT_NE(stuck.failure.find("no joint motion feeds the body back through wall1"), std::string::npos) << stuck.failure;
    }
  }
}

/// Options planning the waypoints themselves, stopping at each (no blended trajectory).
PathOptions stopping_options() {
  PathOptions options;
  options.blend = false;
  return options;
}

/// The path of `scene` as planned (stopping_options()).
PathResult plan_stopping(const Scene& scene) { return plan_path(scene, stopping_options()); }

/// stopping_options() to the scene's own goal solutions only (no goals with room).
PathOptions stopping_at_own_goals() {
  PathOptions options = stopping_options();
  options.extra_goal_clearances.clear();
  return options;
}

// The final proof may take a segment's proof from the search (the very same certify_motion call):
// what it reports must be what certify_motion of every segment, made afresh, reports. (The planned
// waypoints; a blended trajectory's proof is made afresh on its samples: the test below.)
TEST(PathPlanner, FinalProofIsEverySegmentCertifiedAfresh) {
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_sample(name);
    const PathResult path = plan_stopping(scene);
    ASSERT_EQ(path.status, PathStatus::found) << path.failure;
    KinematicsWorkspace ws(scene.robot);
    double min_clearance = std::numeric_limits<double>::infinity();
    int samples = 0;
    for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
      const MotionCheck check = certify_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]);
      EXPECT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
      min_clearance = std::min(min_clearance, check.min_clearance);
      samples += check.samples;
    }
    EXPECT_EQ(path.min_clearance, min_clearance);
    EXPECT_EQ(path.motion_samples, samples);
  }
}

// Straightening from the retracted configuration towards the start, the arm keeps
// PathOptions::free_clearance where it has the room: paper12's planned path keeps those 2 mm on
// every segment (each proven again with MotionOptions::clearance), where without them its
// straightening grazes wall1 (within half a millimetre).
TEST(PathPlanner, StraighteningTowardsTheStartKeepsItsRoom) {
  const Scene scene = load_sample("paper12");
  const PathResult kept = plan_stopping(scene);
  ASSERT_EQ(kept.status, PathStatus::found) << kept.failure;
  KinematicsWorkspace ws(scene.robot);
  const MotionOptions room{.clearance = PathOptions{}.free_clearance};
  for (std::size_t k = 0; k + 1 < kept.waypoints.size(); ++k) {
    const MotionCheck check = certify_motion(scene, ws, kept.waypoints[k], kept.waypoints[k + 1], room);
    EXPECT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
  }
  EXPECT_GE(kept.min_clearance, scene.solver.margin + room.clearance);
  PathOptions grazing_options = stopping_options();
  grazing_options.free_clearance = 0.0;
  const PathResult grazing = plan_path(scene, grazing_options);
  ASSERT_EQ(grazing.status, PathStatus::found) << grazing.failure;
  EXPECT_LT(grazing.min_clearance, 0.5e-3);
}

// Where a planned path keeps less than PathOptions::free_clearance, its waypoints are pushed off
// the obstacles (and pushed ones inserted where a motion dips between its ends), each change kept
// only where its motions are proven and keep what the motions they replace kept. The middle
// configurations' paths on the paper's scenes come within 1.5 mm as planned; pushed, they keep
// half a millimetre more, valid by independent 1 mm samples; without the room asked nothing is
// pushed and the path is the one planned. So is the pull-back's on generated seed 62, whose
// straightening has no room to keep (its ends keep 1 mm) and dips to 0.13 mm between them
// (without the room asked its straightening differs too, so only that nothing is pushed). There a
// push that keeps the pairs near the room from coming in lifts the path to over 1.2 mm (pushes
// whose rows were only the pairs too close left 0.94 mm, the others swinging into the wall).
TEST(PathPlanner, PushingWaypointsOffTheObstaclesRaisesTheLeastClearance) {
  const auto expect_raised = [](const Scene& scene, PathOptions options, bool same_plan) {
    const PathResult raised = expect_valid_path(scene, options);
    EXPECT_GT(raised.clearance_pushed, 0);
    EXPECT_LT(raised.clearance_before_push, 1.5e-3);
    EXPECT_GT(raised.min_clearance, raised.clearance_before_push + 0.5e-3);
    options.free_clearance = 0.0;
    const PathResult planned = plan_path(scene, options);
    EXPECT_EQ(planned.status, PathStatus::found) << planned.failure;
    EXPECT_EQ(planned.clearance_pushed, 0);
    if (same_plan && planned.status == PathStatus::found) {
      EXPECT_EQ(planned.min_clearance, raised.clearance_before_push);
    }
    return raised.min_clearance;
  };
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    PathOptions options = stopping_options();
    options.method = PathMethod::waypoints;
    expect_raised(load_sample(name), options, true);
  }
  SCOPED_TRACE("generated seed 62");
  const Scene seed62 = generate_feasible_scene(62).scene;
  EXPECT_GT(expect_raised(seed62, stopping_options(), false), seed62.solver.margin + 1.2e-3);
}

// On a long arm a push of 0.05 rad on each joint could carry a link through a thin wall: the
// pushed waypoint was valid, no proven motion joined it, and the path kept what it had. Pushes now
// move no robot point more than 1 cm: generated seed 103 of 25 to 40 joints (25 joints, three
// thin holes, two pillars) keeps 0.71 mm stopping at its waypoints, from 0.10 mm as planned (0.30 mm when each push
// took only the pairs too close as rows, 0.10 mm with all rows and the 0.05 rad bound).
TEST(PathPlanner, PushesOnALongArmKeepItsLinksOnTheirSideOfTheWalls) {
  GeneratorOptions long_arms;
  long_arms.min_joints = 25;
  long_arms.max_joints = 40;
  const Scene scene = generate_feasible_scene(103, long_arms).scene;
  ASSERT_EQ(scene.robot.dof(), 25);
  const PathResult path = expect_valid_path(scene, stopping_options());
  EXPECT_GT(path.clearance_pushed, 0);
  EXPECT_LT(path.clearance_before_push, 0.2e-3);
  EXPECT_GT(path.min_clearance, scene.solver.margin + 0.5e-3);
}

// Where one link crosses a thin hole at a slant, the rows of its pieces are nearly parallel:
// the least motion meeting them was found by coordinate ascent, which after its 200 sweeps still
// fell short of them, so no push was made. Generated seed 914 (10 joints, L5 through the thin
// hole 0.10 mm from its rim as planned, the goal itself 0.68 mm from it) kept 0.10 mm; the exact
// least motion lifts it to within the goal's own clearance (the scene's own goals only: below,
// a goal with room replaces it).
TEST(PathPlanner, PushesLiftALinkCrossingAThinHoleAtASlant) {
  const Scene scene = generate_feasible_scene(914).scene;
  const PathResult path = expect_valid_path(scene, stopping_at_own_goals());
  EXPECT_LT(path.clearance_before_push, 0.2e-3);
  EXPECT_GT(path.min_clearance, scene.solver.margin + 0.5e-3);
}

// The pushes move no goal: where a path comes closest at its goal, under the free clearance, the
// goal solved again with room is tried, and its path replaces the first where it keeps more.
// Generated seed 1015: the scene's own goal keeps 0.19 mm from wall3 (L12), and so does its path;
// the goal solved keeping 6 mm more gives a path that keeps more than 1.5 mm.
TEST(PathPlanner, GoalWithRoomReplacesAPathThatComesClosestAtItsGoal) {
  const Scene scene = generate_feasible_scene(1015).scene;
  const PathResult own = expect_valid_path(scene, stopping_at_own_goals());
  EXPECT_LT(own.min_clearance, scene.solver.margin + 0.5e-3);
  EXPECT_EQ(own.goal_extra_clearance, 0.0);
  EXPECT_EQ(own.replaced_path_clearance, -1.0);
  const PathResult roomier = expect_valid_path(scene, stopping_options());
  EXPECT_GT(roomier.goal_extra_clearance, 0.0);
  EXPECT_EQ(roomier.replaced_path_clearance, own.min_clearance);
  EXPECT_GT(roomier.min_clearance, scene.solver.margin + 1.5e-3);
  // With no free clearance asked, nothing is replaced.
  PathOptions validity_alone = stopping_options();
  validity_alone.free_clearance = 0.0;
  const PathResult plain = plan_path(scene, validity_alone);
  EXPECT_EQ(plain.status, PathStatus::found) << plain.failure;
  EXPECT_EQ(plain.goal_extra_clearance, 0.0);
}

// The pull-back makes its first attempt on every goal before any retry (plan_path(scene, options)):
// on generated seed 43 no first attempt comes back from the scene's own goal solutions, and the
// first on the goal solved again with 6 mm of room plans (85 ms as measured); the scene's own
// goals alone are planned only by a retry (retry 7, 1.1 s). One goal planned in full is its first
// attempt and then plan_path_after_first().
TEST(PathPlanner, FirstAttemptsOnEveryGoalComeBeforeAnyRetry) {
  const Scene scene = generate_feasible_scene(43).scene;
  const PathResult path = expect_valid_path(scene, PathOptions{});
  EXPECT_EQ(path.attempt, 0);
  EXPECT_GT(path.goal_extra_clearance, 0.0);
  EXPECT_NE(path_summary(scene, path).find("the pull-back's first attempt came back from none of the scene's own goal solutions"),
            std::string::npos)
      << path_summary(scene, path);
  PathOptions own_only;
  own_only.extra_goal_clearances.clear();
  const PathResult own = plan_path(scene, own_only);
  ASSERT_EQ(own.status, PathStatus::found) << own.failure;
  EXPECT_GT(own.attempt, 0);
  EXPECT_EQ(own.goal_extra_clearance, 0.0);
  const Eigen::VectorXd goal = own.waypoints.back();
  PathOptions first_only;
  first_only.retry = false;
  first_only.fallback_to_waypoints = false;
  const PathResult first = plan_path(scene, goal, first_only);
  EXPECT_EQ(first.status, PathStatus::stuck);
  const PathResult after = plan_path_after_first(scene, goal, PathOptions{}, first);
  EXPECT_EQ(after.attempt, own.attempt);
  EXPECT_TRUE(after.waypoints == own.waypoints);
  EXPECT_GE(after.plan_us, first.plan_us);
}

// The blended trajectory keeps PathOptions::blend_clearance_share (0.8) of what the planned path
// keeps above the margin (up to that share of the free clearance): a blend that cuts its corner
// closer is passed slower. On generated seed 142 the planned path keeps 2.26 mm; the blend where
// the tool comes out of wall1 came within 0.36 mm of its rim at full speed; that corner is now
// slowed, none is a stop.
TEST(PathPlanner, BlendsKeepMostOfThePlannedClearance) {
  const Scene scene = generate_feasible_scene(142).scene;
  const PathResult planned = plan_stopping(scene);
  ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
  const PathResult blended = expect_valid_path(scene, PathOptions{});
  ASSERT_GT(blended.planned_waypoints, 0) << blended.blend_skipped;
  const double margin = scene.solver.margin;
  const PathOptions defaults;
  const double floor = defaults.blend_clearance_share * std::min(planned.min_clearance - margin, defaults.free_clearance);
  EXPECT_GT(floor, 1.5e-3);
  EXPECT_GE(blended.min_clearance, margin + floor);
  EXPECT_GE(blended.slowed_corners, 1);
  EXPECT_EQ(blended.stops, 0);
}

// A blended trajectory's blends are proven as polylines (certify_path), its other chords by the
// planned segments they lie on; every chord certified on its own afresh is valid too, and the whole
// path certified afresh as one polyline measures the same least clearance to within the half
// millimetre a sample can miss.
TEST(PathPlanner, BlendedProofHoldsChordByChordAndWhole) {
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_sample(name);
    const PathResult path = plan_path(scene);
    ASSERT_EQ(path.status, PathStatus::found) << path.failure;
    ASSERT_GT(path.planned_waypoints, 0);
    KinematicsWorkspace ws(scene.robot);
    for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
      const MotionCheck check = certify_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]);
      EXPECT_TRUE(check.valid) << "chord " << k << ": " << check.problem;
    }
    const PathCertificate whole = certify_path(scene, ws, path.waypoints);
    EXPECT_TRUE(whole.check.valid) << whole.check.problem;
    EXPECT_NEAR(whole.check.min_clearance, path.min_clearance, 0.5e-3);
  }
}

// A proof says where it measured its least clearance (MotionCheck::min_clearance_t, on
// PathCertificate::min_segment of a polyline): the configuration there, measured again, has that
// clearance (the sampled check, which measures every pair at each sample) or less (the proof,
// which measures there only the pairs due). The pushes insert a waypoint there where a motion dips
// between their samples.
TEST(PathPlanner, ProofsSayWhereTheyMeasuredTheLeastClearance) {
  const Scene scene = load_sample("paper14");
  const PathResult path = plan_path(scene);
  ASSERT_EQ(path.status, PathStatus::found) << path.failure;
  KinematicsWorkspace ws(scene.robot);
  const auto clearance_at = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t) {
    const ValidityOptions plain{.require_goal = false, .require_passages = false};
    return check_configuration(scene, ws, a + t * (b - a), plain).min_clearance;
  };
  int inside = 0;
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const Eigen::VectorXd& a = path.waypoints[k];
    const Eigen::VectorXd& b = path.waypoints[k + 1];
    const MotionCheck proof = certify_motion(scene, ws, a, b), sampled = check_motion(scene, ws, a, b);
    ASSERT_TRUE(proof.valid && sampled.valid) << proof.problem << sampled.problem;
    EXPECT_LE(clearance_at(a, b, proof.min_clearance_t), proof.min_clearance + 1e-12) << "segment " << k;
    EXPECT_NEAR(clearance_at(a, b, sampled.min_clearance_t), sampled.min_clearance, 1e-12) << "segment " << k;
    inside += proof.min_clearance_t > 0.0 && proof.min_clearance_t < 1.0;
  }
  EXPECT_GT(inside, 0);
  const PathCertificate whole = certify_path(scene, ws, path.waypoints);
  ASSERT_TRUE(whole.check.valid) << whole.check.problem;
  ASSERT_LT(whole.min_segment + 1, path.waypoints.size());
  EXPECT_LE(clearance_at(path.waypoints[whole.min_segment], path.waypoints[whole.min_segment + 1],
                         whole.check.min_clearance_t),
            whole.check.min_clearance + 1e-12);
}

// Shortening (PathOptions::shorten) on the paper's scenes: the path keeps its ends and stays valid
// by independent 1 mm samples, with under half the waypoints, no less clearance than the path it
// shortens, less joint-space length and a shorter duration; the waypoints it keeps are the planned
// path's own, in order (the planned waypoints themselves, not blended). By default the pull-back's
// path along the track is left as planned and the middle configurations' is shortened.
TEST(PathPlanner, ShortenedPathKeepsItsClearanceWithFewerWaypoints) {
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_sample(name);
    const PathResult planned = plan_stopping(scene);
    ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
    EXPECT_EQ(planned.shortened_from, 0);
    PathOptions options = stopping_options();
    options.shorten = Shortening::always;
    const PathResult shortened = expect_valid_path(scene, options);
    ASSERT_GE(shortened.waypoints.size(), 2u);
    EXPECT_EQ(shortened.shortened_from, static_cast<int>(planned.waypoints.size()));
    EXPECT_LT(2 * shortened.waypoints.size(), planned.waypoints.size());
    EXPECT_GE(shortened.min_clearance, planned.min_clearance);
    EXPECT_LT(shortened.joint_length, planned.joint_length);
    EXPECT_LT(shortened.t.back(), planned.t.back());
    std::size_t at = 0;
    for (const Eigen::VectorXd& q : shortened.waypoints) {
      while (at < planned.waypoints.size() && planned.waypoints[at] != q) ++at;
      EXPECT_LT(at, planned.waypoints.size()) << "a waypoint the planned path does not have, or out of order";
    }
    PathOptions middle = stopping_options();
    middle.method = PathMethod::waypoints;
    const PathResult middle_path = expect_valid_path(scene, middle);
    EXPECT_GT(middle_path.shortened_from, static_cast<int>(middle_path.waypoints.size()));
  }
}

// The blended trajectory (the default) on the paper's scenes: valid by independent 1 mm samples,
// the same planned path (its waypoint count, events through every wall) run in less time than
// stopping at each waypoint, stopping at few corners, its samples within every joint's limits.
TEST(PathPlanner, BlendedTrajectoryPassesTheCornersAtSpeed) {
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_sample(name);
    const PathResult planned = plan_stopping(scene);
    ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
    EXPECT_EQ(planned.planned_waypoints, 0);
    EXPECT_EQ(planned.stops, planned.corners);
    const PathResult blended = expect_valid_path(scene, PathOptions{});
    ASSERT_EQ(blended.planned_waypoints, static_cast<int>(planned.waypoints.size()));
    EXPECT_GT(blended.waypoints.size(), planned.waypoints.size());
    EXPECT_EQ(blended.corners, planned.corners);
    EXPECT_LT(4 * blended.stops, blended.corners);
    EXPECT_LT(blended.t.back(), 0.5 * planned.t.back());
    EXPECT_GT(blended.blend_us, 0.0);
    EXPECT_EQ(blended.waypoints.back(), planned.waypoints.back());
    for (std::size_t k = 0; k + 1 < blended.waypoints.size(); ++k) {
      const double dt = blended.t[k + 1] - blended.t[k];
      ASSERT_GT(dt, 0.0) << "sample " << k;
      const double rate = (blended.waypoints[k + 1] - blended.waypoints[k]).cwiseAbs().maxCoeff() / dt;
      EXPECT_LE(rate, PathOptions{}.timing.max_velocity * (1 + 1e-9)) << "chord " << k;
    }
  }
}

/// Points 0..count-1 on a line (the first coordinate), as a path.
std::vector<Eigen::VectorXd> numbered_path(int count) {
  std::vector<Eigen::VectorXd> path;
  for (int k = 0; k < count; ++k) path.push_back(Eigen::VectorXd::Constant(1, k));
  return path;
}

std::vector<int> numbers(const std::vector<Eigen::VectorXd>& path) {
  std::vector<int> out;
  for (const Eigen::VectorXd& q : path) out.push_back(static_cast<int>(q[0]));
  return out;
}

TEST(ShortcutPath, JumpsAsFarAsAccepted) {
  const std::vector<Eigen::VectorXd> path = numbered_path(20);
  int tests = 0;
  const auto within_five = [&](std::size_t a, std::size_t b) {
    ++tests;
    EXPECT_LT(a + 1, b);
    return b - a <= 5;
  };
  EXPECT_EQ(numbers(shortcut_path(path, within_five)), (std::vector<int>{0, 5, 10, 15, 19}));
  // From each kept waypoint: reach 2, 4, 8 (refused), then 6 (refused), 5: about 2 log2 of the jump.
  EXPECT_LE(tests, 5 * 4);
}

TEST(ShortcutPath, KeepsThePathWhereNothingIsAcceptedAndOnlyItsEndsWhereAllIs) {
  const std::vector<Eigen::VectorXd> path = numbered_path(33);
  EXPECT_EQ(numbers(shortcut_path(path, [](std::size_t, std::size_t) { return false; })), numbers(path));
  int tests = 0;
  const auto all = [&](std::size_t, std::size_t) { return ++tests > 0; };
  EXPECT_EQ(numbers(shortcut_path(path, all)), (std::vector<int>{0, 32}));
  EXPECT_LE(tests, 6);  // reach 2, 4, 8, 16, 32
  EXPECT_EQ(numbers(shortcut_path(numbered_path(2), all)), (std::vector<int>{0, 1}));
}

// A refused segment between accepted ones: every segment of the result is accepted or the path's own.
TEST(ShortcutPath, EverySegmentIsAcceptedOrThePathsOwn) {
  const std::vector<Eigen::VectorXd> path = numbered_path(40);
  const auto joins = [](std::size_t a, std::size_t b) { return !(a <= 7 && b >= 9 && b <= 12) && b - a <= 17; };
  const std::vector<int> kept = numbers(shortcut_path(path, joins));
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), 39);
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    const auto a = static_cast<std::size_t>(kept[k]), b = static_cast<std::size_t>(kept[k + 1]);
    EXPECT_LT(a, b);
    EXPECT_TRUE(b == a + 1 || joins(a, b)) << a << " -> " << b;
  }
}

// path_events() as it was before it skipped samples: every sample of 5 mm examined.
bool inside_wall_extent(const Wall& wall, const Vec3& p) {
  const Vec3 c = wall_coordinates(wall, p);
  return std::abs(c.x()) <= wall.size.x() / 2 && std::abs(c.y()) <= wall.size.y() / 2;
}

int first_threading_link(const Wall& wall, const KinematicsWorkspace& ws) {
  for (std::size_t i = 0; i + 1 < ws.points.size(); ++i) {
    const double sa = wall.normal.dot(ws.points[i] - wall.center), sb = wall.normal.dot(ws.points[i + 1] - wall.center);
    if ((sa < 0.0) == (sb < 0.0)) continue;
    if (inside_wall_extent(wall, ws.points[i] + (sa / (sa - sb)) * (ws.points[i + 1] - ws.points[i]))) return static_cast<int>(i);
  }
  return -1;
}

std::vector<PathEvent> every_sample_events(const Scene& scene, const std::vector<Eigen::VectorXd>& waypoints) {
  std::vector<PathEvent> events;
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  const std::vector<double> levers = motion_levers(chain);
  KinematicsWorkspace before(chain), after(chain);
  std::vector<int> threading(scene.obstacles.size(), -1);
  forward_kinematics(chain, before, waypoints.front());
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    if (const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape)) threading[o] = first_threading_link(*wall, before);
  }
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::VectorXd& qa = waypoints[k - 1];
    const Eigen::VectorXd& qb = waypoints[k];
    const int steps = std::max(1, static_cast<int>(std::ceil(motion_bound(levers, qa, qb) / 5e-3)));
    forward_kinematics(chain, before, qa);
    for (int step = 1; step <= steps; ++step) {
      forward_kinematics(chain, after, qa + (static_cast<double>(step) / steps) * (qb - qa));
      for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
        const Wall* wall = std::get_if<Wall>(&scene.obstacles[o].shape);
        if (!wall) continue;
        const std::string& name = scene.obstacles[o].name;
        bool joint_crossed = false;
        for (int i = 2; i <= n + 1; ++i) {
          const Vec3& a = before.points[static_cast<std::size_t>(i)];
          const Vec3& b = after.points[static_cast<std::size_t>(i)];
          const double sa = wall->normal.dot(a - wall->center), sb = wall->normal.dot(b - wall->center);
          if ((sa < 0.0) == (sb < 0.0)) continue;
          if (!inside_wall_extent(*wall, a + (sa / (sa - sb)) * (b - a))) continue;
          joint_crossed = true;
          events.push_back({k, (i == n + 1 ? std::string("tool") : "J" + std::to_string(i)) + " passed through " + name});
        }
        const int now = first_threading_link(*wall, after);
        if (now != threading[o] && !joint_crossed) {
          events.push_back({k, now >= 0 ? "L" + std::to_string(now) + " entered " + name + " across its edge"
                                        : "L" + std::to_string(threading[o]) + " left " + name + " across its edge"});
        }
        threading[o] = now;
      }
      std::swap(before, after);
    }
  }
  return events;
}

void expect_events_of_every_sample(const Scene& scene, const std::vector<Eigen::VectorXd>& waypoints) {
  const std::vector<PathEvent> fast = path_events(scene, waypoints);
  const std::vector<PathEvent> slow = every_sample_events(scene, waypoints);
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t k = 0; k < fast.size(); ++k) {
    EXPECT_EQ(fast[k].index, slow[k].index) << k;
    EXPECT_EQ(fast[k].text, slow[k].text) << k;
  }
}

// path_events() skips runs of samples that provably find nothing: it must find what examining
// every sample finds, on planned paths and on long random motions (which also slide links into
// and out of openings across the walls' edges).
TEST(PathEvents, FindWhatEverySampleFinds) {
  for (const char* name : {"paper12", "paper14"}) {
    SCOPED_TRACE(name);
    const Scene scene = load_sample(name);
    const PathResult path = plan_path(scene);
    ASSERT_EQ(path.status, PathStatus::found) << path.failure;
    EXPECT_FALSE(path.events.empty());
    expect_events_of_every_sample(scene, path.waypoints);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  int edge_events = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = generate_feasible_scene(seed).scene;
    std::vector<Eigen::VectorXd> waypoints;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd q(scene.robot.dof());
      for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = angle(rng);
      waypoints.push_back(q);
    }
    expect_events_of_every_sample(scene, waypoints);
    for (const PathEvent& e : path_events(scene, waypoints)) edge_events += e.text.ends_with("across its edge");
  }
  EXPECT_GT(edge_events, 0);
}

// The generated scene of `seed` (with a start).
Scene generated_with_start(std::uint64_t seed) {
  GeneratedScene generated = generate_feasible_scene(seed);
  if (!generated.scene.start) throw std::logic_error("generated scene " + std::to_string(seed) + " has no start");
  return std::move(generated.scene);
}

/// The middle configurations' path of the scene (PathMethod::waypoints, which the pull-back also
/// falls back to where it is stuck).
PathResult planned_by_waypoints(const Scene& scene) {
  PathOptions options;
  options.method = PathMethod::waypoints;
  return plan_path(scene, options);
}

void expect_found_by_waypoints(const PathResult& path) {
  ASSERT_EQ(path.status, PathStatus::found) << path.failure;
  EXPECT_EQ(path.method, "waypoints");
}

// Generated seed 135: back from the goal the middle configurations bring the arm out of both
// walls, but the straight tool route from the start runs into wall1 (the start's upper arm is
// beyond its edge); the random trees join the start to them.
TEST(PathPlanner, WaypointsJoinTheStartByTrees) {
  const Scene scene = generated_with_start(135);
  const PathResult path = planned_by_waypoints(scene);
  ASSERT_NO_FATAL_FAILURE(expect_found_by_waypoints(path));
  EXPECT_EQ(path.waypoints.front(), *scene.start);
  KinematicsWorkspace ws(scene.robot);
  EXPECT_TRUE(check_configuration(scene, ws, path.waypoints.back()).valid);
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << " at t " << check.invalid_t << ": " << check.problem;
  }
  for (const char* wall : {"wall1", "wall2"}) {
    EXPECT_TRUE(std::any_of(path.events.begin(), path.events.end(),
                            [&](const PathEvent& e) { return e.text.ends_with(std::string("passed through ") + wall); }))
        << "no event for " << wall;
  }
}

// Generated seed 208: the middle configurations find a path, but one of its segments, accepted
// by their 1 mm samples, comes too close to a wall for the proof; it is replaced by a proven
// connection, so the path is handed out proven.
TEST(PathPlanner, WaypointsSegmentsTheProofRefusesAreReconnected) {
  const Scene scene = generated_with_start(208);
  const PathResult path = planned_by_waypoints(scene);
  ASSERT_NO_FATAL_FAILURE(expect_found_by_waypoints(path));
  KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    EXPECT_TRUE(certify_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]).valid) << "segment " << k;
  }
}

// The trees go around a ball that the straight motion between two valid configurations hits, by
// segments that the 1 mm samples confirm.
TEST(TreeConnect, GoesAroundABallInTheWay) {
  Scene scene = load_sample("paper12");
  scene.obstacles.clear();
  scene.passages.clear();
  Eigen::VectorXd qa = *scene.start;
  qa[1] = 0.8;  // the arm leans over
  Eigen::VectorXd qb = qa;
  qb[0] += 1.5;  // and swings about the base's axis
  KinematicsWorkspace ws(scene.robot);
  forward_kinematics(scene.robot, ws, 0.5 * (qa + qb));
  const Vec3 middle = 0.5 * (ws.points[4] + ws.points[5]);
  scene.obstacles.push_back({"ball1", Ball{middle, 0.05}});
  const ValidityOptions free{.require_goal = false, .require_passages = false};
  ASSERT_TRUE(check_configuration(scene, ws, qa, free).valid);
  ASSERT_TRUE(check_configuration(scene, ws, qb, free).valid);
  ASSERT_FALSE(certify_motion(scene, ws, qa, qb).valid);
  const TreeConnectResult tree = tree_connect(scene, ws, qa, qb);
  ASSERT_TRUE(tree.found) << tree.failure;
  ASSERT_GE(tree.waypoints.size(), 3u);
  EXPECT_EQ(tree.waypoints.front(), qa);
  EXPECT_EQ(tree.waypoints.back(), qb);
  EXPECT_LE(tree.checks, TreeConnectOptions{}.max_checks);
  for (std::size_t k = 0; k + 1 < tree.waypoints.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, tree.waypoints[k], tree.waypoints[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << ": " << check.problem;
  }
}

// Generated seed 17: the pull-back's first attempt brings the arm out of its walls, but the
// straight connection to the start is held by an obstacle near the base. The trees' samples that
// draw only the joints up to a random one (TreeConnectOptions::prefix_share) go around it where
// uniform samples alone do not within the same checks; the pull-back then plans at that attempt.
TEST(TreeConnect, SamplesOfTheJointsByTheBaseGoAroundAnObstacleThere) {
  const Scene scene = generate_feasible_scene(17).scene;
  PathOptions first_only;
  first_only.retry = false;
  first_only.fallback_to_waypoints = false;
  first_only.extra_goal_clearances.clear();
  PathOptions no_trees = first_only;
  no_trees.tree_checks = 0;
  const PathResult stuck = plan_path(scene, no_trees);
  ASSERT_EQ(stuck.status, PathStatus::stuck);
  ASSERT_EQ(stuck.failure.rfind("pull-back reached the first wall but found no connection to the start", 0), 0u)
      << stuck.failure;
  ASSERT_FALSE(stuck.stuck_retraction.empty());
  const Eigen::VectorXd& retracted = stuck.stuck_retraction.back();
  KinematicsWorkspace ws(scene.robot);
  TreeConnectOptions uniform;
  uniform.prefix_share = 0.0;
  EXPECT_FALSE(tree_connect(scene, ws, retracted, *scene.start, uniform).found);
  const TreeConnectResult tree = tree_connect(scene, ws, retracted, *scene.start);
  ASSERT_TRUE(tree.found) << tree.failure;
  EXPECT_EQ(tree.waypoints.front(), retracted);
  EXPECT_EQ(tree.waypoints.back(), *scene.start);
  for (std::size_t k = 0; k + 1 < tree.waypoints.size(); ++k) {
    EXPECT_TRUE(certify_motion(scene, ws, tree.waypoints[k], tree.waypoints[k + 1]).valid) << "segment " << k;
  }
  const PathResult path = expect_valid_path(scene, first_only);
  EXPECT_EQ(path.method, "pull-back");
  EXPECT_EQ(path.attempt, 0);
}

TEST(PathPlanner, NoStartIsBadInput) {
  Scene scene = load_sample("paper12");
  scene.start.reset();
  EXPECT_THROW(plan_path(scene), std::invalid_argument);
}

TEST(PathPlanner, StraightMoveWhenNothingIsInTheWay) {
  Scene scene = load_sample("paper12");
  scene.obstacles.clear();
  scene.passages.clear();
  Eigen::VectorXd goal = *scene.start;
  goal[1] = 0.3;
  goal[3] = -0.2;
  // plan_path(scene, goal_q) takes a valid goal configuration: the scene's goal is its tool pose.
  const Eigen::Isometry3d tool = tool_pose(scene.robot, goal);
  scene.goal = Goal{tool.translation(), Eigen::Matrix3d(tool.linear())};
  for (PathMethod method : {PathMethod::pull_back, PathMethod::waypoints}) {
    PathOptions options;
    options.method = method;
    const PathResult path = plan_path(scene, goal, options);
    ASSERT_EQ(path.status, PathStatus::found) << path.failure;
    EXPECT_EQ(path.waypoints.front(), *scene.start);
    EXPECT_EQ(path.waypoints.back(), goal);
  }
}

TEST(MotionCheck, LeversAreTheDistalLengthsPlusTheRadius) {
  const Scene scene = load_sample("paper12");
  const std::vector<double> levers = motion_levers(scene.robot);
  ASSERT_EQ(static_cast<int>(levers.size()), scene.robot.dof());
  EXPECT_NEAR(levers.back(), scene.robot.lengths.back() + scene.robot.radius, 1e-15);
  EXPECT_NEAR(levers.front(), scene.robot.reach() - scene.robot.lengths.front() + scene.robot.radius, 1e-12);
}

TEST(MotionCheck, SamplesSoThatNoPointMovesMoreThanTheBound) {
  const Scene scene = load_sample("paper12");
  KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd qa = *scene.start;
  Eigen::VectorXd qb = qa;
  qb[0] = 0.1;
  const MotionCheck check = check_motion(scene, ws, qa, qb, {.max_move = 1e-3});
  ASSERT_TRUE(check.valid) << check.problem;
  const double bound = motion_bound(motion_levers(scene.robot), qa, qb);
  EXPECT_EQ(check.samples, static_cast<int>(std::ceil(bound / 1e-3)) + 1);
}

TEST(MotionCheck, FindsTheWallOnTheWay) {
  const Scene scene = load_sample("paper12");
  KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd qa = *scene.start;
  Eigen::VectorXd qb = qa;
  qb[2] = M_PI / 2;  // the whole arm swings down through wall1
  ASSERT_TRUE(check_configuration(scene, ws, qa, {.require_goal = false, .require_passages = false}).valid);
  const MotionCheck check = check_motion(scene, ws, qa, qb);
  EXPECT_FALSE(check.valid);
  EXPECT_GT(check.invalid_t, 0.0);
  EXPECT_FALSE(check.problem.empty());
}

TEST(MotionCertificate, FindsTheWallOnTheWayWithFewerSamples) {
  const Scene scene = load_sample("paper12");
  KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd qa = *scene.start;
  Eigen::VectorXd qb = qa;
  qb[2] = M_PI / 2;  // the whole arm swings down through wall1
  const MotionCheck dense = check_motion(scene, ws, qa, qb);
  const MotionCheck certified = certify_motion(scene, ws, qa, qb);
  EXPECT_FALSE(certified.valid);
  EXPECT_FALSE(certified.problem.empty());
  EXPECT_GT(certified.invalid_t, 0.0);
  // No pair can have crossed into the wall before the dense samples saw it, give or take one step.
  const double step = 1e-3 / motion_bound(motion_levers(scene.robot), qa, qb);
  EXPECT_GE(certified.invalid_t, dense.invalid_t - step - 1e-12);
  // A free swing far from everything is proven with fewer configurations than 1 mm steps.
  Eigen::VectorXd qc = qa;
  qc[0] = -0.5;
  const MotionCheck free_dense = check_motion(scene, ws, qa, qc);
  const MotionCheck free_certified = certify_motion(scene, ws, qa, qc);
  ASSERT_TRUE(free_dense.valid) << free_dense.problem;
  EXPECT_TRUE(free_certified.valid) << free_certified.problem;
  EXPECT_LT(free_certified.samples, free_dense.samples);
}

// Soundness: the certificate never proves a motion that dense sampling (0.2 mm) refutes, on
// random motions about the reference solutions' neighbourhood of walls, holes and gaps.
TEST(MotionCertificate, NeverProvesAMotionThatDenseSamplingRefutes) {
  int proven = 0, refuted = 0, polylines_proven = 0, polylines_refuted = 0;
  for (const char* name : {"paper12", "paper14", "six"}) {
    const Scene scene = load_sample(name);
    KinematicsWorkspace ws(scene.robot);
    const IkResult goals = goal_solutions(scene, 4);
    ASSERT_FALSE(goals.solutions.empty()) << name;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    const ValidityOptions free{.require_goal = false, .require_passages = false};
    auto compare = [&](const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, const std::string& what) {
      const MotionCheck certified = certify_motion(scene, ws, qa, qb);
      const MotionCheck dense = check_motion(scene, ws, qa, qb, {.max_move = 2e-4});
      if (certified.valid) {
        ++proven;
        EXPECT_TRUE(dense.valid) << name << " " << what << ": proven, but dense sampling finds " << dense.problem;
        EXPECT_GE(dense.min_clearance, scene.solver.margin - 1e-12) << name << " " << what;
      } else {
        ++refuted;
      }
    };
    // From one goal solution to another: mostly through some wall.
    for (std::size_t i = 0; i < goals.solutions.size(); ++i) {
      for (std::size_t j = i + 1; j < goals.solutions.size(); ++j) {
        compare(goals.solutions[i].q, goals.solutions[j].q, "solution " + std::to_string(i) + " to " + std::to_string(j));
      }
    }
    for (int k = 0; k < 600; ++k) {
      const Eigen::VectorXd& centre = goals.solutions[static_cast<std::size_t>(k) % goals.solutions.size()].q;
      const double reach = k % 3 == 0 ? 0.01 : (k % 3 == 1 ? 0.04 : 0.1);  // radians: short motions to long ones
      Eigen::VectorXd qa = centre, qb = centre;
      for (Eigen::Index i = 0; i < qa.size(); ++i) {
        qa[i] += 0.002 * noise(rng);
        qb[i] += reach * noise(rng);
      }
      if (!check_configuration(scene, ws, qa, free).valid || !check_configuration(scene, ws, qb, free).valid) continue;
      compare(qa, qb, "motion " + std::to_string(k));
    }
    // Polylines (certify_path, the pairs' budgets carried across the waypoints): a bent motion of
    // four segments it proves has every segment valid by dense sampling.
    for (int k = 0; k < 300; ++k) {
      const Eigen::VectorXd& centre = goals.solutions[static_cast<std::size_t>(k) % goals.solutions.size()].q;
      const double reach = k % 2 == 0 ? 0.002 : 0.008;  // radians per segment
      std::vector<Eigen::VectorXd> path{centre};
      for (Eigen::Index i = 0; i < centre.size(); ++i) path[0][i] += 0.002 * noise(rng);
      for (int s = 0; s < 4; ++s) {
        Eigen::VectorXd next = path.back();
        for (Eigen::Index i = 0; i < next.size(); ++i) next[i] += reach * noise(rng);
        path.push_back(next);
      }
      const PathCertificate certified = certify_path(scene, ws, path);
      if (!certified.check.valid) {
        ++polylines_refuted;
        EXPECT_LT(certified.segment, path.size() - 1);
        continue;
      }
      ++polylines_proven;
      for (std::size_t s = 0; s + 1 < path.size(); ++s) {
        const MotionCheck dense = check_motion(scene, ws, path[s], path[s + 1], {.max_move = 2e-4});
        EXPECT_TRUE(dense.valid) << name << " polyline " << k << " segment " << s << ": proven, but " << dense.problem;
      }
    }
  }
  // Both outcomes occur, so the comparison means something.
  std::printf("certify_motion: %d motions proven, %d refuted; certify_path: %d polylines proven, %d refuted\n",
              proven, refuted, polylines_proven, polylines_refuted);
  EXPECT_GT(proven, 30);
  EXPECT_GT(refuted, 10);
  EXPECT_GT(polylines_proven, 30);
  EXPECT_GT(polylines_refuted, 10);
}

// MotionOptions::clearance: a motion proven with it keeps that much above the margin by dense
// sampling too; one whose end keeps less is refused, naming the shortfall; and on random motions
// about paper14's goal solutions some motions proven with the margin alone are refused with it.
TEST(MotionCertificate, KeepsTheClearanceAskedOrRefusesTheMotion) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  const IkResult goals = goal_solutions(scene, 4);
  ASSERT_FALSE(goals.solutions.empty());
  constexpr double kKeep = 0.003;
  const MotionOptions keeping{.clearance = kKeep};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  const ValidityOptions free{.require_goal = false, .require_passages = false};
  int kept = 0, refused_only_with_it = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd& centre = goals.solutions[static_cast<std::size_t>(k) % goals.solutions.size()].q;
    Eigen::VectorXd qa = centre, qb = centre;
    for (Eigen::Index i = 0; i < qa.size(); ++i) {
      qa[i] += 0.002 * noise(rng);
      qb[i] += 0.03 * noise(rng);
    }
    const ValidityReport a = check_configuration(scene, ws, qa, free), b = check_configuration(scene, ws, qb, free);
    if (!a.valid || !b.valid) continue;
    const MotionCheck plain = certify_motion(scene, ws, qa, qb);
    const MotionCheck with_room = certify_motion(scene, ws, qa, qb, keeping);
    const MotionCheck sampled = check_motion(scene, ws, qa, qb, {.max_move = 2e-4, .clearance = kKeep});
    if (with_room.valid) {
      ++kept;
      EXPECT_TRUE(plain.valid) << "motion " << k;
      EXPECT_TRUE(sampled.valid) << "motion " << k << ": proven to keep 3 mm, but dense sampling finds " << sampled.problem;
    } else if (plain.valid) {
      ++refused_only_with_it;
    }
    if (std::min(a.min_clearance, b.min_clearance) < scene.solver.margin + kKeep) {
      EXPECT_FALSE(with_room.valid) << "motion " << k << ": an end keeps less than asked";
      EXPECT_FALSE(sampled.valid) << "motion " << k;
      if (!with_room.valid) {
        EXPECT_NE(with_room.problem.find("less than the 0.003 m asked"), std::string::npos) << with_room.problem;
      }
    }
  }
  std::printf("certify_motion keeping 3 mm: %d motions proven, %d proven only without it\n", kept, refused_only_with_it);
  EXPECT_GT(kept, 20);
  EXPECT_GT(refused_only_with_it, 20);
}

TEST(PathTiming, TrapezoidAndTriangleMeetAtTheCornerDistance) {
  const TimingLimits limits{.max_velocity = 1.0, .max_acceleration = 2.0};
  const double corner = limits.max_velocity * limits.max_velocity / limits.max_acceleration;
  EXPECT_NEAR(trapezoid_duration(corner * (1 - 1e-12), limits), trapezoid_duration(corner, limits), 1e-9);
  EXPECT_NEAR(trapezoid_duration(3.0, limits), 3.0 + 0.5, 1e-12);
  EXPECT_NEAR(trapezoid_duration(0.125, limits), 2.0 * std::sqrt(0.125 / 2.0), 1e-12);
  EXPECT_EQ(trapezoid_duration(0.0, limits), 0.0);
}

TEST(PathTiming, TheLongestTravelSetsEachSegment) {
  std::vector<Eigen::VectorXd> waypoints{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, -1), Eigen::Vector2d(2, -1)};
  const std::vector<double> t = time_parameterise(waypoints);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_NEAR(t[1], 2.0 + 0.5, 1e-12);
  EXPECT_NEAR(t[2], t[1], 1e-12);
  EXPECT_THROW(time_parameterise(waypoints, {.max_velocity = 0.0}), std::invalid_argument);
}

TEST(PathTiming, EachLimitIsSetByItsSlowestJoint) {
  // J1 travels 2 rad at 1 rad/s; J2 only 0.5 rad but at 0.1 rad/s: J2 sets the velocity. J1's
  // acceleration limit (2 rad/s^2 over 2 rad) is tighter than J2's (10 over 0.5): J1 sets that.
  TimingLimits limits;
  limits.velocity = {1.0, 0.1};
  limits.acceleration = {2.0, 10.0};
  std::vector<Eigen::VectorXd> waypoints{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0.5)};
  const double velocity = std::min(1.0 / 2.0, 0.1 / 0.5), acceleration = std::min(2.0 / 2.0, 10.0 / 0.5);
  const std::vector<double> t = time_parameterise(waypoints, limits);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[1], trapezoid_duration(1.0, {.max_velocity = velocity, .max_acceleration = acceleration}), 1e-12);
  // Neither joint exceeds its own limits: peak rate = travel * s' peak, with s' peak = velocity.
  EXPECT_LE(0.5 * velocity, 0.1 + 1e-12);
  // Without lists every joint has the common limits: the longest travel sets the time.
  TimingLimits common;
  EXPECT_NEAR(time_parameterise(waypoints, common)[1], trapezoid_duration(2.0, common), 1e-12);
  limits.velocity = {1.0};
  EXPECT_THROW(time_parameterise(waypoints, limits), std::invalid_argument);
  limits.velocity = {1.0, -1.0};
  EXPECT_THROW(time_parameterise(waypoints, limits), std::invalid_argument);
}

TEST(PathFiles, JsonReadsBackAndCsvHasOneRowPerWaypoint) {
  const Scene scene = load_sample("paper12");
  PathResult path;
  path.status = PathStatus::found;
  path.method = "pull-back";
  path.waypoints = {*scene.start, Eigen::VectorXd::Constant(scene.robot.dof(), 0.1)};
  path.t = time_parameterise(path.waypoints);
  path.events = {{1, "tool passed through wall1"}};
  path.min_clearance = 0.01;
  path.attempt = 9;
  EXPECT_NE(path_json(scene, path).find("\"retraction\": \"track\""), std::string::npos) << "stats.retraction";
  path.attempt = 11;
  path.retraction = Retraction::least_motion;
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "rrsim_path_test.json";
  const std::string json = path_json(scene, path);
  EXPECT_NE(json.find("\"attempt\": 11"), std::string::npos) << "stats.attempt";
  EXPECT_NE(json.find("\"retraction\": \"least-motion\""), std::string::npos) << "stats.retraction";
  EXPECT_NE(path_summary(scene, path).find("found by the pull-back's retry 11, by least motion"), std::string::npos);
  PathResult steered = path;
  steered.retraction = Retraction::steered_least_motion;
  EXPECT_NE(path_json(scene, steered).find("\"retraction\": \"steered-least-motion\""), std::string::npos);
  EXPECT_NE(path_summary(scene, steered).find("by least motion steered along the feed check's way"), std::string::npos);
  EXPECT_EQ(json.find("blend_skipped"), std::string::npos);
  EXPECT_EQ(json.find("blend_expired"), std::string::npos);
  PathResult unblended = path;
  unblended.blend_skipped = "the time ran out while blending";
  EXPECT_NE(path_json(scene, unblended).find("\"blend_skipped\": \"the time ran out while blending\""), std::string::npos);
  PathResult cut_short = path;
  cut_short.planned_waypoints = 2;
  cut_short.blend_expired = true;
  EXPECT_NE(path_json(scene, cut_short).find("\"blend_expired\": true"), std::string::npos);
  EXPECT_NE(path_summary(scene, cut_short).find("(the time ran out while blending the others)"), std::string::npos);
  {
    std::ofstream out(file);
    out << json;
  }
  const PathFile back = read_path_file(file, scene.robot.dof());
  std::filesystem::remove(file);
  EXPECT_EQ(back.method, "pull-back");
  ASSERT_EQ(back.q.size(), 2u);
  EXPECT_TRUE(back.q[1].isApprox(path.waypoints[1]));
  EXPECT_NEAR(back.t[1], path.t[1], 1e-12);
  ASSERT_EQ(back.events.size(), 1u);
  EXPECT_EQ(back.events[0].text, "tool passed through wall1");
  const std::string csv = path_csv(path);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,q1,q2,q3,q4,q5,q6,q7,q8,q9,q10,q11,q12");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

}  // namespace
}  // namespace rrsim
