#include "rrsim/export/gltf_export.hpp"

#include "gltf_memory_io.hpp"
#include "gltf_shapes.hpp"

#include <Eigen/Geometry>
#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace rrsim {
namespace {

using gltf_detail::Tessellation;

struct Colour {
  float r, g, b, a;
};

// The palette of the pictures (render_style.hpp), as linear factors.
constexpr Colour kLink{230 / 255.f, 159 / 255.f, 0.f, 1.f};
constexpr Colour kWall{86 / 255.f, 180 / 255.f, 233 / 255.f, 0.55f};
constexpr Colour kBall{204 / 255.f, 121 / 255.f, 167 / 255.f, 0.8f};
constexpr Colour kPillar{0.f, 158 / 255.f, 115 / 255.f, 0.8f};
constexpr Colour kMesh{0.55f, 0.55f, 0.55f, 1.f};
constexpr Colour kModel{86 / 255.f, 180 / 255.f, 233 / 255.f, 0.3f};

aiMatrix4x4 to_ai(const Eigen::Isometry3d& X) {
  const Eigen::Matrix4d m = X.matrix();
  return aiMatrix4x4(static_cast<ai_real>(m(0, 0)), static_cast<ai_real>(m(0, 1)), static_cast<ai_real>(m(0, 2)),
                     static_cast<ai_real>(m(0, 3)), static_cast<ai_real>(m(1, 0)), static_cast<ai_real>(m(1, 1)),
                     static_cast<ai_real>(m(1, 2)), static_cast<ai_real>(m(1, 3)), static_cast<ai_real>(m(2, 0)),
                     static_cast<ai_real>(m(2, 1)), static_cast<ai_real>(m(2, 2)), static_cast<ai_real>(m(2, 3)), 0, 0, 0,
                     1);
}

aiQuaternion to_ai(const Eigen::Quaterniond& q) {
  return aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()), static_cast<ai_real>(q.y()),
                      static_cast<ai_real>(q.z()));
}

Eigen::Isometry3d translation(const Vec3& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

// The pose taking z onto `direction` with its origin at `origin`.
Eigen::Isometry3d along(const Vec3& origin, const Vec3& direction) {
  Eigen::Isometry3d X = translation(origin);
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), direction.normalized()).toRotationMatrix();
  return X;
}

Eigen::Isometry3d joint_rotation(JointAxis axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis_vector(axis)).toRotationMatrix();
  return X;
}

// Builds the aiScene; assimp's types own their parts through raw arrays, which its destructor
// frees, so every part is allocated the way assimp expects and handed over at once.
class SceneBuilder {
 public:
  SceneBuilder() : scene_(std::make_unique<aiScene>()) {}

  unsigned material(const std::string& name, const Colour& c) {
    auto m = std::make_unique<aiMaterial>();
    const aiString n(name);
    m->AddProperty(&n, AI_MATKEY_NAME);
    // assimp's glTF writer multiplies the base colour's alpha by the opacity: alpha goes in once.
    const aiColor4D base(c.r, c.g, c.b, 1.f);
    m->AddProperty(&base, 1, AI_MATKEY_BASE_COLOR);
    const aiColor3D diffuse(c.r, c.g, c.b);
    m->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    const float opacity = c.a;
    m->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
    const float metallic = 0.f, roughness = 0.7f;
    m->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
    m->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
    materials_.push_back(std::move(m));
    return static_cast<unsigned>(materials_.size() - 1);
  }

