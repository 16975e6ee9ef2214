#pragma once
/// @file
/// Placement of text labels so that no two overlap: each label tries candidate
/// positions around its anchor, nearest first, and takes the first that overlaps
/// neither a placed label nor a blocked area and lies inside the drawing area.

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace rrsim {

/// An axis-aligned box in pixels, [x0, x1) x [y0, y1).
struct LabelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  /// Whether the interiors of two boxes intersect (touching edges do not overlap).
  bool overlaps(const LabelBox& other) const {
    return x0 < other.x1 && other.x0 < x1 && y0 < other.y1 && other.y0 < y1;
  }
  /// Whether this box lies inside `outer`.
  bool inside(const LabelBox& outer) const {
    return x0 >= outer.x0 && y0 >= outer.y0 && x1 <= outer.x1 && y1 <= outer.y1;
  }
};

/// Places labels one by one without overlap.
class LabelPlacer {
 public:
  /// Labels must lie inside `area`.
  explicit LabelPlacer(const LabelBox& area) : area_(area) {}

  /// Marks a box that labels should avoid (a joint marker, a legend).
  void block(const LabelBox& box) { blocked_.push_back(box); }

  /// A free box of `size` (width, height) near `anchor`, at least `gap` pixels from it, and
  /// remembers it; nullopt when every candidate overlaps. Blocked areas are given up only
  /// when no candidate avoids them; placed labels never are.
  std::optional<LabelBox> place(const Eigen::Vector2d& anchor, const Eigen::Vector2d& size, double gap);

  /// Takes exactly `box` when it overlaps no placed label (a caption at a fixed place);
  /// returns whether it did.
  bool claim(const LabelBox& box);

  /// Every label placed so far.
  const std::vector<LabelBox>& labels() const { return labels_; }

 private:
  std::optional<LabelBox> first_free(const Eigen::Vector2d& anchor, const Eigen::Vector2d& size, double gap,
                                     bool respect_blocked) const;

  LabelBox area_;
  std::vector<LabelBox> blocked_;
  std::vector<LabelBox> labels_;
};

}  // namespace rrsim
