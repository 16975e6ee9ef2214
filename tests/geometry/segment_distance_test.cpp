// Closed-form segment-point, segment-segment and segment-line distances against numerical
// minimisation: the distance from a point moving along a segment to a convex set is convex in
// the parameter, so a golden-section search on it is a reference independent of the closed forms.

#include "rrsim/geometry/clearance.hpp"

#include "geometry_test_support.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace rrsim {
namespace {

/// Minimum over s in [0, 1] of a convex function, by golden-section search.
double convex_minimum(const std::function<double(double)>& g) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - ratio * (hi - lo);
  double x2 = lo + ratio * (hi - lo);
  double g1 = g(x1);
  double g2 = g(x2);
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    if (g1 < g2) {
      hi = x2;
      x2 = x1;
      g2 = g1;
      x1 = hi - ratio * (hi - lo);
      g1 = g(x1);
    } else {
      lo = x1;
      x1 = x2;
      g1 = g2;
      x2 = lo + ratio * (hi - lo);
      g2 = g(x2);
    }
  }
  return std::min({g(0.0), g(1.0), g1, g2});
}

/// Distance from p to segment s by golden-section search along s (no closed form).
double point_reference(const Segment& s, const Vec3& p) {
  return convex_minimum([&](double t) { return (test::at(s, t) - p).norm(); });
}

double pair_reference(const Segment& first, const Segment& second) {
  return convex_minimum([&](double s) { return point_reference(second, test::at(first, s)); });
}

void expect_pair_distance(const Segment& first, const Segment& second, double tolerance = 1e-12) {
  const SegmentPairDistance d = segment_segment_distance(first, second);
  EXPECT_NEAR(d.distance, pair_reference(first, second), tolerance);
  EXPECT_GE(d.s, 0.0);
  EXPECT_LE(d.s, 1.0);
  EXPECT_GE(d.t, 0.0);
  EXPECT_LE(d.t, 1.0);
  EXPECT_NEAR((test::at(first, d.s) - test::at(second, d.t)).norm(), d.distance, 1e-14);
  const SegmentPairDistance swapped = segment_segment_distance(second, first);
  EXPECT_NEAR(swapped.distance, d.distance, 1e-14);
}

TEST(SegmentPointDistance, MatchesSearchAlongTheSegment) {
  test::Random random(21);
  for (int i = 0; i < 2000; ++i) {
    const Segment s{random.in_box(Vec3::Ones()), random.in_box(Vec3::Ones())};
    const Vec3 p = random.in_box(Vec3::Constant(1.5));
    const SegmentDistance d = segment_point_distance(s, p);
    EXPECT_NEAR(d.distance, point_reference(s, p), 1e-12);
    EXPECT_NEAR((test::at(s, d.t) - p).norm(), d.distance, 1e-15);
  }
}

TEST(SegmentPointDistance, HandlesDegenerateSegmentsAndEnds) {
  const Segment point{Vec3(1, 2, 3), Vec3(1, 2, 3)};
  const SegmentDistance d = segment_point_distance(point, Vec3(1, 2, 5));
  EXPECT_DOUBLE_EQ(d.distance, 2.0);
  EXPECT_EQ(d.t, 0.0);
  const Segment s{Vec3::Zero(), Vec3(1, 0, 0)};
  EXPECT_EQ(segment_point_distance(s, Vec3(-1, 1, 0)).t, 0.0);
  EXPECT_DOUBLE_EQ(segment_point_distance(s, Vec3(-1, 1, 0)).distance, std::sqrt(2.0));
  EXPECT_EQ(segment_point_distance(s, Vec3(3, 0, 0)).t, 1.0);
  EXPECT_DOUBLE_EQ(segment_point_distance(s, Vec3(0.25, 0, 2)).t, 0.25);
}

TEST(SegmentSegmentDistance, RandomSkewSegments) {
  test::Random random(22);
  for (int i = 0; i < 2000; ++i) {
    expect_pair_distance({random.in_box(Vec3::Ones()), random.in_box(Vec3::Ones())},
                         {random.in_box(Vec3::Ones()), random.in_box(Vec3::Ones())});
  }
}

TEST(SegmentSegmentDistance, CrossingSegmentsAreAtZero) {
  test::Random random(23);
  for (int i = 0; i < 500; ++i) {
    const Vec3 x = random.in_box(Vec3::Ones());
    const Segment first = random.segment_through(x, 0.1, 1.0);
    const Segment second = random.segment_through(x, 0.1, 1.0);
    const SegmentPairDistance d = segment_segment_distance(first, second);
    // The normal equations lose accuracy as 1 / sin(angle): a few eps of the coordinates over it.
    const double sine =
        (first.b - first.a).normalized().cross((second.b - second.a).normalized()).norm();
    EXPECT_NEAR(d.distance, 0.0, 1e-14 / sine);
    if (sine > 0.1) {
      EXPECT_LT((test::at(first, d.s) - x).norm(), 1e-13);
    }
  }
}

