#include "rrsim/export/render_projection.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrsim {

const char* to_string(View view) {
  switch (view) {
    case View::front: return "front";
    case View::top: return "top";
    case View::side: return "side";
    case View::oblique: return "oblique";
  }
  return "?";
}

std::string view_caption(View view) {
  switch (view) {
    case View::front: return "front (x-z), seen from -y";
    case View::top: return "top (x-y), seen from +z";
    case View::side: return "side (y-z), seen from +x";
    case View::oblique: return "oblique, seen from -y, +x, above";
  }
  return "?";
}

std::vector<View> parse_views(std::string_view list) {
  std::vector<View> views;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string word(list.substr(start, comma - start));
    View view;
    if (word == "front") view = View::front;
    else if (word == "top") view = View::top;
    else if (word == "side") view = View::side;
    else if (word == "oblique") view = View::oblique;
    else throw std::invalid_argument("unknown view '" + word + "' (expected front, top, side or oblique)");
    if (std::find(views.begin(), views.end(), view) != views.end()) {
      throw std::invalid_argument("view '" + word + "' given twice");
    }
    views.push_back(view);
    start = comma + 1;
  }
  return views;
}

void Bounds3::add(const Eigen::Vector3d& p_W, double radius) {
  min = min.cwiseMin(p_W - Eigen::Vector3d::Constant(radius));
  max = max.cwiseMax(p_W + Eigen::Vector3d::Constant(radius));
}

Eigen::Vector3d Projection::to_world(const Eigen::Vector2d& px, double d) const {
  return right * ((px.x() - offset.x()) / scale) + up * ((offset.y() - px.y()) / scale) + toward_viewer * d;
}

Projection view_axes(View view) {
  Projection p;
  p.view = view;
  switch (view) {
    case View::front: p.right = Eigen::Vector3d::UnitX(); p.up = Eigen::Vector3d::UnitZ(); break;
    case View::top: p.right = Eigen::Vector3d::UnitX(); p.up = Eigen::Vector3d::UnitY(); break;
    case View::side: p.right = Eigen::Vector3d::UnitY(); p.up = Eigen::Vector3d::UnitZ(); break;
    case View::oblique: {
      // Seen from azimuth -60 degrees (between +x and -y) and 25 degrees above.
      const double az = -60.0 * M_PI / 180.0, el = 25.0 * M_PI / 180.0;
      const Eigen::Vector3d toward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      p.up = (Eigen::Vector3d::UnitZ() - toward.z() * toward).normalized();
      p.right = p.up.cross(toward);
      break;
    }
  }
  p.toward_viewer = p.right.cross(p.up);
  return p;
}

namespace {
// Screen extents (right, up) of the eight corners of the box.
Eigen::Vector4d screen_extent(const Projection& axes, const Bounds3& b) {
  Eigen::Vector4d e(1e300, -1e300, 1e300, -1e300);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                            (k & 4) ? b.max.z() : b.min.z());
    const double x = axes.right.dot(c), y = axes.up.dot(c);
    e = Eigen::Vector4d(std::min(e[0], x), std::max(e[1], x), std::min(e[2], y), std::max(e[3], y));
  }
  return e;
}
}  // namespace

double fit_scale(View view, const Bounds3& bounds, const PixelRect& rect, int margin) {
  const Eigen::Vector4d e = screen_extent(view_axes(view), bounds);
  const double w = std::max(e[1] - e[0], 1e-6), h = std::max(e[3] - e[2], 1e-6);
  return std::min((rect.width - 2.0 * margin) / w, (rect.height - 2.0 * margin) / h);
}

Projection centred_projection(View view, const Bounds3& bounds, const PixelRect& rect, double scale) {
  Projection p = view_axes(view);
  p.scale = scale;
  const Eigen::Vector4d e = screen_extent(p, bounds);
  const double cx = 0.5 * (e[0] + e[1]), cy = 0.5 * (e[2] + e[3]);
  p.offset = Eigen::Vector2d(rect.x + 0.5 * rect.width - scale * cx, rect.y + 0.5 * rect.height + scale * cy);
  return p;
}

double nice_length(double target) {
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= target) return m * decade;
  }
  return decade;
}

}  // namespace rrsim
