#include "rrsim/kinematics/newton_solver.hpp"

#include "rrsim/kinematics/validity.hpp"
#include "sample_scenes.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rrsim {
namespace {

using testing::load_sample;
using testing::references;

TEST(NewtonSolver, ConvergesQuadraticallyNearTheReference) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.03);
  for (const auto& ref : references()) {
    const Scene scene = load_sample(ref.scene);
    const ConstraintEquations eq = make_equations(scene);
    NewtonWorkspace ws(scene.robot, eq);
    Eigen::VectorXd q0 = ref.q;
    for (int i = 0; i < q0.size(); ++i) q0[i] += noise(rng);
    const SolveResult result = solve_newton(scene.robot, eq, ws, q0, {.record_history = true});
    ASSERT_EQ(result.status, SolveStatus::converged) << ref.scene;
    EXPECT_LE(result.iterations, 12) << ref.scene;
    EXPECT_LE(result.position_residual, 1e-9);
    EXPECT_LE(result.orientation_residual, 1e-9);
    // Quadratic: the last steps shrink the residual by far more than a constant factor.
    const auto& h = result.history;
    ASSERT_GE(h.size(), 3u);
    EXPECT_LT(h[h.size() - 1], 1e-3 * h[h.size() - 3]) << ref.scene;
    KinematicsWorkspace kin(scene.robot);
    const ValidityReport report = check_configuration(scene, kin, result.q);
    EXPECT_TRUE(report.valid) << ref.scene << ": " << (report.problems.empty() ? "" : report.problems.front());
  }
}

TEST(NewtonSolver, ReportsFailureHonestlyOnAnUnreachableGoal) {
  Scene scene = load_sample("paper14");
  scene.goal->position = Eigen::Vector3d(10.0, 0.0, 0.0);  // far beyond the reach of 2.2 m
  const ConstraintEquations eq = make_equations(scene);
  NewtonWorkspace ws(scene.robot, eq);
  const SolveResult result = solve_newton(scene.robot, eq, ws, references()[1].q, {.max_iterations = 40});
  EXPECT_NE(result.status, SolveStatus::converged);
  EXPECT_GT(result.position_residual, 7.0);
}

TEST(NewtonSolver, KeepsJointLimits) {
  const Scene scene = load_sample("paper14");
  const ConstraintEquations eq = make_equations(scene);
  NewtonWorkspace ws(scene.robot, eq);
  const SolveResult result = solve_newton(scene.robot, eq, ws, Eigen::VectorXd::Zero(14), {.max_iterations = 60});
  for (int i = 0; i < 14; ++i) {
    EXPECT_GE(result.q[i], scene.robot.limits[i].lower);
    EXPECT_LE(result.q[i], scene.robot.limits[i].upper);
  }
}

}  // namespace
}  // namespace rrsim
