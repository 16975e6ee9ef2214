// Signed distances to walls with holes and gaps, thin and thick, under random world poses: the
// point signed distance against an independent formulation (ReferenceWall), the segment minimum
// against dense sampling, and deliberately built touching and grazing configurations.

#include "rrsim/geometry/clearance.hpp"

#include "geometry_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace rrsim {
namespace {

enum class WallKind { hole, gap, hole_and_gap, many_holes };

/// A random wall of the kind, in its own frame (centre 0, normal x, up z), of random size and
/// thickness (zero, thin or thick), its openings disjoint and strictly inside.
Wall random_wall(test::Random& random, WallKind kind) {
  const int thickness_class = random.integer(0, 2);
  const double thickness = thickness_class == 0   ? 0.0
                           : thickness_class == 1 ? random.uniform(0.002, 0.02)
                                                  : random.uniform(0.04, 0.15);
  const Vec2 size(random.uniform(0.3, 1.2), random.uniform(0.3, 1.0));
  std::vector<Opening> openings;
  const double room = 0.5 * std::min(size.x(), size.y());
  switch (kind) {
    case WallKind::hole:
      openings.push_back(
          {OpeningType::hole,
           Vec2(random.uniform(-0.2, 0.2) * size.x(), random.uniform(-0.2, 0.2) * size.y()),
           random.uniform(0.01, 0.5 * room)});
      break;
    case WallKind::gap:
      openings.push_back({OpeningType::gap, Vec2(random.uniform(-0.25, 0.25) * size.x(), 0.0),
                          random.uniform(0.005, 0.2 * size.x())});
      break;
    case WallKind::hole_and_gap:
      // Hole in the left half, gap in the right half, a second small hole at the top left.
      openings.push_back({OpeningType::hole, Vec2(-0.25 * size.x(), -0.15 * size.y()),
                          random.uniform(0.01, 0.2 * std::min(size.x(), size.y()))});
      openings.push_back(
          {OpeningType::gap, Vec2(0.25 * size.x(), 0.0), random.uniform(0.005, 0.2 * size.x())});
      openings.push_back({OpeningType::hole, Vec2(-0.3 * size.x(), 0.3 * size.y()),
                          random.uniform(0.005, 0.1 * std::min(size.x(), size.y()))});
      break;
    case WallKind::many_holes:
      // A 4 x 3 grid: more openings than the search keeps inline.
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 3; ++j) {
          const Vec2 cell(size.x() / 4.0, size.y() / 3.0);
          openings.push_back({OpeningType::hole, Vec2((i - 1.5) * cell.x(), (j - 1.0) * cell.y()),
                              random.uniform(0.05, 0.4) * std::min(cell.x(), cell.y())});
        }
      }
      break;
  }
  return make_wall(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), thickness, size, openings);
}

/// A point near a feature of the wall (in its own frame): a hole's rim or axis, a gap's edge or
/// end corner, a corner or edge of the rectangle, or the face; then moved by up to `spread`.
Vec3 point_near_feature(test::Random& random, const Wall& wall, double spread) {
  const double hw = 0.5 * wall.size.x();
  const double hh = 0.5 * wall.size.y();
  const double ht = 0.5 * wall.thickness;
  const double s = random.uniform(-1.0, 1.0) > 0.0 ? ht : -ht;
  Vec3 local;
  const Opening& o = wall.openings[random.integer(0, static_cast<int>(wall.openings.size()) - 1)];
  switch (random.integer(0, 5)) {
    case 0: {  // on an opening's rim or edge, at a face or inside the slab
      const double phi = random.uniform(0.0, 2.0 * std::numbers::pi);
      const Vec2 edge = o.type == OpeningType::hole
                            ? Vec2(o.at + o.half_width * Vec2(std::cos(phi), std::sin(phi)))
                            : Vec2(o.at.x() + (phi < std::numbers::pi ? 1 : -1) * o.half_width,
                                   random.uniform(-hh, hh));
      local = Vec3(edge.x(), edge.y(), random.integer(0, 1) ? s : random.uniform(-ht, ht));
      break;
    }
    case 1:  // in the opening
      local = Vec3(o.at.x(), o.type == OpeningType::hole ? o.at.y() : random.uniform(-hh, hh),
                   random.uniform(-ht, ht));
      break;
    case 2:  // a gap's end corner, or an opening's centre at the top edge
      local = Vec3(o.at.x() + (random.integer(0, 1) ? 1 : -1) * o.half_width,
                   random.integer(0, 1) ? hh : -hh, s);
      break;
    case 3:  // a corner of the wall
      local = Vec3(random.integer(0, 1) ? hw : -hw, random.integer(0, 1) ? hh : -hh, s);
      break;
    case 4:  // an edge of the wall
      local = random.integer(0, 1)
                  ? Vec3(random.uniform(-hw, hw), random.integer(0, 1) ? hh : -hh, s)
                  : Vec3(random.integer(0, 1) ? hw : -hw, random.uniform(-hh, hh), s);
      break;
    default:  // anywhere about the wall
      local = Vec3(random.uniform(-hw, hw), random.uniform(-hh, hh), random.uniform(-ht, ht));
      break;
  }
  // Wall coordinates are (u, v, s) = (y, z, x) of the wall's own frame.
  const Vec3 moved = local + random.in_box(Vec3::Constant(spread));
  return Vec3(moved.z(), moved.x(), moved.y());
}

