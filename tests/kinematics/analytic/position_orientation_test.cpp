#include "rrsim/kinematics/analytic/obstacle_constraints.hpp"
#include "rrsim/kinematics/analytic/position_orientation.hpp"

#include "instance_count.hpp"
#include "scan.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

namespace rrsim::analytic {
namespace {

using testing::angle_distance;
using testing::instance_count;
using testing::random_angle;
using testing::random_perpendicular;
using testing::random_point;
using testing::random_unit;
using testing::scan_roots;

bool same_angles(const std::array<double, 3>& a, const std::array<double, 3>& b, double tolerance) {
  for (std::size_t m = 0; m < 3; ++m) {
    if (angle_distance(a[m], b[m]) > tolerance) return false;
  }
  return true;
}

double scale_of(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& x, const Vec3& p) {
  return (x - i.origin).norm() + (p - i.origin).norm() + (j.origin - i.origin).norm() + (k.origin - i.origin).norm();
}

// Reference roots in delta_k, independent of the eliminant: for each delta_k, the two
// delta_j that satisfy the axial invariant of joint i, and the distance invariant there.
std::vector<double> reference_roots(const JointLine& i, const JointLine& j, const JointLine& k, const Vec3& x,
                                    const Vec3& p, double L) {
  std::vector<double> roots;
  for (int branch = 0; branch < 2; ++branch) {
    const auto g = [&](double delta_k) {
      const Vec3 z = rotate_point(k, delta_k, x);
      const Vec3 w = z - j.origin;
      const Vec3 par = j.axis * j.axis.dot(w);
      const Vec3 perp = w - par;
      const TrigPoly1 h{i.axis.dot(perp), i.axis.dot(j.axis.cross(w)), i.axis.dot(j.origin + par - p)};
      const double amplitude = std::hypot(h.a, h.b);
      if (amplitude == 0.0 || std::abs(h.c) > amplitude) return std::nan("");
      const double dj = std::atan2(h.b, h.a) + (branch == 0 ? 1.0 : -1.0) * std::acos(-h.c / amplitude);
      const Vec3 y = rotate_point(j, dj, z);
      return (y - i.origin).squaredNorm() - (p - i.origin).squaredNorm();
    };
    // Sign changes between defined neighbours only.
    const int n = 20000;
    double prev_x = 0.0, prev = std::nan("");
    for (int m = 0; m <= n; ++m) {
      const double xk = -M_PI + 2.0 * M_PI * m / n;
      const double value = g(xk);
      if (!std::isnan(value) && !std::isnan(prev) && (value < 0.0) != (prev < 0.0)) {
        double lo = prev_x, hi = xk, flo = prev;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          const double fm = g(mid);
          if (std::isnan(fm)) break;
          if ((fm < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = fm;
          } else {
            hi = mid;
          }
        }
        // A jump across an undefined stretch is no root: require a small value.
        if (std::abs(g(0.5 * (lo + hi))) < 1e-6 * L * L) roots.push_back(0.5 * (lo + hi));
      }
      prev_x = xk;
      prev = value;
    }
  }
  return roots;
}

TEST(PositionThreeJoints, RandomLinesAllBranchesNoneMissed) {
  std::mt19937 rng(21);
  int branches = 0;
  const int trials = instance_count(1000);
  for (int trial = 0; trial < trials; ++trial) {
    const JointLine i{random_point(rng), random_unit(rng)};
    const JointLine j{random_point(rng), random_unit(rng)};
    const JointLine k{random_point(rng), random_unit(rng)};
    const Vec3 x = random_point(rng);
    const std::array<double, 3> known = {random_angle(rng), random_angle(rng), random_angle(rng)};
    const Vec3 p = move_by_three(i, j, k, x, known);
    const double L = scale_of(i, j, k, x, p);
    const PositionBranches solutions = position_three_joints(i, j, k, x, p);
    bool found = false;
    for (const PositionSolution& s : solutions) {
      EXPECT_LE((move_by_three(i, j, k, x, s.delta) - p).norm(), 1e-12 * L) << trial;
      EXPECT_GE(s.condition, 0.0);
      EXPECT_LE(s.condition, 1.0);
      found = found || same_angles(s.delta, known, 1e-7);
    }
    EXPECT_TRUE(found) << trial;
    for (double r : reference_roots(i, j, k, x, p, L)) {
      bool matched = false;
      for (const PositionSolution& s : solutions) matched = matched || angle_distance(s.delta[2], r) < 1e-5;
      EXPECT_TRUE(matched) << trial << " delta_k " << r;
    }
    branches += solutions.count;
  }
  EXPECT_GT(branches, 2 * trials);
}

TEST(PositionThreeJoints, DegenerateAxes) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 2000; ++trial) {
    JointLine i{random_point(rng), random_unit(rng)};
    JointLine j{random_point(rng), random_unit(rng)};
    const JointLine k{random_point(rng), random_unit(rng)};
    Vec3 x = random_point(rng);
    switch (trial % 4) {
      case 0:  // axes i and j parallel
        j.axis = i.axis;
        break;
      case 1:  // axes i and j intersect
        j.origin = i.origin + 0.3 * i.axis + 0.2 * j.axis;
        break;
      case 2:  // the point on axis k: joint k cannot move it
        x = k.origin + 0.2 * k.axis;
        break;
      default:  // axes i and j coincide: a lost degree of freedom
        j = {i.origin + 0.1 * i.axis, i.axis};
        break;
    }
    const std::array<double, 3> known = {random_angle(rng), random_angle(rng), random_angle(rng)};
    const Vec3 p = move_by_three(i, j, k, x, known);
    const double L = scale_of(i, j, k, x, p);
    const PositionBranches solutions = position_three_joints(i, j, k, x, p);
    for (const PositionSolution& s : solutions) {
      for (double d : s.delta) EXPECT_TRUE(std::isfinite(d));
      EXPECT_LE((move_by_three(i, j, k, x, s.delta) - p).norm(), 1e-12 * L) << trial;
    }
    // Cases 0, 1: regular solutions still exist (the known one unless it is singular).
    if (trial % 4 < 2) {
      bool found = false;
      for (const PositionSolution& s : solutions) found = found || same_angles(s.delta, known, 1e-6);
      EXPECT_TRUE(found) << trial;
    }
    if (trial % 4 == 2) {
      EXPECT_FALSE(solutions.empty()) << trial;
    }
  }
}

