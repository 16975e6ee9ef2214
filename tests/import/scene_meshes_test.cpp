// Mesh obstacles in scenes (issue 6): the desk sample's mesh is modeled at load into named
// primitives, the mesh itself is kept for the final check, and validity reports the clearance
// to the mesh next to the clearance to its (conservative) model.

#include "rrsim/import/scene_loader.hpp"

#include "rrsim/import/input_error.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <variant>

namespace rrsim {
namespace {

namespace fs = std::filesystem;
const fs::path kSamples = fs::path(RRSIM_SOURCE_DIR) / "samples";

// Distance from p to triangle abc, by projection onto the plane or the nearest edge (brute force,
// independent of the AABB tree).
double point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  if (n.norm() > 0.0) {
    const Vec3 unit = n.normalized();
    const Vec3 q = p - unit * unit.dot(p - a);
    const bool inside = ((b - a).cross(q - a)).dot(n) >= 0 && ((c - b).cross(q - b)).dot(n) >= 0 &&
                        ((a - c).cross(q - c)).dot(n) >= 0;
    if (inside) return (p - q).norm();
  }
  auto edge = [&](const Vec3& u, const Vec3& v) {
    const double t = std::clamp((p - u).dot(v - u) / std::max((v - u).squaredNorm(), 1e-300), 0.0, 1.0);
    return (p - (u + t * (v - u))).norm();
  };
  return std::min({edge(a, b), edge(b, c), edge(c, a)});
}

// Segment-to-mesh distance sampled densely along the segment: an upper bound within `step` of exact.
double sampled_distance(const TriangleMesh& mesh, const Vec3& a, const Vec3& b, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k) {
    const Vec3 p = a + (static_cast<double>(k) / samples) * (b - a);
    for (const auto& t : mesh.triangles) {
      best = std::min(best, point_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
    }
  }
  return best;
}

TEST(SceneMeshes, DeskIsModeledIntoNamedPrimitivesWithTheBooksGap) {
  const Scene scene = load_scene(kSamples / "desk.yaml");
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshObstacle& mesh = scene.meshes[0];
  ASSERT_TRUE(mesh.mesh && mesh.surface);
  EXPECT_EQ(mesh.mesh->triangles.size(), 456u);
  EXPECT_GE(mesh.primitives.size(), 4u);
  EXPECT_EQ(mesh.primitives.size(), scene.obstacles.size());
  EXPECT_NEAR(mesh.model.coverage, 1.0, 1e-12);
  EXPECT_LE(mesh.model.worst_outside, 1e-4);
  int gaps = 0;
  for (const std::size_t k : mesh.primitives) {
    EXPECT_EQ(scene.obstacles[k].name.rfind("desk_objects.", 0), 0u) << scene.obstacles[k].name;
    if (const auto* wall = std::get_if<Wall>(&scene.obstacles[k].shape)) {
      for (const Opening& o : wall->openings) {
        if (o.type != OpeningType::gap) continue;
        ++gaps;
        EXPECT_NEAR(2.0 * o.half_width, 0.080, 1e-6);  // the books stand 80 mm apart
        EXPECT_LE(2.0 * o.half_width, 0.080 + 1e-9);    // never wider than it is
      }
    }
  }
  EXPECT_EQ(gaps, 1);
}

TEST(SceneMeshes, MeshClearanceIsExactAndNeverBelowTheModelsClearance) {
  const Scene scene = load_scene(kSamples / "desk.yaml");
  const TriangleMesh& mesh = *scene.meshes[0].mesh;
  KinematicsWorkspace ws(scene.robot);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q(scene.robot.dof());
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false, .require_passages = false});
    ASSERT_EQ(report.meshes.size(), 1u);
    const ObstacleClearance& c = report.meshes[0];
    // The model covers the mesh, so the mesh is never nearer than the model (0.1 mm slack).
    EXPECT_GE(report.mesh_clearance, report.min_clearance - 1e-4);
    // The tightest link's distance agrees with a brute-force sampled distance (an upper bound).
    const double sampled = sampled_distance(mesh, ws.points[c.link], ws.points[c.link + 1], 400);
    if (c.clearance + scene.robot.radius > 0.0) {
      const double step = (ws.points[c.link + 1] - ws.points[c.link]).norm() / 400.0;
      EXPECT_LE(c.clearance + scene.robot.radius, sampled + 1e-9);
      EXPECT_GE(c.clearance + scene.robot.radius, sampled - step);
      ++checked;
    }
    // No other link is nearer the mesh than the one reported.
    for (int link = 0; link <= scene.robot.dof(); ++link) {
      EXPECT_GE(sampled_distance(mesh, ws.points[link], ws.points[link + 1], 20) - scene.robot.radius,
                c.clearance - 1e-9);
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(SceneMeshes, ALinkThroughABookIsInvalidAgainstTheMeshItself) {
  Scene scene = load_scene(kSamples / "desk.yaml");
  // Without its primitives only the mesh can object: lay the arm flat through the left book.
  scene.obstacles.clear();
  scene.passages.clear();
  for (MeshObstacle& m : scene.meshes) m.primitives.clear();
  scene.robot.base = Eigen::Isometry3d::Identity();
  scene.robot.base.translation() = Eigen::Vector3d(0.4, 0.055, 0.1);
  scene.robot.base.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot.dof());
  const ValidityReport report = check_configuration(scene, ws, q, {.require_goal = false, .require_passages = false});
  EXPECT_FALSE(report.valid);
  EXPECT_LT(report.mesh_clearance, 0.0);
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(std::find_if(report.problems.begin(), report.problems.end(),
                         [](const std::string& p) { return p.find("vs mesh desk_objects") != std::string::npos; }),
            report.problems.end());
}

TEST(SceneMeshes, APassageNamingTheMeshPointsToItsWalls) {
  const fs::path file = fs::temp_directory_path() / "rrsim_scene_meshes_passage.yaml";
  {
    std::ifstream in(kSamples / "desk.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string scene = text.str();
    const std::string mesh_path = (kSamples / "meshes" / "desk.obj").string();
    scene.replace(scene.find("meshes/desk.obj"), std::string("meshes/desk.obj").size(), mesh_path);
    std::ofstream out(file);
    out << scene << "passages:\n- {obstacle: desk_objects, link: 10}\n";
  }
  try {
    load_scene(file);
    FAIL() << "a passage through a mesh was accepted";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("is a mesh"), std::string::npos) << what;
    EXPECT_NE(what.find("desk_objects.books_1"), std::string::npos) << what;
  }
  fs::remove(file);
}

}  // namespace
}  // namespace rrsim
