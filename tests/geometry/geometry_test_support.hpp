#pragma once
/// @file
/// Shared by the geometry tests: seeded random poses and segments, the brute-force minimum of a
/// point signed distance along a segment, and an independent reference for the wall's point
/// signed distance (a decomposition of the solid into boxes and hole surfaces, searched
/// numerically), so that the closed forms are checked against a different formulation.

#include "rrsim/geometry/clearance.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace rrsim::test {

/// A rigid transform of the world: p -> R p + p0.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 p0 = Vec3::Zero();

  Vec3 point(const Vec3& p) const { return R * p + p0; }
  Vec3 direction(const Vec3& d) const { return R * d; }
  Segment segment(const Segment& s) const { return {point(s.a), point(s.b)}; }
  Ball ball(const Ball& b) const { return {point(b.center), b.radius}; }
  Pillar pillar(const Pillar& p) const {
    return {point(p.point), direction(p.direction), p.radius, p.length};
  }
  Wall wall(const Wall& w) const {
    Wall out = w;
    out.center = point(w.center);
    out.normal = direction(w.normal);
    out.u = direction(w.u);
    out.v = direction(w.v);
    return out;
  }
};

/// Seeded random numbers for the tests.
class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  Vec3 in_box(const Vec3& half) {
    return {uniform(-half.x(), half.x()), uniform(-half.y(), half.y()),
            uniform(-half.z(), half.z())};
  }
  Vec3 unit_vector() {
    std::normal_distribution<double> normal;
    Vec3 v(normal(engine_), normal(engine_), normal(engine_));
    while (v.norm() < 1e-6) v = Vec3(normal(engine_), normal(engine_), normal(engine_));
    return v.normalized();
  }
  Pose pose(double reach = 2.0) {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(engine_), normal(engine_), normal(engine_), normal(engine_));
    q.normalize();
    return {q.toRotationMatrix(), in_box(Vec3::Constant(reach))};
  }
  /// A segment of a length in [lo, hi] through a point, in a random direction.
  Segment segment_through(const Vec3& p, double lo, double hi) {
    const Vec3 d = unit_vector();
    const double length = uniform(lo, hi);
    const double along = uniform(0.0, 1.0);
    return {p - along * length * d, p + (1.0 - along) * length * d};
  }

 private:
  std::mt19937 engine_;
};

/// Point of a segment at parameter t.
inline Vec3 at(const Segment& s, double t) { return s.a + t * (s.b - s.a); }

/// The least of `samples + 1` evenly spaced values of the point signed distance along a segment.
template <class Shape>
double sampled_minimum(const Segment& s, const Shape& shape, int samples) {
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i) {
    least = std::min(least, signed_distance(at(s, static_cast<double>(i) / samples), shape));
  }
  return least;
}

/// Samples along a segment in the distance tests' reference scans.
inline constexpr int kSegmentSamples = 2000;

/// Checks a segment's signed distance against dense sampling: no sample below it (up to `slack`),
/// and the best sample within the sampling resolution L / (2 N) above it; and that the reported
/// parameter attains the reported distance.
template <class Shape>
void expect_matches_sampling(const Segment& s, const Shape& shape, const SegmentDistance& exact,
                             int samples, double slack = 1e-9) {
  const double brute = sampled_minimum(s, shape, samples);
  const double length = (s.b - s.a).norm();
  EXPECT_GE(brute, exact.distance - slack) << "a sample lies below the minimum";
  EXPECT_LE(brute - exact.distance, length / (2.0 * samples) + 1e-9)
      << "the minimum is not attained near any sample";
  EXPECT_GE(exact.t, 0.0);
  EXPECT_LE(exact.t, 1.0);
  EXPECT_NEAR(signed_distance(at(s, exact.t), shape), exact.distance, 1e-9)
      << "the reported parameter does not attain the distance";
}

