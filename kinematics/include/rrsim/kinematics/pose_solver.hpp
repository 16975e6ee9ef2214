#pragma once
/// @file
/// The lean pose-only solver, for scenes without obstacles, meshes or passages: damped least
/// squares on the goal's 6 pose rows (3 for a position-only goal) with fixed-size algebra,
///   dq = J^T (J J^T + lambda^2 I)^(-1) e,   lambda^2 = damping |e|^2 + bias,
/// e = [p_goal - p; w log(R_goal R^T)] with the orientation weight w = position tolerance /
/// orientation tolerance (metres per radian), J the tool Jacobian with its angular rows times w.
/// The damping vanishes near the solution (quadratic convergence), the step is scaled so that no
/// joint moves more than max_step, and every iterate is clamped into the joint limits. All
/// buffers live in PoseWorkspace: no allocation per iteration.
///
/// Measured on paper14 (callgrind), the library's sin and cos were 87% of forward_kinematics()
/// and that half of an iteration: the iteration keeps each joint's cosine and sine and turns
/// them by the step taken (angle addition, the step's by its Taylor series), and runs the frame
/// recursion of forward_kinematics() on them, with the tool Jacobian's columns (jacobian.hpp)
/// formed as J J^T is summed. The end is checked by check_configuration(), on the exact FK.

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/scene.hpp"
#include "rrsim/kinematics/solve_result.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <cstdint>
#include <string>

namespace rrsim {

/// Options of the pose-only solver.
struct PoseOptions {
  int max_iterations = 60;  ///< per start
  int restarts = 8;         ///< further starts (fixed-seed random configurations within the limits)
  double accuracy = 0.1;    ///< converge to this fraction of the scene's tolerances
  double damping = 0.1;     ///< lambda^2 = damping |e|^2 + bias (|e| weighted, metres)
  double bias = 1e-12;      ///< the damping floor, metres^2
  double max_step = 1.0;    ///< radians per joint per iteration
  int stall_iterations = 12;  ///< a start ends when its error has not halved for this many iterations
  std::uint64_t seed = 1;   ///< of the restarts' configurations
};

/// Preallocated buffers of solve_pose() for one chain (at most 64 joints).
struct PoseWorkspace {
  explicit PoseWorkspace(const Chain& chain);

  KinematicsWorkspace kinematics;                               ///< for check_configuration()
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 64, 6> jacobian_transpose;  ///< of the weighted tool Jacobian
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 64> axes;      ///< world axis of each joint
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 64> origins;   ///< world position of each joint
  Eigen::Array<double, Eigen::Dynamic, 1, 0, 64, 1> cosines;    ///< of the joint angles q
  Eigen::Array<double, Eigen::Dynamic, 1, 0, 64, 1> sines;
  Eigen::Array<double, Eigen::Dynamic, 1, 0, 64, 1> turn;       ///< the step last taken, radians
  Eigen::VectorXd q;
  Eigen::VectorXd step;
};

/// One start: iterates from q0 until the pose error is within `accuracy` times the tolerances
/// (converged), the iteration cap (max_iterations) or no progress (diverged). The result's q is
/// within the joint limits; its residuals are the position error (m) and rotation angle (rad).
/// Throws std::invalid_argument when q0 or the workspace does not fit the chain.
SolveResult solve_pose(const Chain& chain, const Goal& goal, const SolverSettings& settings, PoseWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q0, const PoseOptions& options = {});

/// What solve_pose_scene() found.
struct PoseSolution {
  bool solved = false;         ///< `q` passed check_configuration
  Eigen::VectorXd q;           ///< the solution, or the last start's end when not solved
  ValidityReport report;       ///< check_configuration of `q`
  int iterations = 0;          ///< summed over all starts
  int starts = 0;              ///< starts tried
  std::string failure;         ///< when not solved: why, with the best errors
};

/// Whether the scene is for the pose-only solver: a goal, no obstacles, meshes or passages.
bool pose_only(const Scene& scene);

/// The scene's start (zeros when it has none), then options.restarts random starts within the
/// limits: the first end that check_configuration accepts (limits, self-collision, pose).
PoseSolution solve_pose_scene(const Scene& scene, PoseWorkspace& ws, const PoseOptions& options = {});

}  // namespace rrsim
