// Scene loading (spec section 2): the shared reference scenes read back field by field,
// defaults as rrcheck applies them, and a catalogue of broken scenes, each rejected with an
// InputError that names the file, the line and the field of the problem.

#include "rrsim/import/scene_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "rrsim/import/input_error.hpp"

namespace rrsim {
namespace {

namespace fs = std::filesystem;

const fs::path kShared = RRSIM_SHARED_DIR;
const fs::path kData = fs::path(RRSIM_SOURCE_DIR) / "tests" / "import" / "data" / "scenes";
// Inline scenes are named as if they sat next to the fixtures, so relative mesh paths resolve there.
const fs::path kInline = kData / "inline.yaml";
constexpr double kDeg = M_PI / 180.0;
constexpr double kTight = 1e-12;

// R = Rz(y) Ry(p) Rx(r), built here independently of the library's rpy_to_rotation.
Eigen::Matrix3d rpy_degrees(double r, double p, double y) {
  return (Eigen::AngleAxisd(y * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(p * kDeg, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(r * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

const Wall& wall_of(const Scene& scene, std::size_t k) { return std::get<Wall>(scene.obstacles.at(k).shape); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Relations every wall must satisfy, whatever the file said.
void expect_wall_frame(const Wall& wall, const Eigen::Vector3d& declared_normal) {
  EXPECT_NEAR(wall.normal.norm(), 1.0, kTight);
  EXPECT_NEAR(wall.u.norm(), 1.0, kTight);
  EXPECT_NEAR(wall.v.norm(), 1.0, kTight);
  EXPECT_NEAR(wall.u.dot(wall.normal), 0.0, kTight);
  EXPECT_NEAR(wall.v.dot(wall.normal), 0.0, kTight);
  EXPECT_TRUE(wall.u.isApprox(wall.v.cross(wall.normal), kTight));
  EXPECT_TRUE(wall.normal.isApprox(declared_normal.normalized(), kTight));
  for (const Opening& o : wall.openings) {
    EXPECT_GT(o.half_width, 0.0);
    EXPECT_LT(std::abs(o.at.x()) + o.half_width, wall.size.x() / 2.0);
    if (o.type == OpeningType::hole) {
      EXPECT_LT(std::abs(o.at.y()) + o.half_width, wall.size.y() / 2.0);
    }
  }
}

void expect_uniform_limits(const Chain& robot, double degrees) {
  ASSERT_EQ(static_cast<int>(robot.limits.size()), robot.dof());
  for (const JointLimit& limit : robot.limits) {
    EXPECT_DOUBLE_EQ(limit.lower, -degrees * kDeg);
    EXPECT_DOUBLE_EQ(limit.upper, degrees * kDeg);
  }
}

// ------------------------------------------------------------------ InputError

TEST(InputError, WhatNamesFileLineFieldAndMessage) {
  const InputError error("scenes/a.yaml", 12, "obstacles[1].radius", "expected a number >= 0 m, found -1");
  EXPECT_STREQ(error.what(), "scenes/a.yaml:12: obstacles[1].radius: expected a number >= 0 m, found -1");
  EXPECT_EQ(error.file(), fs::path("scenes/a.yaml"));
  EXPECT_EQ(error.line(), 12);
  EXPECT_EQ(error.field(), "obstacles[1].radius");
}

TEST(InputError, OmitsAnUnknownLineAndAnEmptyField) {
  EXPECT_STREQ(InputError("a.yaml", 0, "robot", "missing").what(), "a.yaml: robot: missing");
  EXPECT_STREQ(InputError("a.yaml", 3, "", "YAML syntax error").what(), "a.yaml:3: YAML syntax error");
  EXPECT_STREQ(InputError("a.yaml", 0, "", "empty").what(), "a.yaml: empty");
}

TEST(InputError, IsOneLine) {
  const std::string what = InputError("a.yaml", 2, "name", "first\nsecond\r\nthird").what();
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(what.find('\r'), std::string::npos);
  EXPECT_TRUE(contains(what, "first second"));
}

// ------------------------------------------------------------------ the shared scenes

TEST(SharedScenes, Paper14ReadsAsWritten) {
  const fs::path file = kShared / "scenes" / "paper14.yaml";
  const Scene scene = load_scene(file);
  EXPECT_EQ(scene.name, "paper14");
  EXPECT_TRUE(contains(scene.description, "14-DOF robot"));
  EXPECT_EQ(scene.source, file);

  const Chain& robot = scene.robot;
  ASSERT_EQ(robot.dof(), 14);
  const std::vector<JointAxis> axes{JointAxis::z, JointAxis::x, JointAxis::y, JointAxis::x, JointAxis::y,
                                    JointAxis::x, JointAxis::y, JointAxis::x, JointAxis::y, JointAxis::x,
                                    JointAxis::y, JointAxis::z, JointAxis::x, JointAxis::z};
  EXPECT_EQ(robot.axes, axes);
  const std::vector<double> lengths{0.2,  0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15,
                                    0.15, 0.15, 0.15, 0.15, 0.05, 0.05, 0.12};
  EXPECT_EQ(robot.lengths, lengths);
  EXPECT_DOUBLE_EQ(robot.radius, 0.02);
  expect_uniform_limits(robot, 170.0);
  EXPECT_TRUE(robot.base.isApprox(Eigen::Isometry3d::Identity(), kTight));

  ASSERT_EQ(scene.obstacles.size(), 2u);
  EXPECT_TRUE(scene.meshes.empty());
  EXPECT_EQ(scene.obstacles[0].name, "wall1");
  EXPECT_EQ(scene.obstacles[1].name, "wall2");
  const Wall& wall1 = wall_of(scene, 0);
  EXPECT_TRUE(wall1.center.isApprox(Eigen::Vector3d(0.496892336, -0.126785479, 0.5), kTight));
  expect_wall_frame(wall1, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(wall1.v.isApprox(Eigen::Vector3d::UnitZ(), kTight));
  EXPECT_DOUBLE_EQ(wall1.thickness, 0.09);
  EXPECT_TRUE(wall1.size.isApprox(Eigen::Vector2d(1.2, 1.0), kTight));
  EXPECT_EQ(wall1.model, WallModel::automatic);
  ASSERT_EQ(wall1.openings.size(), 1u);
  EXPECT_EQ(wall1.openings[0].type, OpeningType::hole);
  EXPECT_DOUBLE_EQ(wall1.openings[0].half_width, 0.045);
  EXPECT_TRUE(wall1.openings[0].at.isZero());

  const Wall& wall2 = wall_of(scene, 1);
  EXPECT_TRUE(wall2.center.isApprox(Eigen::Vector3d(1.082209291, -0.219490577, 0.5), kTight));
  expect_wall_frame(wall2, Eigen::Vector3d::UnitX());
  ASSERT_EQ(wall2.openings.size(), 1u);
  EXPECT_EQ(wall2.openings[0].type, OpeningType::gap);
  EXPECT_DOUBLE_EQ(wall2.openings[0].half_width, 0.035);

  ASSERT_TRUE(scene.goal);
  EXPECT_TRUE(scene.goal->position.isApprox(Eigen::Vector3d(1.443194743, -0.110216683, 0.334886222), kTight));
  ASSERT_TRUE(scene.goal->rotation);
  EXPECT_TRUE(scene.goal->rotation->isApprox(rpy_degrees(125.620962865, 48.879964011, 162.453302999), 1e-12));

  ASSERT_TRUE(scene.start);
  ASSERT_EQ(scene.start->size(), 14);
  EXPECT_TRUE(scene.start->isZero());

  ASSERT_EQ(scene.passages.size(), 2u);
  EXPECT_EQ(scene.passages[0].obstacle, 0u);
  EXPECT_EQ(scene.passages[0].link, 6);
  EXPECT_EQ(scene.passages[1].obstacle, 1u);
  EXPECT_EQ(scene.passages[1].link, 10);

  const SolverSettings defaults;
  EXPECT_EQ(scene.solver.margin, defaults.margin);
  EXPECT_EQ(scene.solver.position_tolerance, defaults.position_tolerance);
  EXPECT_EQ(scene.solver.orientation_tolerance, defaults.orientation_tolerance);
}

TEST(SharedScenes, Paper12ReadsAsWritten) {
  const Scene scene = load_scene(kShared / "scenes" / "paper12.yaml");
  EXPECT_EQ(scene.name, "paper12");
  ASSERT_EQ(scene.robot.dof(), 12);
  ASSERT_EQ(scene.robot.lengths.size(), 13u);
  EXPECT_DOUBLE_EQ(scene.robot.lengths.front(), 0.2);
  EXPECT_DOUBLE_EQ(scene.robot.lengths.back(), 0.12);
  expect_uniform_limits(scene.robot, 170.0);
  ASSERT_EQ(scene.obstacles.size(), 2u);
  EXPECT_TRUE(wall_of(scene, 1).center.isApprox(Eigen::Vector3d(0.932209291, -0.126785479, 0.407294902), kTight));
  EXPECT_EQ(wall_of(scene, 1).openings.at(0).type, OpeningType::gap);
  ASSERT_TRUE(scene.goal && scene.goal->rotation);
  EXPECT_TRUE(scene.goal->rotation->isApprox(rpy_degrees(65.925882096, 61.254696164, 101.952776753), 1e-12));
  ASSERT_EQ(scene.passages.size(), 2u);
  EXPECT_EQ(scene.passages[0].link, 6);
  EXPECT_EQ(scene.passages[1].obstacle, 1u);
  EXPECT_EQ(scene.passages[1].link, 9);
  ASSERT_TRUE(scene.start);
  EXPECT_EQ(scene.start->size(), 12);
}

TEST(SharedScenes, SixReadsAllSixObstacleTypes) {
  const Scene scene = load_scene(kShared / "scenes" / "six.yaml");
  ASSERT_EQ(scene.robot.dof(), 20);
  EXPECT_DOUBLE_EQ(scene.robot.radius, 0.018);
  ASSERT_EQ(scene.obstacles.size(), 6u);
  const std::vector<std::string> names{"thin_hole", "thick_hole", "thin_gap", "thick_gap", "ball", "pillar"};
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(scene.obstacles[k].name, names[k]);

  const std::vector<Eigen::Vector3d> normals{{0.902521518, -0.422588852, 0.082907009},
                                             {0.99234004, 0.033826106, 0.118815152},
                                             {0.944836061, 0.26051959, 0.198530505},
                                             {0.971919934, -0.154631971, 0.177371347}};
  const std::vector<WallModel> models{WallModel::thin, WallModel::thick, WallModel::thin, WallModel::thick};
  const std::vector<OpeningType> types{OpeningType::hole, OpeningType::hole, OpeningType::gap, OpeningType::gap};
  const std::vector<double> half_widths{0.04, 0.034, 0.035, 0.03};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(names[k]);
    const Wall& wall = wall_of(scene, k);
    expect_wall_frame(wall, normals[k]);
    EXPECT_EQ(wall.model, models[k]);
    ASSERT_EQ(wall.openings.size(), 1u);
    EXPECT_EQ(wall.openings[0].type, types[k]);
    EXPECT_DOUBLE_EQ(wall.openings[0].half_width, half_widths[k]);
    // up [0, 0, 1] projected into the plane: v lies in the plane spanned by z and the normal.
    EXPECT_NEAR(wall.v.dot(Eigen::Vector3d::UnitZ().cross(normals[k]).normalized()), 0.0, kTight);
    EXPECT_GT(wall.v.z(), 0.0);
  }

  const Ball& ball = std::get<Ball>(scene.obstacles[4].shape);
  EXPECT_TRUE(ball.center.isApprox(Eigen::Vector3d(1.595249194, -0.165180442, 0.691530681), kTight));
  EXPECT_DOUBLE_EQ(ball.radius, 0.04);
  const Pillar& pillar = std::get<Pillar>(scene.obstacles[5].shape);
  EXPECT_TRUE(pillar.point.isApprox(Eigen::Vector3d(0.311816682, -0.076077041, 0.497024951), kTight));
  EXPECT_TRUE(pillar.direction.isApprox(Eigen::Vector3d::UnitZ(), kTight));
  EXPECT_DOUBLE_EQ(pillar.radius, 0.015);
  ASSERT_TRUE(pillar.length);
  EXPECT_DOUBLE_EQ(*pillar.length, 1.0);

  ASSERT_EQ(scene.passages.size(), 4u);
  const std::vector<int> links{4, 7, 10, 13};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(scene.passages[i].obstacle, i);
    EXPECT_EQ(scene.passages[i].link, links[i]);
  }
}

TEST(SharedScenes, DeskRecordsItsMeshObstacle) {
  const Scene scene = load_scene(kShared / "scenes" / "desk.yaml");
  EXPECT_EQ(scene.name, "desk");
  ASSERT_EQ(scene.robot.dof(), 14);
  EXPECT_DOUBLE_EQ(scene.robot.radius, 0.018);
  EXPECT_TRUE(scene.robot.base.translation().isApprox(Eigen::Vector3d(0, 0, 0.025), kTight));
  EXPECT_TRUE(scene.robot.base.linear().isApprox(Eigen::Matrix3d::Identity(), kTight));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshObstacle& mesh = scene.meshes[0];
  // The mesh's model is the scene's only obstacles (scene_meshes_test.cpp checks the model).
  EXPECT_EQ(mesh.primitives.size(), scene.obstacles.size());
  EXPECT_FALSE(scene.obstacles.empty());
  EXPECT_EQ(mesh.name, "desk_objects");
  EXPECT_TRUE(fs::equivalent(mesh.file, kShared / "meshes" / "desk.obj"));
  EXPECT_DOUBLE_EQ(mesh.scale, 0.001);
  EXPECT_TRUE(mesh.pose.isApprox(Eigen::Isometry3d::Identity(), kTight));
  ASSERT_TRUE(scene.goal && scene.goal->rotation);
  EXPECT_TRUE(scene.goal->rotation->isApprox(rpy_degrees(142.142350952, 56.589874142, 143.922734011), 1e-12));
  EXPECT_TRUE(scene.passages.empty());
}

TEST(SharedScenes, EveryStartIsWithinItsLimits) {
  for (const char* stem : {"paper12", "paper14", "six", "desk"}) {
    SCOPED_TRACE(stem);
    const Scene scene = load_scene(kShared / "scenes" / (std::string(stem) + ".yaml"));
    ASSERT_TRUE(scene.start);
    ASSERT_EQ(scene.start->size(), scene.robot.dof());
    for (int i = 0; i < scene.robot.dof(); ++i) {
      EXPECT_GE((*scene.start)[i], scene.robot.limits[i].lower);
      EXPECT_LE((*scene.start)[i], scene.robot.limits[i].upper);
    }
    for (const Passage& p : scene.passages) {
      ASSERT_LT(p.obstacle, scene.obstacles.size());
      EXPECT_TRUE(std::holds_alternative<Wall>(scene.obstacles[p.obstacle].shape));
      EXPECT_GE(p.link, 0);
      EXPECT_LE(p.link, scene.robot.dof());
    }
  }
}

TEST(SharedScenes, JsonVersionReadsLikeTheYaml) {
  const Scene yaml = load_scene(kShared / "scenes" / "paper14.yaml");
  const Scene json = load_scene(kData / "paper14.json");
  EXPECT_EQ(json.name, yaml.name);
  EXPECT_EQ(json.description, yaml.description);
  EXPECT_EQ(json.robot.axes, yaml.robot.axes);
  EXPECT_EQ(json.robot.lengths, yaml.robot.lengths);
  EXPECT_EQ(json.robot.radius, yaml.robot.radius);
  ASSERT_EQ(json.robot.limits.size(), yaml.robot.limits.size());
  for (std::size_t i = 0; i < json.robot.limits.size(); ++i) {
    EXPECT_EQ(json.robot.limits[i].lower, yaml.robot.limits[i].lower);
    EXPECT_EQ(json.robot.limits[i].upper, yaml.robot.limits[i].upper);
  }
  ASSERT_EQ(json.obstacles.size(), yaml.obstacles.size());
  for (std::size_t k = 0; k < json.obstacles.size(); ++k) {
    EXPECT_EQ(json.obstacles[k].name, yaml.obstacles[k].name);
    const Wall& a = wall_of(json, k);
    const Wall& b = wall_of(yaml, k);
    EXPECT_EQ(a.center, b.center);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.thickness, b.thickness);
    EXPECT_EQ(a.openings.at(0).half_width, b.openings.at(0).half_width);
  }
  ASSERT_TRUE(json.goal && json.goal->rotation);
  EXPECT_EQ(json.goal->position, yaml.goal->position);
  EXPECT_EQ(*json.goal->rotation, *yaml.goal->rotation);
  ASSERT_EQ(json.passages.size(), 2u);
  EXPECT_EQ(json.passages[1].link, 10);
}

TEST(SharedScenes, JsonStringWhereANumberIsExpected) {
  const std::string text =
      R"({"format": "rrsim-scene/1",
 "robot": {"joints": "R P R", "links": [0.1, 0.1, 0.1, "0.1"], "radius": 0.01}})";
  try {
    parse_scene(text, "inline.json");
    FAIL() << "a quoted number was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robot.links[3]");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "found the string \"0.1\"")) << e.what();
  }
}

// ------------------------------------------------------------------ a well-formed inline scene

// Every broken scene below is this one with one change; obstacle indices 0..5 are w1, w2, w3, b, p, m.
const std::string kGood = R"(# a small scene using every field
format: rrsim-scene/1
name: good
description: five joints, three walls, a ball, a pillar and a mesh
robot:
  joints: R P P' P R
  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]
  radius: 0.02
  limits: [-170, 170]
  base: {position: [0.1, 0.2, 0.3], rpy: [0, 0, 90]}
