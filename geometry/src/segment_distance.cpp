/// @file
/// Closest distances between segments, points and lines (closed forms).

#include "rrsim/geometry/clearance.hpp"

#include <algorithm>
#include <limits>

namespace rrsim {
namespace {

// Below this value of sin^2 of the angle between two segments, the interior stationary point of
// their squared distance is ill-conditioned, so the boundary candidates are checked as well.
constexpr double kNearlyParallel = 1e-6;

double clamp_unit(double t) { return std::clamp(t, 0.0, 1.0); }

/// Parameter in [0, 1] of the point of a + t d closest to p; 0 for a degenerate segment.
double closest_parameter(const Vec3& a, const Vec3& d, double d_squared, const Vec3& p) {
  if (!(d_squared > 0.0)) return 0.0;
  return clamp_unit((p - a).dot(d) / d_squared);
}

}  // namespace

SegmentDistance segment_point_distance(const Segment& segment, const Vec3& p_W) {
  const Vec3 d = segment.b - segment.a;
  const double t = closest_parameter(segment.a, d, d.squaredNorm(), p_W);
  return {(segment.a + t * d - p_W).norm(), t};
}

SegmentPairDistance segment_segment_distance(const Segment& first, const Segment& second) {
  // Minimises |r + s d1 - t d2| over the unit square: at the stationary point of the convex
  // quadratic when it lies inside the square, otherwise on one of the square's four edges.
  const Vec3 d1 = first.b - first.a;
  const Vec3 d2 = second.b - second.a;
  const Vec3 r = first.a - second.a;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double b = d1.dot(d2);
  const double c = d1.dot(r);
  const double f = d2.dot(r);

  SegmentPairDistance best{std::numeric_limits<double>::infinity(), 0.0, 0.0};
  const auto consider = [&](double s, double t) {
    const double distance = (r + s * d1 - t * d2).norm();
    if (distance < best.distance) best = {distance, s, t};
  };

  const double denominator = a * e - b * b;
  if (denominator > 0.0) {
    const double s = (b * f - c * e) / denominator;
    const double t = (a * f - b * c) / denominator;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) {
      consider(s, t);
      if (denominator > kNearlyParallel * a * e) return best;
    }
  }
  consider(0.0, e > 0.0 ? clamp_unit(f / e) : 0.0);
  consider(1.0, e > 0.0 ? clamp_unit((f + b) / e) : 0.0);
  consider(a > 0.0 ? clamp_unit(-c / a) : 0.0, 0.0);
  consider(a > 0.0 ? clamp_unit((b - c) / a) : 0.0, 1.0);
  return best;
}

SegmentDistance segment_line_distance(const Segment& segment, const Vec3& point,
                                      const Vec3& direction) {
  // The distance to the line is the norm of the component across it, which is affine along the
  // segment: the distance from the origin to the segment of those components.
  const Vec3 axis = direction.normalized();
  const auto across = [&](const Vec3& p) -> Vec3 {
    const Vec3 w = p - point;
    return w - w.dot(axis) * axis;
  };
  return segment_point_distance({across(segment.a), across(segment.b)}, Vec3::Zero());
}

}  // namespace rrsim
