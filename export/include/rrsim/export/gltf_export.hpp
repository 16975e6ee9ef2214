#pragma once
/// @file
/// The scene as glTF 2.0 through assimp's exporter, for any 3D viewer: the robot as a node per
/// joint (the configuration is the nodes' rotations) with a capsule per link, the obstacles
/// tessellated (walls as slabs with their holes and gaps cut out), the mesh obstacles as meshes,
/// coloured materials, and optionally a path as an animation (rotation keys per joint node).
/// glTF is y up: the root node turns rrsim's z-up world frame W into it.

#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rrsim {

/// Joint angles q[k] (radians) reached at times t[k] (seconds, non-decreasing).
struct GltfMotion {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
};

/// What the export shows.
struct GltfExportOptions {
  Eigen::VectorXd q;                 ///< configuration of the joint nodes, radians (n angles)
  std::optional<GltfMotion> motion;  ///< one animation "path" when given
  int slices = 32;                   ///< segments around every circle
};

/// One written file, its path beside the requested one (a .gltf has its .bin buffer).
struct ExportedFile {
  std::filesystem::path path;
  std::string bytes;
};

/// Names of the nodes the export makes, for viewers and tests.
std::string gltf_joint_node(int joint);  ///< "joint<i>", i = 1..n
std::string gltf_link_node(int link);    ///< "link<i>", i = 0..n

/// The scene as glTF: `file` ending in .glb gives one binary file (assimp's "glb2"), any other
/// ending JSON (.gltf, "gltf2") plus its buffer file. Mesh obstacles whose `mesh` is set are
/// included; a mesh obstacle's modeled primitives are shown under its node. Throws
/// std::invalid_argument when q or the motion does not fit the robot, std::runtime_error when
/// assimp cannot export.
std::vector<ExportedFile> scene_to_gltf(const Scene& scene, const GltfExportOptions& options,
                                        const std::filesystem::path& file);

}  // namespace rrsim
