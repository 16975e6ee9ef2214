#include "rrsim/kinematics/analytic/joint_geometry.hpp"

#include <cmath>

namespace rrsim::analytic {

Vec3 rotate_direction(const Vec3& axis, double delta, const Vec3& d) {
  const double c = std::cos(delta), s = std::sin(delta);
  return d * c + axis.cross(d) * s + axis * (axis.dot(d) * (1.0 - c));
}

Vec3 rotate_point(const JointLine& joint, double delta, const Vec3& x) {
  return joint.origin + rotate_direction(joint.axis, delta, x - joint.origin);
}

JointLine rotate_line(const JointLine& joint, double delta, const JointLine& line) {
  return {rotate_point(joint, delta, line.origin), rotate_direction(joint.axis, delta, line.axis)};
}

LinkLine rotate_link(const JointLine& joint, double delta, const LinkLine& link) {
  return {rotate_point(joint, delta, link.point), rotate_direction(joint.axis, delta, link.direction), link.length};
}

Mat3 rotation_matrix(const Vec3& axis, double delta) {
  return Eigen::AngleAxisd(delta, axis).toRotationMatrix();
}

double rotation_onto(const Vec3& axis, const Vec3& u, const Vec3& v) {
  const Vec3 up = u - axis * axis.dot(u);
  const Vec3 vp = v - axis * axis.dot(v);
  return std::atan2(axis.dot(up.cross(vp)), up.dot(vp));
}

JointLine joint_line(const KinematicsWorkspace& ws, int joint) {
  return {ws.points[static_cast<std::size_t>(joint + 1)], ws.joint_axes[static_cast<std::size_t>(joint)]};
}

LinkLine link_line(const Chain& chain, const KinematicsWorkspace& ws, int link) {
  const auto index = static_cast<std::size_t>(link);
  return {ws.points[index], ws.rotations[index].col(2), chain.lengths[index]};
}

}  // namespace rrsim::analytic
