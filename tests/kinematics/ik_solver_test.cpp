// The IK solver on the reference scenes: every method reaches a valid solution from the
// scene's start, every solution passes the one validity test, and --all gives distinct
// solutions sorted by clearance.

#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/scene_generator.hpp"

#include "sample_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rrsim {
namespace {

using testing::load_sample;

void expect_valid_solutions(const Scene& scene, const IkResult& result, const std::string& what) {
  ASSERT_FALSE(result.solutions.empty()) << what << ": " << result.failure;
  KinematicsWorkspace ws(scene.robot);
  for (const IkSolution& s : result.solutions) {
    const ValidityReport report = check_configuration(scene, ws, s.q);
    EXPECT_TRUE(report.valid) << what << ": " << (report.problems.empty() ? "" : report.problems.front());
    EXPECT_LE(report.position_error, 1e-8) << what;
    EXPECT_LE(report.orientation_error, 1e-8) << what;
    EXPECT_GE(report.min_clearance, scene.solver.margin) << what;
  }
}

TEST(IkSolver, AutoSolvesEveryReferenceScene) {
  for (const char* name : {"paper12", "paper14", "six"}) {
    const Scene scene = load_sample(name);
    const IkResult result = solve_ik(scene);
    expect_valid_solutions(scene, result, name);
    EXPECT_LE(result.iterations, 20) << name;
    EXPECT_FALSE(result.plan.empty());
  }
}

TEST(IkSolver, NewtonFromTheAnalyticStartSolvesEveryReferenceScene) {
  for (const char* name : {"paper12", "paper14", "six"}) {
    const Scene scene = load_sample(name);
    const IkResult result = solve_ik(scene, {.method = IkMethod::newton});
    expect_valid_solutions(scene, result, name);
  }
}

TEST(IkSolver, PureSweepsSolveThePaperScenesLinearly) {
  for (const char* name : {"paper12", "paper14"}) {
    const Scene scene = load_sample(name);
    const IkResult result = solve_ik(scene, {.method = IkMethod::semi, .record_history = true});
    expect_valid_solutions(scene, result, std::string(name) + " semi");
    ASSERT_GE(result.history.size(), 10u) << name;
    // Linear convergence: over the last ten sweeps the residual shrinks by a steady factor below one.
    const auto& h = result.history;
    const double rate = std::pow(h[h.size() - 1] / h[h.size() - 11], 0.1);
    EXPECT_LT(rate, 0.9) << name;
    EXPECT_GT(rate, 0.05) << name;
  }
}

TEST(IkSolver, AllSolutionsAreDistinctAndSortedByClearance) {
  const Scene scene = load_sample("paper14");
  const IkResult result = solve_ik(scene, {.all = true});
  expect_valid_solutions(scene, result, "paper14 --all");
  EXPECT_GE(result.solutions.size(), 2u);
  for (std::size_t a = 0; a < result.solutions.size(); ++a) {
    if (a > 0) {
      EXPECT_GE(result.solutions[a - 1].report.min_clearance, result.solutions[a].report.min_clearance);
    }
    for (std::size_t b = a + 1; b < result.solutions.size(); ++b) {
      EXPECT_GT((result.solutions[a].q - result.solutions[b].q).cwiseAbs().maxCoeff(), 1e-3);
    }
  }
}

TEST(IkSolver, TouchedBallBecomesAContactLimit) {
  // In `six` the first candidate's L15 runs through the ball; the contact round moves it out.
  const Scene scene = load_sample("six");
  const IkResult result = solve_ik(scene);
  expect_valid_solutions(scene, result, "six");
  KinematicsWorkspace ws(scene.robot);
  const ValidityReport report = check_configuration(scene, ws, result.solutions.front().q);
  for (const ObstacleClearance& c : report.obstacles) {
    if (!std::holds_alternative<Wall>(scene.obstacles[c.obstacle].shape)) {
      EXPECT_GT(c.clearance, 0.0);
    }
  }
}

// Generated seed 78: 10 joints against the pose and two thin holes, 10 equations; the
// links through both opening centres and the pose have no exact common solution (Newton stops
// some 6e-5 from it), but the openings' play allows one (the scene was built around one). The
// nearest candidate converged on the pose alone is valid, threading included.
TEST(IkSolver, NearestCandidateOnThePoseAloneWhenThePassageCentresOverconstrain) {
  const GeneratedScene generated = generate_feasible_scene(78);
  ASSERT_EQ(generated.scene.robot.dof(), 10);
  const IkResult result = solve_ik(generated.scene);
  expect_valid_solutions(generated.scene, result, "generated seed 78");
  ASSERT_FALSE(result.solutions.empty());
  EXPECT_EQ(result.solutions.front().branch, "the nearest candidate converged on the pose alone");
}

// Generated seed 5987: 10 joints, L4 through a thin gap and L7 through a thin hole; the analytic
// blocks take nine of the ten joints (the gap J4, the hole J6 and J7, the position J2, J3 and J5,
// the wrist). Every candidate from every initial value converges refused; the openings' play
// allows a solution (the scene was built around one), which the goal repair reaches by small
// motions that keep the pose. (Seed 1875 was this test's scene until the backbone laid from the
// zero configuration solved it.)
TEST(IkSolver, RefusedCandidateRepairedOnThePoseWhereNoJointIsLeftToSpare) {
  const GeneratedScene generated = generate_feasible_scene(5987);
  ASSERT_EQ(generated.scene.robot.dof(), 10);
  ASSERT_EQ(generated.scene.passages.size(), 2u);
  ASSERT_EQ(generated.scene.passages.front().link, 4);
  const IkResult result = solve_ik(generated.scene);
  expect_valid_solutions(generated.scene, result, "generated seed 5987");
  ASSERT_FALSE(result.solutions.empty()) << result.failure;
  EXPECT_EQ(result.solutions.front().branch, "a refused candidate repaired on the goal pose");
  EXPECT_GT(result.solutions.front().iterations, 0);  // the repair's steps and its polish on the pose
  KinematicsWorkspace ws(generated.scene.robot);
  const ValidityReport report = check_configuration(generated.scene, ws, result.solutions.front().q);
  ASSERT_EQ(report.passages.size(), 2u);
  for (const auto& passage : report.passages) EXPECT_TRUE(passage.crosses && passage.inside && passage.forward);
}

// Generated seed 234: its start bends J3 back (-90 degrees), and the backbone laid from it folds
// the arm (J3 at its limit, -170), from which no candidate comes out valid; the arm was made bent
// forward (J3 at +95). The backbone laid from the zero configuration instead solves it.
TEST(IkSolver, BackboneLaidFromZerosWhereTheStartFoldsTheArm) {
  const GeneratedScene generated = generate_feasible_scene(234);
  ASSERT_TRUE(generated.scene.start.has_value());
  ASSERT_LT((*generated.scene.start)[2], -1.5);
  ASSERT_GT(generated.q_made_from[2], 1.5);
  const IkResult result = solve_ik(generated.scene);
  expect_valid_solutions(generated.scene, result, "generated seed 234");
  ASSERT_FALSE(result.solutions.empty()) << result.failure;
  EXPECT_EQ(result.solutions.front().branch.rfind("start 5: ", 0), 0u) << result.solutions.front().branch;
  EXPECT_GT(result.solutions.front().q[2], 1.5);  // J3 bent forward, as the arm was made
}

// Generated seed 2346: from every initial value the branch of the smallest increments comes out
// refused (L8 in a ball); --all, which tries every branch combination of the first, found the
// solution that auto missed. Auto now tries them too before it gives up.
TEST(IkSolver, AutoTriesEveryBranchOfTheFirstInitialValueBeforeItGivesUp) {
  const GeneratedScene generated = generate_feasible_scene(2346);
  const IkResult result = solve_ik(generated.scene);
  expect_valid_solutions(generated.scene, result, "generated seed 2346");
  ASSERT_FALSE(result.solutions.empty()) << result.failure;
  EXPECT_EQ(result.solutions.front().branch.rfind("every branch of start 0: ", 0), 0u) << result.solutions.front().branch;
  IkOptions all;
  all.all = true;
  EXPECT_FALSE(solve_ik(generated.scene, all).solutions.empty());
}

TEST(IkSolver, UnreachableGoalFailsWithAReason) {
  Scene scene = load_sample("paper14");
  scene.goal->position = Eigen::Vector3d(5.0, 0.0, 0.5);  // beyond the 2.07 m reach
  const IkResult result = solve_ik(scene);
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_NE(result.failure.find("beyond the robot's reach"), std::string::npos) << result.failure;
}

TEST(IkSolver, UnreachableOrientationNamesTheConstraint) {
  Scene scene = load_sample("paper14");
  scene.obstacles.clear();
  scene.passages.clear();
  scene.goal->position = Eigen::Vector3d(0.0, 0.0, 2.0);  // within the 2.07 m reach, but not with the tool sideways
  scene.goal->rotation = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));  // tool sideways
  const IkResult result = solve_ik(scene);
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_NE(result.failure.find("could not be met"), std::string::npos) << result.failure;
  EXPECT_NE(result.failure.find("best residual"), std::string::npos) << result.failure;
}

TEST(IkSolver, PositionOnlyGoal) {
  Scene scene = load_sample("paper14");
  scene.goal->rotation.reset();
  const IkResult result = solve_ik(scene);
  expect_valid_solutions(scene, result, "paper14 position only");
}

}  // namespace
}  // namespace rrsim

namespace rrsim {
namespace {

TEST(IkSolver, PassagesAreChosenAutomaticallyWhenTheSceneHasNone) {
  for (const char* name : {"paper12", "paper14", "six"}) {
    Scene scene = testing::load_sample(name);
    const std::size_t walls = scene.passages.size();
    scene.passages.clear();
    const IkResult result = solve_ik(scene);
    ASSERT_FALSE(result.solutions.empty()) << name << ": " << result.failure;
    EXPECT_NE(result.passages.find("chosen automatically"), std::string::npos) << name;
    // Every wall between base and goal is threaded by the solution, as the validity test checks.
    EXPECT_EQ(result.solutions.front().report.passages.size(), walls) << name;
    for (const PassageCheck& p : result.solutions.front().report.passages) {
      EXPECT_TRUE(p.crosses && p.inside && p.forward) << name;
    }
  }
}

}  // namespace
}  // namespace rrsim
