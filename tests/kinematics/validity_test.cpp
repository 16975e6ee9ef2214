// The validity test of a configuration on the reference scenes: the configurations the
// scenes were made from are valid, and each way of breaking one is caught.

#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <gtest/gtest.h>

#include "rrsim/geometry/clearance.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <variant>

namespace rrsim {
namespace {

Eigen::VectorXd degrees(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v * M_PI / 180.0;
  return q;
}

Scene load_sample(const char* name) {
  return load_scene(std::string(RRSIM_SOURCE_DIR) + "/samples/" + name + ".yaml");
}

struct Reference {
  const char* scene;
  Eigen::VectorXd q;
};

std::vector<Reference> references() {
  return {{"paper12", degrees({0, 0, 90, 25, 0, -25, 18, 0, -18, 20, -35, 10})},
          {"paper14", degrees({0, 0, 90, 25, 0, -25, 0, 18, 0, -18, 30, 0, -40, 15})},
          {"six", degrees({0, 0, 85, 10, -8, -12, 6, 9, -5, -10, 8, 12, -6, -9, 7, 10, 5, 20, -30, 10})}};
}

TEST(Validity, ReferenceConfigurationsAreValid) {
  for (const Reference& ref : references()) {
    const Scene scene = load_sample(ref.scene);
    KinematicsWorkspace ws(scene.robot);
    const ValidityReport report = check_configuration(scene, ws, ref.q);
    EXPECT_TRUE(report.valid) << ref.scene << ": " << (report.problems.empty() ? "" : report.problems.front());
    EXPECT_LT(report.position_error, 1e-8) << ref.scene;
    EXPECT_LT(report.orientation_error, 1e-8) << ref.scene;
    EXPECT_GE(report.min_clearance, 0.0) << ref.scene;
    EXPECT_EQ(report.obstacles.size(), scene.obstacles.size());
    ASSERT_EQ(report.passages.size(), scene.passages.size());
    for (const PassageCheck& p : report.passages) {
      EXPECT_TRUE(p.crosses && p.inside) << ref.scene << " passage of L" << p.passage.link;
    }
  }
}

TEST(Validity, MovedWristBreaksTheGoalOnly) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  Eigen::VectorXd q = references()[1].q;
  q[13] += 0.1;  // the last wrist joint turns the tool about its own axis: orientation only
  const ValidityReport report = check_configuration(scene, ws, q);
  EXPECT_FALSE(report.valid);
  EXPECT_NEAR(report.orientation_error, 0.1, 1e-9);
  EXPECT_LT(report.position_error, 1e-8);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems.front().find("orientation error"), std::string::npos);
  EXPECT_TRUE(check_configuration(scene, ws, q, {.require_goal = false}).valid);
}

TEST(Validity, JointLimitsAreEnforcedWithRoundOffSlack) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  Eigen::VectorXd q = references()[1].q;
  q[0] = scene.robot.limits[0].upper + 1e-12;
  EXPECT_TRUE(check_configuration(scene, ws, q, {.require_goal = false}).joints_out_of_limits.empty());
  q[0] = scene.robot.limits[0].upper + 1e-6;
  const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false});
  ASSERT_EQ(report.joints_out_of_limits.size(), 1u);
  EXPECT_EQ(report.joints_out_of_limits.front(), 0);
  EXPECT_FALSE(report.valid);
}

TEST(Validity, TurningTheBaseDrivesLinksIntoTheWall) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  Eigen::VectorXd q = references()[1].q;
  q[0] += 0.2;  // swings L6 sideways out of the hole, into the first wall
  const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false});
  EXPECT_FALSE(report.valid);
  EXPECT_LT(report.obstacles[0].clearance, 0.0);
  EXPECT_EQ(report.min_clearance_obstacle, 0);
  EXPECT_FALSE(report.passages[0].inside && report.obstacles[0].clearance >= 0.0);
}

TEST(Validity, WrongPassageLinkIsReported) {
  Scene scene = load_sample("paper14");
  scene.passages[0].link = 2;  // L2 lies well before the first wall
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport report = check_configuration(scene, ws, references()[1].q);
  EXPECT_FALSE(report.valid);
  EXPECT_FALSE(report.passages[0].crosses);
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems.front().find("L2 does not cross wall1"), std::string::npos);
}

TEST(Validity, FoldedChainCollidesWithItself) {
  Scene scene = load_sample("paper14");
  scene.obstacles.clear();
  scene.passages.clear();
  KinematicsWorkspace ws(scene.robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  q[1] = 160 * M_PI / 180;  // P joints fold the chain back onto itself
  q[3] = 160 * M_PI / 180;
  const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false});
  EXPECT_LT(report.self_clearance, 0.0);
  EXPECT_FALSE(report.valid);
}

