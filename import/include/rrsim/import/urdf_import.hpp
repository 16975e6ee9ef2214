#pragma once
/// @file
/// Reads a URDF serial chain of revolute joints that fits the conventions of spec
/// section 1 (joint axes +x, +y or +z of the link frame, each joint origin a pure
/// translation along the parent link's z, no branches) into a Chain, with urdfdom.

#include "rrsim/kinematics/chain.hpp"

#include <filesystem>
#include <optional>
#include <string_view>

namespace rrsim {

/// Loads a URDF file. `radius` overrides the link radius read from the collision
/// cylinders. Throws InputError naming the joint and the assumption it breaks.
Chain load_urdf(const std::filesystem::path& file, std::optional<double> radius = std::nullopt);

/// Parses URDF text; `file` names it in errors.
Chain parse_urdf(std::string_view xml, const std::filesystem::path& file,
                 std::optional<double> radius = std::nullopt);

}  // namespace rrsim
