#pragma once
/// @file
/// Which joints synthesise which constraint (the paper's Phi_1 .. Phi_4), chosen by the
/// joints' world axes at the current configuration rather than by joint type:
/// - orientation: the last three joints (a wrist; their axes usually meet in a point);
/// - each contact limit with a ball or pillar: the nearest free joint before its link;
/// - each passage, base to tip: the joint at the passage link's start (J_M) and the nearest
///   free joints before it that move the link the way its equations need;
/// - position: three free joints whose 3 x 3 Jacobian of the positioned point (the wrist
///   centre, or the tool tip for a position-only goal) is best conditioned.
/// Joints in no block are the redundant ones: the Newton finish uses them too.

#include "rrsim/kinematics/constraint_equations.hpp"

#include <array>
#include <string>
#include <vector>

namespace rrsim {

/// The kind of one analytic synthesis.
enum class BlockKind { thick_hole, thin_hole, thick_gap, thin_gap, contact, position, orientation };

/// Lower-case name of a block kind.
const char* to_string(BlockKind kind);

/// One analytic synthesis and its joints (0-based), in the order its sub-solver names them:
/// thick hole (i, j, k, m); thin hole and thick gap (k, m); thin gap and contact (k); position (i, j, k);
/// orientation (the three wrist joints).
struct SynthesisBlock {
  BlockKind kind = BlockKind::position;
  std::array<int, 4> joints{};
  int joint_count = 0;
  int passage = -1;  ///< index into ConstraintEquations::passages, -1 for other blocks
  int contact = -1;  ///< index into ConstraintEquations::contacts, -1 for other blocks
};

/// The blocks in sweep order and the positioned point.
struct SweepPlan {
  std::vector<SynthesisBlock> blocks;
  std::vector<int> free_joints;  ///< joints in no block: the redundant ones
  int positioned_point = 0;  ///< index into KinematicsWorkspace::points (or n + 1 for the tip)
  Vec3 offset_T = Vec3::Zero();  ///< tip minus positioned point, in the tool frame (constant for a wrist centre)
  bool wrist_centre = false;     ///< the wrist's axes meet at the positioned point
  std::string failure;           ///< why no plan could be made, empty when fine
};

/// Makes the plan at the configuration in `ws` (FK done). Throws nothing; `failure` says
/// what is missing (e.g. too few free joints before a passage). `position_choice` 0 takes the
/// most distal independent triple for the position; k > 0 the k-th best conditioned triple of
/// free joints (the paper's Fig. 10: change the combination when the sweeps do not converge).
SweepPlan plan_sweep(const Chain& chain, const ConstraintEquations& equations, const KinematicsWorkspace& ws,
                     int position_choice = 0);

/// The target of the positioned point for the goal: p_goal - R_goal offset_T.
Vec3 positioned_target(const SweepPlan& plan, const ConstraintEquations& equations);

/// A readable description, e.g. "thick_hole wall1 (J2, J3, J5, J6); position (J1, J8, J11); orientation (J12, J13, J14)".
std::string describe(const SweepPlan& plan, const ConstraintEquations& equations, const Scene& scene);

}  // namespace rrsim
