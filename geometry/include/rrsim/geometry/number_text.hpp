#pragma once
/// @file
/// Numbers and vectors as they are written into messages (errors, reports): `precision`
/// significant digits, -0 written as 0, vectors as "[x, y, z]".

#include <Eigen/Core>

#include <string>

namespace rrsim {

std::string format_number(double value, int precision = 6);

std::string format_vector(const Eigen::Ref<const Eigen::VectorXd>& v, int precision = 6);

/// The shortest text that reads back to `value` exactly (std::to_chars), for files that are read again.
std::string shortest_number(double value);

}  // namespace rrsim
