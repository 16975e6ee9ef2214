#pragma once
/// @file
/// Forward kinematics into a preallocated workspace (no allocation per call):
/// F0 = Base, T = F0 Tz(l0) prod_i( Rot(axis_i, q_i) Tz(l_i) ).

#include "rrsim/geometry/obstacles.hpp"
#include "rrsim/kinematics/chain.hpp"

#include <vector>

namespace rrsim {

/// Frames of every link for one configuration; sized for one chain by its constructor.
struct KinematicsWorkspace {
  explicit KinematicsWorkspace(const Chain& chain);

  /// p_W of the base origin (index 0), joints J1..Jn (1..n) and the tool tip (n + 1);
  /// link Li runs from points[i] to points[i + 1].
  std::vector<Eigen::Vector3d> points;
  /// R_WLi, orientation of link Li's frame (i = 0..n); its z column is the link direction.
  std::vector<Eigen::Matrix3d> rotations;
  /// World direction of joint J(i+1)'s axis, i = 0..n-1.
  std::vector<Eigen::Vector3d> joint_axes;
  /// X_WT, the tool frame; its origin is the tool tip.
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
};

/// Computes every frame of `chain` at joint angles `q` (radians, size n) into `ws`.
/// Throws std::invalid_argument when q or ws does not fit the chain.
void forward_kinematics(const Chain& chain, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The frames of links L0..L`last` alone (0 <= last <= n): points[0..last + 1], rotations[0..last],
/// joint_axes[0..last - 1]; the rest of `ws` (the tool frame too) is left as it was. For a caller
/// that needs only the links nearest the base.
void forward_kinematics_to(const Chain& chain, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, int last);

/// Link Li of the frames in `ws` (i = 0..n), from points[i] to points[i + 1].
Segment link_segment(const KinematicsWorkspace& ws, int link);

/// Convenience: the tool frame X_WT at `q` (allocates a workspace).
Eigen::Isometry3d tool_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rrsim
