#pragma once
/// @file
/// Reads `rrsim-scene/1` files (YAML; JSON is valid YAML) into a Scene, validating
/// every field. Degrees in the file become radians; relative paths are resolved
/// against the scene file's folder.

#include "rrsim/kinematics/scene.hpp"

#include <filesystem>
#include <string_view>

namespace rrsim {

/// Loads and validates a scene file. Throws InputError naming file, line and field.
Scene load_scene(const std::filesystem::path& file);

/// Parses scene text; `file` names it in errors and anchors relative paths.
Scene parse_scene(std::string_view text, const std::filesystem::path& file);

}  // namespace rrsim
