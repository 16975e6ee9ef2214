#pragma once
/// @file
/// Exact signed distances between a segment (a link's axis) and obstacle solids.
///
/// The signed distance of a point to a solid is its Euclidean distance to the solid
/// when outside and minus its distance to the solid's boundary when inside. The
/// signed distance of a segment is the minimum over its points. The clearance of a
/// capsule of radius c is that minus c: negative when capsule and solid overlap.
///
/// Balls and pillars are in closed form. Walls use the exact point signed distance
/// of the slab-minus-openings prism, minimised along the segment by a Lipschitz
/// branch-and-bound (the signed distance is 1-Lipschitz in the point), tightened by
/// chord bounds of its concave parts (geometry/src/wall_distance.cpp), which is
/// proven to be within `tolerance` of the true minimum.

#include "rrsim/geometry/obstacles.hpp"

namespace rrsim {

/// The minimum of a signed distance along a segment and where it is attained.
struct SegmentDistance {
  double distance = 0.0;  ///< metres; negative inside the solid
  double t = 0.0;         ///< parameter in [0, 1] of the closest point, a + t (b - a)
};

/// Default accuracy of the branch-and-bound minimisation, metres.
inline constexpr double kDistanceTolerance = 1e-10;

/// Signed distance from a point to each solid.
double signed_distance(const Vec3& p_W, const Ball& ball);
double signed_distance(const Vec3& p_W, const Pillar& pillar);
double signed_distance(const Vec3& p_W, const Wall& wall);
double signed_distance(const Vec3& p_W, const Obstacle& obstacle);

/// Minimum signed distance from a segment to each solid. For walls the distance returned is
/// attained at t and exceeds the true minimum by at most `tolerance` (and rounding, ~1e-15 L);
/// throws std::invalid_argument when the tolerance is negative or NaN.
SegmentDistance signed_distance(const Segment& segment, const Ball& ball);
SegmentDistance signed_distance(const Segment& segment, const Pillar& pillar);
SegmentDistance signed_distance(const Segment& segment, const Wall& wall,
                                double tolerance = kDistanceTolerance);
SegmentDistance signed_distance(const Segment& segment, const Obstacle& obstacle,
                                double tolerance = kDistanceTolerance);

/// Whether the segment keeps a signed distance of at least `bound` from the solid, up to
/// kDistanceTolerance in favour of keeping: true iff the minimum is >= bound - kDistanceTolerance
/// (so a touching configuration computed with rounding error keeps a bound of 0, and
/// `signed_distance(...).distance >= bound` implies true). Decides exactly, stopping as soon as
/// the answer is proven (cheaper than the distance). Throws std::invalid_argument for a NaN bound.
bool keeps_distance(const Segment& segment, const Obstacle& obstacle, double bound);

/// Closest distance between two segments (closed form) and the parameters of the closest points.
struct SegmentPairDistance {
  double distance = 0.0;
  double s = 0.0;  ///< on the first segment
  double t = 0.0;  ///< on the second
};
SegmentPairDistance segment_segment_distance(const Segment& first, const Segment& second);

/// Closest distance from a segment to a point, and the parameter of the closest point.
SegmentDistance segment_point_distance(const Segment& segment, const Vec3& p_W);

/// Closest distance from a segment to an infinite line through `point` along unit `direction`.
SegmentDistance segment_line_distance(const Segment& segment, const Vec3& point, const Vec3& direction);

}  // namespace rrsim