obstacles:
  - {name: w1, type: hole, center: [0.3, 0, 0.3], normal: [2, 0, 0], up: [0, 0, 1], thickness: 0.05, size: [1.0, 1.0], radius: 0.05}
  - {name: w2, type: gap, center: [0.6, 0, 0.3], normal: [1, 0, 0], thickness: 0.05, size: [1.0, 1.0], width: 0.08, model: thick}
  - name: w3
    type: wall
    center: [0.9, 0, 0.3]
    normal: [1, 0, 0]
    thickness: 0.02
    size: [1.0, 0.8]
    model: thin
    openings:
      - {type: hole, at: [0.2, 0.1], radius: 0.05}
      - {type: gap, at: -0.2, width: 0.06}
  - {name: b, type: ball, center: [0.5, 0.5, 0.5], radius: 0.05}
  - {name: p, type: pillar, point: [0.5, -0.5, 0], direction: [0, 0, 3], radius: 0.03, length: 1.0}
  - {name: m, type: mesh, file: meshes/box.obj, scale: 0.5, pose: {position: [0, 1, 0], rpy: [0, 0, 90]}}
goal: {position: [1.0, 0, 0.3], rpy: [0, 90, 0]}
start: {q: [0, 10, -20, 170, -170]}
passages:
  - {obstacle: w1, link: 2}
  - {obstacle: w3, link: 4}
