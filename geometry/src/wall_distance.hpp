#pragma once
/// @file
/// Private to the geometry layer: the decision form of the wall branch-and-bound.

#include "rrsim/geometry/obstacles.hpp"

namespace rrsim::detail {

/// Whether the segment keeps a signed distance of at least `bound` from the wall, up to the
/// tolerance: whether its minimum is >= bound - tolerance.
bool keeps_distance(const Segment& segment, const Wall& wall, double bound, double tolerance);

}  // namespace rrsim::detail
