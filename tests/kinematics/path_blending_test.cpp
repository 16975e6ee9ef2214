// The blended trajectory (path_blending.hpp): it starts and ends at the path's ends at rest, keeps
// every joint's velocity and acceleration limits in its samples' finite differences, passes the
// corners without stopping where the proof allows, and stops where it does not.
#include "rrsim/kinematics/path_blending.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

namespace rrsim {
namespace {

using Path = std::vector<Eigen::VectorXd>;

/// Velocity of chord i of the samples (its mean velocity).
Eigen::VectorXd chord_velocity(const BlendedTrajectory& b, std::size_t i) {
  return (b.waypoints[i + 1] - b.waypoints[i]) / (b.t[i + 1] - b.t[i]);
}

/// Checks the samples' finite differences against the limits: each chord's mean velocity, and the
/// change between two chords' velocities over the time between their midpoints (the mean
/// acceleration there), both at rest before the first and after the last.
void expect_within_limits(const BlendedTrajectory& b, const TimingLimits& limits) {
  ASSERT_GE(b.waypoints.size(), 2u);
  ASSERT_EQ(b.t.size(), b.waypoints.size());
  const Eigen::Index dof = b.waypoints.front().size();
  EXPECT_EQ(b.t.front(), 0.0);
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(dof);
  double previous_mid = 0.0;
  for (std::size_t i = 0; i + 1 <= b.waypoints.size(); ++i) {
    const bool last = i + 1 == b.waypoints.size();
    if (!last) {
      ASSERT_GT(b.t[i + 1], b.t[i]) << "sample " << i;
    }
    const Eigen::VectorXd v = last ? Eigen::VectorXd::Zero(dof) : chord_velocity(b, i);
    const double mid = last ? b.t.back() : 0.5 * (b.t[i] + b.t[i + 1]);
    for (Eigen::Index j = 0; j < dof; ++j) {
      EXPECT_LE(std::abs(v[j]), joint_velocity_limit(limits, j) * (1 + 1e-9)) << "chord " << i << " J" << j + 1;
      const double a = (v[j] - previous[j]) / (mid - previous_mid);
      EXPECT_LE(std::abs(a), joint_acceleration_limit(limits, j) * (1 + 1e-6)) << "chord " << i << " J" << j + 1;
    }
    previous = v;
    previous_mid = mid;
  }
}

TEST(PathBlending, ALoneSegmentTakesTheTrapezoidsTimeOnTheSegment) {
  const TimingLimits limits{.max_velocity = 1.0, .max_acceleration = 2.0};
  for (const double travel : {3.0, 0.125}) {
    const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(travel, -travel / 2)};
    const BlendedTrajectory b = blend_corners(path, limits, nullptr);
    ASSERT_TRUE(b.proven);
    EXPECT_NEAR(b.t.back(), trapezoid_duration(travel, limits), 1e-9) << travel;
    EXPECT_EQ(b.waypoints.front(), path.front());
    EXPECT_EQ(b.waypoints.back(), path.back());
    for (const Eigen::VectorXd& q : b.waypoints) EXPECT_NEAR(q[1], -q[0] / 2, 1e-12) << "off the segment";
    expect_within_limits(b, limits);
  }
}

TEST(PathBlending, StraightRunsOfWaypointsAreOneMotion) {
  // Ten collinear waypoints: no corner to turn, so the robot runs them as one trapezoid.
  const TimingLimits limits;
  Path path;
  for (int k = 0; k <= 10; ++k) path.push_back(Eigen::Vector3d(0.3 * k, -0.1 * k, 0.0));
  const BlendedTrajectory b = blend_corners(path, limits, nullptr);
  EXPECT_EQ(b.corners, 9);
  EXPECT_EQ(b.stops, 0);
  EXPECT_NEAR(b.t.back(), trapezoid_duration(3.0, limits), 1e-9);
  expect_within_limits(b, limits);
}

TEST(PathBlending, RandomPathsKeepTheLimitsAndTakeNoLongerThanStopping) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(-0.4, 0.4);
  TimingLimits limits;
  limits.velocity = {1.0, 0.5, 2.0, 1.0};
  limits.acceleration = {2.0, 1.0, 4.0, 0.5};
  for (int trial = 0; trial < 50; ++trial) {
    Path path{Eigen::Vector4d::Zero()};
    const int waypoints = 2 + trial % 12;
    for (int k = 0; k < waypoints; ++k) {
      Eigen::VectorXd next = path.back();
      for (Eigen::Index j = 0; j < next.size(); ++j) next[j] += step(rng) * (trial % 3 == 0 ? 0.05 : 1.0);
      path.push_back(next);
    }
    const BlendedTrajectory b = blend_corners(path, limits, nullptr);
    ASSERT_TRUE(b.proven);
    EXPECT_EQ(b.waypoints.front(), path.front());
    EXPECT_EQ(b.waypoints.back(), path.back());
    EXPECT_EQ(b.stops, 0);
    expect_within_limits(b, limits);
    EXPECT_LE(b.t.back(), time_parameterise(path, limits).back() * (1 + 1e-9)) << "trial " << trial;
  }
}