solver: {margin: 0.001, tolerance: {position: 1e-5, orientation: 2e-5}, velocity: [30, 30, 60, 90, 90],
         acceleration: 180}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test scene has no \"" + from + "\"");
  return text.replace(at, from.size(), to);
}

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) throw std::logic_error("test scene has no \"" + needle + "\"");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

TEST(InlineScene, EveryFieldReads) {
  const Scene scene = parse_scene(kGood, kInline);
  EXPECT_EQ(scene.name, "good");
  EXPECT_EQ(scene.source, kInline);
  ASSERT_EQ(scene.robot.dof(), 5);
  EXPECT_TRUE(scene.robot.base.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), kTight));
  EXPECT_TRUE(scene.robot.base.linear().isApprox(rpy_degrees(0, 0, 90), kTight));

  // Five declared solids, then the primitives modeling the mesh (a box: one slab).
  ASSERT_EQ(scene.obstacles.size(), 6u);
  EXPECT_EQ(scene.obstacles[5].name.rfind("m.", 0), 0u) << scene.obstacles[5].name;  // "<mesh>.<object>_<k>"
  EXPECT_EQ(scene.meshes[0].primitives, std::vector<std::size_t>{5});
  expect_wall_frame(wall_of(scene, 0), Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(wall_of(scene, 1).model, WallModel::thick);
  const Wall& w3 = wall_of(scene, 2);
  expect_wall_frame(w3, Eigen::Vector3d::UnitX());
  EXPECT_EQ(w3.model, WallModel::thin);
  EXPECT_TRUE(w3.size.isApprox(Eigen::Vector2d(1.0, 0.8), kTight));
  ASSERT_EQ(w3.openings.size(), 2u);
  EXPECT_EQ(w3.openings[0].type, OpeningType::hole);
  EXPECT_TRUE(w3.openings[0].at.isApprox(Eigen::Vector2d(0.2, 0.1), kTight));
  EXPECT_DOUBLE_EQ(w3.openings[0].half_width, 0.05);
  EXPECT_EQ(w3.openings[1].type, OpeningType::gap);
  EXPECT_DOUBLE_EQ(w3.openings[1].at.x(), -0.2);
  EXPECT_DOUBLE_EQ(w3.openings[1].half_width, 0.03);
  EXPECT_TRUE(std::get<Pillar>(scene.obstacles[4].shape).direction.isApprox(Eigen::Vector3d::UnitZ(), kTight));

  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "m");
  EXPECT_TRUE(fs::equivalent(scene.meshes[0].file, kData / "meshes" / "box.obj"));
  EXPECT_DOUBLE_EQ(scene.meshes[0].scale, 0.5);
  EXPECT_TRUE(scene.meshes[0].pose.translation().isApprox(Eigen::Vector3d(0, 1, 0), kTight));
  EXPECT_TRUE(scene.meshes[0].pose.linear().isApprox(rpy_degrees(0, 0, 90), kTight));

  ASSERT_TRUE(scene.start);
  EXPECT_NEAR((*scene.start)[1], 10 * kDeg, kTight);
  EXPECT_NEAR((*scene.start)[3], 170 * kDeg, kTight);  // on the limit is within it
  ASSERT_EQ(scene.passages.size(), 2u);
  EXPECT_EQ(scene.passages[1].obstacle, 2u);
  EXPECT_EQ(scene.passages[1].link, 4);
  EXPECT_DOUBLE_EQ(scene.solver.margin, 0.001);
  EXPECT_DOUBLE_EQ(scene.solver.position_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(scene.solver.orientation_tolerance, 2e-5);
  // Joint rates in degrees per second in the file, radians inside; one number means every joint.
  ASSERT_EQ(scene.solver.timing.velocity.size(), 5u);
  EXPECT_NEAR(scene.solver.timing.velocity[0], 30 * kDeg, kTight);
  EXPECT_NEAR(scene.solver.timing.velocity[4], 90 * kDeg, kTight);
  EXPECT_TRUE(scene.solver.timing.acceleration.empty());
  EXPECT_NEAR(scene.solver.timing.max_acceleration, 180 * kDeg, kTight);
}

