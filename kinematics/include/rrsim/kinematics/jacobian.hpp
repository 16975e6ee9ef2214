#pragma once
/// @file
/// Geometric Jacobians from a workspace filled by forward_kinematics().
/// Column i of the Jacobian of a point p moved by the chain is
/// [ w_i x (p - p_Ji) ; w_i ] for joints proximal to p, zero otherwise,
/// where w_i is joint i's world axis: the rows are linear then angular velocity.

#include "rrsim/kinematics/forward_kinematics.hpp"

namespace rrsim {

/// 6 x n Jacobian of the tool frame (linear velocity of the tip, then angular velocity).
/// Throws std::invalid_argument when J is not 6 x n.
void tool_jacobian(const Chain& chain, const KinematicsWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> J);

/// 6 x n Jacobian of the point at arc length `s` along link Li (0 <= s <= l_i; i = 0..n).
/// Joints J1..Ji move it; the rest give zero columns (all of them for L0).
/// Throws std::invalid_argument when J is not 6 x n or `link` is not in 0..n.
void link_point_jacobian(const Chain& chain, const KinematicsWorkspace& ws, int link, double s,
                         Eigen::Ref<Eigen::MatrixXd> J);

}  // namespace rrsim
