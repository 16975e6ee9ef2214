#include "path_search.hpp"

#include "rrsim/kinematics/path_shortcut.hpp"
#include "rrsim/kinematics/tree_connect.hpp"

#include <algorithm>
#include <limits>

namespace rrsim::detail {

/// Connects qa to qb by straight segments, appending the waypoints after qa (qb last).
bool Planner::connect(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int depth, std::vector<Eigen::VectorXd>& out,
                      const MotionOptions* keeping) {
  const MotionOptions& motion = keeping ? *keeping : search_motion_;
  report("connecting, " + std::to_string(out.size()) + " waypoints");
  if (out_of_time()) return false;
  if (checks_left_ <= 0) {
    if (last_problem_.empty()) last_problem_ = "gave up after " + std::to_string(options_.max_checks) + " segment checks";
    return false;
  }
  --checks_left_;
  const MotionCheck check = proofs_.certify(scene_, ws_, qb, qa, motion);  // as the final path runs it
  if (check.valid) {
    out.push_back(qb);
    return true;
  }
  if (depth <= 0) {
    last_problem_ = check.problem;
    return false;
  }
  const Eigen::VectorXd mid = 0.5 * (qa + qb);
  const double spread = 0.5 * (qb - qa).cwiseAbs().maxCoeff() + 0.05;
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int attempt = 0; attempt <= options_.perturbation_tries; ++attempt) {
    Eigen::VectorXd m = mid;
    if (attempt > 0) {
      for (Eigen::Index i = 0; i < m.size(); ++i) m[i] += spread * 0.5 * noise(rng_);
      clamp_limits(m);
    }
    if (!valid(m)) continue;
    std::vector<Eigen::VectorXd> trial;
    if (connect(qa, m, depth - 1, trial, keeping) && connect(m, qb, depth - 1, trial, keeping)) {
      out.insert(out.end(), trial.begin(), trial.end());
      return true;
    }
    if (attempt == 0 && depth <= 1) break;
  }
  if (last_problem_.empty()) last_problem_ = check.problem;
  return false;
}

/// From q towards `target` along the straight joint-space line, each point pushed off the
/// obstacles by the contact rows, each step keeping the room of PathOptions::free_clearance where
/// its ends have it; appends the waypoints (target last) and returns whether it arrived, or gives
/// up to connect() for the rest (keeping that room first).
bool Planner::relax(const Eigen::VectorXd& from, const Eigen::VectorXd& target, std::vector<Eigen::VectorXd>& out) {
  // No body is followed, but the openings' terms of cost() still pull the body points that were
  // in them towards `none`'s one point, the world origin: that draws the arm in as it straightens.
  // Without them paper14's path is longer and closer (14.5 rad and 3.0 mm, against 13.9 and 3.6).
  const Polyline none{{Vec3::Zero()}, {0.0}};
  const std::vector<BodyPoint> no_body;
  Eigen::VectorXd q = from;
  double alpha = 0.0, h = 0.1;
  // Whether q and the target keep the room (has_room()), each measured once.
  bool q_room = has_room(q);
  const bool target_room = has_room(target);
  while (true) {
    report("straightening towards the start, " + std::to_string(out.size()) + " waypoints");
    if (out_of_time()) return false;
    if (clear_step(q, q_room, target, target_room, true)) {
      out.push_back(target);
      return true;
    }
    if (h < 1e-3 || alpha >= 1.0) break;
    const double a = std::min(1.0, alpha + h);
    const Eigen::VectorXd aim = from + a * (target - from);
    Eigen::VectorXd next = q;
    track(none, no_body, 0.0, aim, 0.0, next, 1.0, 0.0);
    const bool next_room = has_room(next);
    if (clear_step(q, q_room, next, next_room, false)) {
      out.push_back(next);
      q = next;
      q_room = next_room;
      alpha = a;
      h = std::min(0.1, 1.5 * h);
    } else {
      h *= 0.5;
    }
  }
  // No step keeps the room: first a connection that keeps it (where both ends have it), on half
  // the checks left, then any; what the first found wrong is not the failure's to report.
  if (q_room && target_room) {
    const MotionOptions keeping = keeping_room();
    const int checks = checks_left_;
    const std::string problem = last_problem_;
    checks_left_ = checks / 2;
    std::vector<Eigen::VectorXd> kept;
    const bool connected = connect(q, target, options_.max_depth, kept, &keeping);
    checks_left_ += checks - checks / 2;
    if (connected) {
      out.insert(out.end(), kept.begin(), kept.end());
      return true;
    }
    last_problem_ = problem;
  }
  return connect(q, target, options_.max_depth, out);
}