TEST(InlineScene, DefaultsAreRrchecks) {
  const std::string text = R"(format: rrsim-scene/1
robot: {joints: RPP'PR, links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05], radius: 0.02}
obstacles:
  - {type: ball, center: [1, 0, 0]}
  - {type: pillar, point: [0, 1, 0], direction: [1, 0, 0]}
  - {type: hole, center: [0.3, 0, 0.3], normal: [1, 0, 0], thickness: 0.05, radius: 0.05}
  - {type: gap, center: [0, 0, 2], normal: [0, 0.1, 1], thickness: 0.05, width: 0.1}
  - {type: wall, center: [0, 0, 3], normal: [0, 0, 1], thickness: 0.05}
goal: {position: [1, 0, 0]}
start:
passages: ~
)";
  const Scene scene = parse_scene(text, kInline);
  EXPECT_EQ(scene.name, "inline");  // the file's stem
  EXPECT_TRUE(scene.description.empty());
  expect_uniform_limits(scene.robot, 180.0);
  EXPECT_TRUE(scene.robot.base.isApprox(Eigen::Isometry3d::Identity(), kTight));
  ASSERT_EQ(scene.obstacles.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(scene.obstacles[k].name, "obstacle" + std::to_string(k));
  EXPECT_DOUBLE_EQ(std::get<Ball>(scene.obstacles[0].shape).radius, 0.0);
  EXPECT_DOUBLE_EQ(std::get<Pillar>(scene.obstacles[1].shape).radius, 0.0);
  EXPECT_FALSE(std::get<Pillar>(scene.obstacles[1].shape).length);
  const Wall& hole = wall_of(scene, 2);
  EXPECT_TRUE(hole.size.isApprox(Eigen::Vector2d(1.0, 1.0), kTight));
  EXPECT_EQ(hole.model, WallModel::automatic);
  EXPECT_TRUE(hole.v.isApprox(Eigen::Vector3d::UnitZ(), kTight));
  // |n_z| >= 0.9: a horizontal wall's default up is world x.
  for (std::size_t k : {3u, 4u}) {
    const Wall& wall = wall_of(scene, k);
    EXPECT_NEAR(wall.v.y(), 0.0, kTight);
    EXPECT_GT(wall.v.x(), 0.9);
  }
  EXPECT_TRUE(wall_of(scene, 4).openings.empty());
  ASSERT_TRUE(scene.goal);
  EXPECT_FALSE(scene.goal->rotation);
  EXPECT_FALSE(scene.start);
  EXPECT_TRUE(scene.passages.empty());
  EXPECT_TRUE(scene.meshes.empty());
}

TEST(InlineScene, PerJointLimitsAndGapAtForms) {
  std::string text =
      replaced(kGood, "limits: [-170, 170]", "limits: [[-10, 10], [-20, 20], [-30, 30], [-170, 170], [-170, 170]]");
  text = replaced(text, "{type: gap, at: -0.2, width: 0.06}", "{type: gap, at: [-0.2, 0.3], width: 0.06}");
  const Scene scene = parse_scene(text, kInline);
  ASSERT_EQ(scene.robot.limits.size(), 5u);
  EXPECT_DOUBLE_EQ(scene.robot.limits[2].lower, -30 * kDeg);
  EXPECT_DOUBLE_EQ(scene.robot.limits[2].upper, 30 * kDeg);
  EXPECT_DOUBLE_EQ(wall_of(scene, 2).openings[1].at.x(), -0.2);
}

TEST(InlineScene, UrdfRobotIsReadNextToTheScene) {
  const Scene scene = load_scene(kData / "urdf_robot.yaml");
  ASSERT_EQ(scene.robot.dof(), 3);
  EXPECT_EQ(scene.robot.axes, (std::vector<JointAxis>{JointAxis::z, JointAxis::x, JointAxis::y}));
  ASSERT_EQ(scene.robot.lengths.size(), 4u);
  EXPECT_NEAR(scene.robot.lengths[0], 0.1, kTight);
  EXPECT_NEAR(scene.robot.lengths[3], 0.15, kTight);
  EXPECT_DOUBLE_EQ(scene.robot.radius, 0.03);  // the scene's radius overrides the URDF's 0.025
  ASSERT_EQ(scene.robot.limits.size(), 3u);
  EXPECT_DOUBLE_EQ(scene.robot.limits[1].upper, 1.5);
  ASSERT_TRUE(scene.start);
  EXPECT_NEAR((*scene.start)[2], -170 * kDeg, kTight);
}

TEST(InlineScene, StartIsCheckedAgainstUrdfLimits) {
  const std::string text = "format: rrsim-scene/1\nrobot: {urdf: robots/arm3.urdf}\nstart: {q: [0, 90, 0]}\n";
  try {
    parse_scene(text, kInline);
    FAIL() << "accepted a start outside the URDF's limits";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "start.q[1]");
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "joint J2 at 90 deg is outside its limits [-85.9437, 85.9437] deg")) << e.what();
  }
}