TEST(PositionThreeJoints, TargetOnFirstAxis) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 500; ++trial) {
    const JointLine i{random_point(rng), random_unit(rng)};
    const JointLine j{random_point(rng), random_unit(rng)};
    const JointLine k{random_point(rng), random_unit(rng)};
    const Vec3 p = i.origin + 0.3 * i.axis;
    // A point that joints j, k can bring onto p: p moved back by a random (j, k) turn.
    const Vec3 x = rotate_point(k, -random_angle(rng), rotate_point(j, -random_angle(rng), p));
    const PositionBranches solutions = position_three_joints(i, j, k, x, p);
    const double L = scale_of(i, j, k, x, p);
    EXPECT_FALSE(solutions.empty()) << trial;
    for (const PositionSolution& s : solutions) {
      for (double d : s.delta) EXPECT_TRUE(std::isfinite(d));
      EXPECT_LE((move_by_three(i, j, k, x, s.delta) - p).norm(), 1e-12 * L) << trial;
    }
  }
}

Chain random_chain(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> axis(0, 2);
  std::uniform_real_distribution<double> length(0.05, 0.3);
  std::vector<JointAxis> axes;
  std::vector<double> lengths;
  for (int m = 0; m < n; ++m) axes.push_back(static_cast<JointAxis>(axis(rng)));
  for (int m = 0; m <= n; ++m) lengths.push_back(length(rng));
  return make_chain(axes, lengths, 0.01, {JointLimit{}});
}

TEST(PositionThreeJoints, RandomChainsReachTheTargetByForwardKinematics) {
  std::mt19937 rng(24);
  int recovered = 0, regular = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 3 + trial % 4;
    const Chain chain = random_chain(rng, n);
    KinematicsWorkspace ws(chain);
    Eigen::VectorXd q(n);
    for (int m = 0; m < n; ++m) q[m] = random_angle(rng);
    std::vector<int> pick(static_cast<std::size_t>(n));
    for (int m = 0; m < n; ++m) pick[static_cast<std::size_t>(m)] = m;
    std::shuffle(pick.begin(), pick.end(), rng);
    std::array<int, 3> joints = {pick[0], pick[1], pick[2]};
    std::sort(joints.begin(), joints.end());
    Eigen::VectorXd q_goal = q;
    for (int m : joints) q_goal[m] = random_angle(rng);
    forward_kinematics(chain, ws, q_goal);
    const Vec3 target = ws.tool.translation();
    const double sigma_goal = [&] {
      // The three joints' position Jacobian at the goal.
      Mat3 J;
      for (int c = 0; c < 3; ++c) {
        const JointLine line = joint_line(ws, joints[static_cast<std::size_t>(c)]);
        J.col(c) = line.axis.cross(target - line.origin);
      }
      return J.jacobiSvd().singularValues()[2];
    }();
    forward_kinematics(chain, ws, q);
    const PositionBranches solutions = position_three_joints(ws, joints, ws.tool.translation(), target);
    bool found = false;
    for (const PositionSolution& s : solutions) {
      Eigen::VectorXd q_new = q;
      for (std::size_t c = 0; c < 3; ++c) q_new[joints[c]] += s.delta[c];
      EXPECT_LE((tool_pose(chain, q_new).translation() - target).norm(), 1e-12 * (1.0 + chain.reach())) << trial;
      bool same = true;
      for (std::size_t c = 0; c < 3; ++c) same = same && angle_distance(q_new[joints[c]], q_goal[joints[c]]) < 1e-6;
      found = found || same;
    }
    if (sigma_goal > 1e-3) {
      ++regular;
      recovered += found;
      EXPECT_TRUE(found) << trial << " n " << n << " " << composition_string(chain.axes);
    }
  }
  EXPECT_GT(regular, 1000);
  EXPECT_EQ(recovered, regular);
}

