// Wall frames, wall coordinates, thin/thick classification and elementary types.

#include "rrsim/geometry/obstacles.hpp"

#include "geometry_test_support.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrsim {
namespace {

Wall wall_with_normal(const Vec3& normal, const std::optional<Vec3>& up = std::nullopt) {
  return make_wall(Vec3(0.1, -0.2, 0.3), normal, up, 0.09, Vec2(1.2, 1.0), {});
}

void expect_right_handed_frame(const Wall& wall) {
  EXPECT_NEAR(wall.normal.norm(), 1.0, 1e-15);
  EXPECT_NEAR(wall.u.norm(), 1.0, 1e-15);
  EXPECT_NEAR(wall.v.norm(), 1.0, 1e-15);
  EXPECT_NEAR(wall.u.dot(wall.v), 0.0, 1e-15);
  EXPECT_NEAR(wall.u.dot(wall.normal), 0.0, 1e-15);
  EXPECT_NEAR(wall.v.dot(wall.normal), 0.0, 1e-15);
  EXPECT_LT((wall.u - wall.v.cross(wall.normal)).norm(), 1e-15);
}

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no exception)";
}

TEST(MakeWall, NormalisesTheNormalAndBuildsARightHandedFrame) {
  test::Random random(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 normal = random.in_box(Vec3::Constant(3.0));
    const Wall wall = wall_with_normal(normal);
    expect_right_handed_frame(wall);
    EXPECT_LT((wall.normal - normal.normalized()).norm(), 1e-15);
  }
}

TEST(MakeWall, UpIsTheHintProjectedIntoThePlane) {
  test::Random random(12);
  for (int i = 0; i < 200; ++i) {
    const Vec3 normal = random.unit_vector();
    const Vec3 up = random.in_box(Vec3::Constant(2.0));
    if ((up - up.dot(normal) * normal).norm() < 1e-3 * up.norm()) continue;
    const Wall wall = wall_with_normal(normal * 2.5, up);
    expect_right_handed_frame(wall);
    const Vec3 projected = (up - up.dot(normal) * normal).normalized();
    EXPECT_LT((wall.v - projected).norm(), 1e-12);
  }
}

