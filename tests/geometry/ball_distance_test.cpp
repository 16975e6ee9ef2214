// Segment and point signed distances to balls and points, under random world poses.

#include "rrsim/geometry/clearance.hpp"

#include "geometry_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rrsim {
namespace {

void check_random_segments(unsigned seed, double radius) {
  test::Random random(seed);
  for (int i = 0; i < 3000; ++i) {
    const test::Pose pose = random.pose();
    const Ball local{Vec3::Zero(), radius};
    const Segment local_segment =
        random.segment_through(random.in_box(Vec3::Constant(radius + 0.1)), 0.0, 0.4);
    const Ball ball = pose.ball(local);
    const Segment segment = pose.segment(local_segment);
    const SegmentDistance d = signed_distance(segment, ball);
    test::expect_matches_sampling(segment, ball, d, test::kSegmentSamples);
    EXPECT_NEAR(d.distance, signed_distance(local_segment, local).distance, 1e-12)
        << "pose changed it";
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(BallDistance, RandomSegmentsMatchSampling) { check_random_segments(31, 0.05); }

TEST(BallDistance, RandomSegmentsToAPointMatchSampling) { check_random_segments(32, 0.0); }

TEST(BallDistance, PointSignedDistance) {
  const Ball ball{Vec3(1, 2, 3), 0.5};
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(1, 2, 3), ball), -0.5);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(1, 2, 3.2), ball), -0.3);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(1, 4, 3), ball), 1.5);
}

TEST(BallDistance, TangentSegmentAtAKnownDistance) {
  test::Random random(33);
  for (int i = 0; i < 500; ++i) {
    const test::Pose pose = random.pose();
    const double radius = random.uniform(0.0, 0.2);
    const double height = random.uniform(0.0, 0.3);
    const double before = random.uniform(0.01, 0.5);
    const double after = random.uniform(0.01, 0.5);
    // Along x at height `height` over the centre: the foot of the perpendicular is the nearest
    // point.
    const Segment local{Vec3(-before, 0, height), Vec3(after, 0, height)};
    const SegmentDistance d =
        signed_distance(pose.segment(local), pose.ball({Vec3::Zero(), radius}));
    EXPECT_NEAR(d.distance, height - radius, 1e-12);
    EXPECT_NEAR(d.t, before / (before + after), 1e-12);
  }
}

TEST(BallDistance, SegmentEndingShortOfTheBall) {
  const Ball ball{Vec3::Zero(), 0.1};
  const SegmentDistance d = signed_distance(Segment{Vec3(1, 1, 0), Vec3(0.3, 0, 0)}, ball);
  EXPECT_DOUBLE_EQ(d.distance, 0.2);
  EXPECT_EQ(d.t, 1.0);
}

}  // namespace
}  // namespace rrsim
