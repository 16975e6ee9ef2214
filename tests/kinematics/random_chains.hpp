#pragma once
// Test helper: random chains, poses and joint angles for the kinematics tests.

#include "rrsim/kinematics/chain.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace rrsim::test {

inline Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  return X;
}

/// n joints with random axes on a random base; link lengths uniform in [0, max_length), with
/// every seventh one (L3, L10, ...) of zero length.
inline Chain random_chain(std::mt19937& rng, int n, double max_length = 0.4) {
  std::uniform_int_distribution<int> axis(0, 2);
  std::uniform_real_distribution<double> length(0.0, max_length);
  std::vector<JointAxis> axes;
  for (int i = 0; i < n; ++i) axes.push_back(static_cast<JointAxis>(axis(rng)));
  std::vector<double> lengths;
  for (int i = 0; i <= n; ++i) lengths.push_back(i % 7 == 3 ? 0.0 : length(rng));
  return make_chain(axes, lengths, 0.02, {{-M_PI, M_PI}}, random_pose(rng));
}

inline Eigen::VectorXd random_q(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = angle(rng);
  return q;
}

}  // namespace rrsim::test
