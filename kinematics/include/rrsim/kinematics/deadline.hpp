#pragma once
/// @file
/// A cooperative time budget: solvers check expired() in their outer loops and stop there,
/// reporting that the budget ran out. A default-constructed Deadline never expires.

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

namespace rrsim {

/// A point on the steady clock after which work should stop; none means unlimited.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Unlimited.
  Deadline() = default;

  /// `seconds` from now (seconds <= 0: already expired; more than a year, or NaN: unlimited).
  static Deadline after(double seconds) {
    Deadline d;
    if (!(seconds < 3.2e7)) return d;  // beyond any run, and the duration cast must not overflow
    d.at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    return d;
  }

  /// Whether there is a limit at all.
  bool limited() const { return at_.has_value(); }

  /// Whether the limit has passed (always false when unlimited).
  bool expired() const { return at_ && Clock::now() >= *at_; }

  /// Seconds until the limit (0 once it has passed; +inf when unlimited).
  double seconds_left() const {
    if (!at_) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(*at_ - Clock::now()).count());
  }

 private:
  std::optional<Clock::time_point> at_;
};

}  // namespace rrsim
