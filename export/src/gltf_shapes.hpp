#pragma once
/// @file
/// Triangle meshes of the shapes a glTF scene shows: capsules (links, balls, pillars) and walls
/// (slabs with their holes and gaps cut out, a hole as a polygon around its circle).

#include "rrsim/geometry/obstacles.hpp"
#include "rrsim/geometry/triangle_mesh.hpp"

namespace rrsim::gltf_detail {

/// Segments around a circle and rings per hemisphere of the tessellations.
struct Tessellation {
  int slices = 32;
  int rings = 8;
};

/// The capsule of all points within `radius` of the segment from the origin to (0, 0, length),
/// in its own frame; a sphere when the length is 0. Outward, counter-clockwise.
TriangleMesh capsule_mesh(double radius, double length, const Tessellation& t = {});

/// The solid of a wall in world coordinates: its slab minus the gaps (slots across u, the
/// whole height) and holes (a polygon of `t.slices` sides circumscribing each hole's circle,
/// so the drawn solid never covers a point of the real opening). Outward, counter-clockwise;
/// the faces are cut into vertical strips at the holes' corners, each strip into cells between
/// the holes; closed (watertight) in general position.
TriangleMesh wall_mesh(const Wall& wall, const Tessellation& t = {});

}  // namespace rrsim::gltf_detail
