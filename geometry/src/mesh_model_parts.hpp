#pragma once
/// @file
/// The steps of model_mesh (geometry/src/mesh_model*.cpp), one file each: components,
/// box frames, primitive candidates, slab openings, splitting, pairs of slabs, measures.

#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/geometry/mesh_surface.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace rrsim::mesh_model {

/// Splits a mesh into its connected components after welding vertices closer than `weld`
/// (each component keeps only its own vertices, reindexed).
std::vector<TriangleMesh> connected_components(const TriangleMesh& mesh, double weld);

/// An oriented box: centre, axes (columns, right-handed, orthonormal) and half extents.
struct Box {
  Vec3 center = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Vec3 half = Vec3::Zero();
  double volume() const { return 8.0 * half.x() * half.y() * half.z(); }
};

/// The box of `points` with the given axes (the smallest along those axes).
Box box_along(const std::vector<Vec3>& points, const Eigen::Matrix3d& axes);

/// A small oriented box of `points`: the smallest of the world axes, the principal axes, the
/// `extra` axes and, when `optimal`, CGAL's optimal bounding box (deterministic seed; some 20 ms
/// whatever the size, so kept for parts the cheap frames do not fit).
Box oriented_box(const std::vector<Vec3>& points, const std::vector<Eigen::Matrix3d>& extra = {},
                 bool optimal = false);

/// Groups of parallel faces: a direction (unit, sign-normalised) and the area facing it.
struct FaceGroups {
  std::vector<Vec3> directions;
  std::vector<int> group_of_face;  ///< -1 for a face without area or beyond the group cap
};

/// Groups the faces by their area normals (twice the area times the unit normal).
FaceGroups group_faces(const std::vector<Vec3>& area_normals);

/// Axes from the largest group and the largest group orthogonal to it, given each group's area;
/// empty when there are no two orthogonal groups.
std::optional<Eigen::Matrix3d> face_axes(const FaceGroups& groups, const std::vector<double>& area_of_group);

/// Fraction of the faces' area that faces along one of the axes.
double face_share(const FaceGroups& groups, const std::vector<double>& area_of_group, const Eigen::Matrix3d& axes);

/// Volume enclosed by a closed oriented mesh (absolute value of the signed volume).
double enclosed_volume(const TriangleMesh& mesh);

/// A set of primitives with its volume (the sum: overlaps counted twice), the measure by which
/// candidates are compared: all candidates cover the part, the smallest is the tightest.
struct Candidate {
  std::vector<ModeledPrimitive> primitives;
  double volume = 0.0;
};

/// Volume of one primitive (a wall less its openings).
double primitive_volume(const Obstacle& shape);

/// A plain slab (a wall with no openings) filling `box`: its thinnest axis is the normal.
Wall box_wall(const Box& box);

/// The ball about the box centre through the farthest vertex.
Candidate fit_ball(const std::vector<Vec3>& points, const Box& box);

/// The pillar along box axis `axis` through the box centre, radius to the farthest vertex,
/// axis over the full extent.
Candidate fit_pillar(const std::vector<Vec3>& points, const Box& box, int axis);

/// A wall with `normal_axis` of the box as normal and the openings that go all the way
/// through (holes from inner loops of slices, gaps from slots open at an edge); a slot that
/// stops short of the far edge gives a wall with gaps over its depth and a plain slab beyond.
/// Empty when the part is not a closed mesh whose slices close. `surface` is the whole object's
/// (a hole's radius is the distance from its axis to it: never larger than the hole).
std::optional<Candidate> fit_slab(const TriangleMesh& mesh, const Box& box, int normal_axis,
                                  const MeshSurface& surface, const MeshModelOptions& options);

/// Covers a part (not necessarily closed) by plain slabs: cuts it by planes normal to its box
/// axes where the summed volume of the parts' boxes drops most, recursively.
Candidate split_into_boxes(const TriangleMesh& mesh, const MeshModelOptions& options);

/// The smallest of the convex primitives covering the points in `box`: the box as a slab, the
/// ball, or a pillar along one of its axes.
Candidate cover_part(const std::vector<Vec3>& points, const Box& box);

/// Plain slabs that stand side by side with aligned faces and a narrow space between them
/// (two standing books) are merged into one wall with a gap: the space.
void merge_slab_pairs(std::vector<ModeledPrimitive>& primitives);

/// Whether every sample point of `mesh` (those of the coverage measure: vertices and a grid on
/// each triangle) is within `tolerance` of the union.
bool covers_vertices(const TriangleMesh& mesh, const std::vector<ModeledPrimitive>& primitives, double tolerance);

/// Fills coverage, worst_outside and hausdorff_gap of `model` for `mesh` (whose surface is `surface`).
void measure_model(const TriangleMesh& mesh, const MeshSurface& surface, const MeshModelOptions& options,
                   MeshModel& model);

}  // namespace rrsim::mesh_model
