#pragma once
/// @file
/// What every inverse-kinematics method returns: a status, the configuration reached,
/// its residuals, and the history of the residual per iteration (the paper's Fig. 11).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rrsim {

/// How a solve ended.
enum class SolveStatus { converged, max_iterations, diverged, singular };

/// Lower-case name of a status.
const char* to_string(SolveStatus status);

/// Convergence targets of the iterative methods (stricter than the validity tolerance).
struct ConvergenceTolerance {
  double position = 1e-9;     ///< metres, for pose position and every passage row in metres
  double orientation = 1e-9;  ///< radians, for the pose angle and every direction row
};

/// The result of one iterative solve from one start.
struct SolveResult {
  SolveStatus status = SolveStatus::max_iterations;
  Eigen::VectorXd q;                 ///< radians
  int iterations = 0;
  double position_residual = 0.0;    ///< largest metric residual, metres
  double orientation_residual = 0.0; ///< largest angular residual, radians
  std::vector<double> history;       ///< max residual after each iteration (empty unless recorded)
};

}  // namespace rrsim
