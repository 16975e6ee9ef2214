#pragma once
/// @file
/// Orthographic views of the world: front (x-z, seen from -y), top (x-y, seen from +z),
/// side (y-z, seen from +x) and an oblique axonometric view; world points to pixels
/// at one scale (pixels per metre) so that every panel is drawn to scale.

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace rrsim {

/// Which way a panel looks at the world.
enum class View { front, top, side, oblique };

/// Name as the command spells it: "front", "top", "side", "oblique".
const char* to_string(View view);

/// A caption such as "front (x-z), seen from -y".
std::string view_caption(View view);

/// Parses a comma-separated list such as "front,top"; throws std::invalid_argument naming
/// the unknown word, or for an empty list or a repeated view.
std::vector<View> parse_views(std::string_view list);

/// An axis-aligned box in the world, metres.
struct Bounds3 {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);

  /// Grows the box to hold a ball of `radius` about `p_W`.
  void add(const Eigen::Vector3d& p_W, double radius = 0.0);
  bool empty() const { return (min.array() > max.array()).any(); }
};

/// A rectangle of pixels.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x && p.y() >= y && p.x() < x + width && p.y() < y + height;
  }
};

/// One orthographic projection: pixel = offset + scale (right . p, -up . p).
struct Projection {
  View view = View::front;
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();          ///< world direction of screen +x
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();             ///< world direction of screen up
  Eigen::Vector3d toward_viewer = -Eigen::Vector3d::UnitY(); ///< right x up
  double scale = 1.0;                                        ///< pixels per metre
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();          ///< pixel of the world origin

  /// Pixel coordinates (x right, y down) of a world point.
  Eigen::Vector2d to_pixel(const Eigen::Vector3d& p_W) const {
    return {offset.x() + scale * right.dot(p_W), offset.y() - scale * up.dot(p_W)};
  }
  /// Height above the picture plane toward the viewer, metres: larger is nearer.
  double depth(const Eigen::Vector3d& p_W) const { return toward_viewer.dot(p_W); }
  /// The world point at pixel `px` and `depth`.
  Eigen::Vector3d to_world(const Eigen::Vector2d& px, double depth) const;
};

/// The axes of a view at scale 1 and offset 0.
Projection view_axes(View view);

/// Largest scale at which `bounds` fits `rect` in `view`, with `margin` pixels all round.
double fit_scale(View view, const Bounds3& bounds, const PixelRect& rect, int margin);

/// The projection of `view` at `scale` that centres `bounds` in `rect`.
Projection centred_projection(View view, const Bounds3& bounds, const PixelRect& rect, double scale);

/// A round length (1, 2 or 5 times a power of ten) near `target`, metres.
double nice_length(double target);

}  // namespace rrsim
