#include "rrsim/kinematics/progress.hpp"

#include <memory>
#include <utility>

namespace rrsim {

ProgressReport at_most_every(std::chrono::steady_clock::duration period, ProgressReport report) {
  if (!report) return {};
  // Shared by every copy of the callback: the planners each hold one.
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [period, last, report = std::move(report)](const std::string& what) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < period) return;
    *last = now;
    report(what);
  };
}

ProgressReport within(const ProgressReport& report, std::string context) {
  if (!report) return {};
  return [report, context = std::move(context)](const std::string& what) { report(context + ": " + what); };
}

}  // namespace rrsim
