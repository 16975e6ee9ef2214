#include "path_search.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace rrsim::detail {

/// The pull-back from `goal`: the retraction waypoints, goal first.
bool Planner::pull_back(const Eigen::VectorXd& goal, std::vector<Eigen::VectorXd>& out) {
  const Chain& chain = scene_.robot;
  const int n = chain.dof();
  forward_kinematics(chain, ws_, goal);
  Polyline reference;
  for (int i = 1; i <= n + 1; ++i) {
    const Vec3& p = ws_.points[static_cast<std::size_t>(i)];
    reference.arc.push_back(reference.points.empty() ? 0.0 : reference.arc.back() + (p - reference.points.back()).norm());
    reference.points.push_back(p);
  }
  crossings_.clear();
  for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
    const Wall* wall = std::get_if<Wall>(&scene_.obstacles[o].shape);
    if (!wall) continue;
    const MidPlaneCrossing first = first_mid_plane_crossing(*wall, reference.points);
    if (!first.found) continue;
    const std::size_t k = first.segment;
    const double f = first.fraction;
    const Vec3& x = first.point;
    WallCrossing crossing{o, reference.arc[k] + f * (reference.arc[k + 1] - reference.arc[k])};
    const std::size_t nearest = nearest_opening(*wall, x);
    const Opening* opening = nearest < wall->openings.size() ? &wall->openings[nearest] : nullptr;
    if (opening && is_thick(*wall, *opening, chain.radius)) crossing.half_thickness = wall->thickness / 2;
    if (opening && opening->type == OpeningType::gap) crossing.slide = wall->v;
    const Eigen::Matrix3d along = wall->normal * wall->normal.transpose();
    crossing.weighting = along + std::sqrt(options_.centering) *
                                     (Eigen::Matrix3d::Identity() - along - crossing.slide * crossing.slide.transpose());
    crossings_.push_back(crossing);
  }
  std::sort(crossings_.begin(), crossings_.end(), [](const auto& a, const auto& b) { return a.arc < b.arc; });
  const double tip_arc = reference.arc.back();
  double first_arc = tip_arc, first_half = 0.0;
  if (!crossings_.empty()) {
    first_arc = crossings_.front().arc;
    first_half = std::get<Wall>(scene_.obstacles[crossings_.front().obstacle].shape).thickness / 2;
  }
  // The tip ends a little before the first wall's near face.
  const double total = std::max(0.0, tip_arc - (first_arc - first_half - chain.radius - 0.02));
  const double lock = first_arc - options_.lock_distance;
  first_arc_ = first_arc;
  trail_arc_ = crossings_.empty() ? tip_arc : crossings_.back().arc + options_.trail_distance;
  tip_arc_ = tip_arc;

  std::vector<BodyPoint> body;
  double arc = 0.0;
  for (int link = 1; link <= n; ++link) {
    const double length = chain.lengths[static_cast<std::size_t>(link)];
    if (link > 1) body.push_back({link, 0.0, arc});
    body.push_back({link, 0.5 * length, arc + 0.5 * length});
    arc += length;
  }
  body.push_back({n, chain.lengths[static_cast<std::size_t>(n)], arc});
  joint_arc_.assign(static_cast<std::size_t>(n), 0.0);
  for (int j = 1; j < n; ++j) {
    joint_arc_[static_cast<std::size_t>(j)] = joint_arc_[static_cast<std::size_t>(j) - 1] + chain.lengths[static_cast<std::size_t>(j)];
  }

  const Eigen::VectorXd start = *scene_.start;
  out.push_back(goal);
  Eigen::VectorXd q = goal;
  double d = 0.0, h = options_.step;
  if (options_.pull_joint != 0) pull_by_joint(reference, body, lock, start, total, q, d, out);
  stuck_retraction_ = total;  // unless it gets stuck on the way
  while (d < total - 1e-12) {
    report("pulling back, " + std::to_string(static_cast<int>(100.0 * d / total)) + "%");
    if (out_of_time()) return false;
    const double try_h = std::min(h, total - d);
    Eigen::VectorXd next = q;
    track(reference, body, lock, start, d + try_h, next, options_.start_pull, options_.previous_pull);
    // A step counts only when the followed body is where it should be (else the arm is stuck).
    const double lag = opening_lag(reference, d + try_h, next);
    MotionCheck check;
    if (lag > options_.max_lag) {
      check.valid = false;
      std::ostringstream why;
      why.precision(3);
      why << "the body lags " << lag << " m behind its own track in " << scene_.obstacles[lag_obstacle_].name;
      check.problem = why.str();
    } else {
      check = proofs_.certify(scene_, ws_, next, q, search_motion_);  // as the final path runs it
    }
    if (check.valid) {
      out.push_back(next);
      q = next;
      d += try_h;
      h = std::min(options_.step, 1.5 * h);
      continue;
    }
    h *= 0.5;
    if (h < options_.min_step) {
      stuck_ = describe_stuck(reference, d, q, check.problem);
      stuck_retraction_ = d;
      return false;
    }
  }
  return true;
}

