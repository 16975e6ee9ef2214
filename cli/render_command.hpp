#pragma once
/// @file
/// `rrsim render SCENE [--solutions FILE] [--path FILE] [--view front,top,side,oblique] [--out DIR]`,
/// and the pictures `rrsim solve --render DIR` writes.

#include "rrsim/kinematics/ik_solver.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace rrsim::cli {

/// Adds the subcommand to `app`; `exit_code` receives its status (0 written).
void add_render_command(CLI::App& app, int& exit_code);

/// Writes scene.png (the first solution, else the start) and convergence.png (semi-analytic and
/// Newton from the same initial value, plus `method` when it is neither) into `dir`.
void render_solve_pictures(const Scene& scene, const IkResult& result, IkMethod method, const std::filesystem::path& dir);

}  // namespace rrsim::cli
