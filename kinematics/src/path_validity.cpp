#include "rrsim/kinematics/path_validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rrsim {

std::string clearance_shortfall(const Scene& scene, double clearance, const MotionOptions& options) {
  std::ostringstream out;
  out << "keeps " << clearance << " m from the obstacles, less than the " << options.clearance
      << " m asked above the margin of " << scene.solver.margin << " m";
  return out.str();
}

std::vector<double> motion_levers(const Chain& chain) {
  std::vector<double> levers(static_cast<std::size_t>(chain.dof()));
  double distal = chain.radius;
  for (int i = chain.dof() - 1; i >= 0; --i) {
    distal += chain.lengths[static_cast<std::size_t>(i) + 1];
    levers[static_cast<std::size_t>(i)] = distal;
  }
  return levers;
}

double motion_bound(const std::vector<double>& levers, const Eigen::Ref<const Eigen::VectorXd>& qa,
                    const Eigen::Ref<const Eigen::VectorXd>& qb) {
  double bound = 0.0;
  for (Eigen::Index i = 0; i < qa.size(); ++i) bound += std::abs(qb[i] - qa[i]) * levers[static_cast<std::size_t>(i)];
  return bound;
}

MotionCheck check_motion(const Scene& scene, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& qa,
                         const Eigen::Ref<const Eigen::VectorXd>& qb, const MotionOptions& options) {
  const std::vector<double> levers = motion_levers(scene.robot);
  const double bound = motion_bound(levers, qa, qb);
  const int steps = std::max(1, static_cast<int>(std::ceil(bound / options.max_move)));
  const ValidityOptions path_validity{.require_goal = false, .require_passages = false, .meshes = options.meshes};
  MotionCheck result;
  result.min_clearance = std::numeric_limits<double>::infinity();
  result.mesh_clearance = std::numeric_limits<double>::infinity();
  Eigen::VectorXd q(qa.size());
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    q = qa + t * (qb - qa);
    const ValidityReport report = check_configuration(scene, ws, q, path_validity);
    ++result.samples;
    if (report.min_clearance < result.min_clearance) result.min_clearance_t = t;
    result.min_clearance = std::min(result.min_clearance, report.min_clearance);
    result.mesh_clearance = std::min(result.mesh_clearance, report.mesh_clearance);
    if (!report.valid || report.min_clearance < scene.solver.margin + options.clearance) {
      result.valid = false;
      result.invalid_t = t;
      result.problem = !report.problems.empty() ? report.problems.front() : clearance_shortfall(scene, report.min_clearance, options);
      return result;
    }
  }
  return result;
}

}  // namespace rrsim
