#pragma once
/// @file
/// Progress lines of long work (the planners' PathOptions::progress and
/// MiddleConfigurationOptions::progress): the work says what it is doing each time it moves on,
/// and the callback a user gives decides what reaches them. at_most_every() passes on one line a
/// period, however many planners the work runs one after another (rrsim plan prints one a
/// second); within() names the part of the work each line comes from.

#include <chrono>
#include <functional>
#include <string>

namespace rrsim {

/// One line of what the work is doing.
using ProgressReport = std::function<void(const std::string&)>;

/// `report` called with at most one line each `period`, the first a whole period after this
/// call: work that ends within a period says nothing. Empty `report`: empty.
ProgressReport at_most_every(std::chrono::steady_clock::duration period, ProgressReport report);

/// `report` called with `context` and ": " before each line. Empty `report`: empty.
ProgressReport within(const ProgressReport& report, std::string context);

}  // namespace rrsim
