#pragma once
// Dense-scan reference for the analytic sub-solvers' tests: every root of a function of one
// angle on (-pi, pi], found by sign changes and by near-zero local minima of |f|.

#include <cmath>
#include <numbers>
#include <vector>

namespace rrsim::analytic::testing {

inline double angle_distance(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

/// Roots of f on (-pi, pi]: sign changes refined by bisection, and local minima of |f|
/// refined by golden section that reach |f| <= touch_tolerance (tangencies).
template <class F>
std::vector<double> scan_roots(const F& f, double touch_tolerance, int samples = 20000) {
  const double pi = std::numbers::pi;
  const double h = 2.0 * pi / samples;
  std::vector<double> x(static_cast<std::size_t>(samples) + 1), y(x.size());
  for (std::size_t m = 0; m < x.size(); ++m) {
    x[m] = -pi + h * static_cast<double>(m);
    y[m] = f(x[m]);
  }
  std::vector<double> roots;
  for (std::size_t m = 0; m + 1 < x.size(); ++m) {
    if (y[m] == 0.0) {
      roots.push_back(x[m]);
      continue;
    }
    if ((y[m] < 0.0) != (y[m + 1] < 0.0) && y[m + 1] != 0.0) {
      double lo = x[m], hi = x[m + 1], flo = y[m];
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if ((fm < 0.0) == (flo < 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
  }
  const std::size_t n = x.size() - 1;
  for (std::size_t m = 0; m < n; ++m) {
    const double prev = std::abs(y[(m + n - 1) % n]), here = std::abs(y[m]), next = std::abs(y[(m + 1) % n]);
    if (!(here <= prev && here <= next)) continue;
    if ((y[(m + n - 1) % n] < 0.0) != (y[(m + 1) % n] < 0.0)) continue;  // a sign change, found above
    double a = x[m] - h, b = x[m] + h;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int it = 0; it < 80; ++it) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      if (std::abs(f(c)) < std::abs(f(d))) {
        b = d;
      } else {
        a = c;
      }
    }
    const double best = 0.5 * (a + b);
    if (std::abs(f(best)) <= touch_tolerance) roots.push_back(best);
  }
  return roots;
}

/// Whether every reference root has a found root within `tolerance` radians.
template <class Found>
bool all_matched(const std::vector<double>& reference, const Found& found, double tolerance, double* worst = nullptr) {
  bool ok = true;
  for (double r : reference) {
    double best = 1e300;
    for (double s : found) best = std::min(best, angle_distance(r, s));
    if (worst) *worst = std::max(*worst, best);
    if (best > tolerance) ok = false;
  }
  return ok;
}

}  // namespace rrsim::analytic::testing

#include <Eigen/Core>
#include <random>

namespace rrsim::analytic::testing {

/// Random unit vector.
inline Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (v.norm() < 1e-3);
  return v.normalized();
}

/// Random point in the cube [-h, h]^3.
inline Eigen::Vector3d random_point(std::mt19937& rng, double h = 0.5) {
  std::uniform_real_distribution<double> u(-h, h);
  return {u(rng), u(rng), u(rng)};
}

/// Random unit vector perpendicular to the unit vector a.
inline Eigen::Vector3d random_perpendicular(std::mt19937& rng, const Eigen::Vector3d& a) {
  Eigen::Vector3d v;
  do {
    v = random_unit(rng);
    v -= a * a.dot(v);
  } while (v.norm() < 1e-2);
  return v.normalized();
}

/// Random angle in (-pi, pi].
inline double random_angle(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  return u(rng);
}

}  // namespace rrsim::analytic::testing
