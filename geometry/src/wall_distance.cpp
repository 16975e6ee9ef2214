/// @file
/// Signed distance between a point or a segment and a wall: a slab minus its holes and gaps.
///
/// In wall coordinates x = (u, v, s) the solid is P x [-T/2, T/2], T the thickness, P the w x h
/// rectangle minus the openings. Its signed distance is written through features g_i(x), each the
/// signed distance to a superset of the solid:
///
///     u - w/2,  -u - w/2,  v - h/2,  -v - h/2,  s - T/2,  -s - T/2,
///     r - |(u, v) - c|  per hole of radius r at c,   r - |u - c_u|  per gap of half-width r.
///
/// As the openings are disjoint and strictly inside the rectangle, at most one opening feature is
/// positive at any point, and the solid's signed distance is
///
///     f(x) = Phi(g(x)),   Phi(g) = |g^+|  when some g_i > 0,  else  max_i g_i,
///
/// Phi being the signed distance to the negative orthant of feature space. Outside the solid,
/// the distance to a product set is the norm of the distances to its factors, and the distance to
/// P is the norm of the positive in-plane features: beyond an edge or a corner of the rectangle,
/// in a hole or a gap, and above a gap's end, where the nearest point is the corner of the gap.
/// Inside, the distance to the complement is the least distance to the complement of a superset.
///
/// Along a segment x(t), the box features are affine in t and the opening features concave, so
/// each lies on or above its chord over any interval. Phi is convex and nondecreasing in every
/// feature, so on the interval f >= Phi(chords), a convex function of t whose minimum is exact
/// where the features are affine and within O(h^2) of min f elsewhere; it is combined with the
/// Lipschitz bound (f(t0) + f(t1) - L h) / 2, L the segment length. A depth-first
/// branch-and-bound on this bound, splitting at the bound's minimiser, is proven to end within
/// the tolerance of the true minimum, usually after a handful of evaluations.

#include "wall_distance.hpp"

#include "rrsim/geometry/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rrsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kBoxFeatures = 6;
// Walls with up to this many openings are searched without allocating.
constexpr std::size_t kInlineFeatures = kBoxFeatures + 10;
// An interval narrower than this (in t) is settled by its end points (f varies by L 1e-15 on it).
constexpr double kMinWidth = 1e-15;
// Splits fall in the middle half of an interval, so intervals nest at most
// log(1e15) / log(4/3) < 121 deep, and a depth-first stack holds at most one pending sibling per
// level plus two children.
constexpr double kSplitMargin = 0.25;
constexpr std::size_t kStackCapacity = 128;
// Where the chord bound's |g^+| is below this, whether it touches the solid is settled by max g.
constexpr double kNearContact = 1e-9;

/// Phi: the signed distance of a feature vector to the negative orthant, fed one feature at a time.
class OrthantDistance {
 public:
  void add(double g) {
    max_ = std::max(max_, g);
    if (g > 0.0) squares_ += g * g;
  }
  double value() const { return max_ > 0.0 ? std::sqrt(squares_) : max_; }

 private:
  double max_ = -kInf;
  double squares_ = 0.0;
};

/// Calls visit(g_i) for each feature of the wall at wall coordinates x, in the file comment's
/// order.
template <class Visit>
void visit_features(const Wall& wall, const Vec3& x, Visit&& visit) {
  const double half_width = 0.5 * wall.size.x();
  const double half_height = 0.5 * wall.size.y();
  const double half_thickness = 0.5 * wall.thickness;
  visit(x.x() - half_width);
  visit(-x.x() - half_width);
  visit(x.y() - half_height);
  visit(-x.y() - half_height);
  visit(x.z() - half_thickness);
  visit(-x.z() - half_thickness);
  for (const Opening& opening : wall.openings) {
    const double du = x.x() - opening.at.x();
    if (opening.type == OpeningType::hole) {
      const double dv = x.y() - opening.at.y();
      visit(opening.half_width - std::sqrt(du * du + dv * dv));
    } else {
      visit(opening.half_width - std::abs(du));
    }
  }
}

/// A lower bound over an interval, and the interval parameter tau in [0, 1] where it is attained.
struct IntervalBound {
  double value;
  double tau;
};

/// Minimum over tau in [0, 1] of the larger of the chords a0 -> a1 and b0 -> b1.
IntervalBound pair_minimum(double a0, double a1, double b0, double b1) {
  IntervalBound best{std::max(a0, b0), 0.0};
  if (std::max(a1, b1) < best.value) best = {std::max(a1, b1), 1.0};
  const double slope_difference = (a1 - a0) - (b1 - b0);
  if (slope_difference != 0.0) {
    const double tau = (b0 - a0) / slope_difference;
    if (tau > 0.0 && tau < 1.0) {
      const double value = std::max(a0 + (a1 - a0) * tau, b0 + (b1 - b0) * tau);
      if (value < best.value) best = {value, tau};
    }
  }
  return best;
}

