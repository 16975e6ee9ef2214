#pragma once
/// @file
/// Repair and orientation of a triangle soup (CGAL Polygon Mesh Processing): coincident
/// vertices merged, degenerate and duplicate triangles removed, the triangles of each connected
/// component oriented consistently, and closed components oriented outward (so that a solid's
/// signed volume is positive). Open and non-manifold input is kept and reported, never refused.

#include "rrsim/geometry/triangle_mesh.hpp"

#include <cstddef>

namespace rrsim {

/// What the repair changed and what it found.
struct MeshRepairReport {
  std::size_t merged_vertices = 0;        ///< vertices at the position of another one, merged
  std::size_t degenerate_triangles = 0;   ///< removed: repeated corner or collinear corners
  std::size_t duplicate_triangles = 0;    ///< removed: same three corners as another triangle
  std::size_t non_manifold_edges = 0;     ///< edges shared by more than two triangles
  std::size_t non_manifold_vertices = 0;  ///< vertices duplicated to make the surface manifold
  std::size_t border_edges = 0;           ///< edges with a triangle on one side only
  std::size_t components = 0;             ///< connected components of the result
  std::size_t reoriented_triangles = 0;   ///< triangles whose corner order was reversed
  bool closed = false;                    ///< no border edge: the mesh bounds a volume
};

/// A repaired mesh with its report.
struct RepairedMesh {
  TriangleMesh mesh;
  MeshRepairReport report;
};

/// Repairs `soup`. Throws std::invalid_argument for a vertex index out of range or a vertex
/// that is not finite.
RepairedMesh repair_mesh(const TriangleMesh& soup);

}  // namespace rrsim
