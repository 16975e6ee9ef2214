#include "rrsim/kinematics/analytic/trig_roots.hpp"

#include "scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rrsim::analytic {
namespace {

using testing::all_matched;
using testing::angle_distance;
using testing::scan_roots;

constexpr double kPi = std::numbers::pi;

TrigPoly2 random_poly(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {u(rng), u(rng), u(rng), u(rng), u(rng)};
}

// (cos(phi - a) - cos g)(p + q cos(phi - b) + r sin(phi - b)) expanded into coefficients.
TrigPoly2 product(double a, double g, double p, double q, double b) {
  // cos(phi - a) cos(phi - b) = (cos(a - b) + cos(2 phi - a - b)) / 2.
  TrigPoly2 f;
  const double k = -std::cos(g);
  f.c0 = k * p + 0.5 * q * std::cos(a - b);
  f.c1 = p * std::cos(a) + k * q * std::cos(b);
  f.s1 = p * std::sin(a) + k * q * std::sin(b);
  f.c2 = 0.5 * q * std::cos(a + b);
  f.s2 = 0.5 * q * std::sin(a + b);
  return f;
}

TEST(TrigRoots, FitIsExact) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 1000; ++trial) {
    const TrigPoly2 f = random_poly(rng);
    std::array<double, 5> samples{};
    const auto angles = trig_sample_angles2();
    for (std::size_t m = 0; m < 5; ++m) samples[m] = f(angles[m]);
    const TrigPoly2 g = fit_trig_poly2(samples);
    EXPECT_NEAR(g.c0, f.c0, 1e-15);
    EXPECT_NEAR(g.c1, f.c1, 1e-15);
    EXPECT_NEAR(g.s1, f.s1, 1e-15);
    EXPECT_NEAR(g.c2, f.c2, 1e-15);
    EXPECT_NEAR(g.s2, f.s2, 1e-15);
    const TrigPoly1 h{f.c1, f.s1, f.c0};
    std::array<double, 3> s1{};
    const auto angles1 = trig_sample_angles1();
    for (std::size_t m = 0; m < 3; ++m) s1[m] = h(angles1[m]);
    const TrigPoly1 k = fit_trig_poly1(s1);
    EXPECT_NEAR(k.a, h.a, 1e-15);
    EXPECT_NEAR(k.b, h.b, 1e-15);
    EXPECT_NEAR(k.c, h.c, 1e-15);
  }
}

TEST(TrigRoots, RandomPolynomialsAgreeWithScan) {
  std::mt19937 rng(2);
  int total = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const TrigPoly2 f = random_poly(rng);
    const TrigRoots r = trig_roots(f);
    ASSERT_FALSE(r.identically_zero);
    for (double phi : r.roots) {
      EXPECT_LE(std::abs(f(phi)), 1e-13 * f.norm());
      EXPECT_GT(phi, -kPi);
      EXPECT_LE(phi, kPi);
    }
    const auto reference = scan_roots(f, 1e-13 * f.norm(), 4000);
    EXPECT_TRUE(all_matched(reference, r.roots, 1e-6)) << "trial " << trial;
    total += r.roots.count;
  }
  EXPECT_GT(total, 3000);
}

TEST(TrigRoots, KnownRootsIncludingDoubleOnes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const double a = angle(rng), b = angle(rng);
    // Every fourth case a double root: cos(phi - a) = 1 exactly at phi = a.
    const double g = (trial % 4 == 0) ? 0.0 : unit(rng) * kPi;
    const double p = 1.0 + unit(rng), q = unit(rng) * 0.9 * p;
    const TrigPoly2 f = product(a, g, p, q, b);
    const TrigRoots r = trig_roots(f);
    std::vector<double> expected = {a + g, a - g};
    for (double e : expected) {
      double best = 1e9;
      for (double s : r.roots) best = std::min(best, angle_distance(e, s));
      EXPECT_LT(best, g == 0.0 ? 1e-6 : 1e-9) << "trial " << trial;
    }
    for (double phi : r.roots) EXPECT_LE(std::abs(f(phi)), 1e-13 * f.norm());
  }
}

TEST(TrigRoots, TwoDoubleRootsAndRootAtPi) {
  // (cos(phi) - 1)(cos(phi) + 1) = -sin^2: double roots at 0 and pi.
  const TrigPoly2 f = product(0.0, 0.0, 1.0, 1.0, 0.0);
  const TrigRoots r = trig_roots(f);
  ASSERT_EQ(r.roots.count, 2);
  EXPECT_NEAR(r.roots[0], 0.0, 1e-7);
  EXPECT_NEAR(r.roots[1], kPi, 1e-7);
  // Root exactly at pi and nowhere else: 1 + cos(phi).
  const TrigRoots s = trig_roots(TrigPoly2{1.0, 1.0, 0.0, 0.0, 0.0});
  ASSERT_EQ(s.roots.count, 1);
  EXPECT_NEAR(std::abs(s.roots[0]), kPi, 1e-7);
}

TEST(TrigRoots, IdenticallyZeroAndNoRoots) {
  EXPECT_TRUE(trig_roots(TrigPoly2{}).identically_zero);
  EXPECT_TRUE(trig_roots(TrigPoly2{1e-20, 0, 0, 0, 0}, 1e-15).identically_zero);
  EXPECT_EQ(trig_roots(TrigPoly2{3.0, 1.0, 1.0, 0.2, 0.1}).roots.count, 0);
  EXPECT_EQ(trig_roots(TrigPoly1{1.0, 1.0, 2.0}).roots.count, 0);
  EXPECT_TRUE(trig_roots(TrigPoly1{}).identically_zero);
}

TEST(TrigRoots, DegreeOne) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    TrigPoly1 f{u(rng), u(rng), u(rng)};
    if (trial % 5 == 0) f.c = std::hypot(f.a, f.b);  // tangency
    const TrigRoots r = trig_roots(f);
    for (double phi : r.roots) EXPECT_LE(std::abs(f(phi)), 1e-13 * f.norm());
    const auto reference = scan_roots(f, 1e-13 * f.norm(), 4000);
    EXPECT_TRUE(all_matched(reference, r.roots, 1e-6)) << "trial " << trial;
    if (trial % 5 == 0) {
      EXPECT_EQ(r.roots.count, 1);
    }
  }
}

TEST(TrigRoots, QuarticCandidatesContainRealRoots) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const double r1 = u(rng), r2 = u(rng), r3 = u(rng), r4 = u(rng);
    // (x - r1)(x - r2)(x - r3)(x - r4)
    const double a = -(r1 + r2 + r3 + r4);
    const double b = r1 * r2 + r1 * r3 + r1 * r4 + r2 * r3 + r2 * r4 + r3 * r4;
    const double c = -(r1 * r2 * r3 + r1 * r2 * r4 + r1 * r3 * r4 + r2 * r3 * r4);
    const double d = r1 * r2 * r3 * r4;
    const auto xs = quartic_root_candidates(a, b, c, d);
    for (double r : {r1, r2, r3, r4}) {
      double best = 1e9;
      for (double x : xs.x) best = std::min(best, std::abs(x - r));
      EXPECT_LT(best, 1e-5) << trial;
    }
  }
}

}  // namespace
}  // namespace rrsim::analytic
