#pragma once
/// @file
/// The initial value of the semi-analytic solver (the paper's point 2): a backbone curve
/// from the first joint through each declared opening along its axis to the wrist centre,
/// and the chain laid along it joint by joint, as hyper-redundant arms are fitted to a
/// curve (follow the leader). Every joint angle is chosen in closed form.
///
/// The curve is a chain of pieces between key joints: J1, then J_M and J_(M+1) of each
/// passage link L_M placed on the opening's axis, centred on the mid-plane (the link spans
/// the wall), and finally the wrist centre's target. Each piece from A to B is a cubic
/// Bezier leaving A along the chain's direction and arriving along the opening's axis,
/// bulged sideways by beta sin(pi s) b until its length equals the links it must hold.

#include "rrsim/kinematics/constraint_equations.hpp"

#include <vector>

namespace rrsim {

/// A polyline with cumulative arc length, sampled densely from the pieces.
struct BackboneCurve {
  std::vector<Vec3> points;
  std::vector<double> arc;  ///< arc length at each point, arc[0] = 0
  /// Planned arc length of each joint point (index into KinematicsWorkspace::points) up to the
  /// last key: keys sit at their piece ends, joints between spread by their link lengths.
  std::vector<double> planned_arc;

  double length() const { return arc.empty() ? 0.0 : arc.back(); }
  /// The point at arc length s (clamped to the curve).
  Vec3 at(double s) const;
};

/// What the chain must pass through, and which joint index (into ws.points) sits where.
struct BackboneKey {
  int point_index = 0;               ///< index into KinematicsWorkspace::points
  Vec3 position = Vec3::Zero();
  Vec3 tangent = Vec3::Zero();       ///< unit, or zero when free
};

/// The key points of a problem: J1, each passage's link ends, and the target of
/// `end_point_index` (the wrist centre, or the tool tip for a position-only goal).
/// `ws` holds FK at any configuration (J1 and the base do not move).
std::vector<BackboneKey> backbone_keys(const Chain& chain, const ConstraintEquations& equations,
                                       const KinematicsWorkspace& ws, int end_point_index, const Vec3& end_target);

/// The curve through the keys, each piece as long as the links between its two keys; each
/// piece's bulge is turned about its chord by `bulge_turn` quarter turns (0: the natural way).
BackboneCurve make_backbone(const Chain& chain, const std::vector<BackboneKey>& keys, int bulge_turn = 0);

/// Lays joints 0 .. last_joint (0-based) along `curve` from `q` (joints beyond are kept):
/// each joint turns its link towards the planned curve point of the next joint (so that a
/// lag does not accumulate); a joint that turns about its own link (R) instead aims the
/// next joint's plane of motion at the point after.
/// Joint limits are respected. Returns the largest distance of a laid joint from the curve.
double lay_along_backbone(const Chain& chain, const BackboneCurve& curve, int last_joint, Eigen::Ref<Eigen::VectorXd> q,
                          KinematicsWorkspace& ws);

}  // namespace rrsim