TEST(MakeWall, DefaultUpIsWorldZOrWorldXForAHorizontalWall) {
  const Wall vertical = wall_with_normal(Vec3(1, 0, 0));
  EXPECT_LT((vertical.v - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((vertical.u - Vec3(0, 1, 0)).norm(), 1e-15);  // z x x = y

  const Wall tilted = wall_with_normal(Vec3(0.5, 0.0, std::sqrt(0.75)));  // n_z = 0.866 < 0.9
  EXPECT_GT(tilted.v.z(), 0.0);
  EXPECT_NEAR(tilted.v.y(), 0.0, 1e-15);

  const Wall floor = wall_with_normal(Vec3(0, 0, 1));
  EXPECT_LT((floor.v - Vec3::UnitX()).norm(), 1e-15);
  const Wall ceiling = wall_with_normal(Vec3(0, 0, -1));
  EXPECT_LT((ceiling.v - Vec3::UnitX()).norm(), 1e-15);

  const double nz = 0.9;
  const Wall steep = wall_with_normal(Vec3(std::sqrt(1 - nz * nz), 0.0, nz));  // |n_z| >= 0.9: x
  EXPECT_NEAR(steep.v.y(), 0.0, 1e-15);
  EXPECT_GT(steep.v.x(), 0.0);
}

TEST(MakeWall, RejectsBadInputNamingTheValue) {
  // `up`: the up hint, or null for none (not a std::optional<Vec3> argument: GCC 12 with ASan
  // takes a std::nullopt temporary of it for maybe uninitialized).
  const auto build = [](const Vec3& normal, const Vec3* up, double thickness, const Vec2& size) {
    const std::optional<Vec3> hint = up ? std::optional<Vec3>(*up) : std::nullopt;
    return [=] { make_wall(Vec3::Zero(), normal, hint, thickness, size, {}); };
  };
  const Vec3 backwards(-2, 0, 0), zero = Vec3::Zero(), almost_normal(1, 0, 1e-6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(build(Vec3::Zero(), nullptr, 0.1, Vec2::Ones())).find("[0, 0, 0]"),
            std::string::npos);
  EXPECT_NE(message_of(build(Vec3(nan, 0, 1), nullptr, 0.1, Vec2::Ones())).find("nan"),
            std::string::npos);
  EXPECT_NE(message_of(build(Vec3(1, 0, 0), &backwards, 0.1, Vec2::Ones())).find("[-2, 0, 0]"),
            std::string::npos);
  EXPECT_NE(message_of(build(Vec3(1, 0, 0), &zero, 0.1, Vec2::Ones())).find("up"),
            std::string::npos);
  EXPECT_NE(message_of(build(Vec3(1, 0, 0), nullptr, -0.5, Vec2::Ones())).find("-0.5"),
            std::string::npos);
  EXPECT_NE(message_of(build(Vec3(1, 0, 0), nullptr, 0.1, Vec2(1, 0))).find("[1, 0]"),
            std::string::npos);
  EXPECT_NO_THROW(build(Vec3(1, 0, 0), &almost_normal, 0.0, Vec2::Ones())());
}

TEST(MakeWall, KeepsTheGivenValues) {
  const std::vector<Opening> openings{{OpeningType::hole, Vec2(0.1, 0.2), 0.05},
                                      {OpeningType::gap, Vec2(-0.3, 0.0), 0.04}};
  const Wall wall = make_wall(Vec3(1, 2, 3), Vec3(0, 2, 0), std::nullopt, 0.07, Vec2(0.9, 0.8),
                              openings, WallModel::thick);
  EXPECT_EQ(wall.center, Vec3(1, 2, 3));
  EXPECT_EQ(wall.thickness, 0.07);
  EXPECT_EQ(wall.size, Vec2(0.9, 0.8));
  ASSERT_EQ(wall.openings.size(), 2u);
  EXPECT_EQ(wall.openings[1].type, OpeningType::gap);
  EXPECT_EQ(wall.model, WallModel::thick);
}

TEST(WallCoordinates, InvertWorldPlacement) {
  test::Random random(13);
  for (int i = 0; i < 200; ++i) {
    const Wall wall = make_wall(random.in_box(Vec3::Constant(2)), random.unit_vector(),
                                std::nullopt, 0.05, Vec2::Ones(), {});
    const Vec3 local = random.in_box(Vec3::Constant(1));
    const Vec3 p = wall.center + local.x() * wall.u + local.y() * wall.v + local.z() * wall.normal;
    EXPECT_LT((wall_coordinates(wall, p) - local).norm(), 1e-14);
  }
}

TEST(InsideExtent, HalfTheSizeEachWayInThePlaneAtAnyDistance) {
  const Wall wall = make_wall(Vec3(1, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 0.05, Vec2(0.8, 0.6), {});
  const auto at = [&](double u, double v, double s) { return Vec3(wall.center + u * wall.u + v * wall.v + s * wall.normal); };
  EXPECT_TRUE(inside_extent(wall, at(0.0, 0.0, 0.0)));
  EXPECT_TRUE(inside_extent(wall, at(0.39, -0.29, 5.0)));  // far from the plane, inside in it
  EXPECT_TRUE(inside_extent(wall, at(-0.3999, 0.2999, 0.0)));  // just inside the corner
  EXPECT_FALSE(inside_extent(wall, at(0.41, 0.0, 0.0)));
  EXPECT_FALSE(inside_extent(wall, at(0.0, -0.31, 0.0)));
}

TEST(FirstMidPlaneCrossing, FindsTheFirstSegmentThroughTheExtentAndWhereItCrosses) {
  const Wall wall = make_wall(Vec3(1, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 0.05, Vec2(0.8, 0.6), {});
  const auto at = [&](double u, double v, double s) { return Vec3(wall.center + u * wall.u + v * wall.v + s * wall.normal); };
  // Out around the wall's edge (beyond u = 0.4), back through its extent, then out through it again.
  const std::vector<Vec3> body = {at(0.0, 0.0, -0.3), at(0.6, 0.0, -0.1), at(0.4, 0.0, 0.1),
                                  at(0.0, 0.1, -0.3), at(0.0, 0.2, 0.1)};
  const MidPlaneCrossing any = first_mid_plane_crossing(wall, body);
  ASSERT_TRUE(any.found);
  EXPECT_EQ(any.segment, 2u);  // segment 1 crosses outside the extent
  EXPECT_NEAR(any.fraction, 0.25, 1e-12);
  EXPECT_NEAR(any.height_a, 0.1, 1e-12);
  EXPECT_NEAR(any.height_b, -0.3, 1e-12);
  EXPECT_LT((any.point - at(0.3, 0.025, 0.0)).norm(), 1e-12);
  // Going from the first point's side only: segment 2 comes back towards it, segment 3 leaves it.
  const MidPlaneCrossing away = first_mid_plane_crossing(wall, body, CrossingSense::away_from_start);
  ASSERT_TRUE(away.found);
  EXPECT_EQ(away.segment, 3u);
  EXPECT_NEAR(away.fraction, 0.75, 1e-12);
  EXPECT_LT((away.point - at(0.0, 0.175, 0.0)).norm(), 1e-12);
  // Heights given beforehand are used instead of the points' own.
  const std::vector<double> heights = {-1.0, -1.0, -1.0, -1.0, -1.0};
  EXPECT_FALSE(first_mid_plane_crossing(wall, body, CrossingSense::either, heights).found);
  EXPECT_FALSE(first_mid_plane_crossing(wall, std::span<const Vec3>(body).subspan(0, 2)).found);
  EXPECT_FALSE(first_mid_plane_crossing(wall, {}).found);
}

TEST(IsThick, FollowsTheDeclaredModelOrTheFortyFiveDegreeRule) {
  Wall wall = make_wall(Vec3::Zero(), Vec3::UnitX(), std::nullopt, 0.09, Vec2(1.2, 1.0),
                        {{OpeningType::hole, Vec2::Zero(), 0.045}});
  const Opening& hole = wall.openings[0];
  // Free play 2 (0.045 - 0.02) = 0.05 < 0.09: the steepest tilt is atan(0.05 / 0.09) < 45 deg.
  EXPECT_TRUE(is_thick(wall, hole, 0.02));
  // 2 (0.045 - 0.0) = 0.09: not thicker, so thin.
  EXPECT_FALSE(is_thick(wall, hole, 0.0));
  EXPECT_TRUE(is_thick(wall, hole, 0.0001));
  wall.model = WallModel::thin;
  EXPECT_FALSE(is_thick(wall, hole, 0.02));
  wall.model = WallModel::thick;
  EXPECT_TRUE(is_thick(wall, hole, 0.0));
}

TEST(ElementaryType, NamesAllSixTypes) {
  const Obstacle ball = Ball{Vec3::Zero(), 0.05};
  const Obstacle pillar = Pillar{};
  EXPECT_EQ(elementary_type(ball, 0.02), ElementaryType::ball);
  EXPECT_EQ(elementary_type(pillar, 0.02), ElementaryType::pillar);
  const Wall wall = make_wall(Vec3::Zero(), Vec3::UnitX(), std::nullopt, 0.02, Vec2(1.2, 1.0),
                              {{OpeningType::hole, Vec2(0.3, 0.0), 0.05},
                               {OpeningType::gap, Vec2(-0.3, 0.0), 0.05},
                               {OpeningType::hole, Vec2(0.0, 0.3), 0.02}});
  const Obstacle walls = wall;
  EXPECT_EQ(elementary_type(walls, 0.02, 0), ElementaryType::thin_hole);  // 0.02 < 0.06
  EXPECT_EQ(elementary_type(walls, 0.02, 1), ElementaryType::thin_gap);
  EXPECT_EQ(elementary_type(walls, 0.015, 2), ElementaryType::thick_hole);  // 0.02 > 0.01
  Wall thick = wall;
  thick.model = WallModel::thick;
  EXPECT_EQ(elementary_type(Obstacle{thick}, 0.02, 1), ElementaryType::thick_gap);
  EXPECT_THROW(elementary_type(walls, 0.02, 3), std::out_of_range);
  EXPECT_STREQ(to_string(ElementaryType::ball), "ball");
  EXPECT_STREQ(to_string(ElementaryType::pillar), "pillar");
  EXPECT_STREQ(to_string(ElementaryType::thin_gap), "thin_gap");
  EXPECT_STREQ(to_string(ElementaryType::thick_gap), "thick_gap");
  EXPECT_STREQ(to_string(ElementaryType::thin_hole), "thin_hole");
  EXPECT_STREQ(to_string(ElementaryType::thick_hole), "thick_hole");
}

}  // namespace
}  // namespace rrsim
