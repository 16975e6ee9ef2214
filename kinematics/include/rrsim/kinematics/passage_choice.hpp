#pragma once
/// @file
/// Which link threads which opening, when the scene does not say: every wall whose plane
/// separates the base from the goal must be threaded, in the order the straight way from base
/// to goal crosses them; the chain's length is spread along the polyline base -> openings ->
/// goal, and each opening is given the link that lies there, at least three links after the
/// previous one (so each passage keeps joints of its own), and long enough to span a thick wall.

#include "rrsim/kinematics/scene.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// The passages to use: the scene's own when it declares any, else the automatic choice.
std::vector<Passage> choose_passages(const Scene& scene);

/// "wall1 by L6, wall2 by L10".
std::string describe_passages(const Scene& scene, const std::vector<Passage>& passages);

}  // namespace rrsim
