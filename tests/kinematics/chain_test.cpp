#include "rrsim/kinematics/chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace rrsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The message of the std::invalid_argument that `f` throws, or "" when it does not throw.
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string composition_error(std::string_view text) {
  return invalid_argument_message([&] { parse_composition(text); });
}

using Axes = std::vector<JointAxis>;
constexpr JointAxis X = JointAxis::x, Y = JointAxis::y, Z = JointAxis::z;

TEST(ParseComposition, ReadsTokensWithAndWithoutSpaces) {
  EXPECT_EQ(parse_composition("RPP'PP'RPR"), (Axes{Z, X, Y, X, Y, Z, X, Z}));
  EXPECT_EQ(parse_composition("R P P' PP'"), (Axes{Z, X, Y, X, Y}));
  EXPECT_EQ(parse_composition("  R  P'P  "), (Axes{Z, Y, X}));
  EXPECT_EQ(parse_composition("P"), (Axes{X}));
  EXPECT_EQ(parse_composition("P'"), (Axes{Y}));
  EXPECT_EQ(parse_composition("PP"), (Axes{X, X}));
}

TEST(ParseComposition, ReadsThePaperRobot) {
  const Axes axes = parse_composition("R P P' P P' P P' P P' P P' R P R");
  ASSERT_EQ(axes.size(), 14u);
  EXPECT_EQ(axes, (Axes{Z, X, Y, X, Y, X, Y, X, Y, X, Y, Z, X, Z}));
}

TEST(ParseComposition, NamesTheOffendingCharacterAndItsPosition) {
  EXPECT_EQ(composition_error("RPPQ"), "unexpected \"Q\" at position 4; expected R, P or P'");
  EXPECT_EQ(composition_error("R P Q"), "unexpected \"Q\" at position 5; expected R, P or P'");
  EXPECT_EQ(composition_error("Q"), "unexpected \"Q\" at position 1; expected R, P or P'");
  EXPECT_EQ(composition_error("R'"), "unexpected \"'\" at position 2; expected R, P or P'");
  EXPECT_EQ(composition_error("P''"), "unexpected \"'\" at position 3; expected R, P or P'");
  EXPECT_EQ(composition_error("P '"), "unexpected \"'\" at position 3; expected R, P or P'");
  EXPECT_EQ(composition_error("RPr"), "unexpected \"r\" at position 3; expected R, P or P'");
  EXPECT_EQ(composition_error("R,P"), "unexpected \",\" at position 2; expected R, P or P'");
  EXPECT_EQ(composition_error("R\tP"), "unexpected \"\\x09\" at position 2; expected R, P or P'");
}

TEST(ParseComposition, RefusesAnEmptyComposition) {
  EXPECT_EQ(composition_error(""), "empty composition; expected R, P or P'");
  EXPECT_EQ(composition_error("   "), "empty composition; expected R, P or P'");
}

TEST(CompositionString, WritesTokensSeparatedBySpacesAndReadsBack) {
  const Axes axes{Z, X, Y, X, Y, Z, X, Z};
  EXPECT_EQ(composition_string(axes), "R P P' P P' R P R");
  EXPECT_EQ(parse_composition(composition_string(axes)), axes);
  EXPECT_EQ(composition_string({}), "");
}

TEST(JointToken, MatchesTheAxes) {
  EXPECT_STREQ(joint_token(Z), "R");
  EXPECT_STREQ(joint_token(X), "P");
  EXPECT_STREQ(joint_token(Y), "P'");
  EXPECT_EQ(axis_vector(X), Eigen::Vector3d::UnitX());
  EXPECT_EQ(axis_vector(Y), Eigen::Vector3d::UnitY());
  EXPECT_EQ(axis_vector(Z), Eigen::Vector3d::UnitZ());
}

// A valid 3-joint chain to start each error case from.
struct ChainArgs {
  Axes axes{Z, X, Y};
  std::vector<double> lengths{0.1, 0.2, 0.3, 0.4};
  double radius = 0.02;
  std::vector<JointLimit> limits{{-1.0, 1.0}};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();

  std::string error() const {
    return invalid_argument_message([&] { make_chain(axes, lengths, radius, limits, base); });
  }
};

TEST(MakeChain, BuildsAValidChain) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(1, 2, 3)).rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
  const Chain chain = make_chain({Z, X, Y}, {0.1, 0.2, 0.0, 0.4}, 0.02, {{-1.0, 1.0}}, base);
  EXPECT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.axes, (Axes{Z, X, Y}));
  EXPECT_EQ(chain.lengths, (std::vector<double>{0.1, 0.2, 0.0, 0.4}));
  EXPECT_EQ(chain.radius, 0.02);
  ASSERT_EQ(chain.limits.size(), 3u);
  for (const JointLimit& limit : chain.limits) {
    EXPECT_EQ(limit.lower, -1.0);
    EXPECT_EQ(limit.upper, 1.0);
  }
  EXPECT_TRUE(chain.base.isApprox(base, 0.0));
  EXPECT_DOUBLE_EQ(chain.reach(), 0.7);
}

TEST(MakeChain, KeepsOneLimitPairPerJoint) {
  const Chain chain = make_chain({Z, X, Y}, {0.1, 0.2, 0.3, 0.4}, 0.02, {{-1.0, 1.0}, {-2.0, 0.5}, {0.0, 3.0}});
  ASSERT_EQ(chain.limits.size(), 3u);
  EXPECT_EQ(chain.limits[1].lower, -2.0);
  EXPECT_EQ(chain.limits[1].upper, 0.5);
  EXPECT_EQ(chain.limits[2].lower, 0.0);
  EXPECT_EQ(chain.limits[2].upper, 3.0);
}

