#pragma once
/// @file
/// `rrsim export SCENE --urdf FILE`: the scene's robot as URDF, for the usual ROS viewers.

#include <CLI/CLI.hpp>

namespace rrsim::cli {

/// Adds the subcommand to `app`; `exit_code` receives its status (0 written).
void add_export_command(CLI::App& app, int& exit_code);

}  // namespace rrsim::cli