/// The retraction the arm follows best with joint held_joint_ held at turned[held_joint_]: a
/// golden-section search over d in [from, from + 2 step] (each trial a track() from `turned`);
/// the configuration reached there into `reached_q`.
double Planner::followed_retraction(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
                           const Eigen::VectorXd& start, double total, const Eigen::VectorXd& turned, double from,
                           Eigen::VectorXd& reached_q) {
  constexpr double kGolden = 0.6180339887498949;
  const auto follow = [&](double retraction, Eigen::VectorXd& x) {
    x = turned;
    return track(reference, body, lock, start, retraction, x, options_.start_pull, options_.previous_pull);
  };
  double a = from, b = std::min(total, from + 2.0 * options_.step);
  double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
  Eigen::VectorXd q1, q2;
  double f1 = follow(x1, q1), f2 = follow(x2, q2);
  for (int iteration = 0; iteration < 12; ++iteration) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, q2 = q1;
      x1 = b - kGolden * (b - a);
      f1 = follow(x1, q1);
    } else {
      a = x1, x1 = x2, f1 = f2, q1 = q2;
      x2 = a + kGolden * (b - a);
      f2 = follow(x2, q2);
    }
  }
  reached_q = f1 < f2 ? q1 : q2;
  return f1 < f2 ? x1 : x2;
}

/// q with joint j turned by at most `turn` towards `sign`: to its start angle when that lies
/// that way, else to its limit.
Eigen::VectorXd Planner::turned_joint(const Eigen::VectorXd& q, const Eigen::VectorXd& start, int j, double sign, double turn) const {
  const JointLimit& limit = scene_.robot.limits[static_cast<std::size_t>(j)];
  const double end = sign > 0.0 ? (start[j] > q[j] ? start[j] : limit.upper) : (start[j] < q[j] ? start[j] : limit.lower);
  Eigen::VectorXd turned = q;
  turned[j] = std::abs(end - q[j]) <= turn ? end : q[j] + std::copysign(turn, end - q[j]);
  return turned;
}

/// Joint j pulls the arm back from (q, d): it turns towards its start angle (the other way when
/// that retracts nothing) and is held there while the rest of the arm follows, at the
/// retraction it follows best; each step gains at least kLeastGain, keeps the lag within its
/// limit and is proven, and a failing step is retried with half the turn.
Planner::JointPull Planner::pull_joint_from(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
                          const Eigen::VectorXd& start, double total, const Eigen::VectorXd& q0, double d0, int j) {
  constexpr double kLeastGain = 1e-4;  // metres of retraction a step must gain
  JointPull pull{q0, d0, {}, 0.0, 0, {}};
  held_joint_ = j;
  double sign = start[j] >= q0[j] ? 1.0 : -1.0;
  bool sign_known = false;
  double turn = options_.pull_joint_step;
  Eigen::VectorXd reached_q;
  while (pull.d < total - 1e-12) {
    report("pulling back by J" + std::to_string(j + 1) + ", " + std::to_string(static_cast<int>(100.0 * pull.d / total)) + "%");
    if (out_of_time()) {
      pull.stop = "the time ran out";
      break;
    }
    const Eigen::VectorXd turned = turned_joint(pull.q, start, j, sign, turn);
    if (turned[j] == pull.q[j]) {
      pull.stop = pull.q[j] == start[j] ? "it reached its start angle" : "it reached its limit";
      if (!sign_known) {  // it cannot turn its first way at all: the other way
        sign = -sign;
        sign_known = true;
        continue;
      }
      break;
    }
    const double reached = followed_retraction(reference, body, lock, start, total, turned, pull.d, reached_q);
    bool accepted = false;
    if (reached - pull.d < kLeastGain) {
      pull.stop = "turning it further retracts the arm no more";
      if (!sign_known) {
        sign = -sign;
        sign_known = true;
        continue;
      }
    } else if (const double lag = opening_lag(reference, reached, reached_q); lag > options_.max_lag) {
      pull.stop = "the body would lag " + std::to_string(lag) + " m behind its track in " + scene_.obstacles[lag_obstacle_].name;
    } else if (const MotionCheck check = proofs_.certify(scene_, ws_, reached_q, pull.q, search_motion_); !check.valid) {
      pull.stop = check.problem;
    } else {
      accepted = true;
    }
    if (accepted) {
      sign_known = true;
      pull.waypoints.push_back(reached_q);
      pull.q = reached_q;
      pull.pulled += reached - pull.d;
      ++pull.steps;
      pull.d = reached;
      turn = std::min(options_.pull_joint_step, 1.5 * turn);
      continue;
    }
    turn *= 0.5;
    if (turn < options_.pull_joint_step / 16.0) break;
  }
  if (pull.d >= total - 1e-12) pull.stop = "the arm is back through every wall";
  held_joint_ = -1;
  return pull;
}

