#include "rrsim/kinematics/analytic/position_orientation.hpp"

#include <Eigen/SVD>

#include <cmath>

namespace rrsim::analytic {
namespace {

constexpr double kSameSolution = 1e-9;

using Vec2 = Eigen::Vector2d;

// Feet of the common perpendicular of two lines; for parallel lines, line a's origin and its foot on b.
void common_perpendicular(const JointLine& a, const JointLine& b, Vec3& foot_a, Vec3& foot_b) {
  const Vec3 w0 = a.origin - b.origin;
  const double c = a.axis.dot(b.axis);
  const double denom = 1.0 - c * c;
  if (denom > 1e-12) {
    const double s = (c * b.axis.dot(w0) - a.axis.dot(w0)) / denom;
    const double t = b.axis.dot(w0) + s * c;
    foot_a = a.origin + s * a.axis;
    foot_b = b.origin + t * b.axis;
  } else {
    foot_a = a.origin;
    foot_b = b.origin + b.axis * b.axis.dot(w0);
  }
}

Vec3 any_perpendicular(const Vec3& a) {
  const Vec3 seed = std::abs(a.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  return (seed - a * a.dot(seed)).normalized();
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The 3 x 3 position Jacobian of move_by_three() at delta.
Mat3 position_jacobian(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& x,
                       const std::array<double, 3>& delta) {
  const Vec3 p = move_by_three(i, j, k, x, delta);
  const JointLine j1 = rotate_line(i, delta[0], j);
  const JointLine k1 = rotate_line(i, delta[0], rotate_line(j, delta[1], k));
  Mat3 J;
  J.col(0) = i.axis.cross(p - i.origin);
  J.col(1) = j1.axis.cross(p - j1.origin);
  J.col(2) = k1.axis.cross(p - k1.origin);
  return J;
}

// Gauss-Newton on the full residual with a pseudo-inverse step (rank-deficient near singularities).
template <class Residual, class Jacobian>
double polish3(std::array<double, 3>& delta, const Residual& residual, const Jacobian& jacobian, double tolerance) {
  Vec3 r = residual(delta);
  for (int step = 0; step < 4 && r.norm() > tolerance; ++step) {
    const Eigen::JacobiSVD<Mat3> svd(jacobian(delta), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec3 sv = svd.singularValues();
    Vec3 inv = Vec3::Zero();
    for (int m = 0; m < 3; ++m) inv[m] = sv[m] > 1e-10 * sv[0] ? 1.0 / sv[m] : 0.0;
    const Vec3 step_vec = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose() * r;
    std::array<double, 3> next = delta;
    for (int m = 0; m < 3; ++m) next[static_cast<std::size_t>(m)] = wrap_angle(next[static_cast<std::size_t>(m)] - step_vec[m]);
    const Vec3 rn = residual(next);
    if (rn.norm() >= r.norm()) break;
    delta = next;
    r = rn;
  }
  return r.norm();
}

template <class List, class T>
bool is_new(const List& list, const T& candidate) {
  for (const auto& s : list) {
    bool same = true;
    for (std::size_t m = 0; m < 3; ++m) same = same && std::abs(wrap_angle(s.delta[m] - candidate.delta[m])) < kSameSolution;
    if (same) return false;
  }
  return true;
}

}  // namespace

Vec3 move_by_three(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& x,
                   const std::array<double, 3>& delta) {
  return rotate_point(i, delta[0], rotate_point(j, delta[1], rotate_point(k, delta[2], x)));
}

PositionBranches position_three_joints(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& point,
                                       const Vec3& target) {
  PositionBranches out;
  const double L = (point - i.origin).norm() + (target - i.origin).norm() + (j.origin - i.origin).norm() +
                   (k.origin - i.origin).norm();
  if (L == 0.0) return out;
  Vec3 oi, oj;
  common_perpendicular(i, j, oi, oj);
  const Vec3 b = oj - oi;
  const Vec3 e1 = any_perpendicular(j.axis);
  const Vec3 e2 = j.axis.cross(e1);
  const auto planar = [&](const Vec3& v) { return Vec2(v.dot(e1), v.dot(e2)); };
  const Vec2 v1 = 2.0 * planar(b);
  const Vec2 v2 = planar(i.axis);
  const double det = cross2(v1, v2);
  // adj(V) for V with rows v1, v2.
  Eigen::Matrix2d adj;
  adj << v2.y(), -v1.y(), -v2.x(), v1.x();
  const double target_sq = (target - oi).squaredNorm();
  const double target_height = i.axis.dot(target - oi);
  const double ba = b.dot(j.axis), ia = i.axis.dot(j.axis), ib = i.axis.dot(b);
  struct Planar {
    Vec2 w;
    Vec2 C;
  };
  const auto at = [&](double delta_k) {
    const Vec3 w = rotate_point(k, delta_k, point) - oj;
    const double wa = j.axis.dot(w);
    return Planar{planar(w), Vec2(b.squaredNorm() + w.squaredNorm() + 2.0 * ba * wa - target_sq,
                                  ib + ia * wa - target_height)};
  };
  const auto eliminant = [&](double delta_k) {
    const Planar s = at(delta_k);
    return (adj * s.C).squaredNorm() - det * det * s.w.squaredNorm();
  };
  const double tolerance = kBranchTolerance * L;
  const auto residual = [&](const std::array<double, 3>& d) { return Vec3(move_by_three(i, j, k, point, d) - target); };
  const auto jacobian = [&](const std::array<double, 3>& d) { return position_jacobian(i, j, k, point, d); };
  const bool regular = std::abs(det) > 1e-6 * L;
  for (double delta_k : solve_one_joint<2>(eliminant, L * L * L * L)) {
    const Planar s = at(delta_k);
    FixedList<double, 3> deltas_j;
    if (std::abs(det) > 0.0) {
      const Vec2 turned = -(adj * s.C) / det;
      deltas_j.push_back(std::atan2(cross2(s.w, turned), s.w.dot(turned)));
    }
    if (!regular) {
      const bool first = v1.norm() >= v2.norm();
      const Vec2 v = first ? v1 : v2;
      const Vec2 w_perp(-s.w.y(), s.w.x());
      for (double d : trig_roots(TrigPoly1{v.dot(s.w), v.dot(w_perp), first ? s.C.x() : s.C.y()}).roots) {
        deltas_j.push_back(d);
      }
    }
    for (double delta_j : deltas_j) {
      const Vec3 y = rotate_point(j, delta_j, rotate_point(k, delta_k, point));
      PositionSolution solution;
      solution.delta = {rotation_onto(i.axis, y - i.origin, target - i.origin), delta_j, delta_k};
      if (polish3(solution.delta, residual, jacobian, tolerance) > tolerance) continue;
      const Vec3 sv = jacobian(solution.delta).jacobiSvd().singularValues();
      solution.sigma_min = sv[2];
      solution.condition = sv[0] > 0.0 ? sv[2] / sv[0] : 0.0;
      if (is_new(out, solution)) out.push_back(solution);
    }
  }
  return out;
}

PositionBranches position_three_joints(const KinematicsWorkspace& ws, const std::array<int, 3>& joints,
                                       const Vec3& point, const Vec3& target) {
  return position_three_joints(joint_line(ws, joints[0]), joint_line(ws, joints[1]), joint_line(ws, joints[2]), point,
                               target);
}

FixedList<WristSolution, 2> wrist_orientation(const Vec3& w1, const Vec3& w2, const Vec3& w3, const Mat3& R_current,
                                              const Mat3& R_goal) {
  FixedList<WristSolution, 2> out;
  const Mat3 M = R_goal * R_current.transpose();
  const Vec3 t = M * w3;
  const double height = w1.dot(t);
  const auto product = [&](const std::array<double, 3>& d) {
    return Mat3(rotation_matrix(w1, d[0]) * rotation_matrix(w2, d[1]) * rotation_matrix(w3, d[2]));
  };
  // World rotation vector taking the product onto M.
  const auto residual = [&](const std::array<double, 3>& d) {
    const Eigen::AngleAxisd error(Mat3(M * product(d).transpose()));
    return Vec3(-error.angle() * error.axis());
  };
  const auto jacobian = [&](const std::array<double, 3>& d) {
    Mat3 J;
    J.col(0) = w1;
    J.col(1) = rotate_direction(w1, d[0], w2);
    J.col(2) = rotate_direction(w1, d[0], rotate_direction(w2, d[1], w3));
    return J;
  };
  const Vec3 u3 = any_perpendicular(w3);
  for (double d2 : solve_one_joint<1>([&](double d) { return w1.dot(rotate_direction(w2, d, w3)) - height; }, 1.0)) {
    WristSolution solution;
    const Vec3 v = rotate_direction(w2, d2, w3);
    // A double root of subproblem 2 is off by up to sqrt(round-off): the threshold allows it.
    solution.singular = w1.cross(v).norm() < 1e-7;
    const double d1 = solution.singular ? 0.0 : rotation_onto(w1, v, t);
    const Mat3 R12 = rotation_matrix(w1, d1) * rotation_matrix(w2, d2);
    const double d3 = rotation_onto(w3, u3, R12.transpose() * M * u3);
    solution.delta = {d1, d2, d3};
    if (polish3(solution.delta, residual, jacobian, 1e-13) > kBranchTolerance) continue;
    if (is_new(out, solution)) out.push_back(solution);
  }
  return out;
}

FixedList<WristSolution, 2> wrist_orientation(const KinematicsWorkspace& ws, int first, const Mat3& R_goal) {
  const auto f = static_cast<std::size_t>(first);
  return wrist_orientation(ws.joint_axes[f], ws.joint_axes[f + 1], ws.joint_axes[f + 2], ws.tool.linear(), R_goal);
}

}  // namespace rrsim::analytic