// ------------------------------------------------------------------ broken scenes

struct Broken {
  std::string name;
  std::string text;
  std::string field;
  int line;
  std::string message;  ///< a part the message must contain
};

// GoogleTest names a failing case by this instead of dumping its bytes.
void PrintTo(const Broken& c, std::ostream* out) { *out << c.name; }

// kGood with `from` replaced by `to`; the error is expected on the line of `at` (default: `to`).
Broken edit(std::string name, const std::string& from, const std::string& to, std::string field, std::string message,
            const std::string& at = {}) {
  std::string text = replaced(kGood, from, to);
  const int line = line_of(text, at.empty() ? to : at);
  return {std::move(name), std::move(text), std::move(field), line, std::move(message)};
}

std::vector<Broken> broken_scenes() {
  const std::string minimal_robot = "format: rrsim-scene/1\nrobot: {joints: R P R, links: [1, 1, 1, 1], radius: 0.1}\n";
  const std::string unnamed_pillar =
      replaced(replaced(kGood, "{name: b,", "{name: obstacle4,"), "{name: p, type: pillar", "{type: pillar");
  return {
      // the document
      {"empty_text", "", "", 0, "empty"},
      {"only_comments", "# nothing here\n\n", "", 0, "empty"},
      {"top_level_list", "- format\n- robot\n", "", 1, "expected a mapping"},
      {"two_documents", kGood + "---\nformat: rrsim-scene/1\n", "", line_of(kGood, "acceleration: 180") + 2,
       "expected one YAML document, found 2"},
      edit("syntax_error", "  radius: 0.02\n", "    radius: 0.02\n", "", "YAML syntax error"),
      edit("duplicate_key", "  radius: 0.02\n", "  radius: 0.02\n  radius: 0.03\n", "robot.radius",
           "duplicate key 'radius' (first given at line 8)", "radius: 0.03"),
      // format, name, unknown keys
      edit("wrong_format", "format: rrsim-scene/1", "format: rrsim-scene/2", "format",
           "expected rrsim-scene/1, found 'rrsim-scene/2'"),
      {"missing_format", replaced(kGood, "format: rrsim-scene/1\n", ""), "format", 0,
       "expected rrsim-scene/1, found nothing (the field is missing)"},
      edit("unknown_top_level_key", "solver:", "solvr:", "solvr", "unknown field 'solvr' (did you mean 'solver'?)"),
      edit("unknown_obstacle_key", "center: [0.5, 0.5, 0.5], radius: 0.05", "center: [0.5, 0.5, 0.5], radiuss: 0.05",
           "obstacles[3].radiuss", "unknown field 'radiuss' (did you mean 'radius'?)"),
      edit("key_of_another_type", "type: ball, center: [0.5, 0.5, 0.5]",
           "type: ball, normal: [1, 0, 0], center: [0.5, 0.5, 0.5]", "obstacles[3].normal",
           "expected one of: name, type, center, radius"),
      edit("name_not_text", "name: good", "name: [good]", "name", "expected text, found a list of 1 item"),
      // robot
      {"missing_robot", "format: rrsim-scene/1\nname: x\n", "robot", 0, "found nothing (the field is missing)"},
      {"robot_not_a_mapping", "format: rrsim-scene/1\nrobot: 5\n", "robot", 2,
       "expected a mapping {joints, links, radius, limits, base} or {urdf, radius}, found 5"},
      edit("bad_joint_token", "joints: R P P' P R", "joints: R P Q P R", "robot.joints", "unexpected \"Q\""),
      edit("empty_composition", "joints: R P P' P R", "joints: ''", "robot.joints", "empty composition"),
      edit("too_few_joints", "  joints: R P P' P R\n  links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]",
           "  joints: R P\n  links: [0.1, 0.2, 0.2]", "robot.joints", "need 3 to 64 joints", "joints: R P"),
      edit("wrong_number_of_links", "links: [0.1, 0.2, 0.2, 0.2, 0.1, 0.05]", "links: [0.1, 0.2, 0.2, 0.2, 0.1]",
           "robot.links", "expected a list of 6 lengths L0..L5 for 5 joints, found a list of 5 items"),
      edit("negative_link", "links: [0.1, 0.2,", "links: [0.1, -0.2,", "robot.links[1]",
           "expected a number >= 0 m, found -0.2"),
      edit("infinite_link", "links: [0.1, 0.2, 0.2,", "links: [0.1, 0.2, .inf,", "robot.links[2]",
           "expected a finite number, found .inf"),
      edit("nan_radius", "radius: 0.02", "radius: .nan", "robot.radius", "expected a finite number, found .nan"),
      edit("string_radius", "radius: 0.02", "radius: thin", "robot.radius",
           "expected a number > 0 m, found the string \"thin\""),
      edit("quoted_radius", "radius: 0.02", "radius: \"0.02\"", "robot.radius",
           "expected a number > 0 m, found the string \"0.02\""),
      edit("list_radius", "radius: 0.02", "radius: [0.02]", "robot.radius",
           "expected a number > 0 m, found a list of 1 item"),
      edit("map_radius", "radius: 0.02", "radius: {value: 0.02}", "robot.radius",
           "expected a number > 0 m, found a mapping"),
      edit("zero_radius", "radius: 0.02", "radius: 0", "robot.radius", "expected a number > 0 m, found 0"),
      edit("missing_radius", "  radius: 0.02\n", "", "robot.radius",
           "expected a number > 0 m, found nothing (the field is missing)", "robot:"),
      edit("limits_reversed", "limits: [-170, 170]", "limits: [170, -170]", "robot.limits",
           "expected lower < upper, found [170, -170] deg"),
      edit("limits_wrong_pair_count", "limits: [-170, 170]", "limits: [[-170, 170], [-170, 170]]", "robot.limits",
           "expected one pair [lower, upper] or 5 pairs (one per joint), found 2 pairs"),
      edit("base_rpy_short", "rpy: [0, 0, 90]}", "rpy: [0, 90]}", "robot.base.rpy", "expected a list of 3 numbers"),
      edit("urdf_with_joints", "robot:\n", "robot:\n  urdf: arm.urdf\n", "robot.joints",
           "is not allowed together with 'urdf'", "joints:"),
      {"urdf_missing", "format: rrsim-scene/1\nrobot:\n  urdf: robots/none.urdf\n  radius: 0.02\n", "robot.urdf", 3,
       "no such file"},
      // obstacles
      {"obstacles_not_a_list", minimal_robot + "obstacles: {w: 1}\n", "obstacles", 3,
       "expected a list of obstacles, found a mapping"},
      edit("obstacle_not_a_mapping", "  - {name: b,", "  - 7\n  - {name: b,", "obstacles[3]",
           "expected a mapping with the obstacle's type", "- 7"),
      edit("unknown_obstacle_type", "type: ball", "type: cube", "obstacles[3].type",
           "expected one of ball, pillar, hole, gap, wall, mesh, found 'cube'"),
      edit("missing_obstacle_type", "{name: b, type: ball,", "{name: b,", "obstacles[3].type",
           "found nothing (the field is missing)"),
      edit("duplicate_names", "{name: b,", "{name: w1,", "obstacles[3].name",
           "duplicate name 'w1', already used by obstacles[0] (line 12)", "{name: w1, type: ball"),
      {"default_name_taken", unnamed_pillar, "obstacles[4]", line_of(unnamed_pillar, "{type: pillar"),
       "the default name 'obstacle4' of this unnamed obstacle is already used by obstacles[3]"},
      edit("huge_center", "center: [0.5, 0.5, 0.5]", "center: [1e7, 0.5, 0.5]", "obstacles[3].center[0]",
           "expected a number of magnitude at most 1e6, found 1e7"),
      edit("negative_ball_radius", "center: [0.5, 0.5, 0.5], radius: 0.05", "center: [0.5, 0.5, 0.5], radius: -0.05",
           "obstacles[3].radius", "expected a number >= 0 m, found -0.05"),
      edit("zero_pillar_direction", "direction: [0, 0, 3]", "direction: [0, 0, 0]", "obstacles[4].direction",
           "expected a non-zero direction, found [0, 0, 0]"),
      edit("negative_pillar_length", "length: 1.0", "length: -1.0", "obstacles[4].length", "expected a number > 0 m"),
      edit("zero_normal", "normal: [2, 0, 0]", "normal: [0, 0, 0]", "obstacles[0].normal",
           "expected a non-zero normal, found [0, 0, 0]"),
      edit("up_parallel_to_normal", "up: [0, 0, 1]", "up: [-4, 0, 0]", "obstacles[0].up",
           "expected an up direction not parallel to the normal [1, 0, 0], found [-4, 0, 0]"),
      edit("zero_up", "up: [0, 0, 1]", "up: [0, 0, 0]", "obstacles[0].up", "expected a non-zero up direction"),
      edit("zero_thickness", "thickness: 0.05, size: [1.0, 1.0], radius", "thickness: 0, size: [1.0, 1.0], radius",
           "obstacles[0].thickness", "expected a number > 0 m, found 0"),
      edit("zero_size", "size: [1.0, 1.0], radius", "size: [1.0, 0], radius", "obstacles[0].size",
           "expected [width, height] both > 0 m, found [1, 0]"),
      edit("hole_not_smaller_than_wall", "size: [1.0, 1.0], radius: 0.05", "size: [1.2, 1.0], radius: 0.5",
           "obstacles[0].radius", "expected |u| + radius < 0.6 m and |v| + radius < 0.5 m"),
      edit("gap_not_narrower_than_wall", "width: 0.08", "width: 1.0", "obstacles[1].width",
           "does not fit strictly inside the wall of size [1, 1] m"),
      edit("unknown_model", "model: thick", "model: medium", "obstacles[1].model",
           "expected one of thin, thick, auto, found 'medium'"),
      edit("opening_past_the_edge", "{type: hole, at: [0.2, 0.1], radius: 0.05}",
           "{type: hole, at: [0.2, 0.36], radius: 0.05}", "obstacles[2].openings[0]",
           "expected |u| + radius < 0.5 m and |v| + radius < 0.4 m"),
      edit("hole_overlaps_gap", "{type: gap, at: -0.2, width: 0.06}", "{type: gap, at: 0.26, width: 0.06}",
           "obstacles[2].openings[1]",
           "the gap at u = 0.26 with width 0.06 m overlaps openings[0] (the hole at [0.2, 0.1]"),
      edit("holes_overlap", "{type: gap, at: -0.2, width: 0.06}", "{type: hole, at: [0.2, 0.0], radius: 0.07}",
           "obstacles[2].openings[1]",
           "overlaps openings[0] (the hole at [0.2, 0.1] with radius 0.05 m): their centres are 0.1 m apart, "
           "expected more than the sum of the radii 0.12 m"),
      edit("gaps_overlap", "{type: hole, at: [0.2, 0.1], radius: 0.05}", "{type: gap, at: -0.25, width: 0.06}",
           "obstacles[2].openings[1]", "overlaps openings[0] (the gap at u = -0.25", "{type: gap, at: -0.2,"),
      edit("unknown_opening_type", "{type: hole, at: [0.2, 0.1]", "{type: slot, at: [0.2, 0.1]",
           "obstacles[2].openings[0].type", "expected one of hole, gap, found 'slot'"),
      edit("hole_at_scalar", "{type: hole, at: [0.2, 0.1]", "{type: hole, at: 0.2", "obstacles[2].openings[0].at",
           "expected a list of 2 numbers, found 0.2"),
      edit("missing_mesh_file", "file: meshes/box.obj", "file: meshes/gone.stl", "obstacles[5].file",
           "no such file: " + (kData / "meshes" / "gone.stl").string()),
      edit("negative_mesh_scale", "scale: 0.5", "scale: -0.5", "obstacles[5].scale",
           "expected a number > 0, found -0.5"),
      // goal, start, passages, solver
      edit("goal_without_position", "goal: {position: [1.0, 0, 0.3], rpy", "goal: {rpy", "goal.position",
           "found nothing (the field is missing)", "goal:"),
      edit("goal_rpy_string", "rpy: [0, 90, 0]}", "rpy: [0, ninety, 0]}", "goal.rpy[1]",
           "expected a number, found the string \"ninety\""),
      edit("start_wrong_length", "q: [0, 10, -20, 170, -170]", "q: [0, 10, -20, 170]", "start.q",
           "expected a list of 5 joint angles in degrees (one per joint), found a list of 4 items"),
      edit("start_outside_limits", "q: [0, 10, -20, 170, -170]", "q: [0, 10, -175.5, 170, -170]", "start.q[2]",
           "joint J3 at -175.5 deg is outside its limits [-170, 170] deg"),
      edit("start_without_q", "start: {q: [0, 10, -20, 170, -170]}", "start: {angles: [0, 10, -20, 170, -170]}",
           "start.angles", "unknown field 'angles'"),
      edit("unknown_passage_obstacle", "{obstacle: w1, link: 2}", "{obstacle: w9, link: 2}", "passages[0].obstacle",
           "no obstacle named 'w9'; the obstacles are: w1, w2, w3, b, p, m"),
      edit("passage_on_a_ball", "{obstacle: w3, link: 4}", "{obstacle: b, link: 4}", "passages[1].obstacle",
           "obstacle 'b' is a ball; a passage needs a wall"),
      edit("passage_on_a_pillar", "{obstacle: w3, link: 4}", "{obstacle: p, link: 4}", "passages[1].obstacle",
           "is a pillar"),
      edit("passage_on_a_mesh", "{obstacle: w3, link: 4}", "{obstacle: m, link: 4}", "passages[1].obstacle",
           "is a mesh"),
      edit("passage_link_out_of_range", "{obstacle: w3, link: 4}", "{obstacle: w3, link: 6}", "passages[1].link",
           "expected an integer from 0 to 5, found 6"),
      edit("passage_link_not_integer", "{obstacle: w3, link: 4}", "{obstacle: w3, link: 4.5}", "passages[1].link",
           "expected an integer from 0 to 5, found 4.5"),
      {"passage_through_a_plain_wall",
       minimal_robot +
           "obstacles:\n  - {name: slab, type: wall, center: [1, 0, 0], normal: [1, 0, 0], thickness: 0.1}\n"
           "passages: [{obstacle: slab, link: 1}]\n",
       "passages[0].obstacle", 5, "wall 'slab' has no opening"},
      edit("negative_margin", "margin: 0.001", "margin: -0.001", "solver.margin",
           "expected a number >= 0 m, found -0.001"),
      edit("zero_tolerance", "position: 1e-5,", "position: 0,", "solver.tolerance.position", "expected a number > 0 m"),
      edit("velocity_list_too_short", "velocity: [30, 30, 60, 90, 90]", "velocity: [30, 30, 60, 90]",
           "solver.velocity", "expected one number or 5 (one per joint), found 4"),
      edit("zero_joint_velocity", "velocity: [30, 30, 60, 90, 90]", "velocity: [30, 0, 60, 90, 90]",
           "solver.velocity[1]", "expected a number > 0 deg/s, found 0"),
      edit("negative_acceleration", "acceleration: 180", "acceleration: -180", "solver.acceleration",
           "expected a number > 0 deg/s^2, found -180"),
      edit("unknown_solver_key", "solver: {margin: 0.001,", "solver: {margin: 0.001, velocity_limits: [1],",
           "solver.velocity_limits", "unknown field 'velocity_limits'"),
  };
}

