#include "rrsim/kinematics/path_planner.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/middle_configurations.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_shortcut.hpp"
#include "rrsim/kinematics/tool_orientation_hold.hpp"
#include "rrsim/kinematics/tree_connect.hpp"

#include "dense_cholesky.hpp"
#include "normal_equations.hpp"
#include "segment_proofs.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace rrsim {
namespace {

using Clock = std::chrono::steady_clock;

/// A point of the body: on link `link` (1..n), `offset` metres from its proximal joint,
/// at arc length `arc` from J1.
struct BodyPoint {
  int link = 1;
  double offset = 0.0;
  double arc = 0.0;
};

/// A polyline with cumulative arc length.
struct Polyline {
  std::vector<Vec3> points;
  std::vector<double> arc;

  Vec3 at(double s) const {
    if (s <= 0.0) return points.front();
    if (s >= arc.back()) return points.back();
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    const std::size_t k = static_cast<std::size_t>(it - arc.begin());
    const double span = arc[k] - arc[k - 1];
    const double f = span > 0.0 ? (s - arc[k - 1]) / span : 0.0;
    return points[k - 1] + f * (points[k] - points[k - 1]);
  }
};

/// Walls of the scene that the goal polyline crosses inside their extent, with the arc length
/// where it first does.
struct WallCrossing {
  std::size_t obstacle = 0;
  double arc = 0.0;
  double half_thickness = 0.0;  ///< of a thick wall (its window spans +- this); 0 for a thin one
  Vec3 slide = Vec3::Zero();    ///< a gap's slot direction, along which the crossing may slide; 0 for a hole
  /// Weights the residual of a window point: the wall's normal in full (how far the body has slid
  /// through), the rest of the plane by sqrt(centering) (towards the goal's crossing), a gap's
  /// slot direction not at all.
  Eigen::Matrix3d weighting = Eigen::Matrix3d::Identity();
};

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

/// The planner's state for one scene.
class Planner {
 public:
  Planner(const Scene& scene, const PathOptions& options)
      : scene_(scene), options_(options), search_motion_(options.motion), ws_(scene.robot), rng_(options.seed), started_(Clock::now()),
        last_report_(started_), checks_left_(options.max_checks) {
    // Every link against every obstacle and every non-adjacent link: one-sided rows, zero while clear.
    const int n = scene.robot.dof();
    for (int link = 1; link <= n; ++link) {
      for (std::size_t o = 0; o < scene.obstacles.size(); ++o) add_contact(contacts_, scene, o, link, options.contact_gap);
      for (int other = 0; other + 2 <= link; ++other) add_self_contact(contacts_, scene, other, link, options.contact_gap);
    }
    contact_residual_.resize(contacts_.rows());
    contact_jacobian_.resize(contacts_.rows(), n);
    jacobian_.resize(3, n);
    pull_.resize(n);
    search_motion_.meshes = false;
  }

  /// Connects qa to qb by straight segments, appending the waypoints after qa (qb last).
  bool connect(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int depth, std::vector<Eigen::VectorXd>& out) {
    report("connecting, " + std::to_string(out.size()) + " waypoints");
    if (out_of_time()) return false;
    if (checks_left_ <= 0) {
      if (last_problem_.empty()) last_problem_ = "gave up after " + std::to_string(options_.max_checks) + " segment checks";
      return false;
    }
    --checks_left_;
    const MotionCheck check = proofs_.certify(scene_, ws_, qb, qa, search_motion_);  // as the final path runs it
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
      if (connect(qa, m, depth - 1, trial) && connect(m, qb, depth - 1, trial)) {
        out.insert(out.end(), trial.begin(), trial.end());
        return true;
      }
      if (attempt == 0 && depth <= 1) break;
    }
    if (last_problem_.empty()) last_problem_ = check.problem;
    return false;
  }

