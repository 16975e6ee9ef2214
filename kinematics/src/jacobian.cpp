#include "rrsim/kinematics/jacobian.hpp"

#include <stdexcept>
#include <string>

namespace rrsim {
namespace {

void check_sizes(const Chain& chain, const KinematicsWorkspace& ws, const Eigen::Ref<Eigen::MatrixXd>& J,
                 const char* function) {
  const int n = chain.dof();
  if (J.rows() != 6 || J.cols() != n) {
    throw std::invalid_argument(std::string(function) + ": J is " + std::to_string(J.rows()) + " x " +
                                std::to_string(J.cols()) + ", need 6 x " + std::to_string(n));
  }
  if (static_cast<int>(ws.joint_axes.size()) != n || static_cast<int>(ws.points.size()) != n + 2) {
    throw std::invalid_argument(std::string(function) + ": workspace was sized for " +
                                std::to_string(ws.joint_axes.size()) + " joints, chain has " + std::to_string(n));
  }
}

// Columns of the joints J1..J`moving` for a point p_WP rigidly attached distal to all of them.
void point_jacobian(const KinematicsWorkspace& ws, int moving, const Eigen::Vector3d& p_WP,
                    Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  for (int i = 0; i < moving; ++i) {
    const Eigen::Vector3d& w = ws.joint_axes[i];
    J.col(i).head<3>() = w.cross(p_WP - ws.points[i + 1]);
    J.col(i).tail<3>() = w;
  }
}

}  // namespace

void tool_jacobian(const Chain& chain, const KinematicsWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, J, "tool_jacobian");
  point_jacobian(ws, chain.dof(), ws.points[chain.dof() + 1], J);
}

void link_point_jacobian(const Chain& chain, const KinematicsWorkspace& ws, int link, double s,
                         Eigen::Ref<Eigen::MatrixXd> J) {
  check_sizes(chain, ws, J, "link_point_jacobian");
  if (link < 0 || link > chain.dof()) {
    throw std::invalid_argument("link_point_jacobian: link " + std::to_string(link) + " is not in 0.." +
                                std::to_string(chain.dof()));
  }
  point_jacobian(ws, link, ws.points[link] + ws.rotations[link].col(2) * s, J);
}

}  // namespace rrsim