  // With `smooth`, vertex normals averaged over the triangles around each vertex (the round
  // capsules); without, viewers shade every triangle flat, as glTF asks of a mesh without normals.
  unsigned mesh(const std::string& name, const TriangleMesh& tm, unsigned material, bool smooth = false) {
    auto m = std::make_unique<aiMesh>();
    m->mName = aiString(name);
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mMaterialIndex = material;
    m->mNumVertices = static_cast<unsigned>(tm.vertices.size());
    m->mVertices = new aiVector3D[tm.vertices.size()];
    for (std::size_t k = 0; k < tm.vertices.size(); ++k) {
      const Vec3& v = tm.vertices[k];
      m->mVertices[k] = aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z()));
    }
    if (smooth) {
      std::vector<Vec3> normals(tm.vertices.size(), Vec3::Zero());
      for (const auto& t : tm.triangles) {
        const Vec3 n = (tm.vertices[t[1]] - tm.vertices[t[0]]).cross(tm.vertices[t[2]] - tm.vertices[t[0]]);
        for (int c : t) normals[c] += n;
      }
      m->mNormals = new aiVector3D[tm.vertices.size()];
      for (std::size_t k = 0; k < normals.size(); ++k) {
        const Vec3 n = normals[k].normalized();
        m->mNormals[k] = aiVector3D(static_cast<ai_real>(n.x()), static_cast<ai_real>(n.y()), static_cast<ai_real>(n.z()));
      }
    }
    m->mNumFaces = static_cast<unsigned>(tm.triangles.size());
    m->mFaces = new aiFace[tm.triangles.size()];
    for (std::size_t k = 0; k < tm.triangles.size(); ++k) {
      aiFace& f = m->mFaces[k];
      f.mNumIndices = 3;
      f.mIndices = new unsigned[3];
      for (int c = 0; c < 3; ++c) f.mIndices[c] = static_cast<unsigned>(tm.triangles[k][static_cast<std::size_t>(c)]);
    }
    meshes_.push_back(std::move(m));
    return static_cast<unsigned>(meshes_.size() - 1);
  }

  struct Node {
    std::string name;
    aiMatrix4x4 transform;
    std::vector<unsigned> meshes;
    std::vector<std::size_t> children;
  };

  std::size_t node(const std::string& name, const Eigen::Isometry3d& X_PN, std::optional<std::size_t> parent,
                   std::vector<unsigned> meshes = {}) {
    std::string unique = name;
    for (int k = 2; names_.count(unique) > 0; ++k) unique = name + "_" + std::to_string(k);
    names_.insert(unique);
    nodes_.push_back({unique, to_ai(X_PN), std::move(meshes), {}});
    if (parent) nodes_[*parent].children.push_back(nodes_.size() - 1);
    return nodes_.size() - 1;
  }

  const std::string& name_of(std::size_t node) const { return nodes_[node].name; }

  void animation(std::unique_ptr<aiAnimation> a) { animations_.push_back(std::move(a)); }

  // Hands every part to the aiScene; node 0 is the root.
  std::unique_ptr<aiScene> finish() {
    scene_->mRootNode = make_node(0, nullptr);
    scene_->mNumMaterials = static_cast<unsigned>(materials_.size());
    scene_->mMaterials = new aiMaterial*[materials_.size()];
    for (std::size_t k = 0; k < materials_.size(); ++k) scene_->mMaterials[k] = materials_[k].release();
    scene_->mNumMeshes = static_cast<unsigned>(meshes_.size());
    scene_->mMeshes = new aiMesh*[meshes_.size()];
    for (std::size_t k = 0; k < meshes_.size(); ++k) scene_->mMeshes[k] = meshes_[k].release();
    if (!animations_.empty()) {
      scene_->mNumAnimations = static_cast<unsigned>(animations_.size());
      scene_->mAnimations = new aiAnimation*[animations_.size()];
      for (std::size_t k = 0; k < animations_.size(); ++k) scene_->mAnimations[k] = animations_[k].release();
    }
    return std::move(scene_);
  }

 private:
  aiNode* make_node(std::size_t k, aiNode* parent) {
    const Node& n = nodes_[k];
    auto* out = new aiNode(n.name);
    out->mParent = parent;
    out->mTransformation = n.transform;
    if (!n.meshes.empty()) {
      out->mNumMeshes = static_cast<unsigned>(n.meshes.size());
      out->mMeshes = new unsigned[n.meshes.size()];
      std::copy(n.meshes.begin(), n.meshes.end(), out->mMeshes);
    }
    if (!n.children.empty()) {
      out->mNumChildren = static_cast<unsigned>(n.children.size());
      out->mChildren = new aiNode*[n.children.size()];
      for (std::size_t c = 0; c < n.children.size(); ++c) out->mChildren[c] = make_node(n.children[c], out);
    }
    return out;
  }

  std::unique_ptr<aiScene> scene_;
  std::vector<std::unique_ptr<aiMaterial>> materials_;
  std::vector<std::unique_ptr<aiMesh>> meshes_;
  std::vector<std::unique_ptr<aiAnimation>> animations_;
  std::vector<Node> nodes_;
  std::set<std::string> names_;
};

