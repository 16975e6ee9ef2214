/// @file
/// Signed distance between a point or a segment and a ball (closed form).

#include "rrsim/geometry/clearance.hpp"

namespace rrsim {

double signed_distance(const Vec3& p_W, const Ball& ball) {
  return (p_W - ball.center).norm() - ball.radius;
}

SegmentDistance signed_distance(const Segment& segment, const Ball& ball) {
  SegmentDistance d = segment_point_distance(segment, ball.center);
  d.distance -= ball.radius;
  return d;
}

}  // namespace rrsim
