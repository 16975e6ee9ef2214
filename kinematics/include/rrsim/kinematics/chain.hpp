#pragma once
/// @file
/// The immutable model of a serial chain of revolute joints (spec section 1):
/// L0 - J1 - L1 - ... - Jn - Ln, each link Li a straight cylinder along its local z,
/// J(i+1) at the tip of Li, no offsets.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <string_view>
#include <vector>

namespace rrsim {

/// Local rotation axis of a joint: `R` about z (the link's own axis), `P` about x, `P'` about y.
enum class JointAxis { x, y, z };

/// Lower and upper limit of one joint, radians.
struct JointLimit {
  double lower = -M_PI;
  double upper = M_PI;
};

/// A serial chain. Build it with make_chain(), which validates every field.
struct Chain {
  std::vector<JointAxis> axes;      ///< n joint axes
  std::vector<double> lengths;      ///< n + 1 link lengths L0..Ln, metres
  double radius = 0.0;              ///< link cylinder radius, metres
  std::vector<JointLimit> limits;   ///< n joint limits, radians
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< X_WB, pose of the base frame

  /// Number of joints n.
  int dof() const { return static_cast<int>(axes.size()); }
  /// Sum of all link lengths: the farthest the tool tip can be from the base origin.
  double reach() const;
  /// Length along the body from J1 to the point at `fraction` of link L`link` (1..n) from its start.
  double arc_to(int link, double fraction) const;
};

/// Parses a composition string such as "RPP'PP'RPR" (spaces allowed between tokens).
/// Throws std::invalid_argument naming the offending character and its position.
std::vector<JointAxis> parse_composition(std::string_view text);

/// The composition written back with a space between tokens ("R P P' ...").
std::string composition_string(const std::vector<JointAxis>& axes);

/// The letter of one axis: "R", "P" or "P'".
const char* joint_token(JointAxis axis);

/// Unit vector of a joint's local axis.
Eigen::Vector3d axis_vector(JointAxis axis);

/// Builds and validates a chain: 3 to 64 joints, n + 1 finite non-negative lengths,
/// positive finite radius, one limit pair for all or n pairs with lower < upper.
/// Throws std::invalid_argument naming the field ("links", "limits[3]", ...).
Chain make_chain(std::vector<JointAxis> axes, std::vector<double> lengths, double radius,
                 std::vector<JointLimit> limits,
                 const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

/// Rotation matrix from URDF fixed-axis roll-pitch-yaw, R = Rz(y) Ry(p) Rx(r), radians.
Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy);

/// Roll-pitch-yaw (radians) of a rotation matrix, the inverse of rpy_to_rotation.
Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R);

}  // namespace rrsim
