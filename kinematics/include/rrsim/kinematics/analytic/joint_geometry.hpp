#pragma once
/// @file
/// World geometry of joints and links at the current configuration, and the one mechanism
/// every analytic sub-solver shares.
///
/// A joint is a world line (origin o = p_W of the joint, unit axis a). Rotating it by an
/// increment delta moves every distal point x to o + Rot(a, delta)(x - o) and every distal
/// direction d to Rot(a, delta) d, with Rodrigues' formula
///   Rot(a, delta) d = d cos(delta) + (a x d) sin(delta) + a (a . d)(1 - cos(delta)).
/// A constraint with one joint free is then a trigonometric polynomial in delta: it is
/// sampled at fixed angles, fitted exactly, its roots found in closed form
/// (trig_roots.hpp), and every candidate is substituted back into the geometric residual
/// and kept when |residual| <= kBranchTolerance * scale (one check, accept_branch()).
/// Sub-solvers return angle increments to add to the joints' q.

#include "rrsim/kinematics/analytic/trig_roots.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace rrsim::analytic {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Relative tolerance of the substitution check of every branch.
inline constexpr double kBranchTolerance = 1e-12;

/// A joint's world line: origin p_W of the joint and unit world axis.
struct JointLine {
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
};

/// A link's axis: start point p_W (its proximal joint), unit direction, length in metres.
struct LinkLine {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  double length = 0.0;

  /// The distal end, point + length direction.
  Vec3 end() const { return point + length * direction; }
};

/// Up to 4 angle increments of one joint.
using AngleBranches = FixedList<double, 4>;

/// Increments of two joints, in the order the sub-solver names them.
struct AnglePair {
  double first = 0.0;
  double second = 0.0;
};

/// Rot(a, delta) d for a unit axis a.
Vec3 rotate_direction(const Vec3& axis, double delta, const Vec3& d);
/// The point x after rotating `joint` by delta.
Vec3 rotate_point(const JointLine& joint, double delta, const Vec3& x);
/// A distal joint line after rotating `joint` by delta.
JointLine rotate_line(const JointLine& joint, double delta, const JointLine& line);
/// A distal link line after rotating `joint` by delta.
LinkLine rotate_link(const JointLine& joint, double delta, const LinkLine& link);
/// Rot(a, delta) as a matrix.
Mat3 rotation_matrix(const Vec3& axis, double delta);

/// Paden-Kahan subproblem 1: the angle delta in (-pi, pi] that turns the projection of u
/// onto the plane normal to the unit axis a onto that of v,
/// atan2(a . (u_perp x v_perp), u_perp . v_perp); 0 when either projection vanishes.
double rotation_onto(const Vec3& axis, const Vec3& u, const Vec3& v);

/// Joint `joint` (0-based: q[joint], the paper's J_(joint+1)) of a workspace filled by FK.
JointLine joint_line(const KinematicsWorkspace& ws, int joint);
/// Link `link` (0..n; L_M runs from J_M = points[M] to points[M + 1]) of a workspace filled by FK.
LinkLine link_line(const Chain& chain, const KinematicsWorkspace& ws, int link);

/// The one validity check of every candidate: |residual| <= kBranchTolerance * scale.
inline bool accept_branch(double residual, double scale) {
  return std::abs(residual) <= kBranchTolerance * scale;
}

/// All increments delta of one joint with residual(delta) = 0, for a residual that is a
/// trigonometric polynomial of degree `Degree` (1 or 2) in delta, of magnitude `scale`.
/// An identically vanishing residual gives the single branch delta = 0.
template <int Degree, class Residual>
AngleBranches solve_one_joint(const Residual& residual, double scale) {
  static_assert(Degree == 1 || Degree == 2);
  using Poly = std::conditional_t<Degree == 2, TrigPoly2, TrigPoly1>;
  Poly poly;
  if constexpr (Degree == 2) {
    std::array<double, 5> samples{};
    const auto angles = trig_sample_angles2();
    for (std::size_t m = 0; m < 5; ++m) samples[m] = residual(angles[m]);
    poly = fit_trig_poly2(samples);
  } else {
    std::array<double, 3> samples{};
    const auto angles = trig_sample_angles1();
    for (std::size_t m = 0; m < 3; ++m) samples[m] = residual(angles[m]);
    poly = fit_trig_poly1(samples);
  }
  const TrigRoots roots = trig_roots(poly, 1e-14 * scale, kBranchTolerance * scale);
  AngleBranches out;
  if (roots.identically_zero) {
    if (accept_branch(residual(0.0), scale)) out.push_back(0.0);
    return out;
  }
  for (double delta : roots.roots) {
    // The fit carries round-off of the residual's largest terms; two Newton steps on the
    // residual itself (slope from the fit) remove it where the slope is small.
    double best = delta;
    double best_value = residual(delta);
    for (int step = 0; step < 2 && best_value != 0.0; ++step) {
      const double slope = poly.derivative(best);
      if (slope == 0.0) break;
      const double next = wrap_angle(best - best_value / slope);
      const double value = residual(next);
      if (std::abs(value) >= std::abs(best_value)) break;
      best = next;
      best_value = value;
    }
    if (accept_branch(best_value, scale)) out.push_back(best);
  }
  return out;
}

}  // namespace rrsim::analytic
