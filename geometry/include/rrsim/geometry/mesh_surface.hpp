#pragma once
/// @file
/// Exact distance queries to a triangle mesh through an AABB tree (CGAL): the check of
/// solutions and paths against a mesh itself, and the tightness measure of a mesh model.

#include "rrsim/geometry/triangle_mesh.hpp"

#include <memory>

namespace rrsim {

/// The surface of a triangle mesh, with an AABB tree over its triangles; immutable once built,
/// so concurrent queries are safe.
class MeshSurface {
 public:
  /// Builds the tree (O(n log n)). Throws std::invalid_argument for an index out of range.
  explicit MeshSurface(const TriangleMesh& mesh);
  ~MeshSurface();
  MeshSurface(MeshSurface&&) noexcept;
  MeshSurface& operator=(MeshSurface&&) noexcept;

  /// Whether the mesh bounds a volume (closed, manifold), so that `contains` means something.
  bool closed() const;

  /// Whether p lies inside the bounded volume (false for an open mesh).
  bool contains(const Vec3& p_W) const;

  /// Distance from p to the nearest point of any triangle; 0 inside a closed mesh.
  double distance(const Vec3& p_W) const;

  /// Distance from p to the nearest point of any triangle, inside or outside (unsigned).
  double surface_distance(const Vec3& p_W) const;

  /// Distance from a segment to the nearest triangle; 0 when it touches or crosses a
  /// triangle or lies inside a closed mesh. Exact up to floating point rounding.
  double distance(const Segment& s_W) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace rrsim
