#include "rrsim/kinematics/analytic/trig_roots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rrsim::analytic {
namespace {

constexpr double kPi = std::numbers::pi;
// Roots closer than this are one root (a tangency polished from both sides).
constexpr double kMergeAngle = 1e-7;

// Newton on f from phi, falling back to (or, for the real part of a complex pair, starting
// with) Newton on f': a double root split by round-off lies at the critical point.
// Returns the best point found.
template <class Poly>
double polish(const Poly& f, double phi, double tolerance, bool critical_first = false) {
  double best = phi;
  double best_value = std::abs(f(phi));
  double x = phi;
  for (int step = 0; step < 4 && best_value > 0.0 && !critical_first; ++step) {
    const double slope = f.derivative(x);
    if (slope == 0.0) break;
    x -= f(x) / slope;
    const double value = std::abs(f(x));
    if (value < best_value) {
      best = x;
      best_value = value;
    }
  }
  if constexpr (requires { f.second_derivative(phi); }) {
    if (best_value > tolerance || critical_first) {
      x = phi;
      for (int step = 0; step < 4; ++step) {
        const double curvature = f.second_derivative(x);
        if (curvature == 0.0) break;
        x -= f.derivative(x) / curvature;
        const double value = std::abs(f(x));
        if (value < best_value) {
          best = x;
          best_value = value;
        }
      }
    }
  }
  return wrap_angle(best);
}

// Sorts, merges near-equal roots (keeping the smaller |f|) and keeps those within tolerance.
template <class Poly, int N>
FixedList<double, 4> collect(const Poly& f, const FixedList<double, N>& candidates, double tolerance) {
  std::array<double, N> sorted{};
  int n = 0;
  for (double phi : candidates) {
    if (std::abs(f(phi)) <= tolerance) sorted[static_cast<std::size_t>(n++)] = phi;
  }
  // Insertion sort: at most 4 entries.
  for (int m = 1; m < n; ++m) {
    for (int k = m; k > 0 && sorted[static_cast<std::size_t>(k)] < sorted[static_cast<std::size_t>(k - 1)]; --k) {
      std::swap(sorted[static_cast<std::size_t>(k)], sorted[static_cast<std::size_t>(k - 1)]);
    }
  }
  FixedList<double, 4> out;
  for (int m = 0; m < n; ++m) {
    const double phi = sorted[static_cast<std::size_t>(m)];
    if (!out.empty() && phi - out[out.count - 1] < kMergeAngle) {
      if (std::abs(f(phi)) < std::abs(f(out[out.count - 1]))) out[out.count - 1] = phi;
      continue;
    }
    out.push_back(phi);
  }
  // The circle closes: the last root may be the first one seen from the other side of pi.
  if (out.count >= 2 && out[0] + 2.0 * kPi - out[out.count - 1] < kMergeAngle) {
    if (std::abs(f(out[out.count - 1])) < std::abs(f(out[0]))) out[0] = out[out.count - 1];
    --out.count;
  }
  return out;
}

// Roots (or the real part of complex ones, flagged) of y^2 + B y + C.
void quadratic_candidates(double B, double C, QuarticCandidates& out) {
  const double disc = B * B - 4.0 * C;
  if (disc < 0.0) {
    out.from_complex_pair[static_cast<std::size_t>(out.x.count)] = true;
    out.x.push_back(-0.5 * B);
    return;
  }
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  if (q == 0.0) {
    out.x.push_back(0.0);
    out.x.push_back(0.0);
    return;
  }
  out.x.push_back(q);
  out.x.push_back(C / q);
}

}  // namespace