TEST(SegmentSegmentDistance, ParallelAndCollinearSegments) {
  test::Random random(24);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 direction = random.unit_vector();
    const Vec3 a = random.in_box(Vec3::Ones());
    const Segment first{a, a + random.uniform(0.01, 1.0) * direction};
    Vec3 offset = random.in_box(Vec3::Ones());
    if (i % 2 == 0) offset = offset.dot(direction) * direction;  // collinear
    const double along = random.uniform(-1.5, 1.5);
    const double length = random.uniform(0.01, 1.0) * (i % 3 == 0 ? -1.0 : 1.0);
    const Segment second{a + offset + along * direction, a + offset + (along + length) * direction};
    expect_pair_distance(first, second);
  }
}

TEST(SegmentSegmentDistance, NearlyParallelSegments) {
  test::Random random(25);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 direction = random.unit_vector();
    Vec3 across = random.unit_vector().cross(direction).normalized();
    const double angle = std::pow(10.0, random.uniform(-9.0, -2.0));
    const Vec3 tilted = (direction + angle * across).normalized();
    const Vec3 a = random.in_box(Vec3::Ones());
    const Vec3 gap = random.uniform(0.0, 0.1) * random.unit_vector();
    const Segment first{a, a + random.uniform(0.05, 1.0) * direction};
    const Vec3 b = a + gap + random.uniform(-0.5, 0.5) * direction;
    const Segment second{b, b + random.uniform(0.05, 1.0) * tilted};
    expect_pair_distance(first, second, 1e-11);
  }
}

TEST(SegmentSegmentDistance, DegenerateSegments) {
  test::Random random(26);
  for (int i = 0; i < 500; ++i) {
    const Vec3 p = random.in_box(Vec3::Ones());
    const Vec3 q = random.in_box(Vec3::Ones());
    const Segment s{random.in_box(Vec3::Ones()), random.in_box(Vec3::Ones())};
    expect_pair_distance({p, p}, s);
    expect_pair_distance(s, {p, p});
    const SegmentPairDistance points = segment_segment_distance({p, p}, {q, q});
    EXPECT_NEAR(points.distance, (p - q).norm(), 1e-15);
    EXPECT_NEAR(segment_segment_distance({p, p}, s).distance, segment_point_distance(s, p).distance,
                1e-15);
  }
}

TEST(SegmentSegmentDistance, KnownConfigurations) {
  // Perpendicular skew segments one unit apart, crossing in projection at their midpoints.
  const SegmentPairDistance skew =
      segment_segment_distance({Vec3(-1, 0, 0), Vec3(1, 0, 0)}, {Vec3(0, -1, 1), Vec3(0, 1, 1)});
  EXPECT_DOUBLE_EQ(skew.distance, 1.0);
  EXPECT_DOUBLE_EQ(skew.s, 0.5);
  EXPECT_DOUBLE_EQ(skew.t, 0.5);
  // Parallel, overlapping along x, 0.3 apart.
  EXPECT_DOUBLE_EQ(
      segment_segment_distance({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(0.5, 0.3, 0), Vec3(2, 0.3, 0)})
          .distance,
      0.3);
  // Collinear with a gap of 0.5 between the ends.
  EXPECT_DOUBLE_EQ(
      segment_segment_distance({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {Vec3(1.5, 0, 0), Vec3(3, 0, 0)})
          .distance,
      0.5);
}

TEST(SegmentLineDistance, MatchesSearchAlongTheSegment) {
  test::Random random(27);
  for (int i = 0; i < 2000; ++i) {
    const Segment s{random.in_box(Vec3::Ones()), random.in_box(Vec3::Ones())};
    const Vec3 point = random.in_box(Vec3::Ones());
    Vec3 direction = random.unit_vector();
    if (i % 4 == 0) direction = (s.b - s.a).normalized();  // parallel to the segment
    const auto to_line = [&](const Vec3& p) {
      const Vec3 w = p - point;
      return (w - w.dot(direction) * direction).norm();
    };
    const SegmentDistance d = segment_line_distance(s, point, direction);
    EXPECT_NEAR(d.distance, convex_minimum([&](double t) { return to_line(test::at(s, t)); }),
                1e-12);
    EXPECT_NEAR(to_line(test::at(s, d.t)), d.distance, 1e-14);
  }
  // A degenerate segment is a point.
  EXPECT_DOUBLE_EQ(
      segment_line_distance({Vec3(0, 2, 0), Vec3(0, 2, 0)}, Vec3::Zero(), Vec3::UnitZ()).distance,
      2.0);
}

}  // namespace
}  // namespace rrsim
