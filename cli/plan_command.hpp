#pragma once
/// @file
/// `rrsim plan SCENE [--method pull-back|waypoints] [--json FILE] [--csv FILE] [--render DIR]`.

#include <CLI/CLI.hpp>

namespace rrsim::cli {

/// Adds the subcommand to `app`; `exit_code` receives its status (0 planned, 1 no path).
void add_plan_command(CLI::App& app, int& exit_code);

}  // namespace rrsim::cli
