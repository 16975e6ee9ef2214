#include "rrsim/export/render_labels.hpp"

#include <array>
#include <cmath>

namespace rrsim {

std::optional<LabelBox> LabelPlacer::first_free(const Eigen::Vector2d& anchor, const Eigen::Vector2d& size,
                                                double gap, bool respect_blocked) const {
  const double w = size.x(), h = size.y();
  // Rings of candidates, nearest first; on each ring the eight compass positions, then
  // sixteen more in between on the outer rings.
  constexpr int kRings = 8;
  for (int ring = 0; ring < kRings; ++ring) {
    const double d = gap + ring * 0.6 * h;
    const int directions = ring < 2 ? 8 : 16;
    for (int k = 0; k < directions; ++k) {
      const double angle = 2.0 * M_PI * k / directions;
      const double cx = std::cos(angle), cy = -std::sin(angle);
      // The box touches the circle of radius d about the anchor on the side facing it.
      const double x0 = anchor.x() + cx * d + (cx > 0.3 ? 0.0 : cx < -0.3 ? -w : -0.5 * w);
      const double y0 = anchor.y() + cy * d + (cy > 0.3 ? 0.0 : cy < -0.3 ? -h : -0.5 * h);
      const LabelBox box{x0, y0, x0 + w, y0 + h};
      if (!box.inside(area_)) continue;
      bool free = true;
      for (const LabelBox& other : labels_) free = free && !box.overlaps(other);
      if (respect_blocked) {
        for (const LabelBox& other : blocked_) free = free && !box.overlaps(other);
      }
      if (free) return box;
    }
  }
  return std::nullopt;
}

std::optional<LabelBox> LabelPlacer::place(const Eigen::Vector2d& anchor, const Eigen::Vector2d& size, double gap) {
  std::optional<LabelBox> box = first_free(anchor, size, gap, true);
  if (!box) box = first_free(anchor, size, gap, false);
  if (box) labels_.push_back(*box);
  return box;
}

bool LabelPlacer::claim(const LabelBox& box) {
  for (const LabelBox& other : labels_) {
    if (box.overlaps(other)) return false;
  }
  labels_.push_back(box);
  return true;
}

}  // namespace rrsim
