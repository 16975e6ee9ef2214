// glTF export of paper14 read back by assimp: the node per joint and link, one mesh per link
// and obstacle, the animation of a path with one rotation channel per joint and one key per
// waypoint, the joint nodes turned by the configuration (FK of the nodes equals the chain's FK),
// and the scene's extent through rrsim's own import. Both .gltf (with its .bin) and .glb.

#include "rrsim/export/gltf_export.hpp"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <variant>
#include <string>

#include "rrsim/import/mesh_import.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

namespace rrsim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

const fs::path kSamples = fs::path(RRSIM_SOURCE_DIR) / "samples";

Eigen::VectorXd degrees(std::initializer_list<double> d) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(d.size()));
  Eigen::Index k = 0;
  for (double v : d) q[k++] = v * kDeg;
  return q;
}

// The configuration paper14 was made from (tests/cli/CMakeLists.txt).
Eigen::VectorXd paper14_q() { return degrees({0, 0, 90, 25, 0, -25, 0, 18, 0, -18, 30, 0, -40, 15}); }

// A motion from zero to the solution in `steps` waypoints, one second apart.
GltfMotion ramp(const Eigen::VectorXd& q, int steps) {
  GltfMotion m;
  for (int k = 0; k < steps; ++k) {
    m.t.push_back(static_cast<double>(k));
    m.q.push_back(q * (static_cast<double>(k) / (steps - 1)));
  }
  return m;
}

class GltfExportTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    // One folder per process: CTest runs the cases in parallel, each in its own process.
    dir_ = fs::temp_directory_path() / ("rrsim_gltf_" + GetParam().substr(1) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = load_scene(kSamples / "paper14.yaml");
  }
  void TearDown() override {
    if (!getenv("RRSIM_KEEP")) fs::remove_all(dir_);
  }

  fs::path export_to(const GltfExportOptions& options) {
    const fs::path file = dir_ / ("paper14" + GetParam());
    for (const ExportedFile& f : scene_to_gltf(scene_, options, file)) {
      EXPECT_EQ(f.path.parent_path(), file.parent_path());
      std::ofstream(f.path, std::ios::binary) << f.bytes;
    }
    return file;
  }

  fs::path dir_;
  Scene scene_;
};

const aiNode* find(const aiNode* n, const std::string& name) {
  if (name == n->mName.C_Str()) return n;
  for (unsigned k = 0; k < n->mNumChildren; ++k)
    if (const aiNode* f = find(n->mChildren[k], name)) return f;
  return nullptr;
}

std::size_t count_nodes(const aiNode* n) {
  std::size_t c = 1;
  for (unsigned k = 0; k < n->mNumChildren; ++k) c += count_nodes(n->mChildren[k]);
  return c;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

// The node's pose in glTF's frame: the product of its ancestors' transforms.
Eigen::Matrix4d global(const aiNode* n) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  for (; n != nullptr; n = n->mParent) X = to_eigen(n->mTransformation) * X;
  return X;
}

TEST_P(GltfExportTest, NodesAndMeshesReadBack) {
  GltfExportOptions options;
  options.q = paper14_q();
  const fs::path file = export_to(options);
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file.string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  const int n = scene_.robot.dof();
  ASSERT_EQ(n, 14);
  for (int i = 1; i <= n; ++i) EXPECT_NE(find(s->mRootNode, gltf_joint_node(i)), nullptr) << i;
  for (int i = 0; i <= n; ++i) EXPECT_NE(find(s->mRootNode, gltf_link_node(i)), nullptr) << i;
  // root, robot, n joints, n + 1 links, "obstacles", one per obstacle
  EXPECT_EQ(count_nodes(s->mRootNode), 1 + 1 + n + (n + 1) + 1 + scene_.obstacles.size());
  EXPECT_EQ(s->mNumMeshes, (n + 1) + scene_.obstacles.size());
  EXPECT_EQ(s->mNumAnimations, 0u);

  // The joint nodes reproduce the chain: the node of joint i sits at FK's joint point i,
  // the tip of the last link at the tool (glTF frame = W turned so that z becomes y).
  KinematicsWorkspace ws(scene_.robot);
  forward_kinematics(scene_.robot, ws, options.q);
  Eigen::Matrix4d X_GW = Eigen::Matrix4d::Identity();
  X_GW.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector4d p = global(find(s->mRootNode, gltf_joint_node(i))).col(3);
    const Eigen::Vector4d expected = X_GW * ws.points[static_cast<std::size_t>(i)].homogeneous();
    EXPECT_LT((p - expected).norm(), 1e-5) << "joint " << i;  // float precision
  }
}

