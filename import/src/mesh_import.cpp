#include "rrsim/import/mesh_import.hpp"

#include "mesh_file_limits.hpp"
#include "rrsim/geometry/mesh_repair.hpp"
#include "rrsim/import/input_error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/commonMetaData.h>
#include <assimp/metadata.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <system_error>

namespace rrsim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& file, const std::string& reason) { throw InputError(file, 0, "file", reason); }

std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  Eigen::Affine3d a;
  a.matrix() = e;
  return a;
}

// assimp hands Collada (its <up_axis> converted) and glTF (y up by its specification) over with
// y up; rrsim's world has z up, so y becomes z and z becomes -y. Other formats carry no up axis
// and are taken as stored (CAD files are z up). The importer that read the file says which it
// was (the extension when it does not say).
Eigen::Affine3d up_axis_correction(const aiScene& scene, const fs::path& file) {
  std::string format;
  aiString source;
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, source)) format = source.C_Str();
  const std::string ext = lower_extension(file);
  const bool y_up = format.empty() ? (ext == ".dae" || ext == ".zae" || ext == ".gltf" || ext == ".glb")
                                   : (format.rfind("Collada", 0) == 0 || format.rfind("glTF", 0) == 0);
  Eigen::Affine3d r = Eigen::Affine3d::Identity();
  if (y_up) r.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return r;
}

// assimp's placeholders such as "<STL_BINARY>" or "$dummy" name no object.
bool is_real_name(const std::string& name) {
  return !name.empty() && !(name.front() == '<' && name.back() == '>') && name.front() != '$';
}

// One entry per node that has meshes, with its accumulated transform.
struct NodeInstance {
  const aiNode* node;
  Eigen::Affine3d X_FN;  // node to file frame
};

void collect_nodes(const aiNode* node, const Eigen::Affine3d& X_FP, std::vector<NodeInstance>& out, int depth) {
  if (depth > 1000) throw std::runtime_error("node hierarchy deeper than 1000 levels");
  const Eigen::Affine3d X_FN = X_FP * to_eigen(node->mTransformation);
  if (node->mNumMeshes > 0) out.push_back({node, X_FN});
  for (unsigned k = 0; k < node->mNumChildren; ++k) collect_nodes(node->mChildren[k], X_FN, out, depth + 1);
}

std::string object_name(const aiScene& scene, const aiNode& node, std::size_t k, std::set<std::string>& used) {
  std::string name = node.mName.C_Str();
  if (!is_real_name(name)) name = scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
  if (!is_real_name(name)) name = "object" + std::to_string(k);
  std::string unique = name;
  for (int n = 2; used.count(unique) > 0; ++n) unique = name + "_" + std::to_string(n);
  used.insert(unique);
  return unique;
}

// The triangles of the node's meshes in world coordinates, X_WN applied.
TriangleMesh node_mesh(const fs::path& file, const aiScene& scene, const NodeInstance& inst, const Eigen::Affine3d& X_WN,
                       const std::string& name) {
  TriangleMesh mesh;
  const bool mirrored = X_WN.linear().determinant() < 0.0;
  for (unsigned m = 0; m < inst.node->mNumMeshes; ++m) {
    const aiMesh& in = *scene.mMeshes[inst.node->mMeshes[m]];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      const aiVector3D& p = in.mVertices[v];
      const Vec3 p_W = X_WN * Vec3(p.x, p.y, p.z);
      if (!p_W.allFinite())
        refuse(file, "object '" + name + "': vertex " + std::to_string(v) + " has a coordinate that is not finite");
      // The bound of every length in a scene file (spec section 2), in metres after scale and pose.
      constexpr double kFarthest = 1e6;
      if (p_W.cwiseAbs().maxCoeff() > kFarthest)
        refuse(file, "object '" + name + "': vertex " + std::to_string(v) + " lies " +
                         std::to_string(p_W.cwiseAbs().maxCoeff()) + " m out, beyond 1e6 m (check the scale)");
      mesh.vertices.push_back(p_W);
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the format
      std::array<int, 3> t{};
      for (int c = 0; c < 3; ++c) {
        if (face.mIndices[c] >= in.mNumVertices)
          refuse(file, "object '" + name + "': face " + std::to_string(f) + " names vertex " +
                           std::to_string(face.mIndices[c]) + " of " + std::to_string(in.mNumVertices));
        t[static_cast<std::size_t>(c)] = base + static_cast<int>(face.mIndices[c]);
      }
      if (mirrored) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

// The repair's findings that a user should hear of, one line each.
void report_repair(const std::string& name, const MeshRepairReport& r, std::vector<std::string>& warnings) {
  const std::string who = "object '" + name + "': ";
  auto say = [&](std::size_t n, const std::string& what) {
    if (n > 0) warnings.push_back(who + std::to_string(n) + " " + what);
  };
  if (!r.closed) warnings.push_back(who + "open mesh (" + std::to_string(r.border_edges) + " border edges)");
  say(r.non_manifold_edges, "non-manifold edges");
  say(r.non_manifold_vertices, "non-manifold vertices split");
  say(r.degenerate_triangles, "degenerate triangles removed");
  say(r.duplicate_triangles, "duplicate triangles removed");
  say(r.reoriented_triangles, "triangles reoriented");
}

// Why the faces as the format read them cannot go through the post-processing, if they cannot:
// assimp 5.2.5 (as Debian builds it, with assertions) aborts in its triangulation on a face
// without corners (a truncated PLY gives them) and reads out of bounds on an index past the end.
std::optional<std::string> broken_faces(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    if (mesh.mNumFaces > 0 && (mesh.mFaces == nullptr || mesh.mVertices == nullptr))
      return "mesh " + std::to_string(m) + " has faces but no vertex or face data";
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        return "mesh " + std::to_string(m) + ": face " + std::to_string(f) + " has no corners (truncated file?)";
      for (unsigned c = 0; c < face.mNumIndices; ++c)
        if (face.mIndices[c] >= mesh.mNumVertices)
          return "mesh " + std::to_string(m) + ": face " + std::to_string(f) + " names vertex " +
                 std::to_string(face.mIndices[c]) + " of " + std::to_string(mesh.mNumVertices);
    }
  }
  return std::nullopt;
}

