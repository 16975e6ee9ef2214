#pragma once
/// @file
/// Events of a path (rrsim-path/1's `events`): between consecutive waypoints, each joint (and the
/// tool tip) whose side of a wall's mid-plane changes inside the wall's extent, "J10 passed
/// through wall2", and a link that slides into or out of an opening across the wall's edge (a
/// gap is open at its ends). Found on the linear joint-space motion itself, sampled so that no
/// robot point moves more than 5 mm between samples, with runs of samples that provably change
/// nothing skipped.

#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace rrsim {

/// Something that happened on the way to waypoint `index`.
struct PathEvent {
  std::size_t index = 0;
  std::string text;
};

/// The events of a path: joints and the tool tip changing sides of a wall inside its extent.
std::vector<PathEvent> path_events(const Scene& scene, const std::vector<Eigen::VectorXd>& waypoints);

}  // namespace rrsim
