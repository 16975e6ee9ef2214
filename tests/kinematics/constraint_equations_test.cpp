#include "rrsim/kinematics/constraint_equations.hpp"

#include "sample_scenes.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rrsim {
namespace {

using testing::load_sample;
using testing::references;

TEST(ConstraintEquations, VanishAtTheReferenceConfigurations) {
  for (const auto& ref : references()) {
    const Scene scene = load_sample(ref.scene);
    const ConstraintEquations eq = make_equations(scene);
    EXPECT_EQ(eq.passages.size(), scene.passages.size());
    KinematicsWorkspace ws(scene.robot);
    forward_kinematics(scene.robot, ws, ref.q);
    Eigen::VectorXd r(eq.rows());
    evaluate_residual(eq, ws, r);
    // The pose rows vanish exactly; the passages were built so the links pass near the centres.
    EXPECT_LT(r.head<6>().norm(), 1e-8) << ref.scene;
    for (std::size_t k = 0; k < eq.passages.size(); ++k) {
      EXPECT_LT(r.segment(eq.passage_row(k), eq.passages[k].rows()).norm(), 0.03) << ref.scene << " passage " << k;
    }
  }
}

TEST(ConstraintEquations, ModelsFollowTheWalls) {
  const Scene six = load_sample("six");
  const ConstraintEquations eq = make_equations(six);
  ASSERT_EQ(eq.passages.size(), 4u);
  EXPECT_EQ(eq.passages[0].model, PassageModel::thin_hole);
  EXPECT_EQ(eq.passages[1].model, PassageModel::thick_hole);
  EXPECT_EQ(eq.passages[2].model, PassageModel::thin_gap);
  EXPECT_EQ(eq.passages[3].model, PassageModel::thick_gap);
  EXPECT_EQ(eq.rows(), 6 + 2 + 4 + 1 + 2);
}

TEST(ConstraintEquations, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (const auto& ref : references()) {
    const Scene scene = load_sample(ref.scene);
    const ConstraintEquations eq = make_equations(scene);
    const int n = scene.robot.dof();
    KinematicsWorkspace ws(scene.robot);
    Eigen::VectorXd r_plus(eq.rows()), r_minus(eq.rows());
    Eigen::MatrixXd J(eq.rows(), n);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd q = ref.q;
      for (int i = 0; i < n; ++i) q[i] += noise(rng);
      forward_kinematics(scene.robot, ws, q);
      evaluate_jacobian(eq, scene.robot, ws, J);
      Eigen::VectorXd r0(eq.rows());
      evaluate_residual(eq, ws, r0);
      const double h = 1e-6;
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        forward_kinematics(scene.robot, ws, qp);
        evaluate_residual(eq, ws, r_plus);
        forward_kinematics(scene.robot, ws, qm);
        evaluate_residual(eq, ws, r_minus);
        const Eigen::VectorXd numeric = (r_plus - r_minus) / (2 * h);
        // Orientation rows use d log = omega, exact only at the solution: compare them loosely.
        const Eigen::VectorXd difference = J.col(j) - numeric;
        EXPECT_LT(difference.head<3>().norm(), 1e-6) << ref.scene << " joint " << j;
        EXPECT_LT(difference.segment<3>(3).norm(), 0.6 * (r0.segment<3>(3).norm() + 1e-6)) << ref.scene;
        EXPECT_LT(difference.tail(eq.rows() - 6).norm(), 1e-5 * (1.0 + numeric.tail(eq.rows() - 6).norm()))
            << ref.scene << " joint " << j;
      }
    }
  }
}

TEST(ConstraintEquations, RotationLogIsAccurateEverywhere) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (double angle : {0.0, 1e-9, 1e-5, 0.3, 2.0, M_PI - 1e-5, M_PI - 1e-9}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 axis = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const Vec3 w = rotation_log(R);
      EXPECT_NEAR(w.norm(), angle, 1e-9);
      if (angle > 1e-6) {
        EXPECT_LT((w.normalized() - axis).norm(), 1e-5) << angle;
      }
    }
  }
}

}  // namespace
}  // namespace rrsim