bool Planner::clear_step(const Eigen::VectorXd& qa, bool qa_room, const Eigen::VectorXd& qb, bool qb_room,
                         bool qb_is_target) {
  if (qa_room && !qb_room && !qb_is_target) return false;
  // Proven as the final path runs it, from qb to qa.
  return proofs_.certify(scene_, ws_, qb, qa, qa_room && qb_room ? keeping_room() : search_motion_).valid;
}

/// Connects qa to qb by tree_connect() (tree_connect.hpp), appending the waypoints after qa
/// (qb last); on failure sets the last problem.
bool Planner::tree_connection(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, std::vector<Eigen::VectorXd>& out) {
  report("connecting by random trees");
  TreeConnectOptions tree;
  tree.max_checks = options_.tree_checks;
  tree.seed = options_.seed;
  tree.motion = search_motion_;
  tree.deadline = options_.deadline;
  const TreeConnectResult found = tree_connect(scene_, ws_, qa, qb, tree);
  expired_ = expired_ || found.expired;
  if (!found.found) {
    last_problem_ += "; then " + found.failure;
    return false;
  }
  out.insert(out.end(), found.waypoints.begin() + 1, found.waypoints.end());
  return true;
}

/// Replaces each segment of `path` that certify_motion() does not prove by connect(), or else
/// tree_connection(), between its ends; false when one of them finds none.
bool Planner::prove_segments(std::vector<Eigen::VectorXd>& path) {
  std::vector<Eigen::VectorXd> proven{path.front()};
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (out_of_time()) return false;
    if (certify_motion(scene_, ws_, path[k], path[k + 1], search_motion_).valid) {
      proven.push_back(path[k + 1]);
      continue;
    }
    std::vector<Eigen::VectorXd> piece;
    checks_left_ = options_.max_checks;
    if (!connect(path[k], path[k + 1], options_.max_depth, piece)) {
      piece.clear();
      if (options_.tree_checks <= 0 || !tree_connection(path[k], path[k + 1], piece)) return false;
    }
    proven.insert(proven.end(), piece.begin(), piece.end());
  }
  path = std::move(proven);
  return true;
}

std::vector<Eigen::VectorXd> Planner::shortened(const std::vector<Eigen::VectorXd>& path, const Deadline& stop) {
  report("shortening the path");
  double floor = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const MotionCheck* kept = proofs_.find(scene_, path[k], path[k + 1], search_motion_);
    const MotionCheck check = kept ? *kept : proofs_.certify(scene_, ws_, path[k], path[k + 1], search_motion_);
    if (!check.valid) return path;
    floor = std::min(floor, check.min_clearance);
  }
  std::vector<Eigen::VectorXd> shorter = shortcut_path(path, [&](std::size_t a, std::size_t b) {
    if (out_of_time() || stop.expired()) return false;
    report("shortening the path");
    const MotionCheck check = proofs_.certify(scene_, ws_, path[a], path[b], search_motion_);
    return check.valid && check.min_clearance >= floor;
  });
  return shorter;
}

void Planner::report(const std::string& what) {
  phase_ = what;
  if (options_.progress) options_.progress(what);
}

}  // namespace rrsim::detail