// Reads the file as its format gives it, checks the faces, then post-processes: triangulated,
// points and lines dropped, identical vertices joined. Nothing but positions is kept (normals
// would keep STL's coincident corners apart when identical vertices are joined).
const aiScene* read_scene(Assimp::Importer& importer, const fs::path& file) {
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
                                  aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* raw = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  if (raw == nullptr) return nullptr;
  if (auto why = broken_faces(*raw)) refuse(file, *why);
  return importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_SortByPType |
                                      aiProcess_JoinIdenticalVertices);
}

}  // namespace

ImportedMesh import_mesh(const fs::path& file, const MeshImportOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) refuse(file, fs::exists(file, ec) ? "not a regular file" : "no such file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) refuse(file, "cannot read: " + ec.message());
  if (!std::ifstream(file, std::ios::binary)) refuse(file, "cannot open for reading");
  if (size == 0) refuse(file, "empty file");
  if (!(options.scale > 0.0) || !std::isfinite(options.scale))
    refuse(file, "scale " + std::to_string(options.scale) + " is not a positive number");
  if (auto reason = mesh_detail::refuse_before_reading(file, size, options.max_triangles)) refuse(file, *reason);

  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = read_scene(importer, file);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    refuse(file, std::string("assimp: ") + e.what());
  }
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown format";
    // SortByPType removing every mesh: the file held only points or lines.
    if (why.find("No meshes remaining") != std::string::npos) refuse(file, "no triangles (only points or lines)");
    for (const char* empty : {"contains no faces", "has no faces", "mNumMeshes is 0", "contains no vertices"})
      if (why.find(empty) != std::string::npos) refuse(file, "no triangles (assimp: " + why + ")");
    refuse(file, "assimp: " + why);
  }
  if (scene->mRootNode == nullptr) refuse(file, "no triangles (no scene graph)");

  std::vector<NodeInstance> nodes;
  try {
    collect_nodes(scene->mRootNode, Eigen::Affine3d::Identity(), nodes, 0);
  } catch (const std::exception& e) {
    refuse(file, e.what());
  }
  std::size_t triangles = 0;
  for (const NodeInstance& inst : nodes)
    for (unsigned m = 0; m < inst.node->mNumMeshes; ++m) {
      if (inst.node->mMeshes[m] >= scene->mNumMeshes) refuse(file, "a node names a mesh that does not exist");
      triangles += scene->mMeshes[inst.node->mMeshes[m]]->mNumFaces;
    }
  if (triangles > options.max_triangles)
    refuse(file, std::to_string(triangles) + " triangles, more than the cap of " + std::to_string(options.max_triangles));

  const Eigen::Affine3d X_WF = options.pose * Eigen::Scaling(options.scale) * up_axis_correction(*scene, file);
  ImportedMesh result;
  std::set<std::string> used;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    MeshObject object;
    object.name = object_name(*scene, *nodes[k].node, k, used);
    const TriangleMesh soup = node_mesh(file, *scene, nodes[k], X_WF * nodes[k].X_FN, object.name);
    if (soup.triangles.empty()) continue;
    RepairedMesh repaired = repair_mesh(soup);
    if (repaired.mesh.triangles.empty()) {
      result.warnings.push_back("object '" + object.name + "': dropped, all of its " +
                                std::to_string(soup.triangles.size()) + " triangles are degenerate");
      continue;
    }
    report_repair(object.name, repaired.report, result.warnings);
    object.mesh = std::move(repaired.mesh);
    result.objects.push_back(std::move(object));
  }
  if (result.objects.empty()) refuse(file, "no triangles");
  return result;
}

}  // namespace rrsim