TEST(Validity, MarginIsRequiredClearance) {
  Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd q = references()[1].q;
  const double clearance = check_configuration(scene, ws, q).min_clearance;
  scene.solver.margin = clearance * 0.5;
  EXPECT_TRUE(check_configuration(scene, ws, q).valid);
  scene.solver.margin = clearance * 1.5;
  EXPECT_FALSE(check_configuration(scene, ws, q).valid);
}

// The self-clearance's pruning (least bound first) gives what measuring every pair in index order
// gives: the least distance and, among equal ones, the first pair. Random configurations, folded
// ones (colliding) and the straight chain (collinear links, where the bound is exact) of each scene.
TEST(Validity, SelfClearanceEqualsTheExhaustiveMinimum) {
  std::mt19937_64 rng(7);
  int colliding = 0;
  for (const Reference& ref : references()) {
    const Scene scene = load_sample(ref.scene);
    const Chain& chain = scene.robot;
    KinematicsWorkspace ws(chain);
    for (int k = 0; k < 400; ++k) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.dof());
      if (k > 0) {
        for (int i = 0; i < chain.dof(); ++i) {
          std::uniform_real_distribution<double> u(chain.limits[i].lower, chain.limits[i].upper);
          q[i] = u(rng);
        }
      }
      const ValidityReport report = check_configuration(scene, ws, q);
      double least = std::numeric_limits<double>::infinity();
      int first = -1, second = -1;
      const int links = chain.dof() + 1;
      for (int i = 0; i < links; ++i) {
        for (int j = i + 2; j < links; ++j) {
          const double d = segment_segment_distance({ws.points[i], ws.points[i + 1]}, {ws.points[j], ws.points[j + 1]})
                               .distance - 2.0 * chain.radius;
          if (d < least) {
            least = d;
            first = i;
            second = j;
          }
        }
      }
      ASSERT_EQ(report.self_clearance, least) << ref.scene << " configuration " << k;
      ASSERT_EQ(report.self_pair_first, first) << ref.scene << " configuration " << k;
      ASSERT_EQ(report.self_pair_second, second) << ref.scene << " configuration " << k;
      colliding += least < 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(colliding, 10);  // the comparison covers self-colliding configurations too
}

TEST(Validity, WrongSizeConfigurationIsAProblemNotACrash) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport report = check_configuration(scene, ws, Eigen::VectorXd::Zero(3));
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.problems.size(), 1u);
}

TEST(Validity, RotationAngleIsAccurateNearZeroAndPi) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (double angle : {1e-9, 1e-4, 0.5, 3.0, M_PI - 1e-7}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    EXPECT_NEAR(rotation_angle_between(I, R), angle, 1e-12 + 1e-9 * angle);
  }
}

}  // namespace
}  // namespace rrsim

namespace rrsim {
namespace {

TEST(Validity, StartIsCollisionFreeWithoutGoalAndPassages) {
  const Scene scene = load_sample("paper14");
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport free = check_configuration(scene, ws, *scene.start, {.require_goal = false, .require_passages = false});
  EXPECT_TRUE(free.valid) << (free.problems.empty() ? "" : free.problems.front());
  EXPECT_TRUE(free.passages.empty());
  const ValidityReport threaded = check_configuration(scene, ws, *scene.start, {.require_goal = false});
  EXPECT_FALSE(threaded.valid);  // the straight start threads nothing
}

}  // namespace
}  // namespace rrsim

namespace rrsim {
namespace {

// A chain that climbs over a small wall and comes back through its hole from the far side:
// L3 lies along the hole's axis, so the passage equations vanish, but the threading is backwards.
TEST(Validity, PassageFromTheFarSideIsRejected) {
  Scene scene;
  scene.robot = make_chain(parse_composition("P'P'P'"), {1.0, 0.8, 0.5, 0.5}, 0.02, {{-M_PI, M_PI}});
  scene.obstacles.push_back({"wall", make_wall(Vec3(0.5, 0, 0.5), Vec3::UnitX(), std::nullopt, 0.02,
                                               Vec2(0.3, 0.3), {{OpeningType::hole, Vec2::Zero(), 0.05}})});
  scene.passages.push_back({0, 3});
  KinematicsWorkspace ws(scene.robot);
  const Eigen::Vector3d q(M_PI / 2, M_PI / 2, M_PI / 2);
  const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false});
  ASSERT_EQ(report.passages.size(), 1u);
  EXPECT_TRUE(report.passages[0].crosses);
  EXPECT_TRUE(report.passages[0].inside);
  EXPECT_FALSE(report.passages[0].forward);
  EXPECT_GE(report.min_clearance, 0.0);
  EXPECT_FALSE(report.valid);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems.front().find("backwards"), std::string::npos);
}

}  // namespace
}  // namespace rrsim
