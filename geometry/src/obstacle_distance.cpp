/// @file
/// Signed distances and the clearance decision for any obstacle: dispatch to the shape pairs.

#include "rrsim/geometry/clearance.hpp"

#include "wall_distance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace rrsim {

double signed_distance(const Vec3& p_W, const Obstacle& obstacle) {
  return std::visit([&](const auto& shape) { return signed_distance(p_W, shape); }, obstacle);
}

SegmentDistance signed_distance(const Segment& segment, const Obstacle& obstacle,
                                double tolerance) {
  return std::visit(
      [&](const auto& shape) -> SegmentDistance {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Wall>) {
          return signed_distance(segment, shape, tolerance);
        } else {
          return signed_distance(segment, shape);
        }
      },
      obstacle);
}

bool keeps_distance(const Segment& segment, const Obstacle& obstacle, double bound) {
  if (std::isnan(bound)) {
    std::ostringstream message;
    message << "keeps_distance: the bound must be a number, got " << bound;
    throw std::invalid_argument(message.str());
  }
  return std::visit(
      [&](const auto& shape) {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Wall>) {
          return detail::keeps_distance(segment, shape, bound, kDistanceTolerance);
        } else {
          return signed_distance(segment, shape).distance >= bound - kDistanceTolerance;
        }
      },
      obstacle);
}

}  // namespace rrsim
