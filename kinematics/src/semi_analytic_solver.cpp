#include "rrsim/kinematics/semi_analytic_solver.hpp"

#include "rrsim/kinematics/analytic/obstacle_constraints.hpp"
#include "rrsim/kinematics/analytic/position_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace rrsim {
namespace {

using analytic::AnglePair;
using analytic::joint_line;
using analytic::link_line;

/// Index of the candidate to take: the forced one when valid, else the one with the smallest largest increment.
template <class List, class Magnitude>
int choose(const List& list, int forced, const Magnitude& magnitude) {
  if (list.empty()) return -1;
  if (forced >= 0) return forced < list.size() ? forced : -1;
  int best = 0;
  for (int k = 1; k < list.size(); ++k) {
    if (magnitude(list[k]) < magnitude(list[best])) best = k;
  }
  return best;
}

double pair_size(const AnglePair& p) { return std::max(std::abs(p.first), std::abs(p.second)); }

template <std::size_t N>
double array_size(const std::array<double, N>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

void apply(Eigen::Ref<Eigen::VectorXd> q, int joint, double delta) { q[joint] = analytic::wrap_angle(q[joint] + delta); }

/// One damped least-squares step on block b's own equations with its joints (and, with
/// `with_free_joints`, the redundant ones). Used when a block has no exact branch, so the sweep
/// still makes progress, and to polish the thick hole's alternation. Returns the block's
/// residual norm before the step.
double least_squares_step(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan,
                          std::size_t b, KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, bool with_free_joints) {
  const SynthesisBlock& block = plan.blocks[b];
  std::vector<int> joints(block.joints.begin(), block.joints.begin() + block.joint_count);
  if (with_free_joints) joints.insert(joints.end(), plan.free_joints.begin(), plan.free_joints.end());
  forward_kinematics(chain, ws, q);
  Eigen::VectorXd r;
  Eigen::MatrixXd J_full;
  if (block.kind == BlockKind::position) {
    const Vec3 point = plan.positioned_point == chain.dof() + 1 ? ws.tool.translation() : ws.points[plan.positioned_point];
    r = point - positioned_target(plan, equations);
    J_full.setZero(3, chain.dof());
    for (int j = 0; j < chain.dof() && j + 1 < plan.positioned_point; ++j) {
      J_full.col(j) = ws.joint_axes[j].cross(point - ws.points[j + 1]);
    }
  } else {
    ConstraintEquations one;
    if (block.kind == BlockKind::orientation) {
      one.orientation = true;
      one.goal_rotation = equations.goal_rotation;
    } else if (block.kind == BlockKind::contact) {
      one.contacts.push_back(equations.contacts[block.contact]);
    } else {
      one.passages.push_back(equations.passages[block.passage]);
    }
    r.resize(one.rows());
    J_full.resize(one.rows(), chain.dof());
    evaluate_residual(one, ws, r);
    evaluate_jacobian(one, chain, ws, J_full);
  }
  Eigen::MatrixXd J(r.size(), static_cast<Eigen::Index>(joints.size()));
  for (std::size_t c = 0; c < joints.size(); ++c) J.col(static_cast<Eigen::Index>(c)) = J_full.col(joints[c]);
  Eigen::MatrixXd normal = J * J.transpose();
  normal.diagonal().array() += 1e-2 * r.squaredNorm() + 1e-12;
  Eigen::VectorXd step = -J.transpose() * normal.ldlt().solve(r);
  const double largest = step.cwiseAbs().maxCoeff();
  if (largest > 0.35) step *= 0.35 / largest;
  for (std::size_t c = 0; c < joints.size(); ++c) {
    const int j = joints[c];
    q[j] = std::clamp(q[j] + step[static_cast<Eigen::Index>(c)], chain.limits[j].lower, chain.limits[j].upper);
  }
  return r.norm();
}

/// Solves block b at the current FK; returns false when it has no branch. With `count`, only counts.
bool solve_block(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan, std::size_t b,
                 KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, int forced, int* count) {
  const SynthesisBlock& block = plan.blocks[b];
  const auto& J = block.joints;
  forward_kinematics(chain, ws, q);
  auto finish_pairs = [&](const auto& list, int first_joint, int second_joint) {
    if (count) {
      *count = list.size();
      return !list.empty();
    }
    const int k = choose(list, forced, pair_size);
    if (k < 0) return false;
    apply(q, first_joint, list[k].first);
    apply(q, second_joint, list[k].second);
    return true;
  };
  // Three-joint syntheses (wrist, position): each branch carries the three increments in `delta`.
  auto finish_triples = [&](const auto& list) {
    if (count) {
      *count = list.size();
      return !list.empty();
    }
    const int k = choose(list, forced, [](const auto& s) { return array_size(s.delta); });
    if (k < 0) return false;
    for (int a = 0; a < 3; ++a) apply(q, J[a], list[k].delta[a]);
    return true;
  };
  switch (block.kind) {
    case BlockKind::orientation:
      return finish_triples(analytic::wrist_orientation(ws, J[0], equations.goal_rotation));
    case BlockKind::position: {
      const Vec3 point = plan.positioned_point == chain.dof() + 1 ? ws.tool.translation() : ws.points[plan.positioned_point];
      return finish_triples(
          analytic::position_three_joints(ws, {J[0], J[1], J[2]}, point, positioned_target(plan, equations)));
    }
    case BlockKind::contact: {
      const ContactEquations& c = equations.contacts[block.contact];
      const analytic::LinkLine link = link_line(chain, ws, c.link);
      // The contact keeps the link's capsule `distance - radius` clear of the solid: its axis line at
      // ball radius + that from the centre (or pillar radius + that from the pillar's axis).
      const double clear = c.distance;
      const auto* ball = std::get_if<Ball>(c.obstacle);
      const auto* pillar = std::get_if<Pillar>(c.obstacle);
      const auto list = ball ? analytic::ball_contact(joint_line(ws, J[0]), link, ball->center, ball->radius + clear)
                             : analytic::pillar_contact(joint_line(ws, J[0]), link, pillar->point, pillar->direction,
                                                        pillar->radius + clear);
      if (count) {
        *count = list.size();
        return !list.empty();
      }
      const int k = choose(list, forced, [](double d) { return std::abs(d); });
      if (k < 0) return false;
      apply(q, J[0], list[k]);
      return true;
    }
    default: break;
  }
  const PassageEquations& p = equations.passages[block.passage];
  const Wall& wall = *p.wall;
  const Opening& opening = wall.openings[p.opening];
  // The sub-solvers take the wall's normal pointing away from the side the chain comes from (the base's).
  Wall facing = wall;
  if (wall.normal.dot(p.center - ws.points[0]) < 0.0) facing.normal = -wall.normal;
  switch (block.kind) {
    case BlockKind::thick_hole: {
      const analytic::HoleAxis axis = analytic::hole_axis(facing, opening);
      const auto on_axis = analytic::hole_point_on_axis(joint_line(ws, J[0]), joint_line(ws, J[1]), ws.points[p.link], axis);
      if (count) {
        *count = on_axis.size();
        return !on_axis.empty();
      }
      const int k = choose(on_axis, forced, pair_size);
      if (k < 0) return false;
      apply(q, J[0], on_axis[k].first);
      apply(q, J[1], on_axis[k].second);
      forward_kinematics(chain, ws, q);
      const auto along = analytic::hole_link_along_axis(joint_line(ws, J[2]), joint_line(ws, J[3]),
                                                        ws.rotations[p.link].col(2), axis);
      const int a = choose(along, -1, pair_size);
      if (a < 0) return false;
      apply(q, J[2], along[a].first);
      apply(q, J[3], along[a].second);
      // Turning J_k moved J_M off the axis again: finish the paper's alternation with Newton steps
      // on the block's four equations and four joints (quadratic from the analytic estimate).
      for (int polish = 0; polish < 6; ++polish) {
        if (least_squares_step(chain, equations, plan, b, ws, q, false) < 1e-13) break;
      }
      return true;
    }
    case BlockKind::thin_hole:
      return finish_pairs(analytic::thin_hole(joint_line(ws, J[0]), joint_line(ws, J[1]), link_line(chain, ws, p.link),
                                              analytic::hole_axis(facing, opening)),
                          J[0], J[1]);
    case BlockKind::thick_gap:
      return finish_pairs(analytic::thick_gap(joint_line(ws, J[0]), joint_line(ws, J[1]), link_line(chain, ws, p.link),
                                              analytic::gap_slot(facing, opening)),
                          J[0], J[1]);
    case BlockKind::thin_gap: {
      const auto list = analytic::thin_gap(joint_line(ws, J[0]), link_line(chain, ws, p.link), analytic::gap_slot(facing, opening));
      if (count) {
        *count = list.size();
        return !list.empty();
      }
      const int k = choose(list, forced, [](double d) { return std::abs(d); });
      if (k < 0) return false;
      apply(q, J[0], list[k]);
      return true;
    }
    default: return false;
  }
}

double max_residual(const ConstraintEquations& equations, const Eigen::VectorXd& r, double& position, double& orientation) {
  residual_norms(equations, r, position, orientation);
  return std::max(position, orientation);
}

}  // namespace

SweepWorkspace::SweepWorkspace(const Chain& chain, const ConstraintEquations& equations, int anderson_depth)
    : kinematics(chain),
      residual(equations.rows()),
      swept(chain.dof()),
      delta_g(chain.dof(), std::max(anderson_depth, 1)),
      delta_f(chain.dof(), std::max(anderson_depth, 1)),
      last_g(chain.dof()),
      last_f(chain.dof()),
      step(chain.dof()),
      gamma(std::max(anderson_depth, 1)),
      normal(std::max(anderson_depth, 1), std::max(anderson_depth, 1)) {}

SweepReport sweep_once(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan,
                       KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q, const std::vector<int>& branches) {
  SweepReport report;
  for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
    const int forced = b < branches.size() ? branches[b] : -1;
    if (!solve_block(chain, equations, plan, b, ws, q, forced, nullptr)) {
      if (report.blocks_without_branch++ == 0) report.first_failed_block = static_cast<int>(b);
      least_squares_step(chain, equations, plan, b, ws, q, true);
    }
  }
  return report;
}

