#pragma once
/// @file
/// Readable and JSON reports of `rrsim check`: a scene summary and, optionally, the
/// validity findings of one configuration.

#include "rrsim/kinematics/validity.hpp"

#include <optional>
#include <string>

namespace rrsim {

/// What `rrsim check` found: the scene, the start's collision check, and one configuration's test.
struct CheckResult {
  const Scene* scene = nullptr;
  std::optional<ValidityReport> start;          ///< the start, tested without the goal and passages
  std::optional<Eigen::VectorXd> q;             ///< the configuration asked about, radians
  std::optional<ValidityReport> configuration;  ///< its full validity test
};

/// Multi-line text for people.
std::string check_report_text(const CheckResult& result);

/// One JSON document for programs.
std::string check_report_json(const CheckResult& result);

/// A one-line description of an obstacle, e.g. "thick hole r 0.045 m in a 1.2 x 1 x 0.09 m wall".
std::string describe_obstacle(const NamedObstacle& obstacle, double link_radius);

}  // namespace rrsim
