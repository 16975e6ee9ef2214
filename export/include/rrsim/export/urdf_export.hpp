#pragma once
/// @file
/// Writes a Chain as URDF, so that a robot can be viewed in the usual ROS tools and
/// read back by load_urdf() to the same chain.

#include "rrsim/kinematics/chain.hpp"

#include <filesystem>
#include <string>

namespace rrsim {

/// URDF text of `chain` as a robot called `robot_name`: a root link "base" (the world frame),
/// a fixed joint "base_joint" carrying the base pose X_WB to link0, links link0..linkn with
/// cylinder visuals and collisions (radius, length l_i, origin (0 0 l_i/2); a sphere of the
/// radius for a link of length 0), revolute joints joint1..jointn at (0 0 l_{i-1}) with the
/// joint's axis and its limits in radians, and a fixed joint "tool_joint" at (0 0 l_n) to "tool".
std::string chain_to_urdf(const Chain& chain, const std::string& robot_name);

}  // namespace rrsim