double wrap_angle(double phi) {
  double r = std::remainder(phi, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

double TrigPoly2::operator()(double phi) const {
  return c0 + c1 * std::cos(phi) + s1 * std::sin(phi) + c2 * std::cos(2.0 * phi) + s2 * std::sin(2.0 * phi);
}

double TrigPoly2::derivative(double phi) const {
  return -c1 * std::sin(phi) + s1 * std::cos(phi) - 2.0 * c2 * std::sin(2.0 * phi) + 2.0 * s2 * std::cos(2.0 * phi);
}

double TrigPoly2::second_derivative(double phi) const {
  return -c1 * std::cos(phi) - s1 * std::sin(phi) - 4.0 * c2 * std::cos(2.0 * phi) - 4.0 * s2 * std::sin(2.0 * phi);
}

double TrigPoly2::norm() const {
  return std::abs(c0) + std::abs(c1) + std::abs(s1) + std::abs(c2) + std::abs(s2);
}

double TrigPoly1::operator()(double phi) const { return a * std::cos(phi) + b * std::sin(phi) + c; }

double TrigPoly1::derivative(double phi) const { return -a * std::sin(phi) + b * std::cos(phi); }

double TrigPoly1::norm() const { return std::abs(a) + std::abs(b) + std::abs(c); }

std::array<double, 5> trig_sample_angles2() {
  std::array<double, 5> angles{};
  for (std::size_t m = 0; m < 5; ++m) angles[m] = 2.0 * kPi * static_cast<double>(m) / 5.0;
  return angles;
}

std::array<double, 3> trig_sample_angles1() {
  return {0.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0};
}

TrigPoly2 fit_trig_poly2(const std::array<double, 5>& samples) {
  // Inverse DFT on 5 points: frequencies 0, 1, 2 are orthogonal there.
  static const std::array<double, 5> cos1 = {1.0, std::cos(2 * kPi / 5), std::cos(4 * kPi / 5), std::cos(6 * kPi / 5),
                                             std::cos(8 * kPi / 5)};
  static const std::array<double, 5> sin1 = {0.0, std::sin(2 * kPi / 5), std::sin(4 * kPi / 5), std::sin(6 * kPi / 5),
                                             std::sin(8 * kPi / 5)};
  TrigPoly2 f;
  for (std::size_t m = 0; m < 5; ++m) {
    const std::size_t m2 = (2 * m) % 5;
    f.c0 += samples[m];
    f.c1 += samples[m] * cos1[m];
    f.s1 += samples[m] * sin1[m];
    f.c2 += samples[m] * cos1[m2];
    f.s2 += samples[m] * sin1[m2];
  }
  f.c0 /= 5.0;
  f.c1 *= 0.4;
  f.s1 *= 0.4;
  f.c2 *= 0.4;
  f.s2 *= 0.4;
  return f;
}

TrigPoly1 fit_trig_poly1(const std::array<double, 3>& samples) {
  const double h = std::sqrt(3.0) / 2.0;
  TrigPoly1 f;
  f.c = (samples[0] + samples[1] + samples[2]) / 3.0;
  f.a = (2.0 / 3.0) * (samples[0] - 0.5 * samples[1] - 0.5 * samples[2]);
  f.b = (2.0 / 3.0) * (h * samples[1] - h * samples[2]);
  return f;
}

double largest_cubic_root(double a, double b, double c) {
  const double P = b - a * a / 3.0;
  const double Q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
  const double disc = 0.25 * Q * Q + P * P * P / 27.0;
  double y = 0.0;
  if (disc > 0.0) {
    const double u = std::cbrt(-0.5 * Q - std::copysign(std::sqrt(disc), Q));
    y = (u != 0.0) ? u - P / (3.0 * u) : 0.0;
  } else if (P < 0.0) {
    const double r = std::sqrt(-P / 3.0);
    const double cos_arg = std::clamp(-0.5 * Q / (r * r * r), -1.0, 1.0);
    y = 2.0 * r * std::cos(std::acos(cos_arg) / 3.0);
  }
  double x = y - a / 3.0;
  for (int step = 0; step < 2; ++step) {
    const double value = ((x + a) * x + b) * x + c;
    const double slope = (3.0 * x + 2.0 * a) * x + b;
    if (slope == 0.0) break;
    x -= value / slope;
  }
  return x;
}

QuarticCandidates quartic_root_candidates(double a, double b, double c, double d) {
  // Depressed: x = y - a/4, y^4 + p y^2 + q y + r.
  const double a2 = a * a;
  const double p = b - 3.0 * a2 / 8.0;
  const double q = c - 0.5 * a * b + a2 * a / 8.0;
  const double r = d - 0.25 * a * c + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
  QuarticCandidates ys;
  // Resolvent: (y^2 + p/2 + m)^2 = (s y - q / (2 s))^2 with s = sqrt(2 m).
  const double m = std::max(0.0, largest_cubic_root(p, 0.25 * p * p - r, -0.125 * q * q));
  const double scale = 1.0 + std::abs(p) + std::sqrt(std::abs(r));
  if (m > 1e-13 * scale) {
    const double s = std::sqrt(2.0 * m);
    const double k = 0.5 * q / s;
    quadratic_candidates(-s, 0.5 * p + m + k, ys);
    quadratic_candidates(s, 0.5 * p + m - k, ys);
  } else {
    // Biquadratic y^4 + p y^2 + r (q vanishes with m).
    const double disc = p * p - 4.0 * r;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      for (double z : {0.5 * (-p + sq), 0.5 * (-p - sq)}) {
        const double y = std::sqrt(std::max(z, 0.0));
        ys.x.push_back(y);
        ys.x.push_back(-y);
        // A negative z gives y = +-i sqrt(-z): its real part is 0.
        ys.from_complex_pair[static_cast<std::size_t>(ys.x.count - 1)] = z < 0.0;
        ys.from_complex_pair[static_cast<std::size_t>(ys.x.count - 2)] = z < 0.0;
      }
    } else {
      // z = alpha +- i beta: Re sqrt(z) = +- sqrt((|z| + alpha) / 2).
      const double alpha = -0.5 * p;
      const double modulus = std::sqrt(std::max(r, 0.0));
      const double y = std::sqrt(std::max(0.0, 0.5 * (modulus + alpha)));
      ys.x.push_back(y);
      ys.x.push_back(-y);
      ys.from_complex_pair = {true, true, false, false};
    }
  }
  for (int n = 0; n < ys.x.count; ++n) ys.x[n] -= 0.25 * a;
  return ys;
}

TrigRoots trig_roots(const TrigPoly2& f, double zero_tolerance, double root_tolerance) {
  TrigRoots out;
  const double norm = f.norm();
  if (norm <= zero_tolerance || norm == 0.0) {
    out.identically_zero = true;
    return out;
  }
  // Put t = infinity (phi = pi) where |f| is largest among 8 probes: the quartic's leading
  // coefficient is then f(pi + shift), far from zero, and the roots stay at moderate t.
  double peak = 0.0;
  double peak_value = -1.0;
  for (int m = 0; m < 8; ++m) {
    const double phi = kPi * m / 4.0;
    const double value = std::abs(f(phi));
    if (value > peak_value) {
      peak_value = value;
      peak = phi;
    }
  }
  const double shift = peak - kPi;
  const double cs = std::cos(shift), ss = std::sin(shift);
  const double cs2 = std::cos(2.0 * shift), ss2 = std::sin(2.0 * shift);
  const double c0 = f.c0;
  const double c1 = f.c1 * cs + f.s1 * ss;
  const double s1 = f.s1 * cs - f.c1 * ss;
  const double c2 = f.c2 * cs2 + f.s2 * ss2;
  const double s2 = f.s2 * cs2 - f.c2 * ss2;
  // (1 + t^2)^2 g(psi), t = tan(psi / 2).
  const double e4 = c0 - c1 + c2;
  const double e3 = 2.0 * s1 - 4.0 * s2;
  const double e2 = 2.0 * c0 - 6.0 * c2;
  const double e1 = 2.0 * s1 + 4.0 * s2;
  const double e0 = c0 + c1 + c2;
  const QuarticCandidates ts = quartic_root_candidates(e3 / e4, e2 / e4, e1 / e4, e0 / e4);
  const double tolerance = root_tolerance > 0.0 ? root_tolerance : 1e-13 * norm;
  FixedList<double, 4> candidates;
  for (int m = 0; m < ts.x.count; ++m) {
    candidates.push_back(polish(f, shift + 2.0 * std::atan(ts.x[m]), tolerance,
                                ts.from_complex_pair[static_cast<std::size_t>(m)]));
  }
  out.roots = collect(f, candidates, tolerance);
  return out;
}

TrigRoots trig_roots(const TrigPoly1& f, double zero_tolerance, double root_tolerance) {
  TrigRoots out;
  const double norm = f.norm();
  if (norm <= zero_tolerance || norm == 0.0) {
    out.identically_zero = true;
    return out;
  }
  const double amplitude = std::hypot(f.a, f.b);
  const double tolerance = root_tolerance > 0.0 ? root_tolerance : 1e-13 * norm;
  if (amplitude == 0.0) return out;
  const double x = -f.c / amplitude;
  // Beyond 1 by round-off only: a tangency, kept as a candidate for the check below.
  if (std::abs(x) > 1.0 + 1e-10) return out;
  const double theta = std::atan2(f.b, f.a);
  const double spread = std::acos(std::clamp(x, -1.0, 1.0));
  FixedList<double, 2> candidates;
  candidates.push_back(polish(f, theta + spread, tolerance));
  candidates.push_back(polish(f, theta - spread, tolerance));
  out.roots = collect(f, candidates, tolerance);
  return out;
}

}  // namespace rrsim::analytic
