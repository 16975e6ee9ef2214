#include "rrsim/import/urdf_import.hpp"

#include "rrsim/import/input_error.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace rrsim {
namespace {

const std::filesystem::path kData = std::filesystem::path(RRSIM_SOURCE_DIR) / "tests/import/data/urdf";

using Axes = std::vector<JointAxis>;
constexpr JointAxis X = JointAxis::x, Y = JointAxis::y, Z = JointAxis::z;

TEST(LoadUrdf, ReadsTheHandWrittenArm) {
  const Chain chain = load_urdf(kData / "arm7.urdf");
  EXPECT_EQ(chain.axes, (Axes{Z, X, Y, Z, X, Y, Z}));
  const std::vector<double> lengths{0.1, 0.3, 0.25, 0.0, 0.2, 0.1, 0.08, 0.06};
  ASSERT_EQ(chain.lengths.size(), lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) EXPECT_NEAR(chain.lengths[i], lengths[i], 1e-15) << i;
  // base_link's cylinder (L0) is the widest; the world link's pedestal is not part of the chain.
  EXPECT_EQ(chain.radius, 0.05);
  const std::vector<JointLimit> limits{{-2.9, 2.9}, {-1.5, 1.5}, {-2.0, 2.0}, {-M_PI, M_PI},
                                       {-2.5, 2.5}, {-2.0, 2.0}, {-3.0, 3.0}};
  ASSERT_EQ(chain.limits.size(), limits.size());
  for (std::size_t i = 0; i < limits.size(); ++i) {
    EXPECT_EQ(chain.limits[i].lower, limits[i].lower) << i;
    EXPECT_EQ(chain.limits[i].upper, limits[i].upper) << i;
  }
  const Eigen::Matrix3d Rz90 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((chain.base.linear() - Rz90).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((chain.base.translation() - Eigen::Vector3d(1.0, 2.01, 0.0)).norm(), 1e-15);
}

TEST(LoadUrdf, PutsJointOnesRotationIntoTheBaseAndReadsTheToolFromTheLastCylinder) {
  const Chain chain = load_urdf(kData / "tilted3.urdf");
  EXPECT_EQ(chain.axes, (Axes{X, Z, Y}));
  const std::vector<double> lengths{0.2, 0.15, 0.1, 0.12};
  ASSERT_EQ(chain.lengths.size(), lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) EXPECT_NEAR(chain.lengths[i], lengths[i], 1e-15) << i;
  EXPECT_EQ(chain.radius, 0.03);
  EXPECT_EQ(chain.limits[1].lower, -0.5);
  EXPECT_EQ(chain.limits[2].upper, -1.0);
  const Eigen::Matrix3d Ry90 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((chain.base.linear() - Ry90).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((chain.base.translation() - Eigen::Vector3d(0.0, 0.0, 0.1)).norm(), 1e-15);
  // J1 sits where the URDF puts it: at the origin of joint 'a'.
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, Eigen::VectorXd::Zero(3));
  EXPECT_LT((ws.points[1] - Eigen::Vector3d(0.2, 0.0, 0.1)).norm(), 1e-15);
  EXPECT_LT((ws.points[4] - Eigen::Vector3d(0.2 + 0.15 + 0.1 + 0.12, 0.0, 0.1)).norm(), 1e-15);
}

TEST(LoadUrdf, TakesTheRadiusArgumentOverTheCylinders) {
  EXPECT_EQ(load_urdf(kData / "arm7.urdf", 0.011).radius, 0.011);
}

// A 3-joint chain l0 -j1- l1 -j2- l2 -j3- l3 -tool_joint- tool, one joint line each, so that a
// case can replace one joint and know its line. `extra` goes in before </robot>.
struct UrdfText {
  std::string j1 = R"(<joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/>)"
      R"(<origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>)"
      R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  std::string j2 = R"(<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>)"
      R"(<origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>)"
      R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  std::string j3 = R"(<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>)"
      R"(<origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>)"
      R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  std::string tool = R"(<joint name="tool_joint" type="fixed"><parent link="l3"/><child link="tool"/>)"
      R"(<origin xyz="0 0 0.1"/></joint>)";
  std::string l3 = R"(<link name="l3"/>)";
  std::string collision = R"(<collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.02" length="0.2"/>)"
      R"(</geometry></collision>)";
  std::string extra;

  std::string str() const {
    return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n<link name=\"l0\"/>\n" + j1 + "\n<link name=\"l1\">" +
           collision + "</link>\n" + j2 + "\n<link name=\"l2\"/>\n" + j3 + "\n" + l3 + "\n" + tool +
           "\n<link name=\"tool\"/>\n" + extra + "</robot>\n";
  }
};
constexpr int kLineOfJ3 = 8;

// The InputError that parse_urdf throws for `text`; fails the test if it does not throw.
std::optional<InputError> parse_error(const std::string& text, std::optional<double> radius = std::nullopt) {
  try {
    parse_urdf(text, "robot.urdf", radius);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for\n" << text;
  return std::nullopt;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(ParseUrdf, ReadsTheTemplate) {
  const Chain chain = parse_urdf(UrdfText{}.str(), "robot.urdf");
  EXPECT_EQ(chain.axes, (Axes{Z, X, Y}));
  EXPECT_EQ(chain.lengths, (std::vector<double>{0.1, 0.2, 0.2, 0.1}));
  EXPECT_EQ(chain.radius, 0.02);
}

struct RefusalCase {
  const char* what;
  std::string urdf;
  std::string field;
  std::string message;  // a substring of what()
  int line;
};

std::vector<RefusalCase> refusal_cases() {
  std::vector<RefusalCase> cases;
  auto with_j3 = [](const std::string& from, const std::string& to) {
    UrdfText t;
    t.j3 = replace(t.j3, from, to);
    return t.str();
  };
  cases.push_back({"prismatic", with_j3(R"(type="revolute")", R"(type="prismatic")"), "joint 'j3'",
                   "type prismatic is not supported", kLineOfJ3});
  cases.push_back({"floating", with_j3(R"(type="revolute")", R"(type="floating")"), "joint 'j3'",
                   "type floating is not supported", kLineOfJ3});
  cases.push_back({"planar", with_j3(R"(type="revolute")", R"(type="planar")"), "joint 'j3'",
                   "type planar is not supported", kLineOfJ3});
  cases.push_back({"oblique axis", with_j3(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="0 1 1"/>)"), "joint 'j3'",
                   "axis (0 1 1) is not +x, +y or +z of the link frame", kLineOfJ3});
  cases.push_back({"negative axis", with_j3(R"(<axis xyz="0 1 0"/>)", R"(<axis xyz="-1 0 0"/>)"), "joint 'j3'",
                   "axis (-1 0 0) is not +x, +y or +z of the link frame", kLineOfJ3});
  cases.push_back({"rotated origin", with_j3(R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0 0 0.2" rpy="0 0 0.1"/>)"),
                   "joint 'j3'", "origin is rotated by rpy (0 0 0.1)", kLineOfJ3});
  cases.push_back({"sideways offset", with_j3(R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0.01 0 0.2"/>)"),
                   "joint 'j3'", "origin xyz (0.01 0 0.2) is offset sideways", kLineOfJ3});
  cases.push_back({"backwards", with_j3(R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0 0 -0.2"/>)"), "joint 'j3'",
                   "points backwards along the parent's z", kLineOfJ3});
  cases.push_back({"empty limits", with_j3(R"(lower="-1" upper="1")", R"(lower="1" upper="-1")"), "joint 'j3'",
                   "limit lower 1 >= upper -1 (radians)", kLineOfJ3});
  {
    UrdfText t;
    t.j3 = replace(t.j3, "</joint>", R"(<mimic joint="j2" multiplier="1"/></joint>)");
    cases.push_back({"mimic", t.str(), "joint 'j3'", "mimics joint 'j2'", kLineOfJ3});
  }
  {
    UrdfText t;
    t.extra = R"(<link name="side"/><joint name="jx" type="revolute"><parent link="l2"/>)"
              R"(<child link="side"/><axis xyz="0 0 1"/>)"
              R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)"
              "\n";
    cases.push_back({"branch", t.str(), "link 'l2'", "branches into joints", 7});
  }
  {
    UrdfText t;
    t.tool = replace(t.tool, R"(<origin xyz="0 0 0.1"/>)", R"(<origin xyz="0 0 0.1" rpy="0.2 0 0"/>)");
    cases.push_back({"rotated tool", t.str(), "joint 'tool_joint'", "origin is rotated", 10});
  }
  {
    UrdfText t;
    t.tool.clear();
    std::string text = replace(t.str(), "<link name=\"tool\"/>\n", "");
    cases.push_back({"no tool length", text, "link 'l3'", "no fixed tool joint after J3 gives the tool length L3", 9});
  }
  {
    UrdfText t;
    t.tool.clear();
    t.l3 = R"(<link name="l3"><collision><origin xyz="0 0 0.2"/><geometry>)"
           R"(<cylinder radius="0.02" length="0.1"/></geometry></collision></link>)";
    std::string text = replace(t.str(), "<link name=\"tool\"/>\n", "");
    cases.push_back({"misplaced tool cylinder", text, "link 'l3'", "centred at (0 0 length/2)", 9});
  }
  {
    UrdfText t;
    t.collision.clear();
    cases.push_back({"no radius", t.str(), "robot", "no collision cylinder or sphere gives the link radius", 2});
  }
  {
    UrdfText t;
    t.j3 = replace(t.j3, R"(type="revolute")", R"(type="fixed")");
    cases.push_back({"two joints", t.str(), "robot", "joints: need 3 to 64 joints, got 2", 2});
  }
  cases.push_back({"no revolute joints", "<robot name=\"r\"><link name=\"a\"/></robot>", "robot",
                   "has no revolute joints", 1});
  cases.push_back({"not xml", "<robot name=\"r\"><link name=\"a\"></robot>", "", "not a valid URDF", 0});
  cases.push_back({"no robot", "<?xml version=\"1.0\"?><thing/>", "", "not a valid URDF", 0});
  cases.push_back({"no limit", with_j3(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)", ""), "",
                   "not a valid URDF", 0});
  cases.push_back({"dangling link", with_j3(R"(<child link="l3"/>)", R"(<child link="nowhere"/>)"), "",
                   "not a valid URDF", 0});
  return cases;
}

TEST(ParseUrdf, RefusesEachBrokenAssumptionNamingTheJointAndTheLine) {
  for (const RefusalCase& c : refusal_cases()) {
    SCOPED_TRACE(c.what);
    const std::optional<InputError> error = parse_error(c.urdf);
    if (!error) continue;
    const std::string what = error->what();
    EXPECT_EQ(error->field(), c.field) << what;
    EXPECT_EQ(error->file(), "robot.urdf");
    EXPECT_EQ(error->line(), c.line) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
    EXPECT_EQ(what.rfind("robot.urdf", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(ParseUrdf, SaysWhatUrdfdomRefused) {
  UrdfText t;
  t.j3 = replace(t.j3, R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)", "");
  const std::optional<InputError> error = parse_error(t.str());
  ASSERT_TRUE(error);
  // urdfdom's own reason, captured instead of printed to standard error.
  EXPECT_NE(std::string(error->what()).find("j3"), std::string::npos) << error->what();
}

TEST(ParseUrdf, RefusesABadRadiusArgument) {
  const std::optional<InputError> error = parse_error(UrdfText{}.str(), 0.0);
  ASSERT_TRUE(error);
  EXPECT_NE(std::string(error->what()).find("radius: must be finite and > 0 m"), std::string::npos) << error->what();
}

TEST(ParseUrdf, AcceptsRoundOffWhereZeroIsMeant) {
  UrdfText t;
  t.j3 = replace(t.j3, R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="1e-17 -2e-17 0.2" rpy="1e-16 0 0"/>)");
  t.j2 = replace(t.j2, R"(<axis xyz="1 0 0"/>)", R"(<axis xyz="1 6.1e-17 0"/>)");
  const Chain chain = parse_urdf(t.str(), "robot.urdf");
  EXPECT_EQ(chain.axes, (Axes{Z, X, Y}));
  EXPECT_EQ(chain.lengths[2], 0.2);
}

TEST(LoadUrdf, NamesAMissingFile) {
  try {
    load_urdf(kData / "no_such.urdf");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData / "no_such.urdf");
    EXPECT_NE(std::string(e.what()).find("cannot open the URDF file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rrsim
