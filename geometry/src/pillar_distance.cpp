/// @file
/// Signed distance between a point or a segment and a pillar (closed form): the distance to its
/// axis, a segment centred on the pillar's point or an infinite line, minus its radius.

#include "rrsim/geometry/clearance.hpp"

namespace rrsim {
namespace {

/// The finite axis of a pillar that has a length.
Segment axis_segment(const Pillar& pillar, double length) {
  const Vec3 half = (0.5 * length) * pillar.direction.normalized();
  return {pillar.point - half, pillar.point + half};
}

}  // namespace

double signed_distance(const Vec3& p_W, const Pillar& pillar) {
  if (pillar.length) {
    return segment_point_distance(axis_segment(pillar, *pillar.length), p_W).distance -
           pillar.radius;
  }
  const Vec3 axis = pillar.direction.normalized();
  const Vec3 w = p_W - pillar.point;
  return (w - w.dot(axis) * axis).norm() - pillar.radius;
}

SegmentDistance signed_distance(const Segment& segment, const Pillar& pillar) {
  if (pillar.length) {
    const SegmentPairDistance d =
        segment_segment_distance(segment, axis_segment(pillar, *pillar.length));
    return {d.distance - pillar.radius, d.s};
  }
  SegmentDistance d = segment_line_distance(segment, pillar.point, pillar.direction);
  d.distance -= pillar.radius;
  return d;
}

}  // namespace rrsim