/// The pulling joint's share of the retraction (PathOptions::pull_joint), from (q, d): that joint
/// pulls (pull_joint_from()); with pull_joint -1 each joint before the first wall pulls in turn
/// and the one that retracts the arm furthest is taken. Appends the waypoints and advances q and
/// d; sets pulling_joint_, pulled_, pulled_steps_ and pull_stop_.
void Planner::pull_by_joint(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
                   const Eigen::VectorXd& start, double total, Eigen::VectorXd& q, double& d,
                   std::vector<Eigen::VectorXd>& out) {
  const int n = static_cast<int>(q.size());
  if (options_.pull_joint < -1 || options_.pull_joint == 0 || options_.pull_joint > n) {
    throw std::invalid_argument("pull_joint " + std::to_string(options_.pull_joint) + " is not a joint");
  }
  const auto before_first_wall = [&](int j) { return joint_arc_[static_cast<std::size_t>(j)] < first_arc_; };
  int j = options_.pull_joint - 1;
  JointPull best;
  if (options_.pull_joint < 0) {
    j = -1;
    for (int candidate = 0; candidate < n && before_first_wall(candidate) && !out_of_time(); ++candidate) {
      JointPull pull = pull_joint_from(reference, body, lock, start, total, q, d, candidate);
      if (pull.pulled > best.pulled) best = std::move(pull), j = candidate;
    }
    if (j < 0) {
      pull_stop_ = "no joint before the first wall retracts the arm";
      return;
    }
  } else if (!before_first_wall(j)) {
    pull_stop_ = "it is not before the first wall";
    return;
  } else {
    best = pull_joint_from(reference, body, lock, start, total, q, d, j);
  }
  pulling_joint_ = j + 1;
  pulled_ = best.pulled;
  pulled_steps_ = best.steps;
  pull_stop_ = best.stop;
  out.insert(out.end(), best.waypoints.begin(), best.waypoints.end());
  q = best.q;
  d = best.d;
}

std::string Planner::describe_stuck(const Polyline& reference, double d, const Eigen::VectorXd& q,
                           const std::string& problem) const {
  const double tip = reference.arc.back() - d;
  std::ostringstream out;
  out.precision(3);
  out << "pull-back stuck after " << d << " m of retraction with the tool tip ";
  const WallCrossing* beyond = nullptr;
  for (const WallCrossing& c : crossings_) {
    if (c.arc < tip) beyond = &c;
  }
  if (beyond) {
    out << "beyond " << scene_.obstacles[beyond->obstacle].name;
  } else {
    out << "before every wall";
  }
  out << ": " << problem;
  std::vector<int> at_limit;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointLimit& l = scene_.robot.limits[static_cast<std::size_t>(i)];
    if (q[i] <= l.lower + 1e-6 || q[i] >= l.upper - 1e-6) at_limit.push_back(static_cast<int>(i) + 1);
  }
  for (std::size_t k = 0; k < at_limit.size(); ++k) out << (k == 0 ? "; at its limit: J" : ", J") << at_limit[k];
  return out.str();
}

}  // namespace rrsim::detail
