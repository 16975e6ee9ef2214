#pragma once
/// @file
/// `rrsim model MESH [--scale S] [--out FILE.yaml] [--json]`: models the objects of a mesh file
/// as the elementary obstacles (walls with holes and gaps, pillars, balls), prints per object the
/// primitives, their coverage of the mesh, the gap between model and mesh and the time, and
/// writes the primitives as an `rrsim-scene/1` obstacle list to paste into a scene.

#include <CLI/CLI.hpp>

#include <string>

namespace rrsim::cli {

/// Options of `rrsim model`.
struct ModelOptions {
  std::string mesh;
  double scale = 1.0;  ///< file units to metres
  std::string out;     ///< obstacle list file; empty: not written
  bool json = false;
};

/// Adds the subcommand to `app`; `exit_code` receives its status when it runs.
void add_model_command(CLI::App& app, int& exit_code);

/// Runs the modeling. Returns 0; throws InputError on bad input.
int run_model(const ModelOptions& options);

}  // namespace rrsim::cli
