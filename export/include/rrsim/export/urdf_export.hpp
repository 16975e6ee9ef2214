#pragma once
/// @file
/// Writes a Chain as URDF, so that a robot can be viewed in the usual ROS tools and
/// read back by load_urdf() to the same chain.

#include "rrsim/kinematics/chain.hpp"

#include <filesystem>
#include <string>

namespace rrsim {

/// URDF text of `chain` as a robot called `robot_name`: links base, link0..linkn with
/// cylinder visuals and collisions, revolute joints joint1..jointn, and a fixed joint to "tool".
std::string chain_to_urdf(const Chain& chain, const std::string& robot_name);

}  // namespace rrsim