void check_point_distances(unsigned seed, WallKind kind, int cases) {
  test::Random random(seed);
  for (int i = 0; i < cases; ++i) {
    const test::Pose pose = random.pose();
    const Wall local = random_wall(random, kind);
    const Wall wall = pose.wall(local);
    const test::ReferenceWall reference(wall);
    const double spread = std::pow(10.0, random.uniform(-7.0, -0.5));
    const Vec3 p = pose.point(point_near_feature(random, local, spread));
    ASSERT_NEAR(signed_distance(p, wall), reference.signed_distance(p), 1e-9)
        << "case " << i << ", spread " << spread << ", local point "
        << wall_coordinates(wall, p).transpose();
    const Vec3 p_local = pose.R.transpose() * (p - pose.p0);
    ASSERT_NEAR(signed_distance(p, wall), signed_distance(p_local, local), 1e-12)
        << "pose changed it";
  }
}

TEST(WallPointDistance, HoleMatchesReference) { check_point_distances(51, WallKind::hole, 4000); }
TEST(WallPointDistance, GapMatchesReference) { check_point_distances(52, WallKind::gap, 4000); }
TEST(WallPointDistance, HoleAndGapMatchReference) {
  check_point_distances(53, WallKind::hole_and_gap, 4000);
}
TEST(WallPointDistance, ManyHolesMatchReference) {
  check_point_distances(54, WallKind::many_holes, 1000);
}

TEST(WallPointDistance, KnownValues) {
  // Wall coordinates (u, v, s) = (y, z, x): 1.0 x 0.8, 0.1 thick, hole r = 0.1 at (-0.2, 0),
  // gap of half-width 0.05 at u = 0.3.
  const Wall wall = make_wall(
      Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 0.1, Vec2(1.0, 0.8),
      {{OpeningType::hole, Vec2(-0.2, 0.0), 0.1}, {OpeningType::gap, Vec2(0.3, 0.0), 0.05}});
  const auto at_uvs = [&](double u, double v, double s) {
    return signed_distance(Vec3(s, u, v), wall);
  };
  EXPECT_NEAR(at_uvs(0.0, 0.0, 0.3), 0.25, 1e-15);     // over the face
  EXPECT_NEAR(at_uvs(0.0, 0.0, 0.0), -0.05, 1e-15);    // mid-plane, nearest the faces
  EXPECT_NEAR(at_uvs(0.0, 0.38, 0.0), -0.02, 1e-15);   // near the top edge, inside
  EXPECT_NEAR(at_uvs(-0.2, 0.0, 0.0), 0.1, 1e-15);     // on the hole's axis
  EXPECT_NEAR(at_uvs(-0.2, 0.06, 0.05), 0.04, 1e-15);  // in the hole at a face
  EXPECT_NEAR(at_uvs(-0.2, 0.06, 0.08), 0.05, 1e-15);  // above the hole: to the rim
  EXPECT_NEAR(at_uvs(-0.2, 0.11, 0.0), -0.01, 1e-15);  // in the solid by the hole
  EXPECT_NEAR(at_uvs(0.3, 0.0, 0.0), 0.05, 1e-15);     // in the middle of the gap
  EXPECT_NEAR(at_uvs(0.31, 0.43, 0.0), 0.05, 1e-15);   // above the gap: to its corner
  EXPECT_NEAR(at_uvs(0.31, 0.43, 0.17), std::sqrt(0.0025 + 0.0144), 1e-15);  // ... a vertex
  EXPECT_NEAR(at_uvs(0.6, 0.5, 0.0), std::sqrt(0.02), 1e-15);                // beyond a corner
  EXPECT_NEAR(at_uvs(0.0, 0.5, 0.1), std::sqrt(0.0125), 1e-15);              // beyond the top edge
}