void check_q(const Chain& robot, const Eigen::VectorXd& q, const std::string& what) {
  if (q.size() != robot.dof())
    throw std::invalid_argument(what + " has " + std::to_string(q.size()) + " angles, the robot " +
                                std::to_string(robot.dof()) + " joints");
  if (!q.allFinite()) throw std::invalid_argument(what + " has an angle that is not finite");
}

// The robot: base node at X_WB, then joint<i> at the tip of link i-1 turned by q_i; link<i> holds
// the capsule of link i in the frame of joint i (link0 in the base frame).
std::vector<std::size_t> add_robot(SceneBuilder& b, const Chain& robot, const Eigen::VectorXd& q, std::size_t root,
                                   const Tessellation& t) {
  const unsigned mat = b.material("link", kLink);
  const std::size_t base = b.node("robot", robot.base, root);
  std::vector<std::size_t> joints;
  std::size_t frame = base;
  for (int i = 0; i <= robot.dof(); ++i) {
    const double length = robot.lengths[static_cast<std::size_t>(i)];
    const unsigned m = b.mesh(gltf_link_node(i), gltf_detail::capsule_mesh(robot.radius, length, t), mat, true);
    b.node(gltf_link_node(i), Eigen::Isometry3d::Identity(), frame, {m});
    if (i == robot.dof()) break;
    const Eigen::Isometry3d X = translation(Vec3(0, 0, length)) * joint_rotation(robot.axes[static_cast<std::size_t>(i)], q[i]);
    frame = b.node(gltf_joint_node(i + 1), X, frame);
    joints.push_back(frame);
  }
  return joints;
}

// An infinite pillar is drawn as long as the robot's reach around the point of its axis nearest
// the base, on either side.
Pillar visible_pillar(const Pillar& p, const Chain& robot) {
  Pillar out = p;
  if (p.length) return out;
  const Vec3 base = robot.base.translation();
  const Vec3 d = p.direction.normalized();
  out.point = p.point + d * d.dot(base - p.point);
  out.length = 2.0 * (robot.reach() + (out.point - base).norm());
  return out;
}

void add_obstacle(SceneBuilder& b, const NamedObstacle& o, std::size_t parent, const Chain& robot, unsigned wall_mat,
                  unsigned ball_mat, unsigned pillar_mat, const Tessellation& t) {
  if (const auto* ball = std::get_if<Ball>(&o.shape)) {
    const unsigned m = b.mesh(o.name, gltf_detail::capsule_mesh(ball->radius, 0.0, t), ball_mat, true);
    b.node(o.name, translation(ball->center), parent, {m});
  } else if (const auto* pillar = std::get_if<Pillar>(&o.shape)) {
    const Pillar p = visible_pillar(*pillar, robot);
    const Vec3 d = p.direction.normalized();
    const unsigned m = b.mesh(o.name, gltf_detail::capsule_mesh(p.radius, *p.length, t), pillar_mat, true);
    b.node(o.name, along(p.point - d * (*p.length / 2), d), parent, {m});
  } else if (const auto* wall = std::get_if<Wall>(&o.shape)) {
    const unsigned m = b.mesh(o.name, gltf_detail::wall_mesh(*wall, t), wall_mat);
    b.node(o.name, Eigen::Isometry3d::Identity(), parent, {m});
  }
}

