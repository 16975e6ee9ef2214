#include "rrsim/kinematics/jacobian.hpp"

#include "random_chains.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace rrsim {
namespace {

using test::random_chain;
using test::random_q;

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;

// Position and orientation of a point rigidly attached to link `link` at arc length `s`.
struct PointFrame {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};

PointFrame point_frame(const Chain& chain, KinematicsWorkspace& ws, const Eigen::VectorXd& q, int link, double s) {
  forward_kinematics(chain, ws, q);
  return {ws.points[link] + s * ws.rotations[link].col(2), ws.rotations[link]};
}

// Central differences: linear velocity of the point, and the angular velocity as the rotation
// vector of R(q + h) R(q - h)^T over 2h.
Eigen::MatrixXd finite_difference_jacobian(const Chain& chain, const Eigen::VectorXd& q, int link, double s) {
  KinematicsWorkspace ws(chain);
  Eigen::MatrixXd J(6, chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += kStep;
    minus[i] -= kStep;
    const PointFrame a = point_frame(chain, ws, plus, link, s);
    const PointFrame b = point_frame(chain, ws, minus, link, s);
    const Eigen::AngleAxisd delta(a.R * b.R.transpose());
    J.col(i).head<3>() = (a.p - b.p) / (2 * kStep);
    J.col(i).tail<3>() = delta.axis() * delta.angle() / (2 * kStep);
  }
  return J;
}

TEST(ToolJacobian, EqualsFiniteDifferences) {
  std::mt19937 rng(101);
  std::uniform_int_distribution<int> dof(3, 20);
  for (int trial = 0; trial < 300; ++trial) {
    const Chain chain = random_chain(rng, dof(rng), 0.3);
    const Eigen::VectorXd q = random_q(rng, chain.dof());
    KinematicsWorkspace ws(chain);
    forward_kinematics(chain, ws, q);
    Eigen::MatrixXd J(6, chain.dof());
    tool_jacobian(chain, ws, J);
    const Eigen::MatrixXd expected = finite_difference_jacobian(chain, q, chain.dof(), chain.lengths.back());
    EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), kTolerance) << "trial " << trial << "\n" << J - expected;
  }
}

TEST(LinkPointJacobian, EqualsFiniteDifferencesAndIsZeroForDistalJoints) {
  std::mt19937 rng(202);
  std::uniform_int_distribution<int> dof(3, 20);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Chain chain = random_chain(rng, dof(rng), 0.3);
    const int n = chain.dof();
    const Eigen::VectorXd q = random_q(rng, n);
    const int link = std::uniform_int_distribution<int>(0, n)(rng);
    const double s = fraction(rng) * chain.lengths[link];
    KinematicsWorkspace ws(chain);
    forward_kinematics(chain, ws, q);
    Eigen::MatrixXd J = Eigen::MatrixXd::Constant(6, n, 42.0);
    link_point_jacobian(chain, ws, link, s, J);
    const Eigen::MatrixXd expected = finite_difference_jacobian(chain, q, link, s);
    EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), kTolerance) << "trial " << trial << " link " << link;
    EXPECT_TRUE(J.rightCols(n - link).isZero(0.0)) << "trial " << trial << " link " << link;
  }
}

TEST(LinkPointJacobian, OfTheTipOfTheLastLinkIsTheToolJacobian) {
  std::mt19937 rng(303);
  const Chain chain = random_chain(rng, 12, 0.3);
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, random_q(rng, 12));
  Eigen::MatrixXd tool(6, 12), point(6, 12);
  tool_jacobian(chain, ws, tool);
  link_point_jacobian(chain, ws, 12, chain.lengths[12], point);
  EXPECT_LT((tool - point).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(LinkPointJacobian, OfLinkZeroIsZero) {
  std::mt19937 rng(404);
  const Chain chain = random_chain(rng, 7, 0.3);
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, random_q(rng, 7));
  Eigen::MatrixXd J = Eigen::MatrixXd::Ones(6, 7);
  link_point_jacobian(chain, ws, 0, chain.lengths[0] / 2, J);
  EXPECT_TRUE(J.isZero(0.0));
}

TEST(Jacobian, WritesIntoABlockOfALargerMatrix) {
  std::mt19937 rng(505);
  const Chain chain = random_chain(rng, 5, 0.3);
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, random_q(rng, 5));
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(12, 5);
  tool_jacobian(chain, ws, big.bottomRows(6));
  Eigen::MatrixXd alone(6, 5);
  tool_jacobian(chain, ws, alone);
  EXPECT_EQ(big.bottomRows(6), alone);
  EXPECT_TRUE(big.topRows(6).isZero(0.0));
}

TEST(Jacobian, RefusesWrongSizesAndLinks) {
  std::mt19937 rng(606);
  const Chain chain = random_chain(rng, 5, 0.3);
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, random_q(rng, 5));
  Eigen::MatrixXd wrong_cols(6, 4), wrong_rows(3, 5), right(6, 5);
  EXPECT_THROW(tool_jacobian(chain, ws, wrong_cols), std::invalid_argument);
  EXPECT_THROW(tool_jacobian(chain, ws, wrong_rows), std::invalid_argument);
  EXPECT_THROW(link_point_jacobian(chain, ws, 2, 0.0, wrong_cols), std::invalid_argument);
  EXPECT_THROW(link_point_jacobian(chain, ws, -1, 0.0, right), std::invalid_argument);
  EXPECT_THROW(link_point_jacobian(chain, ws, 6, 0.0, right), std::invalid_argument);
  EXPECT_NO_THROW(link_point_jacobian(chain, ws, 5, 0.0, right));
}

}  // namespace
}  // namespace rrsim
