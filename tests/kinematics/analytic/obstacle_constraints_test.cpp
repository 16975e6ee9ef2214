#include "rrsim/kinematics/analytic/obstacle_constraints.hpp"

#include "instance_count.hpp"
#include "scan.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rrsim::analytic {
namespace {

using testing::all_matched;
using testing::angle_distance;
using testing::instance_count;
using testing::random_angle;
using testing::random_perpendicular;
using testing::random_point;
using testing::random_unit;
using testing::scan_roots;

constexpr int kInstances = instance_count(1500);
constexpr int kScanSamples = 20000;

struct OneJointCase {
  JointLine joint;
  LinkLine link;
  double solution = 0.0;  // a known root
  LinkLine moved;         // the link at the known root
};

OneJointCase random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> length(0.05, 0.3);
  OneJointCase c;
  c.joint = {random_point(rng), random_unit(rng)};
  c.link = {random_point(rng), random_unit(rng), length(rng)};
  c.solution = random_angle(rng);
  c.moved = rotate_link(c.joint, c.solution, c.link);
  return c;
}

bool contains(const AngleBranches& roots, double delta, double tolerance) {
  for (double r : roots) {
    if (angle_distance(r, delta) < tolerance) return true;
  }
  return false;
}

double reach(const OneJointCase& c, const Vec3& target) {
  return (c.link.point - c.joint.origin).norm() + (c.joint.origin - target).norm();
}

TEST(BallContact, RandomInstancesAllBranchesNoneMissed) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int branches = 0;
  for (int trial = 0; trial < kInstances; ++trial) {
    const OneJointCase c = random_case(rng);
    const double distance = 0.01 + 0.2 * unit(rng);
    const Vec3 center = c.moved.point + (unit(rng) - 0.5) * c.moved.direction +
                        distance * random_perpendicular(rng, c.moved.direction);
    const AngleBranches roots = ball_contact(c.joint, c.link, center, distance);
    const double scale = std::pow(reach(c, center), 2) + distance * distance;
    for (double delta : roots) {
      EXPECT_LE(std::abs(ball_residual(c.joint, c.link, center, distance, delta)), 1e-12 * scale);
    }
    EXPECT_TRUE(contains(roots, c.solution, 1e-7)) << trial;
    const auto f = [&](double d) { return ball_residual(c.joint, c.link, center, distance, d); };
    EXPECT_TRUE(all_matched(scan_roots(f, 1e-12 * scale, kScanSamples), roots, 1e-5)) << trial;
    branches += roots.count;
  }
  EXPECT_GT(branches, 2 * kInstances);
}

// The ball exactly touching: D^2 is the extremum of dist^2 over the joint's turn, a double root.
TEST(BallContact, TangencyIsFound) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 500; ++trial) {
    const OneJointCase c = random_case(rng);
    const Vec3 center = random_point(rng);
    const auto dist_sq = [&](double d) { return ball_residual(c.joint, c.link, center, 0.0, d); };
    // Golden-section search for the minimum of dist^2 over a coarse bracket.
    double best = 0.0;
    double best_value = 1e300;
    for (int m = 0; m < 360; ++m) {
      const double d = -M_PI + 2.0 * M_PI * m / 360.0;
      if (dist_sq(d) < best_value) {
        best_value = dist_sq(d);
        best = d;
      }
    }
    double a = best - 0.02, b = best + 0.02;
    for (int it = 0; it < 100; ++it) {
      const double x1 = b - 0.618 * (b - a), x2 = a + 0.618 * (b - a);
      if (dist_sq(x1) < dist_sq(x2)) {
        b = x2;
      } else {
        a = x1;
      }
    }
    const double touch = 0.5 * (a + b);
    const double distance = std::sqrt(std::max(dist_sq(touch), 0.0));
    const AngleBranches roots = ball_contact(c.joint, c.link, center, distance);
    EXPECT_TRUE(contains(roots, touch, 1e-5)) << trial << " touching at " << touch;
  }
}

