#pragma once
/// @file
/// Automatic modeling of a mesh object by the elementary obstacles (the paper's II.A, Fig. 2):
/// each connected component becomes walls with holes and gaps, pillars and balls, split into
/// parts until the parts are covered. Conservative: every point of the mesh lies inside the
/// union of the primitives (or within `coverage_tolerance`); openings are never made larger.

#include "rrsim/geometry/triangle_mesh.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// Settings of the modeling.
struct MeshModelOptions {
  double coverage_tolerance = 1e-4;  ///< metres a mesh point may lie outside the model
  /// Also try CGAL's optimal oriented box on an object's largest loose part that has no dominant
  /// planar faces (an organic shape): 20 ms to seconds per part, so off on the fast path, where
  /// the boxes come from the world axes, the principal axes and the largest face groups.
  bool optimal_boxes = false;
};

/// One primitive of a model with what it stands for ("slab", "books gap", ...).
struct ModeledPrimitive {
  Obstacle shape;
  std::string role;  ///< short human text: what part of the mesh it models
};

/// The model of one mesh object and how well it fits.
struct MeshModel {
  std::vector<ModeledPrimitive> primitives;
  double coverage = 0.0;        ///< fraction of the mesh sample points inside the model (1 = all)
  double worst_outside = 0.0;   ///< largest distance of a mesh point outside the model, metres
  double hausdorff_gap = 0.0;   ///< largest distance from the model's surface to the mesh, metres
  double seconds = 0.0;         ///< wall time of the modeling
  std::vector<std::string> warnings;
};

/// Models one object. Throws std::invalid_argument when the mesh has no triangle.
MeshModel model_mesh(const TriangleMesh& mesh, const MeshModelOptions& options = {});

}  // namespace rrsim
