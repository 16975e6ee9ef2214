// Segment and point signed distances to finite pillars (capsules centred on their point) and
// infinite pillars, under random world poses.

#include "rrsim/geometry/clearance.hpp"

#include "geometry_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace rrsim {
namespace {

void check_random_segments(unsigned seed, std::optional<double> length) {
  test::Random random(seed);
  for (int i = 0; i < 3000; ++i) {
    const test::Pose pose = random.pose();
    const Pillar local{Vec3::Zero(), Vec3::UnitZ(), random.uniform(0.0, 0.08), length};
    const double reach = length ? 0.5 * *length + 0.15 : 1.0;
    const Vec3 focus = random.in_box(Vec3(0.15, 0.15, reach));
    const Segment local_segment = random.segment_through(focus, 0.0, 0.4);
    const Pillar pillar = pose.pillar(local);
    const Segment segment = pose.segment(local_segment);
    const SegmentDistance d = signed_distance(segment, pillar);
    test::expect_matches_sampling(segment, pillar, d, test::kSegmentSamples);
    EXPECT_NEAR(d.distance, signed_distance(local_segment, local).distance, 1e-12)
        << "pose changed it";
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(PillarDistance, FiniteRandomSegmentsMatchSampling) { check_random_segments(41, 0.3); }

TEST(PillarDistance, InfiniteRandomSegmentsMatchSampling) {
  check_random_segments(42, std::nullopt);
}

TEST(PillarDistance, PointSignedDistanceOfACapsule) {
  // Axis from (0, 0, -0.5) to (0, 0, 0.5), radius 0.1.
  const Pillar pillar{Vec3::Zero(), Vec3::UnitZ(), 0.1, 1.0};
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0.3, 0, 0.4), pillar), 0.2);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0.04, 0, 0.1), pillar), -0.06);
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0, 0, 0.8), pillar), 0.2);  // beyond the rounded end
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0.3, 0, 0.9), pillar), 0.4);
  const Pillar infinite{Vec3::Zero(), Vec3::UnitZ(), 0.1, std::nullopt};
  EXPECT_DOUBLE_EQ(signed_distance(Vec3(0.3, 0, 50.0), infinite), 0.2);
}

TEST(PillarDistance, KnownSegments) {
  test::Random random(43);
  for (int i = 0; i < 300; ++i) {
    const test::Pose pose = random.pose();
    const double radius = random.uniform(0.0, 0.1);
    const Pillar capsule = pose.pillar({Vec3::Zero(), Vec3::UnitZ(), radius, 1.0});
    const Pillar infinite = pose.pillar({Vec3::Zero(), Vec3::UnitZ(), radius, std::nullopt});
    const double offset = random.uniform(0.0, 0.3);
    // Parallel to the axis, alongside it.
    const Segment alongside = pose.segment({Vec3(offset, 0, -0.2), Vec3(offset, 0, 0.3)});
    EXPECT_NEAR(signed_distance(alongside, capsule).distance, offset - radius, 1e-12);
    EXPECT_NEAR(signed_distance(alongside, infinite).distance, offset - radius, 1e-12);
    // Across the axis beyond the rounded end at 0.5: only the capsule ends there.
    const Segment beyond = pose.segment({Vec3(-1, 0, 0.5 + offset), Vec3(1, 0, 0.5 + offset)});
    EXPECT_NEAR(signed_distance(beyond, capsule).distance, offset - radius, 1e-12);
    EXPECT_NEAR(signed_distance(beyond, infinite).distance, -radius, 1e-12);
    // Skew and perpendicular, crossing the axis at height 0.1.
    const Segment skew = pose.segment({Vec3(offset, -1, 0.1), Vec3(offset, 1, 0.1)});
    const SegmentDistance d = signed_distance(skew, capsule);
    EXPECT_NEAR(d.distance, offset - radius, 1e-12);
    EXPECT_NEAR(d.t, 0.5, 1e-9);
  }
}

TEST(PillarDistance, InfinitePillarAgreesWithALongCapsuleNearItsPoint) {
  // rrcheck models an infinite pillar as a 1 km capsule centred on its point.
  test::Random random(44);
  for (int i = 0; i < 500; ++i) {
    const test::Pose pose = random.pose();
    const Pillar infinite = pose.pillar({Vec3::Zero(), Vec3::UnitZ(), 0.05, std::nullopt});
    const Pillar long_capsule = pose.pillar({Vec3::Zero(), Vec3::UnitZ(), 0.05, 1e3});
    const Segment s = pose.segment(random.segment_through(random.in_box(Vec3::Ones()), 0.0, 0.5));
    EXPECT_NEAR(signed_distance(s, infinite).distance, signed_distance(s, long_capsule).distance,
                1e-9);
  }
}

}  // namespace
}  // namespace rrsim