TEST(PathBlending, ACornerWhoseBlendIsNotProvenIsSlowedThenStopped) {
  // A right-angle corner at (1, 0); the proof refuses any chord with a point more than `reach`
  // inside the corner's square (x < 1 and y > 0 both), so a blend must cut it less than that.
  const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)};
  const TimingLimits limits;
  // At full speed the blend cuts 1/16 into the square, at half speed 1/64, at a quarter 1/256.
  for (const double reach : {1.0, 0.02, 0.001, 0.0}) {
    int proofs = 0;
    const PolylineProof prove = [&](const Path& run) {
      ++proofs;
      PathCertificate proof;
      for (std::size_t i = 0; i < run.size(); ++i) {
        if (std::min(1.0 - run[i].x(), run[i].y()) > reach) {
          proof.check.valid = false;
          proof.segment = i == 0 ? 0 : i - 1;
          break;
        }
      }
      return proof;
    };
    const BlendedTrajectory b = blend_corners(path, limits, prove);
    ASSERT_TRUE(b.proven) << reach;
    EXPECT_GT(proofs, 0);
    const bool corner_sampled = std::find(b.waypoints.begin(), b.waypoints.end(), path[1]) != b.waypoints.end();
    if (reach == 1.0) {
      EXPECT_EQ(b.stops, 0);
      EXPECT_EQ(b.slowed, 0);
      EXPECT_FALSE(corner_sampled) << "the blend cuts the corner";
    } else if (reach == 0.02) {
      EXPECT_EQ(b.stops, 0);
      EXPECT_EQ(b.slowed, 1);
    } else {
      EXPECT_EQ(b.stops, 1) << reach;
      EXPECT_TRUE(corner_sampled) << "a stop is at the waypoint itself";
      EXPECT_NEAR(b.t.back(), time_parameterise(path, limits).back(), 1e-9);
    }
    for (const Eigen::VectorXd& q : b.waypoints) EXPECT_LE(std::min(1.0 - q.x(), q.y()), reach + 1e-12);
    expect_within_limits(b, limits);
  }
}

TEST(PathBlending, AnExpiredDeadlineStopsAtEveryCorner) {
  const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)};
  int proofs = 0;
  const PolylineProof prove = [&](const Path&) {
    ++proofs;
    return PathCertificate{};
  };
  const BlendedTrajectory late = blend_corners(path, {}, prove, {.deadline = Deadline::after(0.0)});
  EXPECT_TRUE(late.proven) << "a stop's samples lie on the path's segments";
  EXPECT_TRUE(late.expired);
  EXPECT_EQ(proofs, 0) << "no proof is begun after the deadline";
  EXPECT_EQ(late.stops, 1);
  EXPECT_NEAR(late.t.back(), time_parameterise(path, {}).back(), 1e-9);
  EXPECT_NE(std::find(late.waypoints.begin(), late.waypoints.end(), path[1]), late.waypoints.end());
  expect_within_limits(late, {});
  const BlendedTrajectory in_time = blend_corners(path, {}, prove, {.deadline = Deadline::after(60.0)});
  EXPECT_TRUE(in_time.proven);
  EXPECT_FALSE(in_time.expired);
  EXPECT_EQ(in_time.stops, 0);
  EXPECT_GT(proofs, 0);
}

