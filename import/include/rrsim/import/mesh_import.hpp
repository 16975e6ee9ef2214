#pragma once
/// @file
/// Mesh files through assimp (STL, OBJ, PLY, OFF, glTF 2.0, FBX, 3MF, Collada, ...): one
/// object per mesh node with the node transforms applied, then the scene's scale and pose,
/// z up (Collada's up-axis conversion undone), repaired and oriented (CGAL PMP).

#include "rrsim/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rrsim {

/// How a mesh file is placed and how much of it is accepted.
struct MeshImportOptions {
  double scale = 1.0;                                      ///< file units to metres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_WM, applied after the scale
  std::size_t max_triangles = 5'000'000;                   ///< memory-safe cap on the whole file
};

/// The objects of a file and what was repaired or doubtful on the way.
struct ImportedMesh {
  std::vector<MeshObject> objects;
  std::vector<std::string> warnings;  ///< "object 'x': open mesh (12 border edges)", ...
};

/// Reads a mesh file. Throws InputError(file, 0, "file", reason) when the file cannot be read,
/// has no triangle, exceeds the cap, or holds coordinates that are not finite.
ImportedMesh import_mesh(const std::filesystem::path& file, const MeshImportOptions& options = {});

}  // namespace rrsim
