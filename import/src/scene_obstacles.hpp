#pragma once
/// @file
/// Reading the `obstacles` list of a scene file (spec section 2): balls, pillars,
/// walls with their openings, and mesh files. Private to the import layer.

#include <filesystem>
#include <vector>

#include "rrsim/kinematics/scene.hpp"
#include "yaml_fields.hpp"

namespace rrsim::detail {

/// The obstacles of a scene: the solids in file order, and the mesh files for a later stage.
struct SceneObstacles {
  std::vector<NamedObstacle> solids;
  std::vector<MeshObstacle> meshes;
};

/// Reads and validates the list of obstacles; mesh files are resolved against `folder`.
/// Names are unique across solids and meshes; an unnamed obstacle K is "obstacleK" (0-based, as rrcheck).
SceneObstacles read_obstacles(const Field& list, const std::filesystem::path& folder);

}  // namespace rrsim::detail