/// Minimum over tau in [0, 1] of Phi(chords), the chords running from the features g0 to g1.
/// `scratch` holds at least as many values as a feature vector.
IntervalBound chord_bound(std::span<const double> g0, std::span<const double> g1,
                          std::span<double> scratch) {
  const std::size_t n = g0.size();
  // |chords^+|^2 is convex and continuously differentiable, its derivative piecewise linear with a
  // kink where a chord changes sign: find the piece where the derivative vanishes.
  const auto half_slope = [&](double tau) {
    double slope = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = g1[i] - g0[i];
      const double chord = g0[i] + d * tau;
      if (chord > 0.0) slope += chord * d;
    }
    return slope;
  };
  double tau = 0.0;
  if (half_slope(0.0) >= 0.0) {
    tau = 0.0;
  } else if (half_slope(1.0) <= 0.0) {
    tau = 1.0;
  } else {
    std::size_t kinks = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if ((g0[i] > 0.0) != (g1[i] > 0.0)) scratch[kinks++] = g0[i] / (g0[i] - g1[i]);
    }
    std::sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(kinks));
    double lo = 0.0;
    double hi = 1.0;
    for (std::size_t k = 0; k < kinks; ++k) {
      if (half_slope(scratch[k]) >= 0.0) {
        hi = scratch[k];
        break;
      }
      lo = scratch[k];
    }
    const double mid = 0.5 * (lo + hi);
    double numerator = 0.0;
    double denominator = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = g1[i] - g0[i];
      if (g0[i] + d * mid > 0.0) {
        numerator += g0[i] * d;
        denominator += d * d;
      }
    }
    tau = denominator > 0.0 ? std::clamp(-numerator / denominator, lo, hi) : lo;
  }
  double squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double chord = g0[i] + (g1[i] - g0[i]) * tau;
    if (chord > 0.0) squares += chord * chord;
  }
  const double outside = std::sqrt(squares);
  if (outside > kNearContact) return {outside, tau};

  // The chords may reach into the orthant, where Phi is max_i chord_i. Its minimum over tau is,
  // by Helly's theorem on the line, the largest over pairs of chords of the pair's minimum.
  IntervalBound inside{-kInf, tau};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i; j < n; ++j) {
      const IntervalBound pair = pair_minimum(g0[i], g1[i], g0[j], g1[j]);
      if (pair.value > inside.value) inside = pair;
    }
  }
  return inside.value < outside ? inside : IntervalBound{outside, tau};
}

/// How a search ended: the least signed distance found, where, and whether it fell below the bound.
struct SearchOutcome {
  double distance = kInf;
  double t = 0.0;
  bool below_bound = false;
};

/// Branch-and-bound minimisation of a wall's signed distance along a segment (file comment).
class SegmentWallSearch {
 public:
  SegmentWallSearch(const Segment& segment, const Wall& wall)
      : wall_(wall),
        start_(wall_coordinates(wall, segment.a)),
        features_(kBoxFeatures + wall.openings.size()) {
    const Vec3 d = segment.b - segment.a;
    step_ = Vec3(wall.u.dot(d), wall.v.dot(d), wall.normal.dot(d));
    length_ = step_.norm();
    if (features_ > kInlineFeatures) heap_.resize(4 * features_);
    double* base = features_ > kInlineFeatures ? heap_.data() : inline_.data();
    g0_ = {base, features_};
    g1_ = {base + features_, features_};
    gm_ = {base + 2 * features_, features_};
    scratch_ = {base + 3 * features_, features_};
  }
  SegmentWallSearch(const SegmentWallSearch&) = delete;
  SegmentWallSearch& operator=(const SegmentWallSearch&) = delete;