class BrokenScene : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenScene, IsRejectedAtItsField) {
  const Broken& c = GetParam();
  try {
    parse_scene(c.text, kInline);
    FAIL() << "accepted a broken scene:\n" << c.text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), kInline);
    EXPECT_EQ(e.field(), c.field) << what;
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_TRUE(contains(what, c.message)) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    std::string head = kInline.string() + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": ";
    if (!c.field.empty()) head += c.field + ": ";
    EXPECT_EQ(what.rfind(head, 0), 0u) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BrokenScene, ::testing::ValuesIn(broken_scenes()),
                         [](const ::testing::TestParamInfo<Broken>& param) { return param.param.name; });

TEST(InlineScene, GoodSceneIsAccepted) { EXPECT_NO_THROW(parse_scene(kGood, kInline)); }

// ------------------------------------------------------------------ broken files

InputError load_error(const fs::path& file) {
  try {
    load_scene(file);
  } catch (const InputError& e) {
    return e;
  }
  throw std::logic_error("loaded " + file.string() + " without an error");
}

TEST(BrokenFile, SyntaxErrorNamesTheLine) {
  const fs::path file = kData / "syntax_error.yaml";
  const InputError e = load_error(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 7);  // the parser notices the unclosed list at the next key
  EXPECT_EQ(e.field(), "");
  EXPECT_TRUE(contains(e.what(), "YAML syntax error")) << e.what();
}

