#include "rrsim/kinematics/analytic/obstacle_constraints.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace rrsim::analytic {
namespace {

// Below this |d x e| the link and the pillar are treated as parallel lines.
constexpr double kParallel = 1e-6;
// Pairs closer than this in both angles are one branch.
constexpr double kSamePair = 1e-9;

template <int N>
void push_unique(FixedList<AnglePair, N>& out, const AnglePair& pair) {
  for (const AnglePair& p : out) {
    if (std::abs(wrap_angle(p.first - pair.first)) < kSamePair &&
        std::abs(wrap_angle(p.second - pair.second)) < kSamePair) {
      return;
    }
  }
  out.push_back(pair);
}

double squared_line_distance(const Vec3& x, const Vec3& d, const Vec3& s, const Vec3& e) {
  const Vec3 n = d.cross(e);
  const double nn = n.norm();
  if (nn < kParallel) return (x - s).cross(e).squaredNorm();
  const double along = (x - s).dot(n) / nn;
  return along * along;
}

// Gauss-Newton on the point's offset from the hole axis in (delta_i, delta_j), with a
// pseudo-inverse step: a double root (axis i perpendicular to the hole axis) leaves the
// closed form off by the square root of round-off, which these steps remove.
double polish_point_on_axis(const JointLine& joint_i, const JointLine& joint_j, const Vec3& point, const HoleAxis& hole,
                            AnglePair& pair, int max_steps = 4) {
  const Vec3& e = hole.direction;
  const auto offset = [&](const AnglePair& p) {
    const Vec3 r = rotate_point(joint_i, p.first, rotate_point(joint_j, p.second, point)) - hole.center;
    return Vec3(r - e * e.dot(r));
  };
  Vec3 r = offset(pair);
  for (int step = 0; step < max_steps; ++step) {
    const Vec3 y = rotate_point(joint_i, pair.first, rotate_point(joint_j, pair.second, point));
    const JointLine j1 = rotate_line(joint_i, pair.first, joint_j);
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = joint_i.axis.cross(y - joint_i.origin);
    J.col(1) = j1.axis.cross(y - j1.origin);
    J -= e * (e.transpose() * J);
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector2d sv = svd.singularValues();
    Eigen::Vector2d inv = Eigen::Vector2d::Zero();
    for (int m = 0; m < 2; ++m) inv[m] = sv[m] > 1e-10 * sv[0] ? 1.0 / sv[m] : 0.0;
    const Eigen::Vector2d step_vec =
        svd.matrixV() * inv.asDiagonal() * svd.matrixU().leftCols<2>().transpose() * r;
    const AnglePair next{wrap_angle(pair.first - step_vec[0]), wrap_angle(pair.second - step_vec[1])};
    const Vec3 rn = offset(next);
    if (rn.norm() >= r.norm()) break;
    pair = next;
    r = rn;
  }
  return r.norm();
}

}  // namespace

GapSlot gap_slot(const Wall& wall, const Opening& opening) {
  return {wall.center + opening.at.x() * wall.u, wall.normal, wall.u};
}

HoleAxis hole_axis(const Wall& wall, const Opening& opening) {
  return {wall.center + opening.at.x() * wall.u + opening.at.y() * wall.v, wall.normal};
}

double ball_residual(const JointLine& joint, const LinkLine& link, const Vec3& center, double distance, double delta) {
  const LinkLine moved = rotate_link(joint, delta, link);
  const Vec3 r = moved.point - center;
  const double along = r.dot(moved.direction);
  return r.squaredNorm() - along * along - distance * distance;
}

AngleBranches ball_contact(const JointLine& joint, const LinkLine& link, const Vec3& center, double distance) {
  const double reach = (link.point - joint.origin).norm() + (joint.origin - center).norm();
  const double scale = reach * reach + distance * distance;
  return solve_one_joint<2>([&](double delta) { return ball_residual(joint, link, center, distance, delta); }, scale);
}

double pillar_residual(const JointLine& joint, const LinkLine& link, const Vec3& line_point,
                       const Vec3& line_direction, double distance, double delta) {
  const LinkLine moved = rotate_link(joint, delta, link);
  return squared_line_distance(moved.point, moved.direction, line_point, line_direction) - distance * distance;
}

AngleBranches pillar_contact(const JointLine& joint, const LinkLine& link, const Vec3& line_point,
                             const Vec3& line_direction, double distance) {
  const double reach = (link.point - joint.origin).norm() + (joint.origin - line_point).norm();
  const double scale = reach * reach + distance * distance;
  const auto polynomial = [&](double delta) {
    const LinkLine moved = rotate_link(joint, delta, link);
    const Vec3 n = moved.direction.cross(line_direction);
    const double along = (moved.point - line_point).dot(n);
    return along * along - distance * distance * n.squaredNorm();
  };
  const AngleBranches roots = solve_one_joint<2>(polynomial, scale);
  AngleBranches out;
  for (double delta : roots) {
    if (accept_branch(pillar_residual(joint, link, line_point, line_direction, distance, delta), scale)) {
      out.push_back(delta);
    }
  }
  return out;
}