Chain wrist_chain(std::mt19937& rng) {
  std::uniform_int_distribution<int> axis(0, 2);
  std::uniform_real_distribution<double> length(0.05, 0.3);
  std::vector<JointAxis> axes = {static_cast<JointAxis>(axis(rng)), static_cast<JointAxis>(axis(rng)), JointAxis::z,
                                 (axis(rng) % 2) ? JointAxis::x : JointAxis::y, JointAxis::z};
  std::vector<double> lengths;
  for (int m = 0; m <= 5; ++m) lengths.push_back(length(rng));
  return make_chain(axes, lengths, 0.01, {JointLimit{}});
}

double rotation_error(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(Mat3(a.transpose() * b)).angle(); }

TEST(WristOrientation, RprChainsHitTheToolRotation) {
  std::mt19937 rng(25);
  int two = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Chain chain = wrist_chain(rng);
    KinematicsWorkspace ws(chain);
    Eigen::VectorXd q(5);
    for (int m = 0; m < 5; ++m) q[m] = random_angle(rng);
    Eigen::VectorXd q_goal = q;
    for (int m = 2; m < 5; ++m) q_goal[m] = random_angle(rng);
    const bool singular = trial % 10 == 0;
    if (singular) q_goal[3] = (trial % 20 == 0) ? 0.0 : M_PI;
    const Mat3 R_goal = tool_pose(chain, q_goal).linear();
    forward_kinematics(chain, ws, q);
    const auto solutions = wrist_orientation(ws, 2, R_goal);
    ASSERT_FALSE(solutions.empty()) << trial;
    bool found = false;
    for (const WristSolution& s : solutions) {
      Eigen::VectorXd q_new = q;
      for (std::size_t c = 0; c < 3; ++c) q_new[2 + static_cast<int>(c)] += s.delta[c];
      EXPECT_LE(rotation_error(tool_pose(chain, q_new).linear(), R_goal), 1e-12) << trial;
      found = found || (angle_distance(q_new[3], q_goal[3]) < 1e-6 &&
                        (singular || (angle_distance(q_new[2], q_goal[2]) < 1e-6 &&
                                      angle_distance(q_new[4], q_goal[4]) < 1e-6)));
      if (singular) {
        EXPECT_TRUE(s.singular) << trial;
        EXPECT_LT(std::abs(s.delta[0]), 1e-7);
      }
    }
    EXPECT_TRUE(found) << trial;
    two += solutions.count == 2;
  }
  EXPECT_GT(two, 2500);
}