TEST_P(GltfExportTest, PathBecomesRotationChannels) {
  GltfExportOptions options;
  options.q = paper14_q();
  options.motion = ramp(options.q, 7);
  const fs::path file = export_to(options);
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file.string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  ASSERT_EQ(s->mNumAnimations, 1u);
  const aiAnimation* a = s->mAnimations[0];
  ASSERT_EQ(a->mNumChannels, 14u);
  for (unsigned c = 0; c < a->mNumChannels; ++c) {
    const aiNodeAnim* ch = a->mChannels[c];
    EXPECT_NE(find(s->mRootNode, ch->mNodeName.C_Str()), nullptr) << ch->mNodeName.C_Str();
    ASSERT_EQ(ch->mNumRotationKeys, 7u) << ch->mNodeName.C_Str();
    // The last key is the solution's rotation of that joint, at the path's last time.
    const int i = std::stoi(std::string(ch->mNodeName.C_Str()).substr(5)) - 1;
    const aiQuaternion& r = ch->mRotationKeys[6].mValue;
    const Eigen::Quaterniond got(r.w, r.x, r.y, r.z);
    const Eigen::Quaterniond want(
        Eigen::AngleAxisd(options.q[i], axis_vector(scene_.robot.axes[static_cast<std::size_t>(i)])));
    EXPECT_LT(got.angularDistance(want), 1e-5) << "joint " << i + 1;
    EXPECT_NEAR(ch->mRotationKeys[6].mTime / (a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 1.0), 6.0, 1e-4);
  }
}

// rrsim's import (glTF y up turned back into z up) gives the scene's extent: the walls and the
// robot at q, all in W.
TEST_P(GltfExportTest, ExtentThroughOwnImport) {
  GltfExportOptions options;
  options.q = paper14_q();
  const fs::path file = export_to(options);
  const ImportedMesh m = import_mesh(file);
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const MeshObject& o : m.objects)
    for (const Vec3& v : o.mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  // Expected from the scene itself: wall corners and link capsules, each grown by its extent.
  Vec3 elo = Vec3::Constant(INFINITY), ehi = -elo;
  auto grow = [&](const Vec3& p, double r) {
    elo = elo.cwiseMin(p - Vec3::Constant(r));
    ehi = ehi.cwiseMax(p + Vec3::Constant(r));
  };
  KinematicsWorkspace ws(scene_.robot);
  forward_kinematics(scene_.robot, ws, options.q);
  for (const Vec3& p : ws.points) grow(p, scene_.robot.radius);
  for (const NamedObstacle& o : scene_.obstacles) {
    const auto* w = std::get_if<Wall>(&o.shape);
    ASSERT_NE(w, nullptr) << "paper14 has walls only";
    for (int su : {-1, 1})
      for (int sv : {-1, 1})
        for (int sn : {-1, 1}) {
          const Vec3 c = w->center + su * w->size.x() / 2 * w->u + sv * w->size.y() / 2 * w->v + sn * w->thickness / 2 * w->normal;
          elo = elo.cwiseMin(c);
          ehi = ehi.cwiseMax(c);
        }
  }
  // A capsule's tessellation reaches its axis-aligned extent only up to cos(pi / slices).
  const double tol = scene_.robot.radius * (1 - std::cos(M_PI / 32)) + 1e-5;
  EXPECT_LT((lo - elo).cwiseAbs().maxCoeff(), tol) << lo.transpose() << " vs " << elo.transpose();
  EXPECT_LT((hi - ehi).cwiseAbs().maxCoeff(), tol) << hi.transpose() << " vs " << ehi.transpose();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return v;
}

