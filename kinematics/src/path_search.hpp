#pragma once
/// @file
/// The planner's search for one scene and one goal (plan_path(), path_planner.hpp): its state and
/// its three parts, each in a file of its own: the pull-back that drives the retraction
/// (pull_back.cpp), the body following its own track at each retraction, a least-squares fit
/// (body_tracking.cpp), and the joint-space connections and shortening (path_search.cpp). Private
/// to the kinematics layer.

#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_planner.hpp"

#include "segment_proofs.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <random>
#include <string>
#include <vector>

namespace rrsim::detail {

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

/// The planner's state for one scene.
class Planner {
 public:
  Planner(const Scene& scene, const PathOptions& options)
      : scene_(scene), options_(options), search_motion_(options.motion), ws_(scene.robot), rng_(options.seed),
        checks_left_(options.max_checks), levers_(motion_levers(scene.robot)) {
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

  /// Connects qa to qb by straight segments, appending the waypoints after qa (qb last); each
  /// proven under `keeping` where given (MotionOptions::clearance), else the search's options.
  bool connect(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, int depth, std::vector<Eigen::VectorXd>& out,
               const MotionOptions* keeping = nullptr);

  /// The pull-back from `goal`: the retraction waypoints, goal first.
  bool pull_back(const Eigen::VectorXd& goal, std::vector<Eigen::VectorXd>& out);

  /// The pull-back by least motion (PathOptions::retraction least_motion): from `goal`, steps of
  /// the least joint motion under which the body's first crossing of a wall moves back along the
  /// body (the later crossings by PathOptions::later_feed of it) while every link keeps 2 mm
  /// (then, where no motion does, 1 mm) above the margin from the obstacles and the other links and every joint stays off
  /// its limits, each moving no robot point more than 2 cm and proven; until the body crosses no
  /// wall. No track is followed: the body goes where the clearance lets it. Steered
  /// (Retraction::steered_least_motion): the joints before the first wall aim along the feed
  /// check's way through it while it lasts. The retraction waypoints, goal first (slide_back.cpp).
  bool slide_back(const Eigen::VectorXd& goal, std::vector<Eigen::VectorXd>& out);

  /// The retraction the arm follows best with joint held_joint_ held at turned[held_joint_]: a
  /// golden-section search over d in [from, from + 2 step] (each trial a track() from `turned`);
  /// the configuration reached there into `reached_q`.
  double followed_retraction(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
                             const Eigen::VectorXd& start, double total, const Eigen::VectorXd& turned, double from,
                             Eigen::VectorXd& reached_q);

  /// q with joint j turned by at most `turn` towards `sign`: to its start angle when that lies
  /// that way, else to its limit.
  Eigen::VectorXd turned_joint(const Eigen::VectorXd& q, const Eigen::VectorXd& start, int j, double sign, double turn) const;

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
                            const Eigen::VectorXd& start, double total, const Eigen::VectorXd& q0, double d0, int j);

  /// The pulling joint's share of the retraction (PathOptions::pull_joint), from (q, d): that joint
  /// pulls (pull_joint_from()); with pull_joint -1 each joint before the first wall pulls in turn
  /// and the one that retracts the arm furthest is taken. Appends the waypoints and advances q and
  /// d; sets pulling_joint_, pulled_, pulled_steps_ and pull_stop_.
  void pull_by_joint(const Polyline& reference, const std::vector<BodyPoint>& body, double lock,
                     const Eigen::VectorXd& start, double total, Eigen::VectorXd& q, double& d,
                     std::vector<Eigen::VectorXd>& out);

  /// From q towards `target` along the straight joint-space line, each point pushed off the
  /// obstacles by the contact rows, each step keeping the room of PathOptions::free_clearance
  /// where its ends have it (clear_step()); appends the waypoints (target last) and returns
  /// whether it arrived, or gives up to connect() for the rest (keeping that room first).
  bool relax(const Eigen::VectorXd& from, const Eigen::VectorXd& target, std::vector<Eigen::VectorXd>& out);

  /// Whether relax() may take the motion qa -> qb, given whether each keeps the room
  /// (has_room()): proven to keep PathOptions::free_clearance above the margin where both do,
  /// else valid; and, where qa keeps it, qb too (or qb is the start, `target`, which may have less).
  bool clear_step(const Eigen::VectorXd& qa, bool qa_room, const Eigen::VectorXd& qb, bool qb_room, bool qb_is_target);

  /// Connects qa to qb by tree_connect() (tree_connect.hpp), appending the waypoints after qa
  /// (qb last); on failure sets the last problem.
  bool tree_connection(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, std::vector<Eigen::VectorXd>& out);

  /// Replaces each segment of `path` that certify_motion() does not prove by connect(), or else
  /// tree_connection(), between its ends; false when one of them finds none.
  bool prove_segments(std::vector<Eigen::VectorXd>& path);

  /// `path` shortened (PathOptions::shorten, path_shortcut.hpp): a straight segment replaces a run
  /// of waypoints where certify_motion() proves it keeping at least the least clearance of the
  /// path's own segments (as the search measures it: a mesh's conservative primitives stand for
  /// it). Unchanged where a segment of `path` is not proven itself; where the deadline passes, the
  /// part shortened by then and the rest as planned (every join after it refused: still proven); the
  /// same where `stop` passes first.
  std::vector<Eigen::VectorXd> shortened(const std::vector<Eigen::VectorXd>& path, const Deadline& stop);