std::unique_ptr<aiAnimation> path_animation(const SceneBuilder& b, const std::vector<std::size_t>& joints,
                                            const Chain& robot, const GltfMotion& motion) {
  if (motion.t.size() != motion.q.size() || motion.t.empty())
    throw std::invalid_argument("motion: " + std::to_string(motion.t.size()) + " times for " +
                                std::to_string(motion.q.size()) + " configurations");
  for (std::size_t k = 0; k < motion.q.size(); ++k) {
    check_q(robot, motion.q[k], "motion q[" + std::to_string(k) + "]");
    if (!std::isfinite(motion.t[k]) || (k > 0 && motion.t[k] < motion.t[k - 1]))
      throw std::invalid_argument("motion t[" + std::to_string(k) + "] is not finite and non-decreasing");
  }
  auto a = std::make_unique<aiAnimation>();
  a->mName = aiString("path");
  a->mTicksPerSecond = 1.0;  // times in seconds
  a->mDuration = motion.t.back() - motion.t.front();
  a->mNumChannels = static_cast<unsigned>(joints.size());
  a->mChannels = new aiNodeAnim*[joints.size()];
  for (std::size_t i = 0; i < joints.size(); ++i) {
    auto* c = new aiNodeAnim;
    a->mChannels[i] = c;
    c->mNodeName = aiString(b.name_of(joints[i]));
    const double length = robot.lengths[i];
    // glTF animates translation, rotation and scale independently; the joint's fixed offset
    // goes in as one translation key so viewers that reset channels keep it.
    c->mNumPositionKeys = 1;
    c->mPositionKeys = new aiVectorKey[1];
    c->mPositionKeys[0] = aiVectorKey(0.0, aiVector3D(0, 0, static_cast<ai_real>(length)));
    c->mNumRotationKeys = static_cast<unsigned>(motion.q.size());
    c->mRotationKeys = new aiQuatKey[motion.q.size()];
    for (std::size_t k = 0; k < motion.q.size(); ++k) {
      const Eigen::Quaterniond r(Eigen::AngleAxisd(motion.q[k][static_cast<Eigen::Index>(i)], axis_vector(robot.axes[i])));
      c->mRotationKeys[k] = aiQuatKey(motion.t[k] - motion.t.front(), to_ai(r));
    }
  }
  return a;
}

}  // namespace

std::string gltf_joint_node(int joint) { return "joint" + std::to_string(joint); }
std::string gltf_link_node(int link) { return "link" + std::to_string(link); }

std::vector<ExportedFile> scene_to_gltf(const Scene& scene, const GltfExportOptions& options,
                                        const std::filesystem::path& file) {
  check_q(scene.robot, options.q, "q");
  const Tessellation t{std::max(8, options.slices), std::max(2, options.slices / 4)};
  SceneBuilder b;
  // glTF is y up: the root turns W (z up) so that W's z becomes glTF's y.
  Eigen::Isometry3d X_GW = Eigen::Isometry3d::Identity();
  X_GW.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  const std::size_t root = b.node(scene.name.empty() ? std::string("rrsim_scene") : scene.name, X_GW, std::nullopt);
  const std::vector<std::size_t> joints = add_robot(b, scene.robot, options.q, root, t);

  const unsigned wall_mat = b.material("wall", kWall), ball_mat = b.material("ball", kBall),
                 pillar_mat = b.material("pillar", kPillar);
  std::set<std::size_t> modeled;
  for (const MeshObstacle& m : scene.meshes) modeled.insert(m.primitives.begin(), m.primitives.end());
  if (modeled.size() < scene.obstacles.size()) {
    const std::size_t parent = b.node("obstacles", Eigen::Isometry3d::Identity(), root);
    for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
      if (modeled.count(k) == 0) add_obstacle(b, scene.obstacles[k], parent, scene.robot, wall_mat, ball_mat, pillar_mat, t);
  }
  if (!scene.meshes.empty()) {
    const unsigned mesh_mat = b.material("mesh", kMesh), model_mat = b.material("model", kModel);
    const std::size_t parent = b.node("meshes", Eigen::Isometry3d::Identity(), root);
    for (const MeshObstacle& m : scene.meshes) {
      std::vector<unsigned> surface;
      if (m.mesh && !m.mesh->triangles.empty()) surface.push_back(b.mesh(m.name, *m.mesh, mesh_mat));
      const std::size_t node = b.node(m.name, Eigen::Isometry3d::Identity(), parent, surface);
      if (m.primitives.empty()) continue;
      const std::size_t model = b.node(m.name + " model", Eigen::Isometry3d::Identity(), node);
      for (std::size_t k : m.primitives)
        if (k < scene.obstacles.size()) add_obstacle(b, scene.obstacles[k], model, scene.robot, model_mat, model_mat, model_mat, t);
    }
  }
  if (options.motion) b.animation(path_animation(b, joints, scene.robot, *options.motion));

  const std::unique_ptr<aiScene> ai = b.finish();
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return gltf_detail::export_to_memory(*ai, ext == ".glb" ? "glb2" : "gltf2", file);
}

}  // namespace rrsim
