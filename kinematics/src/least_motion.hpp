#pragma once
/// @file
/// The least joint motion that meets linearised inequality rows, and the clearance rows it is
/// given. Shared by the pushes off the obstacles along a path (path_clearance.cpp) and the goal
/// repair of the inverse kinematics (goal_repair.cpp). Private to the kinematics layer.

#include "rrsim/geometry/obstacles.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace rrsim::detail {

/// Unit gradient at p of the signed distance to `obstacle` (central differences; the distance is
/// 1-Lipschitz, so its gradient is a unit vector wherever it exists).
Vec3 distance_gradient(const Obstacle& obstacle, const Vec3& p);

/// A clearance linearised at a configuration: its rate along the joints, and its value there.
struct ClearanceRow {
  Eigen::RowVectorXd rate;
  double clearance = 0.0;
  bool between_links = false;  ///< two links' clearance, not a link's to an obstacle
};

/// d(along . p)/dq at ws of the world point p carried by link `link` (p projected on the link's
/// axis); `jacobian` is 6 x n scratch.
Eigen::RowVectorXd rate_along(const Chain& chain, const KinematicsWorkspace& ws, int link, const Vec3& p,
                              const Vec3& along, Eigen::MatrixXd& jacobian);

/// At ws (filled by forward_kinematics()): a row at the closest point of each sixth of every link
/// L1..Ln whose clearance to an obstacle is under `within` (a link that turns in an opening meets
/// its rim elsewhere than where it is closest now), then one at the closest points of every pair of
/// non-adjacent links whose clearance is under `within`.
std::vector<ClearanceRow> clearance_rows(const Scene& scene, const KinematicsWorkspace& ws, double within);

/// The least-norm dq with rows * dq >= lower; false where no dq meets every row (dq is then the
/// dual's answer, which meets them as nearly as it can).
bool least_motion_meeting(const Eigen::MatrixXd& rows, const Eigen::VectorXd& lower, Eigen::VectorXd& dq);

}  // namespace rrsim::detail