double thin_gap_residual(const JointLine& joint, const LinkLine& link, const GapSlot& slot, double delta) {
  const LinkLine moved = rotate_link(joint, delta, link);
  const Vec3 v = slot.normal.cross(slot.across);
  return (moved.point - slot.point).dot(moved.direction.cross(v));
}

AngleBranches thin_gap(const JointLine& joint, const LinkLine& link, const GapSlot& slot) {
  const double scale = (link.point - joint.origin).norm() + (joint.origin - slot.point).norm();
  return solve_one_joint<1>([&](double delta) { return thin_gap_residual(joint, link, slot, delta); }, scale);
}

bool crossing_on_link(const LinkLine& link, const Vec3& plane_point, const Vec3& normal) {
  const double s0 = normal.dot(link.point - plane_point);
  const double s1 = normal.dot(link.end() - plane_point);
  return (s0 <= 0.0 && s1 >= 0.0) || (s0 >= 0.0 && s1 <= 0.0);
}

FixedList<AnglePair, 4> thick_gap(const JointLine& joint_k, const JointLine& joint_m, const LinkLine& link,
                                  const GapSlot& slot) {
  FixedList<AnglePair, 4> out;
  const Vec3& u = slot.across;
  const double scale = (link.point - joint_k.origin).norm() + (joint_k.origin - slot.point).norm();
  const AngleBranches first = solve_one_joint<1>(
      [&](double delta) { return u.dot(rotate_point(joint_k, delta, link.point) - slot.point); }, scale);
  for (double delta_k : first) {
    const JointLine m = rotate_line(joint_k, delta_k, joint_m);
    const LinkLine l = rotate_link(joint_k, delta_k, link);
    const AngleBranches second =
        solve_one_joint<1>([&](double delta) { return u.dot(rotate_direction(m.axis, delta, l.direction)); }, 1.0);
    for (double delta_m : second) {
      const LinkLine final_link = rotate_link(m, delta_m, l);
      if (slot.normal.dot(final_link.point - slot.point) < 0.0 && slot.normal.dot(final_link.end() - slot.point) > 0.0) {
        push_unique(out, {delta_k, delta_m});
      }
    }
  }
  return out;
}

FixedList<AnglePair, 2> thin_hole(const JointLine& joint_k, const JointLine& joint_m, const LinkLine& link,
                                  const HoleAxis& hole) {
  FixedList<AnglePair, 2> out;
  const Vec3& h = hole.center;
  const double scale = (link.point - joint_k.origin).norm() + (h - joint_k.origin).norm();
  const AngleBranches first = solve_one_joint<1>(
      [&](double delta) {
        const JointLine m = rotate_line(joint_k, delta, joint_m);
        return m.axis.dot(h - m.origin);
      },
      scale);
  for (double delta_k : first) {
    const JointLine m = rotate_line(joint_k, delta_k, joint_m);
    const LinkLine l = rotate_link(joint_k, delta_k, link);
    const double delta_m = rotation_onto(m.axis, l.direction, h - l.point);
    const LinkLine final_link = rotate_link(m, delta_m, l);
    const Vec3 to_center = h - final_link.point;
    if (!accept_branch(to_center.cross(final_link.direction).norm(), scale)) continue;
    if (to_center.dot(final_link.direction) < 0.0) continue;
    if (hole.direction.dot(final_link.point - h) <= 0.0 && hole.direction.dot(final_link.end() - h) > 0.0) {
      push_unique(out, {delta_k, delta_m});
    }
  }
  return out;
}

