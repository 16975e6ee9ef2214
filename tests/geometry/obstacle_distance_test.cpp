// Distances through the Obstacle variant, and keeps_distance against signed_distance.

#include "rrsim/geometry/clearance.hpp"

#include "geometry_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rrsim {
namespace {

/// One of each kind of obstacle near the origin, under a random pose.
std::vector<Obstacle> random_obstacles(test::Random& random) {
  const test::Pose pose = random.pose(0.2);
  std::vector<Obstacle> obstacles;
  obstacles.emplace_back(
      pose.ball({random.in_box(Vec3::Constant(0.05)), random.uniform(0.0, 0.1)}));
  obstacles.emplace_back(pose.ball({random.in_box(Vec3::Constant(0.05)), 0.0}));
  obstacles.emplace_back(pose.pillar(
      {Vec3::Zero(), random.unit_vector(), random.uniform(0.0, 0.05), random.uniform(0.0, 0.4)}));
  obstacles.emplace_back(
      pose.pillar({Vec3::Zero(), random.unit_vector(), random.uniform(0.0, 0.05), std::nullopt}));
  const double thickness =
      random.integer(0, 1) ? random.uniform(0.0, 0.02) : random.uniform(0.05, 0.12);
  obstacles.emplace_back(
      pose.wall(make_wall(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), thickness, Vec2(0.6, 0.5),
                          {{OpeningType::hole, Vec2(-0.1, 0.05), random.uniform(0.02, 0.1)},
                           {OpeningType::gap, Vec2(0.17, 0.0), random.uniform(0.01, 0.08)}})));
  return obstacles;
}

Segment random_segment(test::Random& random) {
  return random.segment_through(random.in_box(Vec3::Constant(0.35)), 0.0, 0.3);
}

TEST(ObstacleDistance, DispatchesToTheShape) {
  test::Random random(71);
  for (int i = 0; i < 200; ++i) {
    for (const Obstacle& obstacle : random_obstacles(random)) {
      const Segment s = random_segment(random);
      std::visit(
          [&](const auto& shape) {
            EXPECT_EQ(signed_distance(s.a, obstacle), signed_distance(s.a, shape));
            EXPECT_EQ(signed_distance(s, obstacle).distance, signed_distance(s, shape).distance);
            EXPECT_EQ(signed_distance(s, obstacle).t, signed_distance(s, shape).t);
          },
          obstacle);
    }
  }
}

TEST(KeepsDistance, AgreesWithSignedDistance) {
  test::Random random(72);
  int kept = 0;
  int broken = 0;
  for (int i = 0; i < 2000; ++i) {
    for (const Obstacle& obstacle : random_obstacles(random)) {
      const Segment s = random_segment(random);
      const double d = signed_distance(s, obstacle).distance;
      // Bounds just either side of the distance, and a random one away from it.
      for (const double bound : {d - 1e-7, d + 1e-7, random.uniform(-0.1, 0.2)}) {
        if (std::abs(bound - d) < 1e-9) continue;
        const bool keeps = keeps_distance(s, obstacle, bound);
        EXPECT_EQ(keeps, d >= bound)
            << "obstacle " << obstacle.index() << ", distance " << d << ", bound " << bound;
        (keeps ? kept : broken) += 1;
      }
    }
  }
  // Both answers were exercised many times.
  EXPECT_GT(kept, 5000);
  EXPECT_GT(broken, 5000);
}

TEST(KeepsDistance, TouchingKeepsZeroAndInfiniteBounds) {
  const Obstacle ball = Ball{Vec3::Zero(), 0.1};
  const Segment tangent{Vec3(-1, 0.1, 0), Vec3(1, 0.1, 0)};
  EXPECT_TRUE(keeps_distance(tangent, ball, 0.0));
  EXPECT_FALSE(keeps_distance(tangent, ball, 1e-9));
  const double inf = std::numeric_limits<double>::infinity();
  test::Random random(73);
  for (const Obstacle& obstacle : random_obstacles(random)) {
    const Segment s = random_segment(random);
    EXPECT_TRUE(keeps_distance(s, obstacle, -inf));
    EXPECT_FALSE(keeps_distance(s, obstacle, inf));
    EXPECT_THROW(keeps_distance(s, obstacle, std::nan("")), std::invalid_argument);
  }
}

}  // namespace
}  // namespace rrsim
