#include "least_motion.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/jacobian.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <vector>

namespace rrsim::detail {

/// Unit gradient at p of the signed distance to `obstacle` (central differences; the distance is
/// 1-Lipschitz, so its gradient is a unit vector wherever it exists).
Vec3 distance_gradient(const Obstacle& obstacle, const Vec3& p) {
  constexpr double h = 1e-6;
  Vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = h * Vec3::Unit(axis);
    g[axis] = (signed_distance(p + e, obstacle) - signed_distance(p - e, obstacle)) / (2.0 * h);
  }
  const double norm = g.norm();
  return norm > 1e-9 ? Vec3(g / norm) : Vec3::Zero();
}

Eigen::RowVectorXd rate_along(const Chain& chain, const KinematicsWorkspace& ws, int link, const Vec3& p,
                           const Vec3& along, Eigen::MatrixXd& jacobian) {
  const Vec3 a = ws.points[static_cast<std::size_t>(link)];
  const Vec3 b = ws.points[static_cast<std::size_t>(link) + 1];
  const double length = (b - a).norm();
  const double s = length > 0.0 ? std::clamp((p - a).dot(b - a) / length, 0.0, length) : 0.0;
  link_point_jacobian(chain, ws, link, s, jacobian);
  return along.transpose() * jacobian.topRows(3);
}

std::vector<ClearanceRow> clearance_rows(const Scene& scene, const KinematicsWorkspace& ws, double within) {
  constexpr int kPieces = 6;
  const Chain& chain = scene.robot;
  const int n = chain.dof();
  Eigen::MatrixXd jacobian(6, n);
  std::vector<ClearanceRow> rows;
  for (int link = 1; link <= n; ++link) {
    const Segment segment = link_segment(ws, link);
    for (const NamedObstacle& named : scene.obstacles) {
      const Obstacle& obstacle = named.shape;
      if (keeps_distance(segment, obstacle, within + chain.radius)) continue;
      for (int piece = 0; piece < kPieces; ++piece) {
        const Vec3 from = segment.a + (piece / double(kPieces)) * (segment.b - segment.a);
        const Vec3 to = segment.a + ((piece + 1) / double(kPieces)) * (segment.b - segment.a);
        const SegmentDistance closest = signed_distance(Segment{from, to}, obstacle);
        const double clearance = closest.distance - chain.radius;
        if (clearance >= within) continue;
        const Vec3 p = from + closest.t * (to - from);
        rows.push_back({rate_along(chain, ws, link, p, distance_gradient(obstacle, p), jacobian), clearance, false});
      }
    }
  }
  for (int i = 0; i <= n; ++i) {
    for (int j = i + 2; j <= n; ++j) {
      const Segment first = link_segment(ws, i), second = link_segment(ws, j);
      const SegmentPairDistance pair = segment_segment_distance(first, second);
      const double clearance = pair.distance - 2.0 * chain.radius;
      if (clearance >= within) continue;
      const Vec3 p = first.a + pair.s * (first.b - first.a), r = second.a + pair.t * (second.b - second.a);
      if ((p - r).norm() < 1e-12) continue;
      const Vec3 apart = (p - r).normalized();
      Eigen::RowVectorXd rate = rate_along(chain, ws, j, r, -apart, jacobian);
      if (i > 0) rate += rate_along(chain, ws, i, p, apart, jacobian);
      rows.push_back({rate, clearance, true});
    }
  }
  return rows;
}

/// The least-norm dq with rows * dq >= lower; false where no dq meets every row. Solved in its
/// dual, min 1/2 l'Gl - lower'l over l >= 0 with G = rows rows' and dq = rows' l, by Lawson and
/// Hanson's active set, which ends in a few steps per row, exactly. (Coordinate ascent on the
/// same dual, Hildreth's, crawls where the rows are nearly parallel, as the pieces of one link
/// in a hole are: 200 sweeps left their motion short of the rows by 15 micrometres.) A ridge of
/// 1e-12 of G's largest diagonal keeps G definite where rows depend on each other; it lets each
/// row fall short by the ridge times its multiplier, far below the 1e-8 m the answer is held to.
bool least_motion_meeting(const Eigen::MatrixXd& rows, const Eigen::VectorXd& lower, Eigen::VectorXd& dq) {
  const Eigen::Index m = rows.rows();
  Eigen::MatrixXd gram = rows * rows.transpose();
  gram.diagonal().array() += 1e-12 * std::max(1e-12, gram.diagonal().maxCoeff());
  Eigen::VectorXd multiplier = Eigen::VectorXd::Zero(m);
  std::vector<char> active(static_cast<std::size_t>(m), 0);
  const int steps = 3 * static_cast<int>(m) + 10;
  std::vector<Eigen::Index> set;  // the active rows, in order
  Eigen::MatrixXd g;
  Eigen::VectorXd b;
  set.reserve(static_cast<std::size_t>(m));
  for (int outer = 0; outer < steps; ++outer) {
    // The row most short of its bound joins the active set.
    const Eigen::VectorXd short_by = lower - gram * multiplier;
    Eigen::Index entering = -1;
    double most = 1e-14;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (!active[static_cast<std::size_t>(i)] && short_by[i] > most) {
        most = short_by[i];
        entering = i;
      }
    }
    if (entering < 0) break;
    active[static_cast<std::size_t>(entering)] = 1;
    for (int inner = 0; inner < steps; ++inner) {
      // The active rows met exactly; where that needs a negative multiplier, the way there is
      // followed only until the first multiplier reaches zero, and that row leaves.
      set.clear();
      for (Eigen::Index i = 0; i < m; ++i) {
        if (active[static_cast<std::size_t>(i)]) set.push_back(i);
      }
      const auto k = static_cast<Eigen::Index>(set.size());
      g.resize(k, k);
      b.resize(k);
      for (Eigen::Index r = 0; r < k; ++r) {
        b[r] = lower[set[static_cast<std::size_t>(r)]];
        for (Eigen::Index c = 0; c < k; ++c) g(r, c) = gram(set[static_cast<std::size_t>(r)], set[static_cast<std::size_t>(c)]);
      }
      const Eigen::VectorXd solved = g.llt().solve(b);
      if (solved.minCoeff() > 0.0) {
        for (Eigen::Index r = 0; r < k; ++r) multiplier[set[static_cast<std::size_t>(r)]] = solved[r];
        break;
      }
      double step = 1.0;
      for (Eigen::Index r = 0; r < k; ++r) {
        const double now = multiplier[set[static_cast<std::size_t>(r)]];
        if (solved[r] <= 0.0) step = std::min(step, now / (now - solved[r]));
      }
      for (Eigen::Index r = 0; r < k; ++r) {
        const auto i = set[static_cast<std::size_t>(r)];
        multiplier[i] += step * (solved[r] - multiplier[i]);
        if (multiplier[i] <= 1e-300) {
          multiplier[i] = 0.0;
          active[static_cast<std::size_t>(i)] = 0;
        }
      }
    }
  }
  dq = rows.transpose() * multiplier;
  return (lower - rows * dq).maxCoeff() < 1e-8;
}

}  // namespace rrsim::detail
