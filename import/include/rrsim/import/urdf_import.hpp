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
///
/// The chain runs from the root link to the single leaf; with X_WP the pose of J1's parent
/// link (the fixed joints before J1 composed) and (R_o, t_o) J1's origin:
/// - base = X_WP (R_o, t_o - l0 R_o e_z) with l0 = max(0, t_o . R_o e_z), so offsets at the base are kept;
/// - every later revolute joint's origin is (0 0 l_{i-1}), l >= 0, without rotation;
///   fixed joints after J1 are such translations too and lengthen the current link;
/// - joints are revolute (limits from <limit>) or continuous (limits -pi..pi), axis +x, +y or +z;
/// - l_n is the sum of the fixed joints after Jn, or without them the length of Ln's collision
///   cylinder (along z, centred at (0 0 l_n/2));
/// - the radius is the largest collision cylinder or sphere radius of L0 and the links after it.
/// Offsets and rotations of magnitude <= 1e-9 count as zero.
Chain load_urdf(const std::filesystem::path& file, std::optional<double> radius = std::nullopt);

/// Parses URDF text; `file` names it in errors.
Chain parse_urdf(std::string_view xml, const std::filesystem::path& file,
                 std::optional<double> radius = std::nullopt);

}  // namespace rrsim
