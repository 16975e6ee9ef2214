// Holding the tool's orientation along a path: where a waypoint is changed, the tool has the
// chosen rotation exactly, only the wrist moved, and every segment is still valid (checked here
// by 1 mm sampling, independently of the certificate that decided it).

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/path_planner.hpp"
#include "rrsim/kinematics/tool_orientation_hold.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace rrsim {
namespace {

Scene load_sample(const char* name) {
  return load_scene(std::string(RRSIM_SOURCE_DIR) + "/samples/" + name + ".yaml");
}

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

void expect_orientation_held(const char* sample) {
  const Scene scene = load_sample(sample);
  ASSERT_TRUE(scene.goal && scene.goal->rotation);
  const Eigen::Matrix3d held = *scene.goal->rotation;
  const PathResult planned = plan_path(scene);
  ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
  std::vector<Eigen::VectorXd> waypoints = planned.waypoints;
  const OrientationHold hold = hold_tool_orientation(scene, waypoints, held);
  ASSERT_EQ(hold.held.size(), waypoints.size());
  EXPECT_EQ(hold.inner_count, static_cast<int>(waypoints.size()) - 2);
  EXPECT_EQ(std::count(hold.held.begin(), hold.held.end(), true), hold.held_count);
  // The obstacles leave the wrist free for a good part of the way (measured: paper12 21 of 66,
  // paper14 38 of 76; elsewhere the tool at the goal's rotation would strike a wall it threads).
  EXPECT_GE(hold.held_count, hold.inner_count / 4) << sample;
  EXPECT_FALSE(hold.held.front());
  EXPECT_FALSE(hold.held.back());
  EXPECT_EQ(waypoints.front(), planned.waypoints.front());
  EXPECT_EQ(waypoints.back(), planned.waypoints.back());
  const int n = scene.robot.dof();
  int turned_part_way = 0;
  ASSERT_EQ(hold.deviation.size(), waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const double deviation = rotation_angle(tool_pose(scene.robot, waypoints[k]).linear(), held);
    const double planned_deviation = rotation_angle(tool_pose(scene.robot, planned.waypoints[k]).linear(), held);
    EXPECT_NEAR(hold.deviation[k], deviation, 1e-9) << "waypoint " << k;
    EXPECT_NEAR(hold.planned_deviation[k], planned_deviation, 1e-9) << "waypoint " << k;
    // Only the wrist moved, within its limits, and never away from the held rotation.
    EXPECT_EQ(waypoints[k].head(n - 3), planned.waypoints[k].head(n - 3)) << "waypoint " << k;
    for (int j = n - 3; j < n; ++j) {
      EXPECT_GE(waypoints[k][j], scene.robot.limits[static_cast<std::size_t>(j)].lower);
      EXPECT_LE(waypoints[k][j], scene.robot.limits[static_cast<std::size_t>(j)].upper);
    }
    if (hold.held[k]) {
      EXPECT_LT(deviation, 1e-9) << "waypoint " << k;
    } else {
      EXPECT_LE(deviation, planned_deviation + 1e-9) << "waypoint " << k;
      turned_part_way += deviation < planned_deviation - 1e-3;
    }
  }
  // Where the held rotation is refused, the tool still turns part of the way somewhere.
  EXPECT_GT(turned_part_way, 0) << sample;
  KinematicsWorkspace ws(scene.robot);
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, waypoints[k], waypoints[k + 1]);
    EXPECT_TRUE(check.valid) << sample << " segment " << k << ": " << check.problem;
  }
}

TEST(ToolOrientationHold, HoldsTheGoalRotationOnPaper12) { expect_orientation_held("paper12"); }
TEST(ToolOrientationHold, HoldsTheGoalRotationOnPaper14) { expect_orientation_held("paper14"); }

TEST(ToolOrientationHold, ThePlannerReportsWhatItHeld) {
  const Scene scene = load_sample("paper14");
  PathOptions options;
  options.hold_orientation = *scene.goal->rotation;
  const PathResult path = plan_path(scene, options);
  ASSERT_EQ(path.status, PathStatus::found) << path.failure;
  EXPECT_EQ(path.orientation_inner, static_cast<int>(path.waypoints.size()) - 2);
  int at_goal_rotation = 0;
  for (std::size_t k = 1; k + 1 < path.waypoints.size(); ++k) {
    at_goal_rotation += rotation_angle(tool_pose(scene.robot, path.waypoints[k]).linear(), *options.hold_orientation) < 1e-9;
  }
  EXPECT_GE(at_goal_rotation, path.orientation_held);
  EXPECT_GT(path.orientation_held, 0);
  // Without it nothing is held and nothing reported.
  EXPECT_EQ(plan_path(scene).orientation_held, -1);
}

TEST(ToolOrientationHold, ChangesNothingWithoutInnerWaypoints) {
  const Scene scene = load_sample("paper14");
  std::vector<Eigen::VectorXd> waypoints{*scene.start, *scene.start};
  const OrientationHold hold = hold_tool_orientation(scene, waypoints, Eigen::Matrix3d::Identity());
  EXPECT_EQ(hold.held_count, 0);
  EXPECT_EQ(hold.inner_count, 0);
  EXPECT_EQ(waypoints.front(), *scene.start);
}

}  // namespace
}  // namespace rrsim
