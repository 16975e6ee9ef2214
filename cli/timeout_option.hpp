#pragma once
/// @file
/// The --timeout option of the commands that search (solve, plan): a time budget in seconds.

#include "rrsim/kinematics/deadline.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace rrsim::cli {

/// Adds `--timeout SECONDS` to `command`, storing it in `seconds` (0 when not given: unlimited).
void add_timeout_option(CLI::App& command, double& seconds);

/// The deadline of a budget of `seconds` from now (0: none).
Deadline deadline_after(double seconds);

/// The one-line message of an exhausted budget: "SCENE: time budget of X s exhausted while WHAT".
std::string budget_exhausted(const std::string& scene, double seconds, const std::string& what);

}  // namespace rrsim::cli
