#pragma once
/// @file
/// The inverse kinematics' last resort (ik_solver.cpp): a configuration on the goal pose that the
/// validity test refuses is moved, in small least motions that keep the pose, until it passes.
/// Private to the kinematics layer.

#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <optional>

namespace rrsim::detail {

/// From q (radians), which reaches the goal pose or nearly, a valid goal solution, or none; `pose`
/// holds the scene's goal rows alone (make_equations() without passages or contacts). The analytic
/// sub-solvers put a threaded link on its opening's centre or axis; on a robot with no joint to
/// spare that can leave the link short of its wall or another link in an obstacle, although the
/// opening's play allows a solution (generated seed 5987: a thin gap threaded by L4 and a thin hole
/// by L7, nine of the ten joints in the analytic blocks). Each step is the least joint motion whose
/// linearisation keeps the goal pose (the pose rows' null space, plus a least-norm correction of
/// what is left of it) and meets rows that bring every link piece and link pair near contact to
/// `margin + gap`, and each passage's link across its wall's mid-plane (its proximal end on the
/// base's side); no robot point moves more than 1 cm a step. A step is kept where it lowers the
/// largest fault, else halved; at most `max_steps`. The result passes the whole validity test.
struct GoalRepair {
  Eigen::VectorXd q;
  int iterations = 0;  ///< the repair's steps, then the Newton iterations of its polish on the pose
};
std::optional<GoalRepair> repair_on_goal(const Scene& scene, const ConstraintEquations& pose, const Eigen::VectorXd& q,
                                         int max_steps = 60);

}  // namespace rrsim::detail
