#pragma once
/// @file
/// Value types of the elementary obstacles (spec section 2): ball, pillar and
/// walls with holes and gaps. All lengths in metres, all vectors in the world frame W.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace rrsim {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

/// A straight segment from a to b, the axis of a link capsule.
struct Segment {
  Vec3 a;
  Vec3 b;
};

/// Solid ball of `radius` about `center` (radius 0: a point).
struct Ball {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

/// Pillar: the solid of all points within `radius` of its axis segment, which is
/// centred on `point`, along unit `direction`, `length` long (rounded ends, as a capsule);
/// with no length the axis is an infinite line.
struct Pillar {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  double radius = 0.0;
  std::optional<double> length;
};

/// Kind of an opening through a wall.
enum class OpeningType { hole, gap };

/// How a link crossing an opening is constrained (the paper's thin and thick walls).
enum class WallModel { thin, thick, automatic };

/// An opening through a wall, at in-plane coordinates `at` = (u, v) of its centre.
/// A hole is a cylinder of `half_width` (its radius) along the normal; a gap is a
/// slot of width 2 `half_width` across u that runs the whole height of the wall
/// along v (its `at.y()` is ignored).
struct Opening {
  OpeningType type = OpeningType::hole;
  Vec2 at = Vec2::Zero();
  double half_width = 0.0;
};

/// A slab of `thickness` centred on its mid-plane through `center` with unit `normal`,
/// spanned by the unit in-plane axes `u` = `v` x `normal` and `v` (the projected "up"),
/// of extent `size` = (width along u, height along v), with its openings.
/// The solid is the slab minus the openings; openings are disjoint and inside the wall.
struct Wall {
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
  Vec3 u = Vec3::UnitY();
  Vec3 v = Vec3::UnitZ();
  double thickness = 0.0;
  Vec2 size = Vec2::Ones();
  std::vector<Opening> openings;
  WallModel model = WallModel::automatic;
};

/// Any obstacle solid.
using Obstacle = std::variant<Ball, Pillar, Wall>;

/// An obstacle with the name the scene gives it.
struct NamedObstacle {
  std::string name;
  Obstacle shape;
};

/// The paper's six elementary obstacle types.
enum class ElementaryType { ball, pillar, thin_gap, thick_gap, thin_hole, thick_hole };

/// Builds a wall frame from a normal and an "up" hint (projected into the plane);
/// with no hint, up is world z, or world x for a horizontal wall (|n_z| >= 0.9).
/// Throws std::invalid_argument (naming the value) when the centre is not finite, the normal or
/// up is zero or not finite, up is parallel to the normal, the thickness is negative or the size
/// not positive.
Wall make_wall(const Vec3& center, const Vec3& normal, const std::optional<Vec3>& up_hint,
               double thickness, const Vec2& size, std::vector<Opening> openings,
               WallModel model = WallModel::automatic);

/// In-plane and normal coordinates (u, v, s) of a world point relative to the wall.
Vec3 wall_coordinates(const Wall& wall, const Vec3& p_W);

/// Index of the opening of `wall` nearest the world point p in the wall's plane (a gap by its u
/// coordinate only, a hole by both), or wall.openings.size() when it has none.
std::size_t nearest_opening(const Wall& wall, const Vec3& p_W);

/// Whether a world point lies within the wall's extent in its plane (|u| <= width / 2 and
/// |v| <= height / 2), whatever its distance from the plane.
bool inside_extent(const Wall& wall, const Vec3& p_W);

/// Where a polyline (a body's joints, base to tip) crosses a wall's mid-plane at a point inside
/// the wall's extent: through an opening, when the body is valid.
struct MidPlaneCrossing {
  bool found = false;
  std::size_t segment = 0;    ///< from points[segment] to points[segment + 1]
  double fraction = 0.0;      ///< of that segment from points[segment] at the crossing
  double height_a = 0.0;      ///< points[segment]'s signed distance from the mid-plane (along the normal)
  double height_b = 0.0;      ///< points[segment + 1]'s
  Vec3 point = Vec3::Zero();  ///< the crossing
};

/// Which crossings first_mid_plane_crossing() counts: any, or only those going from the side of
/// the polyline's first point to the other.
enum class CrossingSense { either, away_from_start };

/// The first crossing of `wall`'s mid-plane inside its extent along `points` (a point is on the
/// negative side when its signed distance is below 0, and a segment crosses when its ends are on
/// different sides); found false when there is none. `heights`, when given, holds each point's
/// signed distance from the mid-plane, computed beforehand.
MidPlaneCrossing first_mid_plane_crossing(const Wall& wall, std::span<const Vec3> points,
                                          CrossingSense sense = CrossingSense::either,
                                          std::span<const double> heights = {});

/// Whether a crossing of `opening` by a link of `link_radius` behaves as thick:
/// the declared model, or for `automatic` thick when the wall is thicker than
/// twice the free play 2 (half_width - link_radius), i.e. when the steepest tilt a
/// link can pass with is under 45 degrees.
bool is_thick(const Wall& wall, const Opening& opening, double link_radius);

/// Elementary type of an obstacle (for walls: of one of its openings; throws std::out_of_range
/// when the wall has no opening of that index).
ElementaryType elementary_type(const Obstacle& obstacle, double link_radius, std::size_t opening = 0);

/// Lower-case name of an elementary type ("thick_hole", ...).
const char* to_string(ElementaryType type);

}  // namespace rrsim
