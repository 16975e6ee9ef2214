#pragma once
/// @file
/// Writes a Scene back as an `rrsim-scene/1` YAML file (spec section 2), so that a scene
/// built in memory (e.g. by generate_feasible_scene()) can be saved, checked by rrcheck and
/// read again by load_scene() to the same scene. Angles are written in degrees; every number
/// is written with as few digits as read back to the same double: lengths exactly, angles so
/// that load_scene's degree conversion gives the same radians (to the last bit where some
/// decimal text does, else within one unit in the last place).

#include "rrsim/kinematics/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rrsim {

/// YAML text of `scene`. Mesh files are written relative to `folder` when it is not empty,
/// as given otherwise. A wall with one opening at its centre is written as `type: hole` or
/// `type: gap`, any other wall as `type: wall` with its `openings` list; `up` is the wall's v.
std::string scene_to_yaml(const Scene& scene, const std::filesystem::path& folder = {});

/// YAML text of an obstacle list alone: `obstacles:` and its items written as in a scene (the
/// same short forms), to be pasted into a scene (rrsim model).
std::string obstacles_to_yaml(const std::vector<NamedObstacle>& obstacles);

/// Writes `scene` to `file` atomically (mesh paths relative to the file's folder).
/// Throws std::runtime_error naming the file when it cannot be written.
void write_scene(const std::filesystem::path& file, const Scene& scene);

}  // namespace rrsim
