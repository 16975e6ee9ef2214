#include "timeout_option.hpp"

#include <cmath>
#include <sstream>

namespace rrsim::cli {

void add_timeout_option(CLI::App& command, double& seconds) {
  command
      .add_option("--timeout", seconds,
                  "time budget in seconds; when it runs out the command stops, writes nothing and exits 1")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            double s = 0.0;
            std::istringstream in(value);
            in >> s;
            if (!in || !in.eof() || !std::isfinite(s) || s <= 0.0 || s > 1e9) {
              return "expected a number of seconds > 0 (and at most 1e9), found '" + value + "'";
            }
            return {};
          },
          "SECONDS"));
}

Deadline deadline_after(double seconds) { return seconds > 0.0 ? Deadline::after(seconds) : Deadline{}; }

std::string budget_exhausted(const std::string& scene, double seconds, const std::string& what) {
  std::ostringstream out;
  out << scene << ": time budget of " << seconds << " s exhausted while " << what;
  return out.str();
}

}  // namespace rrsim::cli
