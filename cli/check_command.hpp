#pragma once
/// @file
/// `rrsim check SCENE [--q DEG,...] [--json]`: validates a scene and optionally one configuration.

#include <CLI/CLI.hpp>

#include <string>

namespace rrsim::cli {

/// Options of `rrsim check`.
struct CheckOptions {
  std::string scene;
  std::string q_degrees;  ///< comma-separated degrees; empty when not given
  bool json = false;
};

/// Adds the subcommand to `app`; `exit_code` receives its status when it runs.
void add_check_command(CLI::App& app, int& exit_code);

/// Runs the check. Returns 0 (valid), 1 (configuration not valid); throws on bad input.
int run_check(const CheckOptions& options);

}  // namespace rrsim::cli
