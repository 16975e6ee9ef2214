#pragma once
/// @file
/// The `rrsim-path/1` document (spec section 4) of a planned path, its CSV twin (`t,q1..qn`,
/// radians) and its readable summary.

#include "rrsim/kinematics/path_planner.hpp"

#include <string>

namespace rrsim {

/// JSON text: format, scene, method, waypoints [{t, q}], events [{index, text}], min_clearance,
/// and stats (plan_us, joint_length, tool_length, duration, motion_samples, goal_extra_clearance,
/// shortened_from: the waypoints before PathOptions::shorten, 0 when it dropped none).
std::string path_json(const Scene& scene, const PathResult& path);

/// CSV text: a header `t,q1,...,qn` and one row per waypoint, radians.
std::string path_csv(const PathResult& path);

/// A few lines for people: waypoints, lengths, clearance, duration, time, events.
std::string path_summary(const Scene& scene, const PathResult& path);

}  // namespace rrsim