int branch_count(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan, std::size_t b,
                 KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) {
  Eigen::VectorXd copy = q;
  int count = 0;
  solve_block(chain, equations, plan, b, ws, copy, -1, &count);
  return count;
}

SolveResult solve_semi_analytic(const Chain& chain, const ConstraintEquations& equations, const SweepPlan& plan,
                                SweepWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q0,
                                const SweepOptions& options) {
  SolveResult result;
  result.q = q0;
  const std::vector<int> none;
  const int depth = std::max(options.anderson_depth, 0);
  int stored = 0;
  for (int sweep = 0;; ++sweep) {
    forward_kinematics(chain, ws.kinematics, result.q);
    evaluate_residual(equations, ws.kinematics, ws.residual);
    const double worst = max_residual(equations, ws.residual, result.position_residual, result.orientation_residual);
    if (options.record_history) result.history.push_back(worst);
    result.iterations = sweep;
    if (!std::isfinite(worst)) {
      result.status = SolveStatus::diverged;
      return result;
    }
    if (result.position_residual <= options.tolerance.position &&
        result.orientation_residual <= options.tolerance.orientation) {
      result.status = SolveStatus::converged;
      return result;
    }
    if (sweep == options.max_sweeps) {
      result.status = SolveStatus::max_iterations;
      return result;
    }
    ws.swept = result.q;
    sweep_once(chain, equations, plan, ws.kinematics, ws.swept, sweep == 0 ? options.first_branches : none);
    // Anderson mixing on the fixed point of q -> G(q): f = G(q) - q, combine the last `depth` steps.
    Eigen::VectorXd& f = ws.step;
    f = ws.swept - result.q;
    for (int i = 0; i < f.size(); ++i) f[i] = analytic::wrap_angle(f[i]);
    if (depth == 0 || sweep == 0) {
      ws.last_g = result.q + f;
      ws.last_f = f;
      result.q = ws.last_g;
      continue;
    }
    const int column = (sweep - 1) % depth;
    ws.delta_g.col(column) = (result.q + f) - ws.last_g;
    ws.delta_f.col(column) = f - ws.last_f;
    stored = std::min(stored + 1, depth);
    ws.last_g = result.q + f;
    ws.last_f = f;
    const auto F = ws.delta_f.leftCols(stored);
    auto normal = ws.normal.topLeftCorner(stored, stored);
    normal.noalias() = F.transpose() * F;
    normal.diagonal().array() += 1e-12 * (1.0 + normal.diagonal().maxCoeff());
    ws.gamma.head(stored) = normal.ldlt().solve(F.transpose() * f);
    result.q = ws.last_g - ws.delta_g.leftCols(stored) * ws.gamma.head(stored);
    for (int i = 0; i < result.q.size(); ++i) {
      result.q[i] = std::clamp(result.q[i], chain.limits[i].lower, chain.limits[i].upper);
    }
  }
}

}  // namespace rrsim
