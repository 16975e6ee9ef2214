#pragma once
/// @file
/// A triangle mesh in rrsim's own types (Eigen), as the import layer hands it on and the
/// modeling works on it: third-party mesh types (assimp, CGAL) stay inside their adapters.

#include "rrsim/geometry/obstacles.hpp"

#include <array>
#include <string>
#include <vector>

namespace rrsim {

/// Vertices in metres in the world frame W and triangles as vertex indices, counter-clockwise
/// seen from outside once oriented.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// One object of a mesh file (a mesh node of the file, its transforms applied).
struct MeshObject {
  std::string name;
  TriangleMesh mesh;
};

}  // namespace rrsim