const MeshObject& object(const ImportedMesh& m, const std::string& name) {
  for (const MeshObject& o : m.objects)
    if (o.name == name) return o;
  throw std::out_of_range("no object " + name);
}

// Every tessellated solid comes back closed and outward (no repair warning at all), with the
// volume of its polyhedron: a wall's slab minus its gap's slot or its hole's 32-gon
// (circumscribed: area n r^2 tan(pi / n)); balls and pillars a little less than the round solid.
TEST_P(GltfExportTest, SolidsAreClosedWithTheirVolumes) {
  scene_.obstacles.push_back({"ball", Ball{Vec3(0.3, 0.5, 0.4), 0.05}});
  scene_.obstacles.push_back({"post", Pillar{Vec3(0.3, -0.5, 0.4), Vec3(0, 1, 1).normalized(), 0.03, 0.2}});
  scene_.obstacles.push_back({"pole", Pillar{Vec3(-0.3, 0.0, 0.0), Vec3::UnitZ(), 0.02, std::nullopt}});
  GltfExportOptions options;
  options.q = paper14_q();
  options.slices = 32;
  const ImportedMesh m = import_mesh(export_to(options));
  for (const std::string& w : m.warnings) ADD_FAILURE() << w;
  for (const MeshObject& o : m.objects) EXPECT_GT(signed_volume(o.mesh), 0.0) << o.name;

  const double tol = 1e-5;  // float coordinates
  for (const std::string name : {"wall1", "wall2"}) {
    const NamedObstacle& ob = *std::find_if(scene_.obstacles.begin(), scene_.obstacles.end(),
                                            [&](const NamedObstacle& x) { return x.name == name; });
    const Wall& w = std::get<Wall>(ob.shape);
    ASSERT_EQ(w.openings.size(), 1u);
    const Opening& o = w.openings[0];
    const double cut = o.type == OpeningType::gap ? 2 * o.half_width * w.size.y()
                                                  : 32 * o.half_width * o.half_width * std::tan(M_PI / 32);
    EXPECT_NEAR(signed_volume(object(m, name).mesh), (w.size.x() * w.size.y() - cut) * w.thickness, tol) << name;
  }
  const double ball = signed_volume(object(m, "ball").mesh), round_ball = 4.0 / 3.0 * M_PI * std::pow(0.05, 3);
  EXPECT_LT(ball, round_ball);
  EXPECT_GT(ball, 0.97 * round_ball);
  const double post = signed_volume(object(m, "post").mesh),
               round_post = M_PI * 0.03 * 0.03 * 0.2 + 4.0 / 3.0 * M_PI * std::pow(0.03, 3);
  EXPECT_LT(post, round_post);
  EXPECT_GT(post, 0.97 * round_post);
  // The infinite pole is drawn over the robot's reach on both sides of the base's height.
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const Vec3& v : object(m, "pole").mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_NEAR(hi.z() - lo.z(), 2 * (scene_.robot.reach() + 0.3) + 2 * 0.02, 1e-4);
  EXPECT_NEAR(0.5 * (hi.z() + lo.z()), scene_.robot.base.translation().z(), 1e-5);
}

TEST_P(GltfExportTest, WrongConfigurationIsRefused) {
  GltfExportOptions options;
  options.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(scene_to_gltf(scene_, options, dir_ / ("x" + GetParam())), std::invalid_argument);
  options.q = paper14_q();
  options.motion = ramp(options.q, 3);
  options.motion->t[2] = 0.5;
  EXPECT_THROW(scene_to_gltf(scene_, options, dir_ / ("x" + GetParam())), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Formats, GltfExportTest, ::testing::Values(std::string(".gltf"), std::string(".glb")),
                         [](const auto& format) { return format.param.substr(1); });

}  // namespace
}  // namespace rrsim