TEST(PillarContact, RandomInstancesAllBranchesNoneMissed) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int branches = 0;
  for (int trial = 0; trial < kInstances; ++trial) {
    const OneJointCase c = random_case(rng);
    const double distance = 0.01 + 0.2 * unit(rng);
    const Vec3 e = random_unit(rng);
    const Vec3 n = c.moved.direction.cross(e).normalized();
    const Vec3 s = c.moved.point + (unit(rng) - 0.5) * c.moved.direction + distance * n + (unit(rng) - 0.5) * e;
    const AngleBranches roots = pillar_contact(c.joint, c.link, s, e, distance);
    const double scale = std::pow(reach(c, s), 2) + distance * distance;
    for (double delta : roots) {
      EXPECT_LE(std::abs(pillar_residual(c.joint, c.link, s, e, distance, delta)), 1e-12 * scale);
    }
    EXPECT_TRUE(contains(roots, c.solution, 1e-7)) << trial;
    const auto f = [&](double d) { return pillar_residual(c.joint, c.link, s, e, distance, d); };
    const auto reference = scan_roots(f, 1e-12 * scale, kScanSamples);
    EXPECT_TRUE(all_matched(reference, roots, 1e-5)) << trial;
    branches += roots.count;
  }
  EXPECT_GT(branches, 2 * kInstances);
}

TEST(PillarContact, JointAxisParallelToPillar) {
  // Turning about an axis parallel to the pillar keeps d x e's length: still degree 2.
  std::mt19937 rng(14);
  for (int trial = 0; trial < 500; ++trial) {
    OneJointCase c = random_case(rng);
    const Vec3 e = c.joint.axis;
    const Vec3 n = c.moved.direction.cross(e).normalized();
    const Vec3 s = c.moved.point + 0.05 * n + 0.3 * e;
    const AngleBranches roots = pillar_contact(c.joint, c.link, s, e, 0.05);
    EXPECT_TRUE(contains(roots, c.solution, 1e-7)) << trial;
    for (double delta : roots) {
      EXPECT_LE(std::abs(pillar_residual(c.joint, c.link, s, e, 0.05, delta)), 1e-12);
    }
  }
}

TEST(ThinGap, RandomInstancesAllBranchesNoneMissed) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int branches = 0;
  for (int trial = 0; trial < kInstances; ++trial) {
    const OneJointCase c = random_case(rng);
    const Vec3 normal = random_unit(rng);
    const Vec3 across = random_perpendicular(rng, normal);
    const Vec3 crossing = c.moved.point + unit(rng) * c.moved.length * c.moved.direction;
    const GapSlot slot{crossing + (unit(rng) - 0.5) * normal.cross(across), normal, across};
    const AngleBranches roots = thin_gap(c.joint, c.link, slot);
    const double scale = reach(c, slot.point);
    for (double delta : roots) EXPECT_LE(std::abs(thin_gap_residual(c.joint, c.link, slot, delta)), 1e-12 * scale);
    EXPECT_TRUE(contains(roots, c.solution, 1e-7)) << trial;
    EXPECT_TRUE(crossing_on_link(c.moved, slot.point, normal));
    const auto f = [&](double d) { return thin_gap_residual(c.joint, c.link, slot, d); };
    EXPECT_TRUE(all_matched(scan_roots(f, 1e-12 * scale, kScanSamples), roots, 1e-5)) << trial;
    branches += roots.count;
  }
  EXPECT_GT(branches, kInstances);
}

