#pragma once
/// @file
/// `rrsim export SCENE [--urdf FILE] [--gltf FILE] [--solutions FILE | --path FILE]`: the
/// scene's robot as URDF for the usual ROS viewers, the whole scene as glTF 2.0 (.glb or .gltf)
/// for any 3D viewer, at a solution's configuration or animated along a path.

#include <CLI/CLI.hpp>

namespace rrsim::cli {

/// Adds the subcommand to `app`; `exit_code` receives its status (0 written).
void add_export_command(CLI::App& app, int& exit_code);

}  // namespace rrsim::cli