TEST(MakeChain, AcceptsThreeToSixtyFourJoints) {
  for (const int n : {3, 64}) {
    ChainArgs args;
    args.axes.assign(n, X);
    args.lengths.assign(n + 1, 0.1);
    EXPECT_EQ(args.error(), "") << n;
  }
}

TEST(MakeChain, NamesTheJointCount) {
  ChainArgs args;
  args.axes = {Z, X};
  args.lengths = {0.1, 0.2, 0.3};
  EXPECT_EQ(args.error(), "joints: need 3 to 64 joints, got 2");
  args.axes.assign(65, Z);
  args.lengths.assign(66, 0.1);
  EXPECT_EQ(args.error(), "joints: need 3 to 64 joints, got 65");
}

TEST(MakeChain, NamesTheLengthCount) {
  ChainArgs args;
  args.axes.assign(14, Z);
  args.lengths.assign(14, 0.1);
  EXPECT_EQ(args.error(), "links: need 15 lengths (L0..L14), got 14");
}

TEST(MakeChain, NamesTheBadLength) {
  ChainArgs args;
  args.lengths[2] = -0.1;
  EXPECT_EQ(args.error(), "links[2]: length of L2 must be finite and >= 0 m, got -0.1");
  args.lengths[2] = kNaN;
  EXPECT_EQ(args.error().rfind("links[2]: ", 0), 0u) << args.error();
  args.lengths[2] = 0.0;
  args.lengths[3] = kInf;
  EXPECT_EQ(args.error(), "links[3]: length of L3 must be finite and >= 0 m, got inf");
}

TEST(MakeChain, NamesTheBadRadius) {
  for (const double radius : {0.0, -0.01, kInf, kNaN}) {
    ChainArgs args;
    args.radius = radius;
    EXPECT_EQ(args.error().rfind("radius: must be finite and > 0 m, got ", 0), 0u) << args.error();
  }
}

TEST(MakeChain, NamesTheLimitCount) {
  ChainArgs args;
  args.limits = {{-1, 1}, {-1, 1}};
  EXPECT_EQ(args.error(), "limits: need one pair for all joints or 3 pairs, got 2");
  args.limits = {};
  EXPECT_EQ(args.error(), "limits: need one pair for all joints or 3 pairs, got 0");
}

TEST(MakeChain, NamesTheBadLimitPair) {
  const double ten = 10.0 * M_PI / 180.0;
  ChainArgs args;
  args.limits = {{-1, 1}, {-1, 1}, {ten, -ten}};
  EXPECT_EQ(args.error(), "limits[2] (J3): lower 0.174533 rad (10 deg) >= upper -0.174533 rad (-10 deg)");
  args.limits = {{0.5, 0.5}};
  EXPECT_EQ(args.error().rfind("limits: lower 0.5 rad", 0), 0u) << args.error();
  args.limits = {{-1, 1}, {-kInf, 1}, {-1, 1}};
  EXPECT_EQ(args.error().rfind("limits[1] (J2): limits must be finite", 0), 0u) << args.error();
  args.limits = {{-1, 1}, {-1, kNaN}, {-1, 1}};
  EXPECT_EQ(args.error().rfind("limits[1] (J2): limits must be finite", 0), 0u) << args.error();
}

TEST(MakeChain, RefusesABaseThatIsNotARigidTransform) {
  ChainArgs args;
  args.base.linear() = Eigen::Vector3d(1.0, 1.0, 2.0).asDiagonal();
  EXPECT_EQ(args.error().rfind("base: rotation is not a proper rotation", 0), 0u) << args.error();
  args.base.linear() = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  EXPECT_EQ(args.error().rfind("base: rotation is not a proper rotation", 0), 0u) << args.error();
  args.base = Eigen::Isometry3d::Identity();
  args.base.translation().x() = kNaN;
  EXPECT_EQ(args.error(), "base: pose is not finite");
}

Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

TEST(Rpy, IsFixedAxisRollPitchYaw) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d rpy(angle(rng), angle(rng), angle(rng));
    const Eigen::Matrix3d expected = rz(rpy.z()) * ry(rpy.y()) * rx(rpy.x());
    EXPECT_LT((rpy_to_rotation(rpy) - expected).cwiseAbs().maxCoeff(), 1e-15) << rpy.transpose();
  }
  // A pure yaw of 90 degrees maps x onto y.
  EXPECT_LT((rpy_to_rotation({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(Rpy, RoundTripsAnglesInThePrincipalRange) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI + 1e-9, M_PI - 1e-9);
  std::uniform_real_distribution<double> pitch(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Eigen::Vector3d back = rotation_to_rpy(rpy_to_rotation(rpy));
    EXPECT_LT((back - rpy).cwiseAbs().maxCoeff(), 1e-11) << rpy.transpose() << " -> " << back.transpose();
  }
}

TEST(Rpy, RoundTripsRotationsIncludingGimbalLock) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double lock = M_PI / 2;
  const double pitches[] = {lock, -lock, lock - 1e-13, -lock + 1e-13, lock - 1e-9, lock - 1e-6, 0.0};
  for (int k = 0; k < 500; ++k) {
    const double p = k < 350 ? pitches[k % 7] : angle(rng);
    const Eigen::Matrix3d R = rpy_to_rotation({angle(rng), p, angle(rng)});
    const Eigen::Vector3d rpy = rotation_to_rpy(R);
    EXPECT_LT((rpy_to_rotation(rpy) - R).cwiseAbs().maxCoeff(), 1e-14) << "pitch " << p;
    EXPECT_LE(std::abs(rpy.y()), lock + 1e-15);
    if (p == lock || p == -lock) {
      EXPECT_EQ(rpy.z(), 0.0) << "at the lock, yaw is set to 0";
    }
  }
}

}  // namespace
}  // namespace rrsim
