#include "rrsim/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rrsim {
namespace {

int column(JointAxis axis) {
  switch (axis) {
    case JointAxis::x:
      return 0;
    case JointAxis::y:
      return 1;
    case JointAxis::z:
      return 2;
  }
  return 2;
}

// R * Rot(axis, q) touches only the two columns orthogonal to the axis; writing it out
// avoids a full 3x3 product per joint.
void rotate_about_local_axis(Eigen::Matrix3d& R, JointAxis axis, double q) {
  // With (k, a, b) cyclic, Rot(e_k, q) sends e_a to c e_a + s e_b and e_b to -s e_a + c e_b.
  const int a = (column(axis) + 1) % 3;
  const int b = (column(axis) + 2) % 3;
  const double c = std::cos(q);
  const double s = std::sin(q);
  const Eigen::Vector3d ca = R.col(a);
  const Eigen::Vector3d cb = R.col(b);
  R.col(a) = ca * c + cb * s;
  R.col(b) = cb * c - ca * s;
}

}  // namespace

KinematicsWorkspace::KinematicsWorkspace(const Chain& chain)
    : points(chain.dof() + 2, Eigen::Vector3d::Zero()),
      rotations(chain.dof() + 1, Eigen::Matrix3d::Identity()),
      joint_axes(chain.dof(), Eigen::Vector3d::UnitZ()) {}

void forward_kinematics(const Chain& chain, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics_to(chain, ws, q, chain.dof());
  ws.tool.linear() = ws.rotations.back();
  ws.tool.translation() = ws.points.back();
}

void forward_kinematics_to(const Chain& chain, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, int last) {
  const int n = chain.dof();
  if (last < 0 || last > n) {
    throw std::invalid_argument("forward_kinematics_to: link " + std::to_string(last) + " is not one of L0..L" + std::to_string(n));
  }
  if (q.size() != n) {
    throw std::invalid_argument("forward_kinematics: q has " + std::to_string(q.size()) + " values, chain has " +
                                std::to_string(n) + " joints");
  }
  if (static_cast<int>(ws.joint_axes.size()) != n || static_cast<int>(ws.rotations.size()) != n + 1 ||
      static_cast<int>(ws.points.size()) != n + 2) {
    throw std::invalid_argument("forward_kinematics: workspace was sized for " + std::to_string(ws.joint_axes.size()) +
                                " joints, chain has " + std::to_string(n));
  }
  Eigen::Matrix3d R = chain.base.linear();
  Eigen::Vector3d p = chain.base.translation();
  ws.rotations[0] = R;
  ws.points[0] = p;
  p += R.col(2) * chain.lengths[0];
  ws.points[1] = p;
  for (int i = 0; i < last; ++i) {
    const JointAxis axis = chain.axes[i];
    // The joint's own axis is the one column its rotation leaves unchanged.
    ws.joint_axes[i] = R.col(column(axis));
    rotate_about_local_axis(R, axis, q[i]);
    ws.rotations[i + 1] = R;
    p += R.col(2) * chain.lengths[i + 1];
    ws.points[i + 2] = p;
  }
}

Segment link_segment(const KinematicsWorkspace& ws, int link) { return {ws.points[link], ws.points[link + 1]}; }

Eigen::Isometry3d tool_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, q);
  return ws.tool;
}

}  // namespace rrsim