  /// Pushes the waypoints of `path` that keep less than PathOptions::free_clearance above the
  /// margin off the obstacles they are near (the least joint motion that lifts the distances near
  /// that room to it, push_off()), and inserts such a pushed waypoint where a motion comes closer between its ends
  /// than they do. A change is kept only where both its new motions are proven and each keeps at
  /// least what the motion it replaces kept (or that room), so the path's least clearance never
  /// falls; the start and the goal stay. Returns how many waypoints were pushed or inserted
  /// (path_clearance.cpp).
  int raise_clearance(std::vector<Eigen::VectorXd>& path);

  std::string stuck() const { return stuck_; }
  /// Metres of retraction pull_back() proved before it stopped (all of it when it came through).
  double stuck_retraction() const { return stuck_retraction_; }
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
  const SegmentProofs& proofs() const { return proofs_; }
  /// certify_path() of `path` as the final check (measure()) runs it, with `clearance` metres
  /// above the margin asked (MotionOptions::clearance).
  PathCertificate certify_final(const std::vector<Eigen::VectorXd>& path, double clearance = 0.0) {
    MotionOptions motion = options_.motion;
    motion.clearance = clearance;
    return certify_path(scene_, ws_, path, motion);
  }

  /// Whether q keeps PathOptions::free_clearance above the margin from the obstacles (the
  /// search's primitives); false when that is 0.
  bool has_room(const Eigen::VectorXd& q) {
    return options_.free_clearance > 0.0 && obstacle_clearance(q) >= scene_.solver.margin + options_.free_clearance;
  }

  /// Least obstacle clearance at q (the search's primitives), metres.
  double obstacle_clearance(const Eigen::VectorXd& q) {
    return check_configuration(scene_, ws_, q, {.require_goal = false, .require_passages = false, .meshes = false})
        .min_clearance;
  }

  /// The search's motion options, proving that room all along (MotionOptions::clearance).
  MotionOptions keeping_room() const {
    MotionOptions keeping = search_motion_;
    keeping.clearance = options_.free_clearance;
    return keeping;
  }

  bool valid(const Eigen::VectorXd& q) {
    return check_configuration(scene_, ws_, q, {.require_goal = false, .require_passages = false, .meshes = false}).valid;
  }

 private:
  void report(const std::string& what);

  /// Moves q, whose least obstacle clearance is `clearance`, off the obstacles towards the room of
  /// PathOptions::free_clearance, keeping it valid: steps of the least joint motion under which
  /// every linearised link-obstacle distance near that room reaches it (or the highest level all
  /// can reach) and no two links come closer below it. True when its clearance rose (updated).
  bool push_off(Eigen::VectorXd& q, double& clearance);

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

  Parking parking(const Polyline& reference, double lock, double d) const;

  /// The body-following cost at q (FK into ws_), and with `derivatives` its Gauss-Newton H and g.
  double cost(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
              const Eigen::VectorXd& previous, double d, const Eigen::VectorXd& q, bool derivatives,
              Eigen::MatrixXd& H, Eigen::VectorXd& g, double start_pull, double previous_pull);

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
  bool opening_residual(const Polyline& reference, const WallCrossing& c, double d, double delta, Vec3& r);

  /// Into jacobian_: d p / d q of the point p on link `link` (columns beyond it zero).
  void point_jacobian(int link, const Vec3& p);

  /// Largest distance at q of a body point that should be in an opening from the wall's plane
  /// where it should cross it: how far the body lags behind its sliding.
  double opening_lag(const Polyline& reference, double d, const Eigen::VectorXd& q);

  /// Into near_: the contact rows of contacts_ within kNearContact of their limit at q. One step
  /// moves no link that far, and a row left out that would have been met only costs the step (its
  /// motion is proven anyway), so the many far rows need not be evaluated at every iteration.
  void select_near(const Eigen::VectorXd& q);

  /// -A^-1 b for the symmetric positive definite A of track() (destroyed): Cholesky as plain loops
  /// (dense_cholesky.hpp), Eigen's LDLT only should round-off leave A not positive definite.
  static Eigen::VectorXd solve_damped(Eigen::MatrixXd& A, const Eigen::VectorXd& b);

  /// Levenberg-Marquardt on the body-following least squares at retraction d, from q (the held
  /// joint stays where it is); returns the cost reached.
  double track(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
             double d, Eigen::VectorXd& q, double start_pull, double previous_pull);

  std::string describe_stuck(const Polyline& reference, double d, const Eigen::VectorXd& q,
                             const std::string& problem) const;

  const Scene& scene_;
  const PathOptions& options_;
  // The search lets a mesh's conservative primitives stand for it; measure() checks the mesh too.
  MotionOptions search_motion_;
  SegmentProofs proofs_;
  KinematicsWorkspace ws_;
  std::mt19937_64 rng_;
  int checks_left_ = 0;
  std::vector<double> levers_;  ///< motion_levers() of the robot: the motion proof's bound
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
  double stuck_retraction_ = 0.0;  ///< of the last pull_back()
  int pulled_steps_ = 0;           ///< in that many steps
  bool expired_ = false;

  bool out_of_time() {
    expired_ = expired_ || options_.deadline.expired();
    return expired_;
  }
};

}  // namespace rrsim::detail