void check_segments(unsigned seed, WallKind kind, int cases) {
  test::Random random(seed);
  for (int i = 0; i < cases; ++i) {
    const test::Pose pose = random.pose();
    const Wall local = random_wall(random, kind);
    const Wall wall = pose.wall(local);
    const double spread = std::pow(10.0, random.uniform(-4.0, -1.0));
    const Vec3 focus = pose.point(point_near_feature(random, local, spread));
    const Segment segment = random.segment_through(focus, 0.0, 0.3);
    const SegmentDistance d = signed_distance(segment, wall);
    test::expect_matches_sampling(segment, wall, d, test::kSegmentSamples);
    if (::testing::Test::HasFailure()) {
      FAIL() << "case " << i << ": segment " << wall_coordinates(wall, segment.a).transpose()
             << " -> " << wall_coordinates(wall, segment.b).transpose() << " in wall coordinates";
    }
  }
}

TEST(WallSegmentDistance, HoleMatchesSampling) { check_segments(61, WallKind::hole, 3000); }
TEST(WallSegmentDistance, GapMatchesSampling) { check_segments(62, WallKind::gap, 3000); }
TEST(WallSegmentDistance, HoleAndGapMatchSampling) {
  check_segments(63, WallKind::hole_and_gap, 3000);
}
TEST(WallSegmentDistance, ManyHolesMatchSampling) { check_segments(64, WallKind::many_holes, 300); }

/// A thick wall with one hole (r = 0.045) or one gap (half-width 0.035), 0.09 thick, as paper14's.
Wall paper_wall(OpeningType type, double thickness = 0.09) {
  const double half_width = type == OpeningType::hole ? 0.045 : 0.035;
  return make_wall(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), thickness, Vec2(1.2, 1.0),
                   {{type, Vec2::Zero(), half_width}});
}

/// The segment between wall coordinates a and b, under a pose.
Segment wall_segment(const test::Pose& pose, const Vec3& a, const Vec3& b) {
  const auto world = [&](const Vec3& x) { return pose.point(Vec3(x.z(), x.x(), x.y())); };
  return {world(a), world(b)};
}

TEST(WallSegmentDistance, TiltedThroughAThinHoleOrGap) {
  // A line through the centre at angle theta to the axis keeps r cos(theta) from the rim circle
  // (or from a gap's edges when tilted across the gap).
  test::Random random(65);
  for (int i = 0; i < 500; ++i) {
    const test::Pose pose = random.pose();
    const double theta = random.uniform(0.0, 1.4);
    const Vec3 d(std::sin(theta), 0.0, std::cos(theta));
    const Segment s = wall_segment(pose, -0.3 * d, 0.2 * d);
    for (const OpeningType type : {OpeningType::hole, OpeningType::gap}) {
      const Wall wall = pose.wall(paper_wall(type, 0.0));
      const double r = wall.openings[0].half_width;
      const SegmentDistance sd = signed_distance(s, wall);
      EXPECT_NEAR(sd.distance, r * std::cos(theta), 1e-10);
      EXPECT_NEAR(std::abs(sd.t - 0.6), r * std::sin(theta) / 0.5, 1e-4);
    }
  }
}

