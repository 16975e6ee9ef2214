#pragma once
/// @file
/// `rrsim model MESH [--scale S] [--out FILE.yaml] [--json] [--render DIR [--view V,...]]`: models the objects of a mesh file
/// as the elementary obstacles (walls with holes and gaps, pillars, balls), prints per object the
/// primitives, their coverage of the mesh, the gap between model and mesh and the time, and
/// writes the primitives as an `rrsim-scene/1` obstacle list to paste into a scene; --render
/// draws DIR/model.png, the primitives with the mesh's outline over them (render_model.hpp).

#include <CLI/CLI.hpp>

#include <string>

namespace rrsim::cli {

/// Options of `rrsim model`.
struct ModelOptions {
  std::string mesh;
  double scale = 1.0;  ///< file units to metres
  std::string out;     ///< obstacle list file; empty: not written
  bool json = false;
  std::string render;                          ///< folder of model.png; empty: not drawn
  std::string views = "front,top,side,oblique";
};

/// Adds the subcommand to `app`; `exit_code` receives its status when it runs.
void add_model_command(CLI::App& app, int& exit_code);

/// Runs the modeling. Returns 0; throws InputError on bad input.
int run_model(const ModelOptions& options);

}  // namespace rrsim::cli
