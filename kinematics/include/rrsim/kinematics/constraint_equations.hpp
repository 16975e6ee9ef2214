#pragma once
/// @file
/// The equations that inverse kinematics drives to zero, stacked: the goal pose and one
/// block per declared passage, with their analytic Jacobians. Frames: world W; p_M is
/// joint J_M (the proximal end of link L_M), d_M the unit direction of L_M; a wall has
/// normal n, in-plane axes u, v, and the opening's centre o = c + u0 u + v0 v.
///
/// - position (3 rows, m):        p_T - p_goal
/// - orientation (3 rows, rad):   log(R_T R_goal^T) as a rotation vector in W
/// - thick hole (4 rows):         u.(p_M - o), v.(p_M - o)  [m];  u.d_M, v.d_M  [rad]
///                                J_M on the hole's axis and L_M along it
/// - thin hole (2 rows, m):       u.(x - o), v.(x - o), x = p_M + lambda d_M the crossing
///                                of L_M's line with the mid-plane, lambda = n.(o - p_M) / n.d_M
/// - thick gap (2 rows):          u.(p_M - o) [m];  u.d_M [rad]
///                                J_M on the gap's centre plane and L_M parallel to it
/// - thin gap (1 row, m):         u.(x - o), the crossing on the gap's centre line
///
/// - contact (1 row, m):          min(0, sd(L, solid) - D) with sd the signed segment distance
///                                (clearance.hpp) and D = link radius + gap, or dist(L, L') - D
///                                for two links (one-sided: zero once clear); the paper's contact limit (II.B.1-2), added only
///                                for what a candidate touched. Its Jacobian row is the solid's
///                                distance gradient at the closest point dotted with that point's velocity.
///
/// Which side of the wall J_M and J_(M+1) lie on is not an equation: the validity test decides.

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <vector>

namespace rrsim {

/// How a passage is modeled, from the opening's type and the wall's thin / thick model.
enum class PassageModel { thin_hole, thick_hole, thin_gap, thick_gap };

/// One passage's equations: link `link` through the opening of `wall` centred at `center`.
struct PassageEquations {
  PassageModel model = PassageModel::thick_hole;
  int link = 0;
  std::size_t obstacle = 0;
  const Wall* wall = nullptr;
  std::size_t opening = 0;     ///< index into wall->openings
  bool point_rows = true;      ///< thick passages: false when the goal already fixes J_M's line (see .cpp)
  Vec3 center = Vec3::Zero();  ///< the opening's centre o on the mid-plane (gap: on its centre line)
  int rows() const;
};

/// A contact limit (the paper's II.B.1-2, for any solid): link `link` kept at signed distance
/// `distance` from an obstacle solid, or its axis at `distance` from link `other_link`'s axis.
struct ContactEquations {
  int link = 0;
  const Obstacle* obstacle = nullptr;  ///< null for a contact with another link
  std::size_t obstacle_index = 0;      ///< index into Scene::obstacles when `obstacle` is set
  int other_link = -1;                 ///< the other link of a self contact
  double distance = 0.0;               ///< metres: link radius (twice for a self contact) plus a gap
};

/// All equations of a problem. Build with make_equations(); rows() is their total count.
struct ConstraintEquations {
  bool position = false;
  bool orientation = false;
  Vec3 goal_position = Vec3::Zero();
  Eigen::Matrix3d goal_rotation = Eigen::Matrix3d::Identity();
  std::vector<PassageEquations> passages;
  std::vector<ContactEquations> contacts;

  int rows() const;
  /// First row of contact k in the stacked vector.
  int contact_row(std::size_t k) const;
  /// First row of passage k in the stacked vector.
  int passage_row(std::size_t k) const;
};

/// Rows for the scene's goal and passages, each passage through its wall's first opening
/// (choose another with select_opening()). `scene` must outlive the result.
ConstraintEquations make_equations(const Scene& scene);

/// Adds the contact limit of `link` with obstacle `obstacle` at clearance `gap` beyond touching.
/// Returns false (and adds nothing) when that contact is present already.
bool add_contact(ConstraintEquations& equations, const Scene& scene, std::size_t obstacle, int link, double gap);

/// Adds the contact limit between links `link` and `other_link` at clearance `gap`.
bool add_self_contact(ConstraintEquations& equations, const Scene& scene, int link, int other_link, double gap);

/// Points a passage at opening `index` of its wall, updating its model and centre.
void select_opening(PassageEquations& passage, std::size_t index, double link_radius);

/// Stacked residual r (size rows()) at the configuration in `ws` (filled by forward_kinematics).
void evaluate_residual(const ConstraintEquations& equations, const KinematicsWorkspace& ws,
                       Eigen::Ref<Eigen::VectorXd> r);

/// Stacked Jacobian dr/dq (rows() x n) at the configuration in `ws`.
void evaluate_jacobian(const ConstraintEquations& equations, const Chain& chain, const KinematicsWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J);

/// Secondary rows, one per passage, for the null space of the primary ones (task priority):
///   c_k = n.(m_M - o) - clamp(n.(m_M - o), -h, h),  m_M the midpoint of L_M,
///   h = l_M / 2 - radius (a dead zone: zero while the link crosses the mid-plane with room).
/// Driven to zero by the redundant joints, it keeps J_M before the wall and J_(M+1) after it,
/// where the passage equations alone would let the link slide along the opening's axis.
void evaluate_centering(const ConstraintEquations& equations, const Chain& chain, const KinematicsWorkspace& ws,
                        Eigen::Ref<Eigen::VectorXd> c, Eigen::Ref<Eigen::MatrixXd> J);

/// Rotation vector (axis times angle) of R, accurate near 0 and pi.
Vec3 rotation_log(const Eigen::Matrix3d& R);

}  // namespace rrsim