TEST(ThickHole, PointOnAxisByTwoJoints) {
  std::mt19937 rng(26);
  int perpendicular_found = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointLine i{random_point(rng), random_unit(rng)};
    const JointLine j{random_point(rng), random_unit(rng)};
    const Vec3 x = random_point(rng);
    const double di = random_angle(rng), dj = random_angle(rng);
    const Vec3 p = rotate_point(i, di, rotate_point(j, dj, x));
    Vec3 e = random_unit(rng);
    const int kind = trial % 4;
    if (kind == 1) e = random_perpendicular(rng, i.axis);  // double roots
    if (kind == 2) e = i.axis;                             // axis parallel to joint i
    const HoleAxis hole{p - 0.2 * e, e};
    const double scale = (x - i.origin).norm() + (hole.center - i.origin).norm() + (j.origin - i.origin).norm();
    const auto pairs = hole_point_on_axis(i, j, x, hole);
    bool found = false;
    for (const AnglePair& pair : pairs) {
      const Vec3 y = rotate_point(i, pair.first, rotate_point(j, pair.second, x));
      EXPECT_LE((y - hole.center).cross(e).norm(), 1e-12 * scale) << trial;
      found = found || (angle_distance(pair.first, di) < 1e-6 && angle_distance(pair.second, dj) < 1e-6);
    }
    EXPECT_TRUE(found) << trial << " kind " << kind;
    perpendicular_found += (kind == 1 && found);
    if (kind == 0) {
      // The surface of revolution, scanned in delta_j: every crossing is a branch.
      const auto F = [&](double d) {
        const Vec3 r = rotate_point(j, d, x) - i.origin;
        const Vec3 w0 = hole.center - i.origin;
        const double z = i.axis.dot(r), z0 = i.axis.dot(w0), ez = i.axis.dot(e);
        const double dz = z - z0, g = w0.dot(e) - z0 * ez;
        return ez * ez * (r.squaredNorm() - z * z - w0.squaredNorm() + z0 * z0) - 2.0 * ez * dz * g -
               dz * dz * (1.0 - ez * ez);
      };
      for (double r : scan_roots(F, 1e-12 * scale * scale, 20000)) {
        bool matched = false;
        for (const AnglePair& pair : pairs) matched = matched || angle_distance(pair.second, r) < 1e-5;
        EXPECT_TRUE(matched) << trial;
      }
    }
  }
  EXPECT_EQ(perpendicular_found, 500);
}

TEST(ThickHole, LinkAlongAxisByTwoJoints) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 2000; ++trial) {
    const JointLine k{random_point(rng), random_unit(rng)};
    const JointLine m{random_point(rng), random_unit(rng)};
    const Vec3 d = random_unit(rng);
    const double dk = random_angle(rng), dm = random_angle(rng);
    const HoleAxis hole{random_point(rng), rotate_direction(k.axis, dk, rotate_direction(m.axis, dm, d))};
    const auto pairs = hole_link_along_axis(k, m, d, hole);
    bool found = false;
    for (const AnglePair& pair : pairs) {
      EXPECT_LE((rotate_direction(k.axis, pair.first, rotate_direction(m.axis, pair.second, d)) - hole.direction).norm(),
                1e-12);
      found = found || (angle_distance(pair.first, dk) < 1e-6 && angle_distance(pair.second, dm) < 1e-6);
    }
    EXPECT_TRUE(found) << trial;
  }
}

TEST(ThickHole, AlternationConvergesOnChains) {
  std::mt19937 rng(28);
  int converged = 0;
  const int trials = 500;
  for (int trial = 0; trial < trials; ++trial) {
    // i, j, k, m = joints 0, 1, 3, 5 of "R P R P' R P ..." like chains.
    const std::vector<JointAxis> axes = {JointAxis::z, JointAxis::x, JointAxis::z, JointAxis::y,
                                         JointAxis::z, JointAxis::x, JointAxis::y};
    std::uniform_real_distribution<double> length(0.1, 0.3);
    std::vector<double> lengths;
    for (int n = 0; n < 8; ++n) lengths.push_back(length(rng));
    const Chain chain = make_chain(axes, lengths, 0.01, {JointLimit{}});
    KinematicsWorkspace ws(chain);
    Eigen::VectorXd q_goal(7);
    for (int n = 0; n < 7; ++n) q_goal[n] = 0.8 * random_angle(rng);
    forward_kinematics(chain, ws, q_goal);
    const ThickHoleJoints joints{0, 1, 3, 5};
    const LinkLine link = link_line(chain, ws, joints.m + 1);
    const HoleAxis hole{link.point + 0.5 * link.length * link.direction, link.direction};
    Eigen::VectorXd q = q_goal;
    std::uniform_real_distribution<double> nudge(-0.1, 0.1);
    for (int n : {0, 1, 3, 5}) q[n] += nudge(rng);
    const ThickHoleAlignment result = align_thick_hole(chain, ws, q, joints, hole);
    if (result.converged) {
      ++converged;
      forward_kinematics(chain, ws, q);
      const LinkLine l = link_line(chain, ws, joints.m + 1);
      EXPECT_LE((l.point - hole.center).cross(hole.direction).norm(), 1e-12);
      EXPECT_LE((l.direction - hole.direction).norm(), 1e-12);
    }
  }
  // Measured: about 41% of these nudged starts converge (the rest leave the basin where
  // J_i, J_j can reach the axis); a regression guard, not a target.
  EXPECT_GT(converged, trials / 3);
  std::cout << "thick-hole alternation converged " << converged << " / " << trials << "\n";
}

}  // namespace
}  // namespace rrsim::analytic