  /// Minimises f to within `tolerance`. With a `bound`, decides instead whether min f >=
  /// bound - tolerance: stops at the first point below that level, or when every interval's lower
  /// bound reaches it.
  SearchOutcome run(double tolerance, std::optional<double> bound) {
    SearchOutcome out;
    const std::optional<double> level =
        bound ? std::optional<double>(*bound - tolerance) : std::nullopt;
    if (level && box_lower_bound() >= *level) return out;
    const double f0 = evaluate(0.0, g0_);
    const double f1 = evaluate(1.0, g1_);
    out.distance = f1 < f0 ? f1 : f0;
    out.t = f1 < f0 ? 1.0 : 0.0;
    if (level && out.distance < *level) {
      out.below_bound = true;
      return out;
    }
    const auto threshold = [&] { return level ? *level : out.distance - tolerance; };

    std::array<Node, kStackCapacity> stack;
    std::size_t count = 0;
    const Node root = make_node(0.0, 1.0, f0, f1, g0_, g1_, -kInf);
    if (root.bound < threshold()) stack[count++] = root;
    while (count > 0) {
      const Node node = stack[--count];
      if (node.bound >= threshold()) continue;
      // Features are recomputed rather than stored per node: it keeps the stack small and the
      // search free of allocation for any number of openings.
      evaluate(node.t0, g0_);
      evaluate(node.t1, g1_);
      const double fm = evaluate(node.split, gm_);
      if (fm < out.distance) {
        out.distance = fm;
        out.t = node.split;
        if (level && fm < *level) {
          out.below_bound = true;
          return out;
        }
      }
      const Node left = make_node(node.t0, node.split, node.f0, fm, g0_, gm_, node.bound);
      const Node right = make_node(node.split, node.t1, fm, node.f1, gm_, g1_, node.bound);
      // The child with the lower bound goes on top, to be searched first.
      const bool left_first = left.bound <= right.bound;
      const double prune = threshold();
      for (const Node* child : {left_first ? &right : &left, left_first ? &left : &right}) {
        if (child->bound >= prune || child->t1 - child->t0 <= kMinWidth) continue;
        if (count == kStackCapacity) throw std::logic_error("wall distance: search stack overflow");
        stack[count++] = *child;
      }
    }
    return out;
  }

 private:
  struct Node {
    double t0, t1;  ///< the interval of segment parameters
    double f0, f1;  ///< f at its ends
    double bound;   ///< lower bound of f on it
    double split;   ///< where to evaluate and split it next
  };

  /// f at segment parameter t; the features there go to g.
  double evaluate(double t, std::span<double> g) const {
    const Vec3 x = start_ + t * step_;
    OrthantDistance f;
    std::size_t i = 0;
    visit_features(wall_, x, [&](double feature) {
      g[i++] = feature;
      f.add(feature);
    });
    return f.value();
  }

  /// A cheap lower bound of f on the whole segment: each box feature is least at an end.
  double box_lower_bound() const {
    const Vec3 end = start_ + step_;
    const double hw = 0.5 * wall_.size.x();
    const double hh = 0.5 * wall_.size.y();
    const double ht = 0.5 * wall_.thickness;
    const auto least = [](double a, double b, double half) {
      return std::max(std::min(a, b) - half, -std::max(a, b) - half);
    };
    return std::max({least(start_.x(), end.x(), hw), least(start_.y(), end.y(), hh),
                     least(start_.z(), end.z(), ht)});
  }

  Node make_node(double t0, double t1, double f0, double f1, std::span<const double> g0,
                 std::span<const double> g1, double inherited) {
    const IntervalBound chord = chord_bound(g0, g1, scratch_);
    const double width = t1 - t0;
    const double lipschitz = 0.5 * (f0 + f1 - length_ * width);
    const double split = t0 + width * std::clamp(chord.tau, kSplitMargin, 1.0 - kSplitMargin);
    return {t0, t1, f0, f1, std::max({chord.value, lipschitz, inherited}), split};
  }

  const Wall& wall_;
  Vec3 start_;
  Vec3 step_;
  double length_ = 0.0;
  std::size_t features_;
  std::array<double, 4 * kInlineFeatures> inline_{};
  std::vector<double> heap_;
  std::span<double> g0_, g1_, gm_, scratch_;
};

void check_tolerance(double tolerance) {
  if (!(tolerance >= 0.0)) {
    std::ostringstream message;
    message << "signed_distance: the tolerance must be >= 0 m, got " << tolerance;
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

double signed_distance(const Vec3& p_W, const Wall& wall) {
  OrthantDistance f;
  visit_features(wall, wall_coordinates(wall, p_W), [&](double feature) { f.add(feature); });
  return f.value();
}

SegmentDistance signed_distance(const Segment& segment, const Wall& wall, double tolerance) {
  check_tolerance(tolerance);
  SegmentWallSearch search(segment, wall);
  const SearchOutcome out = search.run(tolerance, std::nullopt);
  return {out.distance, out.t};
}

namespace detail {

bool keeps_distance(const Segment& segment, const Wall& wall, double bound, double tolerance) {
  check_tolerance(tolerance);
  SegmentWallSearch search(segment, wall);
  return !search.run(tolerance, bound).below_bound;
}

}  // namespace detail
}  // namespace rrsim
