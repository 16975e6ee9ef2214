#pragma once
/// @file
/// The paper's obstacle constraints (section II.B), each solved in closed form for its
/// joints with all others fixed, each returning all its branches as increments.
///
/// Notation: a joint line (o, a) at the current configuration; a link line through x with
/// unit direction d, both distal to the joint, moved by delta as joint_geometry.hpp states.
/// Every residual below is a trigonometric polynomial of degree <= 2 in the free angle;
/// every returned branch satisfies its residual to kBranchTolerance relative to the scale
/// given with each function (metres or square metres, as the residual).

#include "rrsim/geometry/obstacles.hpp"
#include "rrsim/kinematics/analytic/joint_geometry.hpp"

namespace rrsim::analytic {

/// A gap's slot: a point on its centre line (in the wall's mid-plane), the wall's unit
/// normal n (pointing from the side the robot comes from) and the unit in-plane axis u
/// across the slot; the centre line runs along v = n x u and the gap's centre plane
/// has normal u.
struct GapSlot {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
  Vec3 across = Vec3::UnitY();
};

/// A hole's axis: its centre on the wall's mid-plane and the unit direction from the
/// near side of the wall to the far side (the wall's normal).
struct HoleAxis {
  Vec3 center = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
};

/// The slot of a gap opening: point = c + u0 u (u0 = opening.at.x()).
GapSlot gap_slot(const Wall& wall, const Opening& opening);
/// The axis of a hole opening: centre c + at.x u + at.y v, direction the wall's normal.
HoleAxis hole_axis(const Wall& wall, const Opening& opening);

/// Ball / point (II.B.1) residual: dist^2(line, b) - D^2 = |x - b|^2 - ((x - b) . d)^2 - D^2
/// after rotating `joint` by delta; square metres.
double ball_residual(const JointLine& joint, const LinkLine& link, const Vec3& center, double distance, double delta);

/// Ball / point (II.B.1): increments of `joint` that put the link's axis line at
/// `distance` (= link radius + ball radius) from `center`; up to 4 branches (either side of
/// the link, either rotation). Scale (|x - o| + |o - b|)^2 + D^2.
AngleBranches ball_contact(const JointLine& joint, const LinkLine& link, const Vec3& center, double distance);

/// Pillar / line (II.B.2) residual: dist^2(link line, pillar line) - D^2, with
/// dist = |(x - s) . (d x e)| / |d x e|, or |(x - s) x e| when d is parallel to e.
double pillar_residual(const JointLine& joint, const LinkLine& link, const Vec3& line_point,
                       const Vec3& line_direction, double distance, double delta);

/// Pillar / line (II.B.2): increments of `joint` that put the link's axis line at
/// `distance` from the line (s, e) (unit e); the roots of
/// ((x - s) . (d x e))^2 - D^2 |d x e|^2, each checked with pillar_residual(); up to 4.
AngleBranches pillar_contact(const JointLine& joint, const LinkLine& link, const Vec3& line_point,
                             const Vec3& line_direction, double distance);

/// Thin-wall gap (II.B.3) residual: (u . (x - c0))(n . d) - (n . (x - c0))(u . d)
/// = (x - c0) . (d x v) with v = n x u, zero when the link's line meets the slot's centre
/// line (crosses the mid-plane at u-coordinate u0); metres. It is of degree 1 in delta:
/// (x - c0) . (d x v) = (o - c0) . (R d x v) + v . R((x - o) x d), each term linear in R.
double thin_gap_residual(const JointLine& joint, const LinkLine& link, const GapSlot& slot, double delta);

/// Thin-wall gap (II.B.3): all increments of `joint` that make the link's line cross the
/// wall's mid-plane on the slot's centre line; 2 branches (the paper's two; whether the
/// crossing lies on the link segment itself says crossing_on_link()).
AngleBranches thin_gap(const JointLine& joint, const LinkLine& link, const GapSlot& slot);

/// Whether the link segment (point .. end) meets the plane through `plane_point` with
/// normal `normal`: its ends are on opposite sides or on the plane.
bool crossing_on_link(const LinkLine& link, const Vec3& plane_point, const Vec3& normal);

/// Thick-wall gap (II.B.4): pairs (delta_k, delta_M) such that J_M (the link's start, on
/// joint_m's line) lies on the gap's centre plane u . (y - c0) = 0 by joint_k (degree 1, 2
/// branches), then the link is parallel to that plane, u . d = 0, by joint_m (degree 1, 2
/// branches); kept when n . (J_M - c0) < 0 < n . (J_(M+1) - c0). Joint_k is proximal to J_M.
FixedList<AnglePair, 4> thick_gap(const JointLine& joint_k, const JointLine& joint_m, const LinkLine& link,
                                  const GapSlot& slot);

/// Thin-wall hole (II.B.5): pairs (delta_k, delta_M). Step 1 by joint_k: the plane swept by
/// the link about J_M's axis contains the hole centre h, a_M . (h - o_M) = 0 (degree 1, 2
/// branches); step 2 by joint_m: the link points at h, delta_M = atan2 (subproblem 1).
/// Kept when the link's line passes through h (to kBranchTolerance relative to
/// |x - o_k| + |h - o_k|) and the segment crosses the wall: n . (J_M - h) <= 0 < n . (J_(M+1) - h).
/// Needs the link perpendicular to J_M's axis (a P or P' joint), else no branch.
FixedList<AnglePair, 2> thin_hole(const JointLine& joint_k, const JointLine& joint_m, const LinkLine& link,
                                  const HoleAxis& hole);

/// Thick-wall hole (II.B.6), part (a): pairs (delta_i, delta_j) that put `point` (distal to
/// both joints, joint_j distal to joint_i) on the hole's axis line (h, e). The axis line
/// swept about joint i is the surface of revolution (r = y - o_i, z = a_i . r,
/// rho^2 = |r|^2 - z^2; w0 = h - o_i, z0 = a_i . w0, rho0^2 = |w0|^2 - z0^2,
/// ez = a_i . e, g = w0 . e - z0 ez)
///   F(y) = ez^2 (rho^2 - rho0^2) - 2 ez (z - z0) g - (z - z0)^2 (1 - ez^2) = 0,
/// a quadric, so F(point moved by joint j) is degree 2 in delta_j: up to 4 roots (double
/// roots when e is perpendicular to a_i). Each gives delta_i by atan2 onto the crossing(s)
/// of the point's circle about axis i with the line (up to 2 when the line lies in the
/// circle's plane). Up to 8 pairs; scale |point - o_i| + |h - o_i| + |o_j - o_i|.
FixedList<AnglePair, 8> hole_point_on_axis(const JointLine& joint_i, const JointLine& joint_j, const Vec3& point,
                                           const HoleAxis& hole);

/// Thick-wall hole (II.B.6), part (b): pairs (delta_k, delta_M) that turn the link's
/// direction d onto the hole's direction e (Paden-Kahan subproblem 2):
/// a_k . Rot(a_M, delta_M) d = a_k . e (degree 1, 2 branches), then delta_k by atan2.
FixedList<AnglePair, 2> hole_link_along_axis(const JointLine& joint_k, const JointLine& joint_m, const Vec3& direction,
                                             const HoleAxis& hole);

/// The four joints of a thick-wall hole, 0-based indices into q: i < j < k < m; the
/// threading link is L_(m+1), which starts at joint m.
struct ThickHoleJoints {
  int i = 0;
  int j = 1;
  int k = 2;
  int m = 3;
};

/// Outcome of align_thick_hole().
struct ThickHoleAlignment {
  bool converged = false;
  int iterations = 0;
  double point_error = 0.0;      ///< distance of J_M from the hole axis, metres
  double direction_error = 0.0;  ///< |d - e|, the link's direction against the axis
};

/// The paper's alternation for a thick-wall hole: repeat part (a) by joints i, j, then part
/// (b) by joints k, m (each time the branch with the smallest increments), with FK of
/// `chain` into `ws` after each, until J_M is on the axis and the link along it to
/// `tolerance` (metres, and radians for the direction), or no branch exists. Updates q.
ThickHoleAlignment align_thick_hole(const Chain& chain, KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                                    const ThickHoleJoints& joints, const HoleAxis& hole, int max_iterations = 200,
                                    double tolerance = 1e-12);

}  // namespace rrsim::analytic
