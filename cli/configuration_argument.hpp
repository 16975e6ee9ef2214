#pragma once
/// @file
/// Parsing of a configuration given on the command line in degrees.

#include <Eigen/Core>

#include <string>

namespace rrsim::cli {

/// Parses "DEG,DEG,..." into radians; `dof` values are expected. Throws rrsim::InputError
/// naming the option and the offending value.
Eigen::VectorXd parse_degrees(const std::string& text, int dof, const std::string& option);

}  // namespace rrsim::cli