  /// The pull-back from `goal`: the retraction waypoints, goal first.
  bool pull_back(const Eigen::VectorXd& goal, std::vector<Eigen::VectorXd>& out) {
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
      for (std::size_t k = 0; k + 1 < reference.points.size(); ++k) {
        const double sa = wall->normal.dot(reference.points[k] - wall->center);
        const double sb = wall->normal.dot(reference.points[k + 1] - wall->center);
        if (sa * sb > 0.0 || sa == sb) continue;
        const double f = sa / (sa - sb);
        const Vec3 x = reference.points[k] + f * (reference.points[k + 1] - reference.points[k]);
        if (!inside_extent(*wall, x)) continue;
        WallCrossing crossing{o, reference.arc[k] + f * (reference.arc[k + 1] - reference.arc[k])};
        const std::size_t nearest = nearest_opening(*wall, x);
        const Opening* opening = nearest < wall->openings.size() ? &wall->openings[nearest] : nullptr;
        if (opening && is_thick(*wall, *opening, chain.radius)) crossing.half_thickness = wall->thickness / 2;
        if (opening && opening->type == OpeningType::gap) crossing.slide = wall->v;
        const Eigen::Matrix3d along = wall->normal * wall->normal.transpose();
        crossing.weighting = along + std::sqrt(options_.centering) *
                                         (Eigen::Matrix3d::Identity() - along - crossing.slide * crossing.slide.transpose());
        crossings_.push_back(crossing);
        break;
      }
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
        return false;
      }
    }
    return true;
  }

  /// The retraction the arm follows best with joint held_joint_ held at turned[held_joint_]: a
  /// golden-section search over d in [from, from + 2 step] (each trial a track() from `turned`);
  /// the configuration reached there into `reached_q`.
  double followed_retraction(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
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
  Eigen::VectorXd turned_joint(const Eigen::VectorXd& q, const Eigen::VectorXd& start, int j, double sign, double turn) const {
    const JointLimit& limit = scene_.robot.limits[static_cast<std::size_t>(j)];
    const double end = sign > 0.0 ? (start[j] > q[j] ? start[j] : limit.upper) : (start[j] < q[j] ? start[j] : limit.lower);
    Eigen::VectorXd turned = q;
    turned[j] = std::abs(end - q[j]) <= turn ? end : q[j] + std::copysign(turn, end - q[j]);
    return turned;
  }

  /// What one joint pulls from (q, d) (pull_joint_from()): where the arm is then, the waypoints
  /// after q, the metres of retraction it drove, in how many steps, and why it stopped.
  struct JointPull {
    Eigen::VectorXd q;
    double d = 0.0;
    std::vector<Eigen::VectorXd> waypoints;
    double pulled = 0.0;
    int steps = 0;
    std::string stop;
  };

  /// Joint j pulls the arm back from (q, d): it turns towards its start angle (the other way when
  /// that retracts nothing) and is held there while the rest of the arm follows, at the
  /// retraction it follows best; each step gains at least kLeastGain, keeps the lag within its
  /// limit and is proven, and a failing step is retried with half the turn.
  JointPull pull_joint_from(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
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
  void pull_by_joint(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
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

  /// From q towards `target` along the straight joint-space line, each point pushed off the
  /// obstacles by the contact rows; appends the waypoints (target last) and returns whether it
  /// arrived, or gives up to connect() for the rest.
  bool relax(const Eigen::VectorXd& from, const Eigen::VectorXd& target, std::vector<Eigen::VectorXd>& out) {
    const Polyline none{{Vec3::Zero()}, {0.0}};
    const std::vector<BodyPoint> no_body;
    Eigen::VectorXd q = from;
    double alpha = 0.0, h = 0.1;
    while (true) {
      report("straightening towards the start, " + std::to_string(out.size()) + " waypoints");
      if (out_of_time()) return false;
      if (proofs_.certify(scene_, ws_, target, q, search_motion_).valid) {
        out.push_back(target);
        return true;
      }
      if (h < 1e-3 || alpha >= 1.0) break;
      const double a = std::min(1.0, alpha + h);
      const Eigen::VectorXd aim = from + a * (target - from);
      Eigen::VectorXd next = q;
      track(none, no_body, 0.0, aim, 0.0, next, 1.0, 0.0);
      if (proofs_.certify(scene_, ws_, next, q, search_motion_).valid) {
        out.push_back(next);
        q = next;
        alpha = a;
        h = std::min(0.1, 1.5 * h);
      } else {
        h *= 0.5;
      }
    }
    return connect(q, target, options_.max_depth, out);
  }

  /// Connects qa to qb by tree_connect() (tree_connect.hpp), appending the waypoints after qa
  /// (qb last); on failure sets the last problem.
  bool tree_connection(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, std::vector<Eigen::VectorXd>& out) {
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
  bool prove_segments(std::vector<Eigen::VectorXd>& path) {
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

  /// `path` shortened (PathOptions::shorten, path_shortcut.hpp): a straight segment replaces a run
  /// of waypoints where certify_motion() proves it keeping at least the least clearance of the
  /// path's own segments (as the search measures it: a mesh's conservative primitives stand for
  /// it). Unchanged where a segment of `path` is not proven itself, or when the deadline passes.
  std::vector<Eigen::VectorXd> shortened(const std::vector<Eigen::VectorXd>& path) {
    report("shortening the path");
    double floor = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const MotionCheck* kept = proofs_.find(scene_, path[k], path[k + 1], search_motion_);
      const MotionCheck check = kept ? *kept : proofs_.certify(scene_, ws_, path[k], path[k + 1], search_motion_);
      if (!check.valid) return path;
      floor = std::min(floor, check.min_clearance);
    }
    std::vector<Eigen::VectorXd> shorter = shortcut_path(path, [&](std::size_t a, std::size_t b) {
      if (out_of_time()) return false;
      report("shortening the path");
      const MotionCheck check = proofs_.certify(scene_, ws_, path[a], path[b], search_motion_);
      return check.valid && check.min_clearance >= floor;
    });
    return expired_ ? path : shorter;
  }

  std::string stuck() const { return stuck_; }
  /// Metres of retraction the pulling joint drove, and why it stopped (pull_by_joint()).
  double pulled() const { return pulled_; }
  int pulling_joint() const { return pulling_joint_; }
  int pulled_steps() const { return pulled_steps_; }
  std::string pull_stop() const { return pull_stop_; }
  /// Whether the deadline stopped the planner, and what it was doing then.
  bool expired() const { return expired_; }
  std::string phase() const { return phase_; }
  std::string last_problem() const { return last_problem_; }
  /// The valid motion proofs of the search, each in the direction of the final path.
  const detail::SegmentProofs& proofs() const { return proofs_; }
  /// certify_path() of `path` as the final check (measure()) runs it.
  PathCertificate certify_final(const std::vector<Eigen::VectorXd>& path) {
    return certify_path(scene_, ws_, path, options_.motion);
  }

  bool valid(const Eigen::VectorXd& q) {
    return check_configuration(scene_, ws_, q, {.require_goal = false, .require_passages = false, .meshes = false}).valid;
  }

 private:
  void report(const std::string& what) {
    phase_ = what;
    if (!options_.progress) return;
    const auto now = Clock::now();
    if (now - last_report_ < std::chrono::seconds(1)) return;
    last_report_ = now;
    options_.progress(what);
  }

  void clamp_limits(Eigen::VectorXd& q) const {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const JointLimit& l = scene_.robot.limits[static_cast<std::size_t>(i)];
      q[i] = std::clamp(q[i], l.lower, l.upper);
    }
  }

  /// Where the body that is no longer followed goes, a hairpin as long as that part of the body:
  /// from J1 up the base's axis for `rise`, across to the point as high above the polyline's
  /// point at `lock`, and down to it (so that the two legs keep that point's distance from the
  /// axis apart). Until the body is long enough for it, the legs are shorter than the body.
  struct Parking {
    bool valid = false;
    Polyline curve;
    Vec3 at(double s) const { return curve.at(s); }
  };

  Parking parking(const Polyline& reference, double lock, double d) const {
    Parking park;
    const Vec3 j1 = reference.points.front();
    const Vec3 base = scene_.robot.base.translation();
    const Vec3 up = (j1 - base).norm() > 1e-9 ? Vec3((j1 - base).normalized()) : Vec3(scene_.robot.base.linear().col(2));
    const Vec3 end = reference.at(std::max(lock, 0.0));
    const double height = up.dot(end - j1);
    const Vec3 across = (end - j1) - height * up;
    const double length = std::max(lock, 0.0) + d;
    // rise + |across| + (rise - height) = length.
    const double rise = std::max({0.5 * (length - across.norm() + height), height, 0.0});
    const std::vector<Vec3> corners{j1, j1 + rise * up, j1 + rise * up + across, end};
    for (const Vec3& c : corners) {
      park.curve.arc.push_back(park.curve.points.empty() ? 0.0 : park.curve.arc.back() + (c - park.curve.points.back()).norm());
      park.curve.points.push_back(c);
    }
    park.valid = across.norm() > 1e-9;
    return park;
  }

  /// The body-following cost at q (FK into ws_), and with `derivatives` its Gauss-Newton H and g.
  double cost(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
              const Eigen::VectorXd& previous, double d, const Eigen::VectorXd& q, bool derivatives,
              Eigen::MatrixXd& H, Eigen::VectorXd& g, double start_pull, double previous_pull) {
    const Chain& chain = scene_.robot;
    const double nu2 = previous_pull * previous_pull;
    constexpr double kBlend = 0.1;  // metres over which a body point's weight fades
    forward_kinematics(chain, ws_, q);
    // A joint whose own point is no longer followed is free: it is pulled harder towards the start.
    const int n = chain.dof();
    for (int j = 0; j < n; ++j) {
      const std::size_t js = static_cast<std::size_t>(j);
      const double followed = body.empty() ? 1.0 : smoothstep((joint_arc_[js] - d - lock) / kBlend);
      pull_[j] = start_pull * start_pull + options_.free_pull * options_.free_pull * (1.0 - followed);
    }
    double f = (pull_.array() * (q - start).array().square()).sum() + nu2 * (q - previous).squaredNorm();
    if (derivatives) {
      H.setZero();
      H.diagonal() = pull_.array() + nu2;
      g = (pull_.array() * (q - start).array()).matrix() + nu2 * (q - previous);
    }
    const Parking park = body.empty() || options_.park_weight <= 0.0 ? Parking{} : parking(reference, lock, d);
    const double park_ramp = smoothstep(d / options_.park_ramp);
    for (const BodyPoint& b : body) {
      const double target_arc = b.arc - d;
      // The part beyond the last wall (the wrist and tool) trails: followed only weakly, so that it
      // can straighten to come back through the last opening.
      const double trailing = b.arc > trail_arc_ ? options_.trail_weight : 1.0;
      const double share = smoothstep((target_arc - lock) / kBlend);
      const double followed = options_.follow_weight * trailing * share;
      const double parked = park.valid ? options_.park_weight * park_ramp * (1.0 - share) : 0.0;
      const double w = followed + parked;
      if (w <= 0.0) continue;
      const std::size_t li = static_cast<std::size_t>(b.link);
      const Vec3 p = ws_.points[li] + b.offset * ws_.rotations[li].col(2);
      const Vec3 target = parked > 0.0 ? Vec3((followed * reference.at(target_arc) + parked * park.at(b.arc)) / w)
                                       : reference.at(target_arc);
      const Vec3 r = p - target;
      f += w * r.squaredNorm();
      if (!derivatives) continue;
      jacobian_.setZero();
      for (int j = 0; j < b.link; ++j) {
        jacobian_.col(j) = ws_.joint_axes[static_cast<std::size_t>(j)].cross(p - ws_.points[static_cast<std::size_t>(j) + 1]);
      }
      detail::add_normal_terms(H, g, jacobian_, r, w, b.link);
    }
    for (const WallCrossing& c : crossings_) {
      for (const double delta : window(c)) {
        Vec3 r;
        if (!opening_residual(reference, c, d, delta, r)) continue;
        const double w = options_.opening_weight;
        f += w * r.squaredNorm();
        if (!derivatives) continue;
        point_jacobian(window_link_, window_point_);
        for (int j = 0; j < window_link_; ++j) jacobian_.col(j) = Vec3(c.weighting * jacobian_.col(j));
        detail::add_normal_terms(H, g, jacobian_, r, w, window_link_);
      }
    }
    if (near_.rows() > 0) {
      evaluate_residual(near_, ws_, contact_residual_);
      const double wc = options_.contact_weight;
      f += wc * contact_residual_.squaredNorm();
      if (derivatives && contact_residual_.minCoeff() < 0.0) {
        evaluate_jacobian(near_, chain, ws_, contact_jacobian_);
        detail::add_normal_terms(H, g, contact_jacobian_, contact_residual_, wc, contact_jacobian_.cols());
      }
    }
    if (derivatives) detail::mirror_upper(H);
    return f;
  }

  /// Arc offsets of a crossing's window: its mid-plane, and both faces of a thick wall.
  struct Window {
    std::array<double, 3> offsets;
    std::size_t count;
    const double* begin() const { return offsets.data(); }
    const double* end() const { return offsets.data() + count; }
  };
  static Window window(const WallCrossing& c) {
    return {{0.0, -c.half_thickness, c.half_thickness}, c.half_thickness > 0.0 ? std::size_t{3} : std::size_t{1}};
  }

  /// At retraction d (FK of q in ws_), the residual of the body point that should be in the opening
  /// of crossing c at arc offset delta: the body point at arc c.arc + d + delta against the goal
  /// body's point at c.arc + delta, weighted by c.weighting. False when that body
  /// point is beyond the tool tip (that part of the arm is back through). Sets window_link_ and
  /// window_point_.
  bool opening_residual(const Polyline& reference, const WallCrossing& c, double d, double delta, Vec3& r) {
    const double sigma = c.arc + d + delta;
    if (sigma > tip_arc_ || sigma < 0.0) return false;
    const int n = scene_.robot.dof();
    int link = 1;
    while (link < n && joint_arc_[static_cast<std::size_t>(link)] <= sigma) ++link;
    const std::size_t li = static_cast<std::size_t>(link);
    window_link_ = link;
    window_point_ = ws_.points[li] + (sigma - joint_arc_[li - 1]) * ws_.rotations[li].col(2);
    r = c.weighting * (window_point_ - reference.at(c.arc + delta));
    return true;
  }

  /// Into jacobian_: d p / d q of the point p on link `link` (columns beyond it zero).
  void point_jacobian(int link, const Vec3& p) {
    jacobian_.setZero();
    for (int j = 0; j < link; ++j) {
      jacobian_.col(j) = ws_.joint_axes[static_cast<std::size_t>(j)].cross(p - ws_.points[static_cast<std::size_t>(j) + 1]);
    }
  }

  /// Largest distance at q of a body point that should be in an opening from the wall's plane
  /// where it should cross it: how far the body lags behind its sliding.
  double opening_lag(const Polyline& reference, double d, const Eigen::VectorXd& q) {
    forward_kinematics(scene_.robot, ws_, q);
    double worst = 0.0;
    for (const WallCrossing& c : crossings_) {
      for (const double delta : window(c)) {
        Vec3 r;
        const Vec3& normal = std::get<Wall>(scene_.obstacles[c.obstacle].shape).normal;
        if (opening_residual(reference, c, d, delta, r) && std::abs(normal.dot(r)) > worst) {
          worst = std::abs(normal.dot(r));
          lag_obstacle_ = c.obstacle;
        }
      }
    }
    return worst;
  }

  /// Into near_: the contact rows of contacts_ within kNearContact of their limit at q. One step
  /// moves no link that far, and a row left out that would have been met only costs the step (its
  /// motion is proven anyway), so the many far rows need not be evaluated at every iteration.
  void select_near(const Eigen::VectorXd& q) {
    constexpr double kNearContact = 0.05;
    forward_kinematics(scene_.robot, ws_, q);
    near_.contacts.clear();
    for (const ContactEquations& c : contacts_.contacts) {
      const Segment link{ws_.points[static_cast<std::size_t>(c.link)], ws_.points[static_cast<std::size_t>(c.link) + 1]};
      const bool far =
          c.obstacle ? keeps_distance(link, *c.obstacle, c.distance + kNearContact)
                     : segment_segment_distance(link, Segment{ws_.points[static_cast<std::size_t>(c.other_link)],
                                                              ws_.points[static_cast<std::size_t>(c.other_link) + 1]})
                               .distance >= c.distance + kNearContact;
      if (!far) near_.contacts.push_back(c);
    }
    contact_residual_.resize(near_.rows());
    contact_jacobian_.resize(near_.rows(), scene_.robot.dof());
  }

  /// -A^-1 b for the symmetric positive definite A of track() (destroyed): Cholesky as plain loops
  /// (dense_cholesky.hpp), Eigen's LDLT only should round-off leave A not positive definite.
  static Eigen::VectorXd solve_damped(Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    const Eigen::VectorXd diagonal = A.diagonal();
    if (detail::cholesky_factor(A)) {
      detail::cholesky_solve(A, x);
      return -x;
    }
    // The factor overwrote the diagonal and the upper triangle; LDLT reads the lower one.
    A.diagonal() = diagonal;
    return -A.ldlt().solve(b);
  }

  /// Levenberg-Marquardt on the body-following least squares at retraction d, from q (the held
  /// joint stays where it is); returns the cost reached.
  double track(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
             double d, Eigen::VectorXd& q, double start_pull, double previous_pull) {
    const int n = scene_.robot.dof();
    const Eigen::VectorXd previous = q;
    Eigen::MatrixXd H(n, n), unused_H;
    Eigen::VectorXd g(n), unused_g;
    // Levenberg damping, m^2 per rad^2; it may grow far: a one-sided contact row met at its edge
    // leaves only tiny steps that lower the cost.
    double lambda = 1e-4;
    select_near(q);
    double f = cost(reference, body, lock, start, previous, d, q, true, H, g, start_pull, previous_pull);
    for (int iteration = 0; iteration < 60 && lambda < 1e9; ++iteration) {
      Eigen::MatrixXd A = H;
      A.diagonal().array() += lambda;
      Eigen::VectorXd b = g;
      // A joint at a limit that the step would push beyond it is held (a bound-constrained step).
      for (int j = 0; j < n; ++j) {
        const JointLimit& l = scene_.robot.limits[static_cast<std::size_t>(j)];
        if (j == held_joint_ || (q[j] <= l.lower + 1e-12 && g[j] > 0.0) || (q[j] >= l.upper - 1e-12 && g[j] < 0.0)) {
          A.row(j).setZero();
          A.col(j).setZero();
          A(j, j) = 1.0;
          b[j] = 0.0;
        }
      }
      Eigen::VectorXd dq = solve_damped(A, b);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > 0.2) dq *= 0.2 / largest;
      Eigen::VectorXd trial = q + dq;
      clamp_limits(trial);
      const double f_trial =
          cost(reference, body, lock, start, previous, d, trial, false, unused_H, unused_g, start_pull, previous_pull);
      if (f_trial < f) {
        q = trial;
        lambda = std::max(1e-7, lambda / 3.0);
        if (f - f_trial < 1e-14 || largest < 1e-9) break;
        f = cost(reference, body, lock, start, previous, d, q, true, H, g, start_pull, previous_pull);
      } else {
        lambda *= 4.0;
      }
    }
    return f;
  }

  std::string describe_stuck(const Polyline& reference, double d, const Eigen::VectorXd& q,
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

  const Scene& scene_;
  const PathOptions& options_;
  // The search lets a mesh's conservative primitives stand for it; measure() checks the mesh too.
  MotionOptions search_motion_;
  detail::SegmentProofs proofs_;
  KinematicsWorkspace ws_;
  std::mt19937_64 rng_;
  Clock::time_point started_, last_report_;
  int checks_left_ = 0;
  std::vector<WallCrossing> crossings_;
  ConstraintEquations contacts_;
  ConstraintEquations near_;  ///< the contacts within kNearContact of their limit where the step began (select_near())
  Eigen::VectorXd contact_residual_;
  Eigen::MatrixXd contact_jacobian_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian_;
  double first_arc_ = 0.0;         ///< arc length of the first wall along the goal's body
  double trail_arc_ = 0.0;         ///< arc length from which the body trails
  double tip_arc_ = 0.0;           ///< arc length of the tool tip from J1
  int window_link_ = 1;            ///< of the last opening_residual()
  std::size_t lag_obstacle_ = 0;   ///< the wall where opening_lag() found the largest lag
  Vec3 window_point_ = Vec3::Zero();
  std::vector<double> joint_arc_;  ///< arc length from J1 of joint J(j+1), j = 0..n-1
  Eigen::VectorXd pull_;           ///< per-joint weight of the pull towards the start
  std::string stuck_, last_problem_, phase_, pull_stop_;
  int held_joint_ = -1;            ///< 0-based joint that track() keeps where it is (-1: none)
  int pulling_joint_ = 0;          ///< 1-based joint that pulled (0: none)
  double pulled_ = 0.0;            ///< metres of retraction the pulling joint drove
  int pulled_steps_ = 0;           ///< in that many steps
  bool expired_ = false;

  bool out_of_time() {
    expired_ = expired_ || options_.deadline.expired();
    return expired_;
  }
};

/// Measures the final path with the motion check of every segment; returns the first problem
/// (empty when every segment and the goal configuration are valid: the path's claim holds).
/// A segment whose very check the search already made (segment_proofs.hpp) takes that proof;
/// `whole`, when given, is the proof of the whole path made already (a blended trajectory's: see
/// blend()).
std::string measure(const Scene& scene, PathResult& result, const MotionOptions& motion,
                    const detail::SegmentProofs& proofs, const MotionCheck* whole = nullptr) {
  KinematicsWorkspace ws(scene.robot);
  std::string problem;
  const ValidityReport goal = check_configuration(scene, ws, result.waypoints.back());
  if (!goal.valid) problem = "the last waypoint is not a valid goal configuration: " + goal.problems.front();
  result.joint_length = result.tool_length = 0.0;
  MotionCheck total;
  total.min_clearance = total.mesh_clearance = std::numeric_limits<double>::infinity();
  if (whole) {
    if (!whole->valid && problem.empty()) problem = "the path fails its proof: " + whole->problem;
    add_check(total, *whole);
  }
  // The tool's path: eight samples over a segment, one over a blended trajectory's chord.
  const int tool_samples = whole ? 1 : 8;
  for (std::size_t k = 0; k + 1 < result.waypoints.size(); ++k) {
    const Eigen::VectorXd& a = result.waypoints[k];
    const Eigen::VectorXd& b = result.waypoints[k + 1];
    if (!whole) {
      const MotionCheck* proven = proofs.find(scene, a, b, motion);
      const MotionCheck check = proven ? *proven : certify_motion(scene, ws, a, b, motion);
      if (!check.valid && problem.empty()) problem = "segment " + std::to_string(k) + " fails: " + check.problem;
      add_check(total, check);
    }
    result.joint_length += (b - a).norm();
    Vec3 previous = tool_pose(scene.robot, a).translation();
    for (int s = 1; s <= tool_samples; ++s) {
      const Eigen::VectorXd q = a + (static_cast<double>(s) / tool_samples) * (b - a);
      forward_kinematics(scene.robot, ws, q);
      result.tool_length += (ws.tool.translation() - previous).norm();
      previous = ws.tool.translation();
    }
  }
  result.min_clearance = total.min_clearance;
  result.mesh_clearance = total.mesh_clearance;
  result.motion_samples = total.samples;
  return problem;
}

/// The path's time stamps passing its corners at speed (path_blending.hpp): its waypoints, proven
/// by measure(), become the blended trajectory's samples. The blends are proven afresh; the other
/// chords lie on the path's segments, so the path's proof holds for them, and its least clearance
/// and configurations measured count with the blends'. Unchanged where some blend is not proven.
void blend(const Scene& scene, const PathOptions& options, Planner& planner, PathResult& result) {
  const auto started = Clock::now();
  BlendOptions blending = options.blending;
  blending.deadline = options.deadline;
  const BlendedTrajectory blended = blend_corners(
      result.waypoints, options.timing,
      [&](const std::vector<Eigen::VectorXd>& run) { return planner.certify_final(run); }, blending);
  if (!blended.proven) {
    result.blend_skipped = blended.expired ? "the time ran out while blending" : "a blend could not be proven";
    return;
  }
  MotionCheck proof = blended.proof;
  MotionCheck planned;
  planned.min_clearance = result.min_clearance;
  planned.mesh_clearance = result.mesh_clearance;
  planned.samples = result.motion_samples;
  add_check(proof, planned);
  PathResult sampled = result;
  sampled.waypoints = blended.waypoints;
  sampled.t = blended.t;
  if (!measure(scene, sampled, options.motion, planner.proofs(), &proof).empty()) {
    result.blend_skipped = "the blended trajectory failed its final check";
    return;
  }
  sampled.planned_waypoints = static_cast<int>(result.waypoints.size());
  sampled.corners = blended.corners;
  sampled.stops = blended.stops;
  sampled.slowed_corners = blended.slowed;
  sampled.blend_us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  result = std::move(sampled);
}

}  // namespace

const char* to_string(PathMethod method) {
  return method == PathMethod::pull_back ? "pull-back" : "waypoints";
}

namespace {

/// One planning attempt with these options (plan_path() below may make several).
PathResult plan_once(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options) {
  const auto started = Clock::now();
  if (!scene.start) throw std::invalid_argument("the scene has no start configuration");
  if (goal_q.size() != scene.robot.dof()) {
    throw std::invalid_argument("goal configuration has " + std::to_string(goal_q.size()) + " angles, the robot " +
                                std::to_string(scene.robot.dof()) + " joints");
  }
  PathResult result;
  result.method = to_string(options.method);
  Planner planner(scene, options);
  if (!planner.valid(*scene.start)) throw std::invalid_argument("the start configuration is not valid");
  const Eigen::VectorXd& start = *scene.start;
  std::vector<Eigen::VectorXd> forward;
  bool found = false;
  if (options.method == PathMethod::pull_back) {
    std::vector<Eigen::VectorXd> retraction;
    if (planner.pull_back(goal_q, retraction)) {
      std::vector<Eigen::VectorXd> link;
      bool linked = planner.relax(retraction.back(), start, link);
      if (!linked && !planner.expired() && options.tree_checks > 0) {
        // The straight connection met a local minimum: two random trees go around it.
        link.clear();
        linked = planner.tree_connection(retraction.back(), start, link);
      }
      if (linked) {
        // link runs from the retracted configuration to the start: reverse everything.
        forward.push_back(start);
        for (auto it = link.rbegin() + 1; it != link.rend(); ++it) forward.push_back(*it);
        for (auto it = retraction.rbegin(); it != retraction.rend(); ++it) forward.push_back(*it);
        found = true;
      } else {
        result.failure = "pull-back reached the first wall but found no connection to the start: " +
                         planner.last_problem();
      }
    } else {
      result.failure = planner.stuck();
    }
  } else {
    MiddleConfigurationOptions middle;
    middle.motion = options.motion;
    middle.deadline = options.deadline;
    middle.progress = options.progress;
    MiddleConfigurationPath m = plan_middle_configurations(scene, goal_q, middle);
    found = m.found;
    if (found) {
      forward = std::move(m.waypoints);
    } else if (m.expired) {
      result.status = PathStatus::expired;
      result.failure = "planning the path (" + m.failure + ")";
    } else {
      result.failure = "no middle configurations connect the start to the goal: " + m.failure;
    }
  }
  if (options.method == PathMethod::pull_back && options.pull_joint != 0) {
    result.pull_joint = planner.pulling_joint() > 0 ? planner.pulling_joint() : std::max(options.pull_joint, 0);
    result.pull_joint_retraction = planner.pulled();
    result.pull_joint_stop = planner.pull_stop();
    result.pull_joint_steps = planner.pulled_steps();
  }
  if (planner.expired()) {
    result.status = PathStatus::expired;
    result.failure = "planning the path (" + planner.phase() + ")";
  } else if (found) {
    forward.front() = start;
    forward.back() = goal_q;
    if (options.shorten) {
      const std::size_t planned = forward.size();
      forward = planner.shortened(forward);
      if (forward.size() < planned) result.shortened_from = static_cast<int>(planned);
    }
    if (options.hold_orientation) {
      OrientationHoldOptions hold_options;
      hold_options.motion = options.motion;
      hold_options.max_wrist_turn_per_metre = options.hold_wrist_turn_per_metre;
      const OrientationHold hold = hold_tool_orientation(scene, forward, *options.hold_orientation, hold_options);
      result.orientation_held = hold.held_count;
      result.orientation_inner = hold.inner_count;
      result.orientation_wrist_step = hold.wrist_step;
      result.orientation_wrist_rate = hold.wrist_rate;
      result.orientation_planned_wrist_rate = hold.planned_wrist_rate;
      for (std::size_t k = 1; k + 1 < forward.size(); ++k) {
        result.orientation_deviation += hold.deviation[k] / hold.inner_count;
        result.orientation_planned_deviation += hold.planned_deviation[k] / hold.inner_count;
      }
    }
    // Every path handed out has passed the exact validity test end to end, whatever built it.
    result.waypoints = forward;
    std::string problem = measure(scene, result, options.motion, planner.proofs());
    // The middle configurations check their segments by 1 mm samples; one the proof refuses is
    // replaced by a proven connection between its ends.
    if (!problem.empty() && options.method == PathMethod::waypoints && planner.prove_segments(forward)) {
      result.waypoints = forward;
      problem = measure(scene, result, options.motion, planner.proofs());
    }
    result.status = PathStatus::found;
    result.t = time_parameterise(result.waypoints, options.timing);
    result.corners = static_cast<int>(result.waypoints.size()) - 2;
    result.stops = result.corners;
    if (problem.empty() && options.blend) blend(scene, options, planner, result);
    result.events = path_events(scene, result.waypoints);
    if (!problem.empty()) {
      result.status = PathStatus::stuck;
      result.failure = "the planned path fails its own validity test: " + problem;
    }
  }
  result.plan_us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  return result;
}

/// The pull-back's attempts after the first is stuck: a third of the step (a slower slide finds
/// its way past joints entering thick walls), then also the whole body following its track
/// (its old form; it passes where the openings alone leave the body free to jam), then those
/// with the contact rows' gap halved, and the finer one with it quartered; then the openings
/// weighted far above the track, the last of these letting the body lag further in them.
std::vector<PathOptions> retry_options(const PathOptions& options) {
  std::vector<PathOptions> retries;
  if (options.method != PathMethod::pull_back || !options.retry) return retries;
  PathOptions finer = options;
  finer.step = options.step / 3.0;
  retries.push_back(finer);
  PathOptions whole_body = finer;
  whole_body.follow_weight = 1.0;
  whole_body.opening_weight = 0.01;
  whole_body.max_lag = 0.05;
  retries.push_back(whole_body);
  // Then both with the contact rows keeping half the gap (room to pass a tight place), and the
  // finer slide with a quarter of it.
  for (PathOptions tighter : {finer, whole_body}) {
    tighter.contact_gap = options.contact_gap / 2.0;
    retries.push_back(tighter);
  }
  PathOptions tightest = finer;
  tightest.contact_gap = options.contact_gap / 4.0;
  retries.push_back(tightest);
  // Then the openings weighted a hundred times more than the body's track (the finer slide, half
  // the gap), and a thousand times (a quarter of the gap): the body slides through the openings
  // first and the rest of the arm leaves its track as far as it must. This passes a wall near the
  // base, which the few joints before it can feed only with the body beyond it bending aside.
  PathOptions openings_first = finer;
  openings_first.opening_weight = 100.0 * options.opening_weight;
  openings_first.contact_gap = options.contact_gap / 2.0;
  retries.push_back(openings_first);
  PathOptions openings_only = options;
  openings_only.opening_weight = 1000.0 * options.opening_weight;
  openings_only.contact_gap = options.contact_gap / 4.0;
  retries.push_back(openings_only);
  // Last, the openings first with the body let lag twice as far behind its track there: a body
  // that leaves its track a little more where the wall lies near the base can still be fed
  // through (every step is still proven; the lag only decides when the slide counts as stuck).
  PathOptions lagging = openings_first;
  lagging.max_lag = 2.0 * options.max_lag;
  retries.push_back(lagging);
  return retries;
}

}  // namespace

PathResult plan_path(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options) {
  const auto started = Clock::now();
  PathResult result = plan_once(scene, goal_q, options);
  if (options.method == PathMethod::pull_back) {
    // The retries keep the pulling joint the first attempt chose, rather than choose again.
    PathOptions retried = options;
    if (options.pull_joint < 0 && result.pull_joint > 0) retried.pull_joint = result.pull_joint;
    for (const PathOptions& retry : retry_options(retried)) {
      if (result.status != PathStatus::stuck) break;
      PathResult again = plan_once(scene, goal_q, retry);
      if (again.status != PathStatus::stuck) result = std::move(again);
    }
    // Stuck pulling back: the middle configurations may still reach this goal.
    if (result.status == PathStatus::stuck && options.fallback_to_waypoints) {
      PathOptions middle = options;
      middle.method = PathMethod::waypoints;
      PathResult again = plan_once(scene, goal_q, middle);
      if (again.status == PathStatus::stuck) {
        result.failure += "; then " + again.failure;
      } else {
        result = std::move(again);
      }
    }
  }
  result.plan_us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  return result;
}

}  // namespace rrsim
