#pragma once
/// @file
/// The pose syntheses of section III: a point placed by three joints, and the tool's
/// rotation by a three-joint wrist, each returning all branches as increments.
///
/// Position by three joints i < j < k (world lines at the current configuration; each
/// later joint is distal to the earlier ones), point x distal to all three, target p:
/// y = T_j(delta_j) T_k(delta_k) x must satisfy the two invariants of joint i,
///   |y - o_i|^2 = |p - o_i|^2  and  a_i . (y - o_i) = a_i . (p - o_i),
/// with o_i, o_j the feet of the common perpendicular of axes i and j (b = o_j - o_i).
/// In the plane normal to a_j (2-D coordinates), with w = z - o_j, z = T_k(delta_k) x:
///   2 b . R(delta_j) w + C1 = 0,  C1 = |b|^2 + |w|^2 + 2 (b . a_j)(a_j . w) - |p - o_i|^2,
///   a_i . R(delta_j) w + C2 = 0,  C2 = a_i . b + (a_i . a_j)(a_j . w) - a_i . (p - o_i),
/// i.e. V R(delta_j) w = -C with the fixed 2 x 2 matrix V = [2 b^T; a_i^T]. Since
/// |R(delta_j) w| = |w|, eliminating delta_j leaves
///   F(delta_k) = |adj(V) C|^2 - det(V)^2 |w|^2 = 0,
/// a trigonometric polynomial of degree 2 in delta_k (C and w are of degree 1): up to 4
/// roots, a quartic. Then delta_j from the two linear equations (or, when V is singular —
/// axes i and j parallel or intersecting, where F degenerates to a square — from the
/// better single equation, 2 roots), delta_i by atan2 (subproblem 1), each solution
/// Newton-polished on the full 3-D residual and kept when |T_i T_j T_k x - p| <= 1e-12 L,
/// L = |x - o_i| + |p - o_i| + |o_j - o_i| + |o_k - o_i|.
///
/// Wrist: Rot(w1, d1) Rot(w2, d2) Rot(w3, d3) R_current = R_goal with the joints' world axes
/// w1, w2, w3 at the current configuration (axes meeting in a point, e.g. R P R).
/// With M = R_goal R_current^T and t = M w3: w1 . Rot(w2, d2) w3 = w1 . t (subproblem 2,
/// degree 1, 2 branches), d1 turns Rot(w2, d2) w3 onto t about w1, d3 the rest
/// (subproblem 1 each). At the singularity (Rot(w2, d2) w3 parallel to w1) d1 = 0 is kept
/// and d3 takes the whole rotation about the common axis.

#include "rrsim/kinematics/analytic/joint_geometry.hpp"

namespace rrsim::analytic {

/// One branch of the three-joint position synthesis.
struct PositionSolution {
  std::array<double, 3> delta{};  ///< increments of joints i, j, k
  double sigma_min = 0.0;         ///< smallest singular value of the 3 x 3 position Jacobian, m/rad
  double condition = 0.0;         ///< sigma_min / sigma_max, in [0, 1]
};

/// All branches of the three-joint position synthesis (up to 4 generically, 8 in degenerate cases).
using PositionBranches = FixedList<PositionSolution, 8>;

/// x moved by joint k, then j, then i (the chain's order): T_i(d_i) T_j(d_j) T_k(d_k) x.
Vec3 move_by_three(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& x,
                   const std::array<double, 3>& delta);

/// All increments (d_i, d_j, d_k) that bring `point` onto `target`; see the file comment.
/// Degenerate inputs (coincident axes, a point on an axis) give the valid branches or none.
PositionBranches position_three_joints(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& point,
                                       const Vec3& target);

/// The same for joints `joints` (0-based, ascending) of a workspace filled by FK.
PositionBranches position_three_joints(const KinematicsWorkspace& ws, const std::array<int, 3>& joints,
                                       const Vec3& point, const Vec3& target);

/// One branch of the wrist synthesis.
struct WristSolution {
  std::array<double, 3> delta{};  ///< increments of the three wrist joints
  bool singular = false;          ///< first and third axes aligned: d1 kept at 0
};

/// Both branches (one at the singularity) of Rot(w1, d1) Rot(w2, d2) Rot(w3, d3) R_current = R_goal;
/// each kept when the rotation angle between the two sides is <= 1e-12 rad.
FixedList<WristSolution, 2> wrist_orientation(const Vec3& w1, const Vec3& w2, const Vec3& w3, const Mat3& R_current,
                                              const Mat3& R_goal);

/// The same for the wrist joints first, first + 1, first + 2 of a workspace filled by FK,
/// turning the tool frame onto R_goal (R_WT).
FixedList<WristSolution, 2> wrist_orientation(const KinematicsWorkspace& ws, int first, const Mat3& R_goal);

}  // namespace rrsim::analytic
