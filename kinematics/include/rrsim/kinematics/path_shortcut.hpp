#pragma once
/// @file
/// Shortcutting a path of waypoints: from each waypoint kept, straight on to a later one wherever
/// `joins` accepts that straight motion, dropping the waypoints between. From waypoint k the reach
/// doubles (k + 2, k + 4, ... and the last waypoint) while `joins` accepts, then halves between
/// the farthest accepted and the nearest refused: about 2 log2(m) tests for a jump of m waypoints,
/// not m. The farthest reach is not guaranteed (a refused segment may lie between accepted ones),
/// only that every segment of the result was accepted or is one of the path's own.
/// The random trees (tree_connect.hpp) and the planner's optional shortening
/// (PathOptions::shorten) both use it, each with its own test.

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace rrsim {

/// The waypoints of `path` kept as above (the first and the last always). joins(a, b), a + 1 < b:
/// whether the straight motion path[a] -> path[b] may replace the waypoints between.
std::vector<Eigen::VectorXd> shortcut_path(const std::vector<Eigen::VectorXd>& path,
                                           const std::function<bool(std::size_t, std::size_t)>& joins);

}  // namespace rrsim