TEST(PathBlending, BlendsProvenBeforeTheDeadlineAreKeptAndTheOtherCornersStop) {
  // Corners far apart: no blend's window reaches the next corner's, so stopping at one corner
  // leaves the others' blends as they were.
  const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 1),
                  Eigen::Vector2d(2, 2)};
  const Deadline deadline = Deadline::after(1.0);
  int proofs = 0;
  const PolylineProof prove = [&](const Path&) {
    ++proofs;
    while (!deadline.expired()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return PathCertificate{};
  };
  const BlendedTrajectory b = blend_corners(path, {}, prove, {.deadline = deadline});
  EXPECT_TRUE(b.proven);
  EXPECT_TRUE(b.expired);
  EXPECT_EQ(proofs, 1) << "the deadline passed during the first proof";
  EXPECT_EQ(b.corners, 3);
  EXPECT_EQ(b.stops, 2);
  const auto sampled = [&](const Eigen::VectorXd& q) {
    return std::find(b.waypoints.begin(), b.waypoints.end(), q) != b.waypoints.end();
  };
  EXPECT_FALSE(sampled(path[1])) << "the first corner's blend, proven in time, cuts it";
  EXPECT_TRUE(sampled(path[2])) << "a stop is at the waypoint itself";
  EXPECT_TRUE(sampled(path[3]));
  expect_within_limits(b, {});
  const BlendedTrajectory unlimited = blend_corners(path, {}, nullptr);
  EXPECT_EQ(unlimited.stops, 0);
  EXPECT_LT(unlimited.t.back(), b.t.back());
  EXPECT_LT(b.t.back(), time_parameterise(path, {}).back());
}

TEST(PathBlending, TheSamplePeriodSetsHowDenselyTheBlendsAreSampled) {
  const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)};
  const BlendedTrajectory coarse = blend_corners(path, {}, nullptr, {.sample_period = 0.1});
  const BlendedTrajectory fine = blend_corners(path, {}, nullptr, {.sample_period = 0.01});
  EXPECT_GT(fine.waypoints.size(), 5 * coarse.waypoints.size() / 2);
  EXPECT_NEAR(fine.t.back(), coarse.t.back(), 1e-9) << "the same trajectory, sampled more densely";
  for (const BlendedTrajectory* b : {&coarse, &fine}) {
    const double period = b == &coarse ? 0.1 : 0.01;
    for (std::size_t k = 1; k < b->t.size(); ++k) {
      // Inside a window a chord spans at most the period; a constant-velocity chord may be longer.
      const double dt = b->t[k] - b->t[k - 1];
      if (dt <= period + 1e-9) continue;
      const Eigen::VectorXd& a = b->waypoints[k - 1];
      const Eigen::VectorXd& c = b->waypoints[k];
      const bool on_first = std::abs(a.y()) < 1e-12 && std::abs(c.y()) < 1e-12;
      const bool on_second = std::abs(a.x() - 1.0) < 1e-12 && std::abs(c.x() - 1.0) < 1e-12;
      EXPECT_TRUE(on_first || on_second) << "a chord of " << dt << " s off the segments, period " << period;
    }
  }
}

TEST(PathBlending, BadLimitsAndEmptyPathsAreRefused) {
  const Path path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)};
  EXPECT_THROW(blend_corners(path, {.max_velocity = 0.0}, nullptr), std::invalid_argument);
  EXPECT_THROW(blend_corners({}, {}, nullptr), std::invalid_argument);
  EXPECT_THROW(blend_corners(path, {}, nullptr, {.sample_period = 0.0}), std::invalid_argument);
  const BlendedTrajectory still = blend_corners({path.front(), path.front()}, {}, nullptr);
  ASSERT_EQ(still.waypoints.size(), 1u);
  EXPECT_EQ(still.t.front(), 0.0);
}

}  // namespace
}  // namespace rrsim