TEST(BrokenFile, EmptyFile) {
  const InputError e = load_error(kData / "empty.yaml");
  EXPECT_EQ(e.line(), 0);
  EXPECT_TRUE(contains(e.what(), "empty.yaml: the file is empty")) << e.what();
}

TEST(BrokenFile, MissingFile) {
  const fs::path file = kData / "no_such_scene.yaml";
  const InputError e = load_error(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 0);
  EXPECT_STREQ(e.what(), (file.string() + ": cannot read the scene: no such file").c_str());
}

TEST(BrokenFile, DirectoryIsNotAScene) {
  const InputError e = load_error(kData);
  EXPECT_TRUE(contains(e.what(), "is a directory")) << e.what();
}

TEST(BrokenFile, MissingMeshNamesTheFile) {
  const InputError e = load_error(kData / "missing_mesh.yaml");
  EXPECT_EQ(e.field(), "obstacles[1].file");
  EXPECT_EQ(e.line(), 14);
  EXPECT_TRUE(contains(e.what(), "meshes/no_such_mesh.stl")) << e.what();
}

TEST(BrokenFile, OverlappingOpeningsNameBoth) {
  const InputError e = load_error(kData / "overlapping_openings.yaml");
  EXPECT_EQ(e.field(), "obstacles[0].openings[1]");
  EXPECT_EQ(e.line(), 17);
  EXPECT_TRUE(contains(e.what(), "overlaps openings[0]")) << e.what();
  EXPECT_TRUE(contains(e.what(), "hole at [0.15, 0]")) << e.what();
}

}  // namespace
}  // namespace rrsim
