#pragma once
/// @file
/// A problem as a scene file states it (spec section 2): robot, obstacles, goal,
/// start, passages and solver settings, in SI units.

#include "rrsim/geometry/mesh_surface.hpp"
#include "rrsim/geometry/obstacles.hpp"
#include "rrsim/kinematics/chain.hpp"
#include "rrsim/kinematics/path_timing.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rrsim {

/// The goal pose of the tool; with no rotation the goal is position-only.
struct Goal {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> rotation;
};

/// A declared passage: link `link` (0..n) threads obstacle `obstacle` (an index into
/// Scene::obstacles, always a wall).
struct Passage {
  std::size_t obstacle = 0;
  int link = 0;
};

/// How well a mesh obstacle's primitives model it (geometry/mesh_model.hpp, summed over its objects).
struct MeshModelSummary {
  double coverage = 0.0;       ///< fraction of the mesh sample points inside the primitives
  double worst_outside = 0.0;  ///< largest distance of a mesh point outside them, metres
  double hausdorff_gap = 0.0;  ///< largest distance from the primitives' surfaces to the mesh, metres
  double seconds = 0.0;        ///< time of import and modeling
  std::vector<std::string> warnings;
};

/// A mesh obstacle as declared, and once loaded (import/scene_loader.hpp) its triangles in W,
/// their surface for the exact final check, and the primitives that model it.
struct MeshObstacle {
  std::string name;
  std::filesystem::path file;
  double scale = 1.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::shared_ptr<const TriangleMesh> mesh;     ///< all objects of the file, in W
  std::shared_ptr<const MeshSurface> surface;   ///< distance queries to `mesh`
  std::vector<std::size_t> primitives;          ///< indices into Scene::obstacles of its model
  MeshModelSummary model;
};

/// Tolerances and margins of the solver and of the validity test.
struct SolverSettings {
  double margin = 0.0;                  ///< required clearance, metres
  double position_tolerance = 1e-6;     ///< metres
  double orientation_tolerance = 1e-6;  ///< radians
  TimingLimits timing;                  ///< of a planned path's time stamps (solver.velocity, solver.acceleration)
};

/// Everything a scene file says.
struct Scene {
  std::string name;
  std::string description;
  std::filesystem::path source;  ///< the file it was read from, if any
  Chain robot;
  std::vector<NamedObstacle> obstacles;
  std::vector<MeshObstacle> meshes;
  std::optional<Goal> goal;
  std::optional<Eigen::VectorXd> start;  ///< radians
  std::vector<Passage> passages;
  SolverSettings solver;
};

}  // namespace rrsim
