#pragma once
/// @file
/// Roots of trigonometric polynomials of degree <= 2 in one angle, in closed form.
///
/// Every analytic sub-solver reduces its constraint, with all joints but one fixed, to
///   f(phi) = c0 + c1 cos(phi) + s1 sin(phi) + c2 cos(2 phi) + s2 sin(2 phi)
/// (degree 2) or f(phi) = a cos(phi) + b sin(phi) + c (degree 1). The coefficients are
/// fitted exactly from samples at the fixed angles 2 pi m / 5 (m = 0..4; 3 samples at
/// 2 pi m / 3 for degree 1): on equally spaced samples the 5 x 5 system is the discrete
/// Fourier transform, whose inverse is fixed.
///
/// Roots, degree 2: the angle is shifted so that phi = pi falls where |f| is largest,
/// then t = tan(phi / 2) turns (1 + t^2)^2 f into a quartic with a leading coefficient
/// f(pi) far from zero (so no root escapes to t = infinity), solved by Ferrari's method with
/// the largest root of the resolvent cubic. Each candidate, including the real part of
/// each complex pair (a double root split by round-off), is polished by Newton steps on f,
/// falling back to Newton on f' (the critical point of a tangency); candidates with
/// |f| <= tolerance are kept, deduplicated. Degree 1: atan2 and acos, 0 to 2 roots.

#include <array>

namespace rrsim::analytic {

/// A fixed-capacity list (no allocation): `count` valid entries of `items`.
template <class T, int N>
struct FixedList {
  std::array<T, N> items{};
  int count = 0;

  /// Appends `value`; silently full at N (callers size N to the mathematical maximum).
  void push_back(const T& value) {
    if (count < N) items[static_cast<std::size_t>(count++)] = value;
  }
  const T& operator[](int index) const { return items[static_cast<std::size_t>(index)]; }
  T& operator[](int index) { return items[static_cast<std::size_t>(index)]; }
  const T* begin() const { return items.data(); }
  const T* end() const { return items.data() + count; }
  int size() const { return count; }
  bool empty() const { return count == 0; }
  static constexpr int capacity() { return N; }
};

/// f(phi) = c0 + c1 cos phi + s1 sin phi + c2 cos 2phi + s2 sin 2phi.
struct TrigPoly2 {
  double c0 = 0.0, c1 = 0.0, s1 = 0.0, c2 = 0.0, s2 = 0.0;

  double operator()(double phi) const;
  /// df/dphi.
  double derivative(double phi) const;
  /// d2f/dphi2.
  double second_derivative(double phi) const;
  /// Sum of |coefficients|, an upper bound of |f|.
  double norm() const;
};

/// f(phi) = a cos phi + b sin phi + c.
struct TrigPoly1 {
  double a = 0.0, b = 0.0, c = 0.0;

  double operator()(double phi) const;
  double derivative(double phi) const;
  double norm() const;
};

/// The angles at which a degree-2 polynomial is sampled for fit_trig_poly2(): 2 pi m / 5.
std::array<double, 5> trig_sample_angles2();
/// The angles at which a degree-1 polynomial is sampled for fit_trig_poly1(): 2 pi m / 3.
std::array<double, 3> trig_sample_angles1();

/// Exact coefficients from samples f(2 pi m / 5), m = 0..4.
TrigPoly2 fit_trig_poly2(const std::array<double, 5>& samples);
/// Exact coefficients from samples f(2 pi m / 3), m = 0..2.
TrigPoly1 fit_trig_poly1(const std::array<double, 3>& samples);

/// Real roots in (-pi, pi], ascending; `identically_zero` when every coefficient is
/// within the zero tolerance (then every angle is a root and `roots` is empty).
struct TrigRoots {
  FixedList<double, 4> roots;
  bool identically_zero = false;
};

/// All real roots of a degree-2 polynomial. A polished candidate is a root when
/// |f| <= root_tolerance (absolute; 0 means 1e-13 f.norm()); f is identically zero when
/// f.norm() <= zero_tolerance.
TrigRoots trig_roots(const TrigPoly2& f, double zero_tolerance = 0.0, double root_tolerance = 0.0);

/// All real roots of a degree-1 polynomial: phi = atan2(b, a) +- acos(-c / hypot(a, b));
/// a tangency (|c| = hypot(a, b) within round-off) gives one root.
TrigRoots trig_roots(const TrigPoly1& f, double zero_tolerance = 0.0, double root_tolerance = 0.0);

/// Candidate roots of a quartic: real roots, and the real part of each complex pair
/// (flagged: a double root split by round-off, to be polished as a critical point).
struct QuarticCandidates {
  FixedList<double, 4> x;
  std::array<bool, 4> from_complex_pair{};
};

/// Real roots of the monic quartic x^4 + a x^3 + b x^2 + c x + d by Ferrari's method,
/// plus the real part of each complex-conjugate pair; unpolished.
QuarticCandidates quartic_root_candidates(double a, double b, double c, double d);

/// Largest real root of the monic cubic x^3 + a x^2 + b x + c (Cardano / trigonometric form,
/// Newton-polished).
double largest_cubic_root(double a, double b, double c);

/// An angle wrapped into (-pi, pi].
double wrap_angle(double phi);

}  // namespace rrsim::analytic