/// Reference signed distance of a wall, formulated independently of the library: the solid is
/// split at its gaps into boxes ("columns"); outside, the nearest point is the nearest point of a
/// column unless that lies in a hole, and then it is on the hole's side surface, found by sampling
/// and refining the angle; inside, the distance is the least one to a column face or hole surface.
class ReferenceWall {
 public:
  explicit ReferenceWall(const Wall& wall) : wall_(wall) {
    hw_ = 0.5 * wall.size.x();
    hh_ = 0.5 * wall.size.y();
    ht_ = 0.5 * wall.thickness;
    std::vector<std::pair<double, double>> cuts;
    for (const Opening& o : wall.openings) {
      if (o.type == OpeningType::gap)
        cuts.emplace_back(o.at.x() - o.half_width, o.at.x() + o.half_width);
    }
    std::sort(cuts.begin(), cuts.end());
    double lo = -hw_;
    for (const auto& [left, right] : cuts) {
      columns_.emplace_back(lo, left);
      lo = right;
    }
    columns_.emplace_back(lo, hw_);
  }

  double signed_distance(const Vec3& p_W) const {
    const Vec3 r = p_W - wall_.center;
    const Vec3 x(wall_.u.dot(r), wall_.v.dot(r), wall_.normal.dot(r));
    return contains(x) ? -depth(x) : distance(x);
  }

 private:
  bool in_hole(const Vec3& x) const {
    for (const Opening& o : wall_.openings) {
      if (o.type == OpeningType::hole && (x.head<2>() - o.at).norm() < o.half_width) return true;
    }
    return false;
  }
  bool contains(const Vec3& x) const {
    if (std::abs(x.z()) > ht_ || std::abs(x.y()) > hh_) return false;
    bool in_column = false;
    for (const auto& [lo, hi] : columns_) in_column = in_column || (x.x() >= lo && x.x() <= hi);
    return in_column && !in_hole(x);
  }
  /// Least distance from the in-plane point q to the circle of radius r about c (sampled, refined).
  static double circle_distance(const Vec2& q, const Vec2& c, double r) {
    const auto at_angle = [&](double phi) {
      return (q - c - r * Vec2(std::cos(phi), std::sin(phi))).norm();
    };
    constexpr int kSamples = 720;
    int best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kSamples; ++k) {
      const double value = at_angle(2.0 * std::numbers::pi * k / kSamples);
      if (value < best_value) {
        best_value = value;
        best = k;
      }
    }
    double lo = 2.0 * std::numbers::pi * (best - 1) / kSamples;
    double hi = 2.0 * std::numbers::pi * (best + 1) / kSamples;
    for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
      const double m1 = lo + (hi - lo) / 3.0;
      const double m2 = hi - (hi - lo) / 3.0;
      if (at_angle(m1) < at_angle(m2))
        hi = m2;
      else
        lo = m1;
    }
    return std::min(best_value, at_angle(0.5 * (lo + hi)));
  }
  double distance(const Vec3& x) const {
    const double over = std::max(std::abs(x.z()) - ht_, 0.0);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [lo, hi] : columns_) {
      const Vec3 nearest(std::clamp(x.x(), lo, hi), std::clamp(x.y(), -hh_, hh_),
                         std::clamp(x.z(), -ht_, ht_));
      if (!in_hole(nearest)) best = std::min(best, (x - nearest).norm());
    }
    for (const Opening& o : wall_.openings) {
      if (o.type != OpeningType::hole) continue;
      const double across = circle_distance(x.head<2>(), o.at, o.half_width);
      best = std::min(best, std::hypot(across, over));
    }
    return best;
  }
  double depth(const Vec3& x) const {
    double best = std::min(ht_ - std::abs(x.z()), hh_ - std::abs(x.y()));
    for (const auto& [lo, hi] : columns_) {
      if (x.x() >= lo && x.x() <= hi) best = std::min({best, x.x() - lo, hi - x.x()});
    }
    for (const Opening& o : wall_.openings) {
      if (o.type == OpeningType::hole)
        best = std::min(best, circle_distance(x.head<2>(), o.at, o.half_width));
    }
    return best;
  }

  const Wall& wall_;
  double hw_, hh_, ht_;
  std::vector<std::pair<double, double>> columns_;
};

}  // namespace rrsim::test
