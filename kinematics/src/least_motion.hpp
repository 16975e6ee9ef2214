#pragma once
/// @file
/// The least joint motion that meets linearised inequality rows, and the distance gradient the
/// rows are made from. Shared by the pushes off the obstacles along a path (path_clearance.cpp) and
/// the goal repair of the inverse kinematics (goal_repair.cpp). Private to the kinematics layer.

#include "rrsim/geometry/obstacles.hpp"

#include <Eigen/Core>

namespace rrsim::detail {

/// Unit gradient at p of the signed distance to `obstacle` (central differences; the distance is
/// 1-Lipschitz, so its gradient is a unit vector wherever it exists).
Vec3 distance_gradient(const Obstacle& obstacle, const Vec3& p);

/// The least-norm dq with rows * dq >= lower; false where no dq meets every row (dq is then the
/// dual's answer, which meets them as nearly as it can).
bool least_motion_meeting(const Eigen::MatrixXd& rows, const Eigen::VectorXd& lower, Eigen::VectorXd& dq);

}  // namespace rrsim::detail
