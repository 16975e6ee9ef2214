// Middle configurations (the paper's path method 1) on the reference scenes: the path runs from
// exactly the scene's start to exactly the goal solution, every segment is proven valid by the
// motion check, and a blocked route is reported as not found with the place it got stuck.

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/middle_configurations.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <variant>

namespace rrsim {
namespace {

Scene load_sample(const char* name) {
  return load_scene(std::string(RRSIM_SOURCE_DIR) + "/samples/" + name + ".yaml");
}

Eigen::VectorXd goal_solution(const Scene& scene) {
  const IkResult ik = solve_ik(scene);
  if (ik.solutions.empty()) throw std::runtime_error("no goal solution: " + ik.failure);
  return ik.solutions.front().q;
}

void expect_valid_path(const char* name) {
  SCOPED_TRACE(name);
  const Scene scene = load_sample(name);
  const Eigen::VectorXd goal = goal_solution(scene);
  const MiddleConfigurationPath path = plan_middle_configurations(scene, goal);
  ASSERT_TRUE(path.found) << path.failure;
  EXPECT_FALSE(path.expired);
  EXPECT_TRUE(path.failure.empty());
  ASSERT_GE(path.waypoints.size(), 3u);  // the walls are in the way: no straight move does it
  EXPECT_EQ(path.waypoints.front(), *scene.start);
  EXPECT_EQ(path.waypoints.back(), goal);
  KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]);
    EXPECT_TRUE(check.valid) << "segment " << k << " at t " << check.invalid_t << ": " << check.problem;
    EXPECT_GE(check.min_clearance, scene.solver.margin) << "segment " << k;
  }
  for (const Eigen::VectorXd& q : path.waypoints) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      EXPECT_GE(q[i], scene.robot.limits[static_cast<std::size_t>(i)].lower);
      EXPECT_LE(q[i], scene.robot.limits[static_cast<std::size_t>(i)].upper);
    }
  }
}

TEST(MiddleConfigurations, PathOnPaper12) { expect_valid_path("paper12"); }
TEST(MiddleConfigurations, PathOnPaper14) { expect_valid_path("paper14"); }

TEST(MiddleConfigurations, StraightMoveWhenNothingIsInTheWay) {
  Scene scene = load_sample("paper12");
  scene.obstacles.clear();
  scene.passages.clear();
  Eigen::VectorXd goal = *scene.start;
  goal[1] = 0.3;
  goal[3] = -0.2;
  const MiddleConfigurationPath path = plan_middle_configurations(scene, goal);
  ASSERT_TRUE(path.found) << path.failure;
  EXPECT_EQ(path.waypoints.front(), *scene.start);
  EXPECT_EQ(path.waypoints.back(), goal);
  KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    EXPECT_TRUE(check_motion(scene, ws, path.waypoints[k], path.waypoints[k + 1]).valid) << "segment " << k;
  }
}

TEST(MiddleConfigurations, TooFewMiddleConfigurationsAreReported) {
  // One middle configuration before the first wall, then straight to the goal, with no
  // subdivision and no seams: the walls stop the straight moves, and the failure says where.
  const Scene scene = load_sample("paper12");
  const Eigen::VectorXd goal = goal_solution(scene);
  MiddleConfigurationOptions options;
  options.spacing = 10.0;
  options.free_spacing = 10.0;
  options.max_depth = 0;
  options.seam_nodes = 0;
  const MiddleConfigurationPath path = plan_middle_configurations(scene, goal, options);
  EXPECT_FALSE(path.found);
  EXPECT_FALSE(path.expired);
  EXPECT_TRUE(path.waypoints.empty());
  EXPECT_NE(path.failure.find("from the start: "), std::string::npos) << path.failure;
  EXPECT_NE(path.failure.find("wall"), std::string::npos) << path.failure;
}

TEST(MiddleConfigurations, ExpiredDeadlineStops) {
  const Scene scene = load_sample("paper12");
  const Eigen::VectorXd goal = goal_solution(scene);
  MiddleConfigurationOptions options;
  options.deadline = Deadline::after(0.0);
  const MiddleConfigurationPath path = plan_middle_configurations(scene, goal, options);
  EXPECT_FALSE(path.found);
  EXPECT_TRUE(path.expired);
  EXPECT_FALSE(path.failure.empty());
}

TEST(MiddleConfigurations, WrongGoalSizeIsBadInput) {
  const Scene scene = load_sample("paper12");
  EXPECT_THROW(plan_middle_configurations(scene, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