TEST(ThickGap, KnownPairFoundAndEveryPairValid) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < kInstances; ++trial) {
    std::uniform_real_distribution<double> length(0.05, 0.3);
    const JointLine joint_k{random_point(rng), random_unit(rng)};
    const LinkLine link{random_point(rng), random_unit(rng), length(rng)};
    const JointLine joint_m{link.point, random_perpendicular(rng, link.direction)};
    const double dk = random_angle(rng), dm = random_angle(rng);
    const JointLine m1 = rotate_line(joint_k, dk, joint_m);
    const LinkLine final_link = rotate_link(m1, dm, rotate_link(joint_k, dk, link));
    const Vec3 across = random_perpendicular(rng, final_link.direction);
    const Vec3 v = final_link.direction.cross(across).normalized();
    const double tilt = (unit(rng) - 0.5) * 2.0;
    const Vec3 normal = (std::cos(tilt) * final_link.direction + std::sin(tilt) * v).normalized();
    const Vec3 point = final_link.point + unit(rng) * final_link.length * final_link.direction +
                       (unit(rng) - 0.5) * normal.cross(across);
    const GapSlot slot{point, normal, across};
    const auto pairs = thick_gap(joint_k, joint_m, link, slot);
    bool found = false;
    for (const AnglePair& p : pairs) {
      const JointLine m = rotate_line(joint_k, p.first, joint_m);
      const LinkLine l = rotate_link(m, p.second, rotate_link(joint_k, p.first, link));
      EXPECT_LE(std::abs(across.dot(l.point - point)), 1e-12 * 2.0);
      EXPECT_LE(std::abs(across.dot(l.direction)), 1e-12);
      EXPECT_LT(normal.dot(l.point - point), 0.0);
      EXPECT_GT(normal.dot(l.end() - point), 0.0);
      found = found || (angle_distance(p.first, dk) < 1e-7 && angle_distance(p.second, dm) < 1e-7);
    }
    EXPECT_TRUE(found) << trial;
    // No pair missed: scan both steps.
    const auto f1 = [&](double d) { return across.dot(rotate_point(joint_k, d, link.point) - point); };
    for (double d1 : scan_roots(f1, 1e-12, kScanSamples)) {
      const JointLine m = rotate_line(joint_k, d1, joint_m);
      const LinkLine l = rotate_link(joint_k, d1, link);
      const auto f2 = [&](double d) { return across.dot(rotate_direction(m.axis, d, l.direction)); };
      for (double d2 : scan_roots(f2, 1e-12, 2000)) {
        const LinkLine fl = rotate_link(m, d2, l);
        if (normal.dot(fl.point - point) < -1e-9 && normal.dot(fl.end() - point) > 1e-9) {
          bool matched = false;
          for (const AnglePair& p : pairs) {
            matched = matched || (angle_distance(p.first, d1) < 1e-5 && angle_distance(p.second, d2) < 1e-5);
          }
          EXPECT_TRUE(matched) << trial;
        }
      }
    }
  }
}

TEST(ThinHole, KnownPairFoundAndEveryPairValid) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int found_count = 0;
  for (int trial = 0; trial < kInstances; ++trial) {
    std::uniform_real_distribution<double> length(0.05, 0.3);
    const JointLine joint_k{random_point(rng), random_unit(rng)};
    const LinkLine link{random_point(rng), random_unit(rng), length(rng)};
    const JointLine joint_m{link.point, random_perpendicular(rng, link.direction)};
    const double dk = random_angle(rng), dm = random_angle(rng);
    const JointLine m1 = rotate_line(joint_k, dk, joint_m);
    const LinkLine final_link = rotate_link(m1, dm, rotate_link(joint_k, dk, link));
    const Vec3 h = final_link.point + (0.05 + 0.9 * unit(rng)) * final_link.length * final_link.direction;
    const Vec3 side = random_perpendicular(rng, final_link.direction);
    const double tilt = (unit(rng) - 0.5) * 2.0;
    const HoleAxis hole{h, (std::cos(tilt) * final_link.direction + std::sin(tilt) * side).normalized()};
    const auto pairs = thin_hole(joint_k, joint_m, link, hole);
    const double scale = (link.point - joint_k.origin).norm() + (h - joint_k.origin).norm();
    bool found = false;
    for (const AnglePair& p : pairs) {
      const JointLine m = rotate_line(joint_k, p.first, joint_m);
      const LinkLine l = rotate_link(m, p.second, rotate_link(joint_k, p.first, link));
      EXPECT_LE((h - l.point).cross(l.direction).norm(), 1e-12 * scale);
      EXPECT_GT(hole.direction.dot(l.end() - h), 0.0);
      found = found || (angle_distance(p.first, dk) < 1e-7 && angle_distance(p.second, dm) < 1e-7);
    }
    EXPECT_TRUE(found) << trial;
    found_count += found;
    // Step 1 scanned: every root whose step 2 threads the segment must be a pair.
    const auto f1 = [&](double d) {
      const JointLine m = rotate_line(joint_k, d, joint_m);
      return m.axis.dot(h - m.origin);
    };
    for (double d1 : scan_roots(f1, 1e-12 * scale, kScanSamples)) {
      const JointLine m = rotate_line(joint_k, d1, joint_m);
      const LinkLine l = rotate_link(joint_k, d1, link);
      const double d2 = rotation_onto(m.axis, l.direction, h - l.point);
      const LinkLine fl = rotate_link(m, d2, l);
      if (hole.direction.dot(fl.point - h) < -1e-9 && hole.direction.dot(fl.end() - h) > 1e-9) {
        bool matched = false;
        for (const AnglePair& p : pairs) matched = matched || angle_distance(p.first, d1) < 1e-5;
        EXPECT_TRUE(matched) << trial;
      }
    }
  }
  EXPECT_EQ(found_count, kInstances);
}

}  // namespace
}  // namespace rrsim::analytic
