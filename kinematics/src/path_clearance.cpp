#include "path_search.hpp"

#include "least_motion.hpp"

#include "rrsim/kinematics/forward_kinematics.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rrsim::detail {

bool Planner::push_off(Eigen::VectorXd& q, double& clearance) {
  const Chain& chain = scene_.robot;
  const int n = chain.dof();
  // Rows, for the linearised clearances within kNear of the room asked (and a little more, so
  // that the step clears it): each one's rate along the joints (clearance_rows()).
  constexpr double kNear = 0.01;
  constexpr double kMaxPointMove = 0.01;
  const double want = scene_.solver.margin + options_.free_clearance;
  const double aim = want + 0.25 * options_.free_clearance;
  const double before = clearance;
  for (int iteration = 0; iteration < 4 && clearance < want; ++iteration) {
    forward_kinematics(chain, ws_, q);
    const std::vector<ClearanceRow> rows = clearance_rows(scene_, ws_, aim + kNear);
    if (std::none_of(rows.begin(), rows.end(), [](const ClearanceRow& r) { return !r.between_links; })) break;
    Eigen::MatrixXd J(static_cast<Eigen::Index>(rows.size()), n);
    for (std::size_t r = 0; r < rows.size(); ++r) J.row(static_cast<Eigen::Index>(r)) = rows[r].rate;
    // The least joint motion that brings every obstacle row to `level` (those above it may come
    // in to it) and keeps the link pairs from coming closer below the room: at the room aimed at
    // where it can, else at the highest level it can, found by halving (the rows can pull against
    // each other, where a link is wedged in an opening).
    const auto lower_at = [&](double level) {
      Eigen::VectorXd lower(static_cast<Eigen::Index>(rows.size()));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const double now = rows[r].clearance;
        lower[static_cast<Eigen::Index>(r)] = rows[r].between_links ? std::min(0.0, aim - now) : level - now;
      }
      return lower;
    };
    Eigen::VectorXd dq;
    if (!least_motion_meeting(J, lower_at(aim), dq)) {
      double low = clearance, high = aim;
      Eigen::VectorXd best = Eigen::VectorXd::Zero(n), trial;
      for (int halving = 0; halving < 6; ++halving) {
        const double level = 0.5 * (low + high);
        if (least_motion_meeting(J, lower_at(level), trial)) {
          low = level;
          best = trial;
        } else {
          high = level;
        }
      }
      dq = best;
    }
    // No point of the robot moves more than kMaxPointMove (motion_bound(), the motion proof's
    // bound: each joint's turn times its lever to the tool tip): a longer step could pass a link
    // through a thin wall between the two configurations, which no motion would then join.
    const double reach = motion_bound(levers_, Eigen::VectorXd::Zero(n), dq);
    if (!std::isfinite(reach) || reach == 0.0) break;
    if (reach > kMaxPointMove) dq *= kMaxPointMove / reach;
    bool improved = false;
    for (int halving = 0; halving < 3 && !improved; ++halving, dq *= 0.5) {
      Eigen::VectorXd trial = q + dq;
      clamp_limits(trial);
      const ValidityReport report =
          check_configuration(scene_, ws_, trial, {.require_goal = false, .require_passages = false, .meshes = false});
      if (!report.valid) continue;
      const double reached = report.min_clearance;
      if (reached > clearance + 1e-7) {
        q = trial;
        clearance = reached;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return clearance > before + 1e-7;
}

int Planner::raise_clearance(std::vector<Eigen::VectorXd>& path) {
  if (options_.free_clearance <= 0.0 || path.size() < 3) return 0;
  const double want = scene_.solver.margin + options_.free_clearance;
  // The least clearance a motion's proof measured (-inf when it is not proven); the proofs are
  // kept, so the final check takes them again.
  const auto proof = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const MotionCheck* known = proofs_.find(scene_, a, b, search_motion_);
    return known ? *known : proofs_.certify(scene_, ws_, a, b, search_motion_);
  };
  const auto kept = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const MotionCheck check = proof(a, b);
    return check.valid ? check.min_clearance : -std::numeric_limits<double>::infinity();
  };
  std::vector<double> room(path.size()), along(path.size() - 1);
  for (std::size_t k = 0; k < path.size(); ++k) room[k] = obstacle_clearance(path[k]);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) along[k] = kept(path[k], path[k + 1]);
  // A change must leave each motion it replaces proven and keeping at least what that kept (or
  // the room): the path's least clearance does not fall.
  const auto holds = [&](double now, double before) {
    return std::isfinite(now) && now >= std::min(before, want) - 1e-12;
  };
  // The push from `origin` (whose clearance is origin_room) to q, or half or a quarter of it,
  // where a motion from a to it or from it to b is not proven or keeps less than the motion it
  // replaces (floor_a, floor_b: holds(), or, `gain`, more than them): true with q, its clearance
  // and the two motions' where one does.
  const auto settle = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& origin,
                          double origin_room, double floor_a, double floor_b, bool gain, Eigen::VectorXd& q,
                          double& clearance, double& before, double& after) {
    const auto keeps = [&](double now, double floor) { return holds(now, floor) && (!gain || now > floor + 1e-9); };
    for (int halving = 0; halving < 3; ++halving) {
      if (halving > 0) {
        q = 0.5 * (origin + q);
        clearance = obstacle_clearance(q);  // its validity: the proofs below test their ends in full
        if (clearance <= origin_room) return false;
      }
      before = kept(a, q);
      if (!keeps(before, floor_a)) continue;
      after = kept(q, b);
      if (keeps(after, floor_b)) return true;
    }
    return false;
  };
  // dirty[k]: waypoint k or a neighbour changed in the last round (all at first); only there can
  // a push or a split that failed before succeed now.
  std::vector<char> dirty(path.size(), 1);
  int pushed = 0;
  for (int round = 0; round < 6; ++round) {
    std::vector<char> changed(path.size(), 0);
    // A waypoint short of the room, pushed off what it is near.
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      if (options_.deadline.expired()) return pushed;
      if (!dirty[k] || room[k] >= want) continue;
      Eigen::VectorXd q = path[k];
      double clearance = room[k];
      double before = 0.0, after = 0.0;
      const bool held = push_off(q, clearance) &&
                        settle(path[k - 1], path[k + 1], path[k], room[k], along[k - 1], along[k], false, q, clearance,
                               before, after);
      if (!held) continue;
      path[k] = q;
      room[k] = clearance;
      along[k - 1] = before;
      along[k] = after;
      changed[k - 1] = changed[k] = changed[k + 1] = 1;
      ++pushed;
    }
    // A motion that comes closer between its ends than they do (up to the room): a waypoint
    // inserted where it comes closest of nine samples and the configuration where its proof
    // measured its least clearance (a dip narrower than a tenth of the motion), pushed.
    std::vector<Eigen::VectorXd> split{path.front()};
    std::vector<double> split_room{room.front()}, split_along;
    std::vector<char> split_changed{changed.front()};
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const bool examine = (dirty[k] || dirty[k + 1] || changed[k] || changed[k + 1]) && !options_.deadline.expired();
      const double ends = std::min({room[k], room[k + 1], want});
      if (examine && along[k] < ends - 0.1 * search_motion_.max_move) {
        Eigen::VectorXd q = 0.5 * (path[k] + path[k + 1]);
        double clearance = std::numeric_limits<double>::infinity();
        const double deepest = proof(path[k], path[k + 1]).min_clearance_t;
        for (int s = 1; s < 11; ++s) {
          const double t = s < 10 ? s / 10.0 : deepest;
          if (s == 10 && (t <= 0.0 || t >= 1.0)) continue;
          const Eigen::VectorXd sample = path[k] + t * (path[k + 1] - path[k]);
          const double c = obstacle_clearance(sample);
          if (c < clearance) {
            clearance = c;
            q = sample;
          }
        }
        const Eigen::VectorXd low = q;
        const double low_room = clearance;
        double before = 0.0, after = 0.0;
        if (push_off(q, clearance) &&
            settle(path[k], path[k + 1], low, low_room, along[k], along[k], true, q, clearance, before, after)) {
          split.push_back(q);
          split_room.push_back(clearance);
          split_along.push_back(before);
          split_changed.back() = 1;
          split_changed.push_back(1);
          ++pushed;
          split.push_back(path[k + 1]);
          split_room.push_back(room[k + 1]);
          split_along.push_back(after);
          split_changed.push_back(1);
          continue;
        }
      }
      split.push_back(path[k + 1]);
      split_room.push_back(room[k + 1]);
      split_along.push_back(along[k]);
      split_changed.push_back(changed[k + 1]);
    }
    path = std::move(split);
    room = std::move(split_room);
    along = std::move(split_along);
    dirty = std::move(split_changed);
    if (std::none_of(dirty.begin(), dirty.end(), [](char c) { return c != 0; })) break;
  }
  return pushed;
}

}  // namespace rrsim::detail
