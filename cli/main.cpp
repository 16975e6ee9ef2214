// The rrsim command: parses arguments and calls one function per subcommand.
// Exit status (spec section 5): 0 done, 1 no solution / not valid, 2 unusable input or usage.

#include "check_command.hpp"
#include "export_command.hpp"
#include "model_command.hpp"
#include "plan_command.hpp"
#include "render_command.hpp"
#include "solve_command.hpp"
#include "rrsim/import/input_error.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

namespace {
constexpr int kBadInput = 2;
}

int main(int argc, char** argv) {
  CLI::App app{"rrsim: semi-analytic inverse kinematics and paths for redundant robots among obstacles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rrsim 0.1.0");
  int exit_code = 0;
  rrsim::cli::add_check_command(app, exit_code);
  rrsim::cli::add_solve_command(app, exit_code);
  rrsim::cli::add_render_command(app, exit_code);
  rrsim::cli::add_export_command(app, exit_code);
  rrsim::cli::add_plan_command(app, exit_code);
  rrsim::cli::add_model_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& done) {
    return app.exit(done);  // --help and --version
  } catch (const CLI::ParseError& error) {
    app.exit(error);
    return kBadInput;  // CLI11 numbers its own codes from 100; the spec says 2
  } catch (const rrsim::InputError& error) {
    std::cerr << "rrsim: " << error.what() << "\n";
    return kBadInput;
  } catch (const std::exception& error) {
    std::cerr << "rrsim: " << error.what() << "\n";
    return kBadInput;
  }
  return exit_code;
}
