#pragma once
/// @file
/// `rrsim solve SCENE [--all] [--method auto|semi|newton] [--json FILE]`.

#include <CLI/CLI.hpp>

namespace rrsim::cli {

/// Adds the subcommand to `app`; `exit_code` receives its status (0 solved, 1 no solution).
void add_solve_command(CLI::App& app, int& exit_code);

}  // namespace rrsim::cli