TEST(WallSegmentDistance, TouchingConfigurations) {
  test::Random random(66);
  for (int i = 0; i < 300; ++i) {
    const test::Pose pose = random.pose();
    const Wall hole = pose.wall(paper_wall(OpeningType::hole));
    const Wall gap = pose.wall(paper_wall(OpeningType::gap));
    const double r = 0.045;
    const double ht = 0.045;
    // Through the hole, touching the rim at both faces (the steepest line through the hole).
    const Vec3 top(r, 0, ht);
    const Vec3 bottom(-r, 0, -ht);
    const Segment diagonal =
        wall_segment(pose, top + 0.5 * (top - bottom), bottom - 0.5 * (top - bottom));
    EXPECT_NEAR(signed_distance(diagonal, hole).distance, 0.0, 1e-10);
    EXPECT_TRUE(keeps_distance(diagonal, hole, -1e-8));
    EXPECT_FALSE(keeps_distance(diagonal, hole, 1e-8));
    // The same across the gap.
    const Vec3 gap_top(0.035, random.uniform(-0.4, 0.4), ht);
    const Vec3 gap_bottom(-0.035, random.uniform(-0.4, 0.4), -ht);
    const Segment across = wall_segment(pose, gap_top + 0.3 * (gap_top - gap_bottom), gap_bottom);
    EXPECT_NEAR(signed_distance(across, gap).distance, 0.0, 1e-10);
    // Resting on the face, and lying on the side of the hole.
    const Segment resting = wall_segment(pose, Vec3(0.1, 0.2, ht), Vec3(0.3, -0.1, ht));
    EXPECT_NEAR(signed_distance(resting, hole).distance, 0.0, 1e-15);
    EXPECT_TRUE(keeps_distance(resting, hole, 0.0));
    EXPECT_FALSE(keeps_distance(resting, hole, 1e-9));
    const double phi = random.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec3 side(r * std::cos(phi), r * std::sin(phi), 0.0);
    const Segment lining = wall_segment(pose, side - Vec3(0, 0, 0.2), side + Vec3(0, 0, 0.2));
    EXPECT_NEAR(signed_distance(lining, hole).distance, 0.0, 1e-12);
    // Along the axis and parallel to it: the hole's radius minus the offset.
    const double offset = random.uniform(0.0, r);
    const Segment parallel = wall_segment(pose, Vec3(offset, 0, -0.3), Vec3(offset, 0, 0.2));
    EXPECT_NEAR(signed_distance(parallel, hole).distance, r - offset, 1e-12);
    // Above a gap's end, across it: the distance to the gap's corner edges.
    const double height = random.uniform(0.0, 0.1);
    const Segment over_end =
        wall_segment(pose, Vec3(-0.2, 0.5 + height, 0.0), Vec3(0.2, 0.5 + height, 0.0));
    EXPECT_NEAR(signed_distance(over_end, gap).distance, height, 1e-12);
    const Segment over_gap =
        wall_segment(pose, Vec3(0.0, 0.5 + height, -0.2), Vec3(0.0, 0.5 + height, 0.2));
    EXPECT_NEAR(signed_distance(over_gap, gap).distance, std::hypot(height, 0.035), 1e-12);
    // Inside the slab, parallel to the faces, away from the edges and the hole: penetration.
    const double depth = random.uniform(0.0, ht);
    const Segment buried =
        wall_segment(pose, Vec3(0.2, -0.3, ht - depth), Vec3(0.4, 0.3, ht - depth));
    EXPECT_NEAR(signed_distance(buried, hole).distance, -depth, 1e-12);
  }
}

TEST(WallSegmentDistance, DegenerateSegmentIsAPoint) {
  test::Random random(67);
  for (int i = 0; i < 500; ++i) {
    const test::Pose pose = random.pose();
    const Wall local = random_wall(random, WallKind::hole_and_gap);
    const Wall wall = pose.wall(local);
    const Vec3 p = pose.point(point_near_feature(random, local, 0.05));
    EXPECT_DOUBLE_EQ(signed_distance(Segment{p, p}, wall).distance, signed_distance(p, wall));
  }
}

TEST(WallSegmentDistance, LooseToleranceStaysWithinIt) {
  test::Random random(68);
  for (int i = 0; i < 500; ++i) {
    const test::Pose pose = random.pose();
    const Wall local = random_wall(random, WallKind::hole_and_gap);
    const Wall wall = pose.wall(local);
    const Segment s =
        random.segment_through(pose.point(point_near_feature(random, local, 0.02)), 0.05, 0.3);
    const double tight = signed_distance(s, wall).distance;
    const double loose = signed_distance(s, wall, 1e-4).distance;
    EXPECT_GE(loose, tight - 1e-10);
    EXPECT_LE(loose, tight + 1e-4);
  }
}

TEST(WallSegmentDistance, RejectsANegativeTolerance) {
  const Wall wall = paper_wall(OpeningType::hole);
  const Segment s{Vec3(-1, 0, 0), Vec3(1, 0, 0)};
  EXPECT_THROW(signed_distance(s, wall, -1e-9), std::invalid_argument);
  EXPECT_THROW(signed_distance(s, wall, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