FixedList<AnglePair, 8> hole_point_on_axis(const JointLine& joint_i, const JointLine& joint_j, const Vec3& point,
                                           const HoleAxis& hole) {
  FixedList<AnglePair, 8> out;
  const Vec3& a = joint_i.axis;
  const Vec3& e = hole.direction;
  const Vec3 w0 = hole.center - joint_i.origin;
  const double z0 = a.dot(w0);
  const double rho0_sq = w0.squaredNorm() - z0 * z0;
  const double ez = a.dot(e);
  const double g = w0.dot(e) - z0 * ez;
  const double scale = (point - joint_i.origin).norm() + w0.norm() + (joint_j.origin - joint_i.origin).norm();
  const auto surface = [&](double delta) {
    const Vec3 r = rotate_point(joint_j, delta, point) - joint_i.origin;
    const double z = a.dot(r);
    const double rho_sq = r.squaredNorm() - z * z;
    const double dz = z - z0;
    return ez * ez * (rho_sq - rho0_sq) - 2.0 * ez * dz * g - dz * dz * (1.0 - ez * ez);
  };
  const AngleBranches roots = solve_one_joint<2>(surface, scale * scale);
  for (double delta_j : roots) {
    const Vec3 y = rotate_point(joint_j, delta_j, point);
    const Vec3 r = y - joint_i.origin;
    const double z = a.dot(r);
    const double rho_sq = r.squaredNorm() - z * z;
    // Points h + t e of the line at the circle's height, or at its radius (line in its plane).
    FixedList<double, 3> ts;
    if (std::abs(ez) > 1e-9) ts.push_back((z - z0) / ez);
    const double qa = 1.0 - ez * ez, qb = 2.0 * g, qc = rho0_sq - rho_sq;
    if (qa > 1e-12) {
      const double disc = qb * qb - 4.0 * qa * qc;
      const double root = std::sqrt(std::max(disc, 0.0));
      if (disc >= -1e-12 * scale * scale) {
        ts.push_back((-qb + root) / (2.0 * qa));
        ts.push_back((-qb - root) / (2.0 * qa));
      }
    }
    for (double t : ts) {
      const Vec3 q = hole.center + t * e;
      AnglePair pair{rotation_onto(a, r, q - joint_i.origin), delta_j};
      double error = (rotate_point(joint_i, pair.first, y) - hole.center).cross(e).norm();
      // A far-off crossing is the quadratic's other root: only near ones are polished.
      if (error > kBranchTolerance * scale && error < 1e-6 * scale) {
        error = polish_point_on_axis(joint_i, joint_j, point, hole, pair);
      }
      if (accept_branch(error, scale)) push_unique(out, pair);
    }
  }
  return out;
}

FixedList<AnglePair, 2> hole_link_along_axis(const JointLine& joint_k, const JointLine& joint_m, const Vec3& direction,
                                             const HoleAxis& hole) {
  FixedList<AnglePair, 2> out;
  const Vec3& e = hole.direction;
  const double target = joint_k.axis.dot(e);
  const AngleBranches roots = solve_one_joint<1>(
      [&](double delta) { return joint_k.axis.dot(rotate_direction(joint_m.axis, delta, direction)) - target; }, 1.0);
  for (double delta_m : roots) {
    const Vec3 d = rotate_direction(joint_m.axis, delta_m, direction);
    const double delta_k = rotation_onto(joint_k.axis, d, e);
    if (accept_branch((rotate_direction(joint_k.axis, delta_k, d) - e).norm(), 1.0)) push_unique(out, {delta_k, delta_m});
  }
  return out;
}

ThickHoleAlignment align_thick_hole(const Chain& chain, KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                                    const ThickHoleJoints& joints, const HoleAxis& hole, int max_iterations,
                                    double tolerance) {
  ThickHoleAlignment result;
  const auto link = joints.m + 1;
  const auto errors = [&] {
    const LinkLine l = link_line(chain, ws, link);
    result.point_error = (l.point - hole.center).cross(hole.direction).norm();
    result.direction_error = (l.direction - hole.direction).norm();
    return result.point_error <= tolerance && result.direction_error <= tolerance;
  };
  // The branch with the smallest increments: the alternation is a continuation.
  const auto smallest = [](const auto& pairs) {
    int best = -1;
    double best_norm = std::numeric_limits<double>::infinity();
    for (int n = 0; n < pairs.count; ++n) {
      const double norm = std::abs(pairs[n].first) + std::abs(pairs[n].second);
      if (norm < best_norm) {
        best_norm = norm;
        best = n;
      }
    }
    return best;
  };
  forward_kinematics(chain, ws, q);
  for (result.iterations = 0; result.iterations < max_iterations; ++result.iterations) {
    if (errors()) {
      result.converged = true;
      return result;
    }
    const auto point_pairs =
        hole_point_on_axis(joint_line(ws, joints.i), joint_line(ws, joints.j), ws.points[static_cast<std::size_t>(link)], hole);
    const int a = smallest(point_pairs);
    AnglePair step = a >= 0 ? point_pairs[a] : AnglePair{};
    if (a < 0) {
      // The axis misses the surface J_i, J_j sweep: take the locally closest point instead.
      polish_point_on_axis(joint_line(ws, joints.i), joint_line(ws, joints.j), ws.points[static_cast<std::size_t>(link)],
                           hole, step);
    }
    q[joints.i] += step.first;
    q[joints.j] += step.second;
    forward_kinematics(chain, ws, q);
    const auto direction_pairs = hole_link_along_axis(joint_line(ws, joints.k), joint_line(ws, joints.m),
                                                      link_line(chain, ws, link).direction, hole);
    const int b = smallest(direction_pairs);
    if (b < 0) return result;
    q[joints.k] += direction_pairs[b].first;
    q[joints.m] += direction_pairs[b].second;
    forward_kinematics(chain, ws, q);
  }
  result.converged = errors();
  return result;
}

}  // namespace rrsim::analytic
