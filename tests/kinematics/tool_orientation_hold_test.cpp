// Holding the tool's orientation along a path: where a waypoint is changed, the tool has the
// chosen rotation exactly, only the wrist moved, and every segment is still valid (checked here
// by 1 mm sampling, independently of the certificate that decided it); the wrist ramps into and
// out of the held rotation no faster than its limit per metre the wrist moves.

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_planner.hpp"
#include "rrsim/kinematics/tool_orientation_hold.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

/// Radians: the largest turn of a wrist joint between two configurations.
double wrist_step(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a.tail<3>() - b.tail<3>()).cwiseAbs().maxCoeff();
}

/// Per segment k (from waypoint k - 1): how far a wrist joint turns beyond what the limit allows
/// (radians; <= 0 within it): max(planned turn, rate * metres the first wrist joint moves).
std::vector<double> wrist_excess(const Scene& scene, const std::vector<Eigen::VectorXd>& planned,
                                 const std::vector<Eigen::VectorXd>& waypoints, double rate) {
  KinematicsWorkspace ws(scene.robot);
  const auto wrist_point = [&](const Eigen::VectorXd& q) {
    forward_kinematics(scene.robot, ws, q);
    return Eigen::Vector3d(ws.points[static_cast<std::size_t>(scene.robot.dof() - 2)]);
  };
  std::vector<double> excess(waypoints.size(), 0.0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const double length = (wrist_point(waypoints[k]) - wrist_point(waypoints[k - 1])).norm();
    const double allowed = std::max(wrist_step(planned[k - 1], planned[k]), rate * length);
    excess[k] = wrist_step(waypoints[k - 1], waypoints[k]) - allowed;
  }
  return excess;
}

void expect_wrist_ramped(const char* sample) {
  const Scene scene = load_sample(sample);
  const Eigen::Matrix3d held = *scene.goal->rotation;
  const PathResult planned = plan_path(scene);
  ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
  const OrientationHoldOptions options;
  ASSERT_GT(options.max_wrist_turn_per_metre, 0.0);  // on by default
  std::vector<Eigen::VectorXd> waypoints = planned.waypoints;
  const OrientationHold hold = hold_tool_orientation(scene, waypoints, held, options);
  // Still a hold (measured: paper12 20 of 66, paper14 26 of 76 against 21 and 38 unlimited).
  EXPECT_GE(hold.held_count, hold.inner_count / 4) << sample;
  EXPECT_EQ(waypoints.front(), planned.waypoints.front());
  EXPECT_EQ(waypoints.back(), planned.waypoints.back());
  const std::vector<double> excess = wrist_excess(scene, planned.waypoints, waypoints, options.max_wrist_turn_per_metre);
  double largest = 0.0, planned_largest = 0.0;
  KinematicsWorkspace ws(scene.robot);
  ASSERT_EQ(hold.fraction.size(), waypoints.size());
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    EXPECT_LE(excess[k], 1e-9) << sample << " segment " << k << ": the wrist turns too fast";
    largest = std::max(largest, wrist_step(waypoints[k - 1], waypoints[k]));
    planned_largest = std::max(planned_largest, wrist_step(planned.waypoints[k - 1], planned.waypoints[k]));
    EXPECT_GE(hold.fraction[k], 0.0);
    EXPECT_LE(hold.fraction[k], 1.0);
    if (k + 1 < waypoints.size()) {
      EXPECT_EQ(hold.held[k], hold.fraction[k] == 1.0) << "waypoint " << k;
    }
    // A changed segment keeps the planned clearance, or 2 mm where that is less (certified
    // again here), and is valid by 1 mm sampling.
    if (waypoints[k - 1] == planned.waypoints[k - 1] && waypoints[k] == planned.waypoints[k]) continue;
    const MotionCheck proof = certify_motion(scene, ws, waypoints[k - 1], waypoints[k], options.motion);
    const MotionCheck as_planned = certify_motion(scene, ws, planned.waypoints[k - 1], planned.waypoints[k], options.motion);
    ASSERT_TRUE(proof.valid) << sample << " segment " << k << ": " << proof.problem;
    EXPECT_GE(proof.min_clearance, std::min(as_planned.min_clearance, options.keep_clearance) - 1e-12) << "segment " << k;
    const MotionCheck sampled = check_motion(scene, ws, waypoints[k - 1], waypoints[k]);
    EXPECT_TRUE(sampled.valid) << sample << " segment " << k << ": " << sampled.problem;
  }
  EXPECT_DOUBLE_EQ(hold.wrist_step, largest);
  EXPECT_DOUBLE_EQ(hold.planned_wrist_step, planned_largest);
  EXPECT_LE(hold.wrist_rate, std::max(options.max_wrist_turn_per_metre, hold.planned_wrist_rate) + 1e-9);
  // The ramps: somewhere the tool is turned part of the way next to a held waypoint.
  int ramps = 0;
  for (std::size_t k = 1; k + 1 < waypoints.size(); ++k) {
    ramps += hold.fraction[k] > 0.0 && hold.fraction[k] < 1.0 && (hold.held[k - 1] || hold.held[k + 1]);
  }
  EXPECT_GT(ramps, 0) << sample;
}

TEST(ToolOrientationHold, RampsTheWristWithinItsLimitOnPaper12) { expect_wrist_ramped("paper12"); }
TEST(ToolOrientationHold, RampsTheWristWithinItsLimitOnPaper14) { expect_wrist_ramped("paper14"); }

TEST(ToolOrientationHold, WithoutTheLimitTheWristTurnsWithinOneSegment) {
  // What the limit is for: unlimited, the held wrist meets the planned one in a single segment.
  const Scene scene = load_sample("paper14");
  const PathResult planned = plan_path(scene);
  ASSERT_EQ(planned.status, PathStatus::found) << planned.failure;
  OrientationHoldOptions options;
  const double rate = options.max_wrist_turn_per_metre;
  options.max_wrist_turn_per_metre = 0.0;
  std::vector<Eigen::VectorXd> waypoints = planned.waypoints;
  const OrientationHold hold = hold_tool_orientation(scene, waypoints, *scene.goal->rotation, options);
  const std::vector<double> excess = wrist_excess(scene, planned.waypoints, waypoints, rate);
  EXPECT_GT(*std::max_element(excess.begin(), excess.end()), 0.5);  // radians beyond the limit (measured 1.4)
  EXPECT_GT(hold.wrist_step, 1.0);
}

TEST(ToolOrientationHold, ThePlannerReportsWhatItHeld) {
  const Scene scene = load_sample("paper14");
  PathOptions options;
  options.blend = false;  // the planned waypoints, where the rotation is held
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
  EXPECT_GT(path.orientation_wrist_step, 0.0);
  EXPECT_GT(path.orientation_wrist_rate, 0.0);
  EXPECT_LE(path.orientation_wrist_rate,
            std::max(options.hold_wrist_turn_per_metre, path.orientation_planned_wrist_rate) + 1e-9);
  EXPECT_GT(path.orientation_planned_wrist_rate, 0.0);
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
