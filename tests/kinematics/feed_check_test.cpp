// The feed check of the first wall (feed_check.hpp): where the joints before that wall can feed
// the arm back through it on a lattice of their angles, and where they cannot.
#include "rrsim/kinematics/feed_check.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/path_planner.hpp"
#include "rrsim/kinematics/scene_generator.hpp"
#include "sample_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rrsim {
namespace {

using testing::load_sample;

Eigen::VectorXd first_goal(const Scene& scene) {
  IkOptions ik;
  ik.all = true;
  const IkResult goals = solve_ik(scene, ik);
  EXPECT_FALSE(goals.solutions.empty()) << goals.failure;
  return goals.solutions.empty() ? Eigen::VectorXd::Zero(scene.robot.dof()) : goals.solutions.front().q;
}

/// The lattice of `degrees` alone, without the finer second look where it blocks.
FeedCheckOptions lattice_of(double degrees) {
  FeedCheckOptions options;
  options.step = degrees * M_PI / 180.0;
  options.refine_nodes = 0;
  return options;
}

std::vector<Eigen::VectorXd> planner_goals(const Scene& scene) {
  std::vector<Eigen::VectorXd> goals;
  for (const PathGoal& goal : path_goals(scene).goals) goals.push_back(goal.q);
  return goals;
}

// Generated seed 1: wall1, a thick hole 0.5 m from J1, threaded by L4; the pull-back is stuck
// there and no other method plans it. On a 3-degree lattice of J1..J5 the crossing cannot get
// from 0.483 m to anywhere near J6 (0.685 m): the whole connected part is walked and it stops
// about 2 cm on.
TEST(FeedCheck, BlocksAWallNearTheBaseItsJointsCannotFeed) {
  const GeneratedScene generated = generate_feasible_scene(1);
  const Scene& scene = generated.scene;
  const Eigen::VectorXd goal = first_goal(scene);
  const FeedCheckOptions options = lattice_of(3.0);
  const FeedCheck check = check_first_wall_feed(scene, goal, options);
  ASSERT_EQ(check.verdict, FeedCheck::Verdict::blocked) << describe(scene, check, options);
  EXPECT_EQ(scene.obstacles[check.wall].name, "wall1");
  EXPECT_EQ(check.link, 4);
  EXPECT_EQ(check.joints, 5);
  EXPECT_GE(check.furthest_arc, check.goal_arc);
  EXPECT_LT(check.furthest_arc, check.needed_arc - 0.1) << describe(scene, check, options);
  EXPECT_GT(check.nodes, 1000);
  const std::string line = describe(scene, check, options);
  EXPECT_NE(line.find("wall1"), std::string::npos) << line;
  EXPECT_NE(line.find("J1..J5"), std::string::npos) << line;
  EXPECT_NE(line.find("no way found"), std::string::npos) << line;
}

// Where the lattice blocks seed 1's first wall (above), the planner, with all its retries and the
// middle configurations, is stuck too. (Release suite only: scripts/sanitize.sh leaves it out, a
// plan through every attempt on every goal, 75 s there; the sanitizer run plans failing scenes in
// PathPlanner's tests.)
TEST(FeedCheck, ThePlannerIsStuckWhereTheLatticeBlocks) {
  EXPECT_EQ(plan_path(generate_feasible_scene(1).scene).status, PathStatus::stuck);
}

// Where the pull-back gets through, the joints before the first wall feed it: seeds 25 (a thick
// gap near the base), 130 (a thin gap near the base) and 4 (a wall threaded by L16: a lattice of
// 17 angles, more than a 64-bit number of nodes could index), and the reference scenes.
TEST(FeedCheck, FeedsWhereThePullBackGetsThrough) {
  const FeedCheckOptions options = lattice_of(3.0);
  for (const std::uint64_t seed : {25u, 130u, 4u}) {
    const GeneratedScene generated = generate_feasible_scene(seed);
    const FeedCheck check = check_first_wall_feed(generated.scene, first_goal(generated.scene), options);
    EXPECT_EQ(check.verdict, FeedCheck::Verdict::feeds) << "seed " << seed << ": " << describe(generated.scene, check, options);
    EXPECT_GE(check.furthest_arc, check.needed_arc - 0.01) << "seed " << seed;
  }
  for (const char* name : {"paper12", "paper14", "six"}) {
    const Scene scene = load_sample(name);
    const FeedCheck check = check_first_wall_feed(scene, first_goal(scene), options);
    EXPECT_EQ(check.verdict, FeedCheck::Verdict::feeds) << name << ": " << describe(scene, check, options);
  }
}

// Blocked, a lattice of half the step looks again. Generated seed 225: its first wall is threaded
// by L9, a lattice of ten angles; at 2 degrees the goal's connected part is exhausted short of
// J11, though the pull-back plans the scene; at 1 degree the crossing reaches J11. Seed 1 (3
// degrees): the finer look finds no way within its budget, and blocked stands.
TEST(FeedCheck, LooksAgainOnAFinerLatticeBeforeItBlocks) {
  const Scene scene = generate_feasible_scene(225).scene;
  const Eigen::VectorXd goal = first_goal(scene);
  const FeedCheck coarse = check_first_wall_feed(scene, goal, lattice_of(2.0));
  EXPECT_EQ(coarse.verdict, FeedCheck::Verdict::blocked) << describe(scene, coarse, lattice_of(2.0));
  EXPECT_EQ(coarse.finer, FeedCheck::Verdict::no_wall);
  const FeedCheckOptions options;  // 2 degrees, then 1
  const FeedCheck check = check_first_wall_feed(scene, goal, options);
  const std::string line = describe(scene, check, options);
  EXPECT_EQ(check.verdict, FeedCheck::Verdict::feeds) << line;
  EXPECT_EQ(check.finer, FeedCheck::Verdict::feeds);
  EXPECT_DOUBLE_EQ(check.step, options.step / 2.0);
  EXPECT_EQ(check.joints, 10);
  EXPECT_GT(check.nodes, coarse.nodes);
  EXPECT_NE(line.find("1-degree lattice of J1..J10 the crossing reaches J11"), std::string::npos) << line;
  EXPECT_NE(line.find("the 2-degree lattice was blocked"), std::string::npos) << line;

  const Scene blocked_scene = generate_feasible_scene(1).scene;
  FeedCheckOptions budgeted = lattice_of(3.0);
  budgeted.refine_nodes = 100000;
  const FeedCheck blocked = check_first_wall_feed(blocked_scene, first_goal(blocked_scene), budgeted);
  EXPECT_EQ(blocked.verdict, FeedCheck::Verdict::blocked) << describe(blocked_scene, blocked, budgeted);
  EXPECT_NE(blocked.finer, FeedCheck::Verdict::no_wall);
  EXPECT_NE(blocked.finer, FeedCheck::Verdict::feeds);
  EXPECT_DOUBLE_EQ(blocked.step, budgeted.step);
}

// Over the goals the planner tries (path_goals()), blocked means blocked from every one. Generated
// seed 308: from its only goal solution of the scene's own margin the lattice is blocked (within
// a few lattice steps), but the planner also solves the goal keeping more clearance, and from
// such a goal the joints feed the wall (the pull-back plans the scene from there). Seed 1: blocked
// from each of its goals.
TEST(FeedCheck, BlockedMeansFromEveryGoalThePlannerTries) {
  const FeedCheckOptions options = lattice_of(3.0);
  const Scene scene = generate_feasible_scene(308).scene;
  const std::vector<Eigen::VectorXd> goals = planner_goals(scene);
  ASSERT_GE(goals.size(), 2u);
  EXPECT_EQ(check_first_wall_feed(scene, goals.front(), options).verdict, FeedCheck::Verdict::blocked);
  const FeedCheck check = check_first_wall_feed(scene, goals, options);
  const std::string line = describe(scene, check, options);
  EXPECT_EQ(check.verdict, FeedCheck::Verdict::feeds) << line;
  EXPECT_GT(check.goal, 0);
  EXPECT_EQ(check.goals, check.goal + 1);
  EXPECT_NE(line.find("blocked from the ones before"), std::string::npos) << line;

  const Scene blocked_scene = generate_feasible_scene(1).scene;
  const std::vector<Eigen::VectorXd> blocked_goals = planner_goals(blocked_scene);
  ASSERT_GE(blocked_goals.size(), 2u);
  const FeedCheck blocked = check_first_wall_feed(blocked_scene, blocked_goals, options);
  EXPECT_EQ(blocked.verdict, FeedCheck::Verdict::blocked) << describe(blocked_scene, blocked, options);
  EXPECT_EQ(blocked.goals, static_cast<int>(blocked_goals.size()));
  EXPECT_EQ(blocked.goal, 0);
  EXPECT_NE(describe(blocked_scene, blocked, options).find("the same from each of the other"), std::string::npos);
  EXPECT_EQ(check_first_wall_feed(blocked_scene, std::vector<Eigen::VectorXd>{}, options).goals, 0);
}

// The nodes must keep the clearance asked for: with more than the goal itself keeps, nothing is
// walked and the goal's crossing is as far as it gets.
TEST(FeedCheck, NodesKeepTheClearanceAskedFor) {
  const Scene scene = load_sample("paper12");
  FeedCheckOptions options = lattice_of(3.0);
  options.clearance = 0.05;
  const FeedCheck check = check_first_wall_feed(scene, first_goal(scene), options);
  EXPECT_EQ(check.verdict, FeedCheck::Verdict::blocked);
  EXPECT_EQ(check.nodes, 1);
  EXPECT_EQ(check.furthest_arc, check.goal_arc);
}

// A budget too small gives neither verdict; no wall, nothing to check.
TEST(FeedCheck, GivesUpOnItsBudgetAndNeedsAWall) {
  const GeneratedScene generated = generate_feasible_scene(1);
  FeedCheckOptions options = lattice_of(3.0);
  options.max_nodes = 500;
  const FeedCheck check = check_first_wall_feed(generated.scene, first_goal(generated.scene), options);
  EXPECT_EQ(check.verdict, FeedCheck::Verdict::gave_up);
  EXPECT_LE(check.nodes, 501);
  Scene open = load_sample("paper12");
  const Eigen::VectorXd goal = first_goal(open);
  std::erase_if(open.obstacles, [](const NamedObstacle& o) { return std::holds_alternative<Wall>(o.shape); });
  open.passages.clear();
  EXPECT_EQ(check_first_wall_feed(open, goal, options).verdict, FeedCheck::Verdict::no_wall);
}

}  // namespace
}  // namespace rrsim
