#include "rrsim/export/urdf_export.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/urdf_import.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace rrsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

Chain paper14() {
  return make_chain(parse_composition("R P P' P P' P P' P P' P P' R P R"),
                    {0.2, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.05, 0.05, 0.12}, 0.02,
                    {{-170 * kDeg, 170 * kDeg}});
}

Chain random_chain(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> axis(0, 2);
  std::uniform_real_distribution<double> length(0.0, 0.5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(0.01, M_PI);
  std::vector<JointAxis> axes;
  std::vector<double> lengths;
  std::vector<JointLimit> limits;
  for (int i = 0; i < n; ++i) {
    axes.push_back(static_cast<JointAxis>(axis(rng)));
    const double a = angle(rng), b = angle(rng);
    limits.push_back({-a, i % 3 == 0 ? b : -a / 2});
  }
  for (int i = 0; i <= n; ++i) lengths.push_back(i % 6 == 1 ? 0.0 : length(rng));
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized().toRotationMatrix();
  base.translation() = 3.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  return make_chain(axes, lengths, std::uniform_real_distribution<double>(0.001, 0.1)(rng), limits, base);
}

void expect_same_chain(const Chain& a, const Chain& b) {
  EXPECT_EQ(a.axes, b.axes);
  ASSERT_EQ(a.lengths.size(), b.lengths.size());
  for (std::size_t i = 0; i < a.lengths.size(); ++i) EXPECT_NEAR(a.lengths[i], b.lengths[i], 1e-12) << "L" << i;
  EXPECT_EQ(a.radius, b.radius);
  ASSERT_EQ(a.limits.size(), b.limits.size());
  for (std::size_t i = 0; i < a.limits.size(); ++i) {
    EXPECT_EQ(a.limits[i].lower, b.limits[i].lower) << "J" << i + 1;
    EXPECT_EQ(a.limits[i].upper, b.limits[i].upper) << "J" << i + 1;
  }
  EXPECT_LT((a.base.linear() - b.base.linear()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.base.translation() - b.base.translation()).norm(), 1e-12);
}

Chain round_trip(const Chain& chain) { return parse_urdf(chain_to_urdf(chain, "test"), "exported.urdf"); }

TEST(UrdfRoundTrip, KeepsPaper14) {
  const Chain chain = paper14();
  const Chain back = round_trip(chain);
  expect_same_chain(chain, back);
  EXPECT_EQ(composition_string(back.axes), "R P P' P P' P P' P P' P P' R P R");
}

TEST(UrdfRoundTrip, KeepsRandomChainsAndTheirKinematics) {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> dof(3, 64);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Chain chain = random_chain(rng, trial == 0 ? 3 : trial == 1 ? 64 : dof(rng));
    const Chain back = round_trip(chain);
    expect_same_chain(chain, back);
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) q[i] = angle(rng);
    EXPECT_LT((tool_pose(chain, q).matrix() - tool_pose(back, q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(UrdfRoundTrip, KeepsARobotOfZeroLengthLinks) {
  const Chain chain = make_chain({JointAxis::z, JointAxis::x, JointAxis::y}, {0, 0, 0, 0}, 0.05, {{-1, 1}});
  const std::string urdf = chain_to_urdf(chain, "points");
  EXPECT_NE(urdf.find("<sphere radius=\"0.05\"/>"), std::string::npos);
  expect_same_chain(chain, round_trip(chain));
}

TEST(ChainToUrdf, WritesTheNamedLinksAndJoints) {
  const std::string urdf = chain_to_urdf(paper14(), "paper14");
  EXPECT_NE(urdf.find("<robot name=\"paper14\">"), std::string::npos);
  EXPECT_NE(urdf.find("<link name=\"base\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<joint name=\"base_joint\" type=\"fixed\">"), std::string::npos);
  for (int i = 0; i <= 14; ++i) {
    EXPECT_NE(urdf.find("<link name=\"link" + std::to_string(i) + "\">"), std::string::npos);
  }
  for (int i = 1; i <= 14; ++i) {
    EXPECT_NE(urdf.find("<joint name=\"joint" + std::to_string(i) + "\" type=\"revolute\">"), std::string::npos);
  }
  EXPECT_EQ(urdf.find("joint15"), std::string::npos);
  EXPECT_NE(urdf.find("<joint name=\"tool_joint\" type=\"fixed\">"), std::string::npos);
  EXPECT_NE(urdf.find("<link name=\"tool\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<cylinder radius=\"0.02\" length=\"0.15\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<origin xyz=\"0 0 0.075\" rpy=\"0 0 0\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("lower=\"-2.9670597283903604\" upper=\"2.9670597283903604\""), std::string::npos);
  EXPECT_NE(urdf.find("<axis xyz=\"0 1 0\"/>"), std::string::npos);
}

TEST(ChainToUrdf, EscapesTheRobotName) {
  const std::string urdf = chain_to_urdf(paper14(), "a&b <\"c\">");
  EXPECT_NE(urdf.find("<robot name=\"a&amp;b &lt;&quot;c&quot;&gt;\">"), std::string::npos);
  EXPECT_NO_THROW(parse_urdf(urdf, "escaped.urdf"));
}

}  // namespace
}  // namespace rrsim
