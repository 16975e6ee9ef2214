#pragma once
/// @file
/// Path generation (the paper's section IV): a path from the scene's start to a goal
/// solution along which every configuration is valid (spec section 4), as waypoints between
/// which the robot moves linearly in joint space.
///
/// - Pull-back (the paper's method): from the goal solution the arm retreats along its own
///   body (follow the leader) out of the openings. At retraction d the body point at arc
///   c + d + delta from J1 is driven to the goal body's point at arc c + delta, for each wall the
///   goal body crosses at arc c and delta in its window (0, and +-half the thickness of a thick
///   wall): fully along the wall's normal (how far the body has slid through), by `centering`
///   in the wall's plane, not at all along a gap's slot (the link may slide along it). The rest
///   of the body follows its own track weakly: at arc sigma towards the goal polyline's point
///   at sigma - d, weighted by follow_weight w(sigma - d), a smooth step that is 1 from shortly
///   before the first wall on and fades out before it; the joints whose points are thus free
///   are pulled weakly towards the start configuration. Each step is damped Gauss-Newton
///   warm-started from the last waypoint:
///     min_q  sum_k w_k |W_k (p_k(q) - P(sigma_k - d))|^2 + mu^2 |q - q_start|^2,
///   plus one-sided contact rows (constraint_equations.hpp) that keep every link `contact_gap`
///   clear of every obstacle and of the other links, heavily weighted.
///   A step whose segment certify_motion() (motion_certificate.hpp) does not prove is halved. When the tool tip is back on the
///   base's side of the first wall, the arm connects to the start (below). Returned reversed.
///   Pulling joint (PathOptions::pull_joint, the paper's "move one joint before the first
///   obstacle"): by default no single joint pulls; every joint before the first wall feeds the
///   slide. With pull_joint = j, the retraction begins with joint j turning towards its start
///   angle (or, when that retracts nothing, the other way) by pull_joint_step per step, held
///   there, while the rest of the arm follows: the step's retraction d is the one the others
///   follow with the least cost (a golden-section search over d, each trial a damped Gauss-Newton
///   solve with joint j held). When turning j retracts the arm no further (it reached its start
///   angle or its limit, the step gains under 0.1 mm, or its motion is not proven), the slide
///   takes over from there as by default. With pull_joint = -1 the joint is chosen: each joint
///   before the first wall pulls in turn, and the one whose pull retracts the arm furthest is
///   taken (its pull, not a second one, goes on the path).
/// - Pull-back by least motion (PathOptions::retraction least_motion; the last three retries): no
///   track is followed. Each step is the least joint motion under which the body's first crossing
///   of a wall moves back along the body by up to 4 mm (the later crossings by later_feed of that:
///   1, then 0), every link keeps 2 mm above the margin from the obstacles and from the other
///   links (1 mm from the step on where no motion keeps 2), and every joint keeps 0.01 rad from its limits (linearised rows; the least-norm motion
///   that meets them, least_motion.hpp); it moves no robot point more than 2 cm and is proven, or
///   halved. It ends when the body crosses no wall, and connects to the start as above. Where the
///   few joints before a wall by the base cannot feed the body along its track, the body beyond can
///   often make way by moves that no track allows (slide_back.cpp). Steered (steered_least_motion,
///   the last retry): the joints before the first wall aim along the way the feed check's lattice
///   finds to feed the body back through that wall (feed_check.hpp), as far as it goes, each step
///   the least motion off that aim meeting the same rows; where the least motion alone pinches a
///   link against a rim early on, the lattice's way can lead round it.
/// - Waypoints (the paper's method 1): middle configurations, IK at intermediate goals along the
///   goal's threading with linear joint-space motion between them (middle_configurations.hpp).
///   Pull-back falls back to it for a goal it is stuck on (PathOptions::fallback_to_waypoints);
///   PathResult::method then says "waypoints". Its segments are checked by 1 mm samples; one that
///   certify_motion() then refuses is replaced by a connection (below) between its ends.
/// - Shortened (PathOptions::shorten; by default all but those along the track): runs of waypoints
///   replaced by straight segments proven to keep the path's own least clearance (path_shortcut.hpp).
/// - Held orientation (PathOptions::hold_orientation): after either method, the wrist turns the
///   tool to the chosen rotation at every waypoint where the motion stays proven
///   (tool_orientation_hold.hpp).
/// - Connection: a straight segment where certify_motion() proves it; else its midpoint (or, when
///   that is not valid, a seeded random perturbation of it) and both halves recursively, to a
///   bounded depth; where that fails too, two random trees grown towards each other
///   (tree_connect.hpp).
/// - Goals with room (PathOptions::extra_goal_clearances): where no path reaches any goal
///   solution, the goal is solved again keeping more clearance from every obstacle than the
///   scene's margin asks, each amount in turn, and each new solution is tried as above. A goal
///   that hugs an obstacle (the IK keeps only the margin) can leave the arm no room to slide
///   back past it; the same pose with the body a centimetre off the pillar often can. Where a
///   path is found but keeps less than the free clearance, closest at or near its goal (which no
///   push moves), the goals with room are tried too, and the first path that keeps more
///   replaces it (PathResult::replaced_path_clearance).
/// - Time stamps (PathOptions::blend, the default): the planned waypoints become a trajectory that
///   passes the corners at speed (path_blending.hpp), handed out as its samples, every chord between
///   them proven; the held orientation's and the pulling joint's statistics are of the planned
///   waypoints. Without blending, the planned waypoints themselves, stopping at each (path_timing.hpp).
/// Events of the path: path_events.hpp.

#include "rrsim/kinematics/deadline.hpp"
#include "rrsim/kinematics/path_blending.hpp"
#include "rrsim/kinematics/path_events.hpp"
#include "rrsim/kinematics/path_timing.hpp"
#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/progress.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rrsim {

/// Which planner runs.
enum class PathMethod { pull_back, waypoints };

/// Name as the command spells it: "pull-back", "waypoints".
const char* to_string(PathMethod method);

/// Name as a message spells it: "pull-back", "middle configurations".
const char* method_phrase(PathMethod method);

/// How the pull-back drives the arm back: the body following its own track (the default), or the
/// least joint motion that feeds the body back through the walls it crosses, with no track, alone
/// or with the joints before the first wall steered along the feed check's way through it.
enum class Retraction { track, least_motion, steered_least_motion };

/// Which found paths plan_path() shortens (PathOptions::shorten, path_shortcut.hpp).
enum class Shortening {
  never,
  /// All but the pull-back's along the body's track (Retraction::track), which are fast and
  /// follow the body closely: shortening them would cost several times their planning (paper14:
  /// 13 -> 49 ms). The others, by least motion (hundreds of small steps that wander) and by the
  /// middle configurations, are shortened for a small part of what they took to plan (generated
  /// seed 1023: 305 -> 45 waypoints, 25.6 -> 12.8 s of time stamps; paper14's middle
  /// configurations: 59 -> 21 waypoints, 16.1 -> 12.1 s, 10 ms on 113 ms).
  unless_along_track,
  always,
};

/// Options of plan_path().
struct PathOptions {
  PathMethod method = PathMethod::pull_back;
  Retraction retraction = Retraction::track;
  /// By least motion (either kind): the share of the first crossing's feed that each later
  /// crossing of a wall must move back by at each step (1: all alike; 0: they may only not advance).
  double later_feed = 1.0;
  double step = 0.015;          ///< metres of retraction per pull-back step (halved where a step fails)
  double min_step = 2e-4;       ///< metres: below this a failing step means stuck
  double lock_distance = 0.15;  ///< metres before the first wall where the body stops being followed
  double start_pull = 0.01;     ///< mu, metres per radian: the free joints' pull towards the start
  double free_pull = 0.0;       ///< metres per radian: extra pull towards the start of joints no longer followed
  double park_weight = 0.0;     ///< weight of the body no longer followed towards its parking curve
  double park_ramp = 0.2;       ///< metres of retraction over which that weight grows from 0
  double trail_weight = 1.0;    ///< weight of the body beyond the last wall (plus trail_distance)
  double trail_distance = 0.1;  ///< metres
  double max_lag = 0.02;        ///< metres a body point in an opening may be off its track before a step fails
  double opening_weight = 1.0;  ///< weight of the body points in the openings (the window of each wall crossed)
  double centering = 0.1;       ///< relative weight of a window point's in-plane offset from the goal's crossing
  double follow_weight = 0.05;  ///< weight of the rest of the body following its track
  double previous_pull = 0.03;  ///< metres per radian: every joint's pull towards the last waypoint
  double contact_gap = 0.004;   ///< metres of clearance the one-sided contact rows keep while pulling back
  double contact_weight = 1e4;  ///< weight of those rows against the body-following ones
  /// Metres above the margin the arm keeps from the obstacles while it straightens from the
  /// retracted configuration towards the start, where it has that room: a step whose ends both
  /// keep it must be proven to keep it all along (MotionOptions::clearance), and once the arm
  /// keeps it, a step may not end closer. Where no step can, the connection falls back to
  /// validity alone. Then, by either method, where the planned path keeps less, its waypoints
  /// are pushed off the obstacles, and pushed ones inserted where a motion dips between its ends,
  /// each change kept only where its motions are proven and keep what those they replace kept
  /// (PathResult::clearance_pushed); before the held orientation, which keeps that clearance too.
  /// 0: validity alone, the path as planned (it may graze an obstacle in free space).
  double free_clearance = 0.002;
  int pull_joint = 0;           ///< 1..n: this joint (before the first wall) pulls the arm back first; -1: the one that pulls furthest; 0: none, the slide alone
  double pull_joint_step = 0.0175;  ///< radians the pulling joint turns per step (halved where a step fails)
  bool retry = true;            ///< pull-back stuck: again with a third of the step, the whole body following its track, smaller contact gaps, the openings weighted far above the track, the body let lag further in them
  bool retry_by_least_motion = true;  ///< with `retry`: the last three retries drive the pull-back by least motion (Retraction::least_motion, then steered_least_motion)
  /// Which paths, after planning, have straight proven segments replace runs of their waypoints
  /// where those keep at least the path's own least clearance (path_shortcut.hpp): fewer stops, a
  /// shorter path and duration, for the proofs it costs (paper14 always: 13 -> 49 ms); before the
  /// held orientation.
  Shortening shorten = Shortening::unless_along_track;
  bool fallback_to_waypoints = true;  ///< pull-back stuck on a goal (after its retries): the middle configurations try it
  int max_depth = 8;            ///< of the connection's subdivision
  int max_checks = 400;         ///< segment checks the connection may spend
  int perturbation_tries = 24;  ///< random midpoints tried per subdivision when the plain one fails
  /// Metres of clearance beyond the scene's margin that the goal is solved again with, in turn,
  /// where no path reaches the scene's own goal solutions; empty: none.
  std::vector<double> extra_goal_clearances{0.006, 0.010, 0.015};
  int tree_checks = 20000;      ///< segment proofs of the random trees (tree_connect.hpp) where that connection fails; 0: none
  std::uint64_t seed = 1;       ///< of those perturbations
  /// The tool's rotation (R_WT) the wrist holds along the path where the obstacles allow it
  /// (tool_orientation_hold.hpp); none: the wrist moves as planned.
  std::optional<Eigen::Matrix3d> hold_orientation;
  /// radians a wrist joint may turn over a segment per metre the wrist moves while it ramps into
  /// and out of the held rotation (OrientationHoldOptions; 0: no limit)
  double hold_wrist_turn_per_metre = 20.0;
  MotionOptions motion;
  TimingLimits timing;
  /// The time stamps pass the corners at speed (path_blending.hpp): the path handed out is then
  /// the blended trajectory's samples, every chord between them proven, each blend keeping
  /// blend_clearance_share of what the planned path keeps above the margin, up to that share of
  /// free_clearance (a blend that cuts its corner closer is passed slower, or stopped at); false:
  /// the planned waypoints themselves, the robot stopping at each (path_timing.hpp).
  bool blend = true;
  /// 0..1 (above). 0.8: on generated seeds 1..200 the least clearance's 10th percentile is 1.89 mm
  /// against 1.82 mm at 0.5, the robot stops at 1 of 23573 corners (0) and slows for 28 (23).
  double blend_clearance_share = 0.8;
  BlendOptions blending;
  /// Called with what the planner is doing each time it moves on (often: wrap a user's callback
  /// in at_most_every(), progress.hpp); plan_path() names the goal and the attempt in each line.
  ProgressReport progress;
  Deadline deadline;            ///< checked in every loop of the planner and the goal IK; on expiry: PathStatus::expired
};

/// How planning ended.
enum class PathStatus { found, no_goal, stuck, expired };

/// A planned path and what it took.
struct PathResult {
  PathStatus status = PathStatus::stuck;
  std::string method;                     ///< "pull-back" or "waypoints"
  std::vector<Eigen::VectorXd> waypoints; ///< radians, start first, goal solution last
  std::vector<double> t;                  ///< seconds (path_blending.hpp, or path_timing.hpp without blending)
  int planned_waypoints = 0;              ///< waypoints as planned, before the blended trajectory was sampled (0: not blended)
  int corners = 0;                        ///< inner waypoints as planned
  int stops = 0;                          ///< of those, where the robot stops (all of them when not blended)
  int slowed_corners = 0;                 ///< of those passed at speed, how many slower than the limits allow
  bool blend_expired = false;             ///< the time ran out while blending: the corners not proven by then are stops
  /// Blending was asked for but the path stops at its waypoints: why (the time ran out, or some
  /// blend could be neither proven nor made a stop); empty otherwise.
  std::string blend_skipped;
  std::vector<PathEvent> events;          ///< in order of index
  double min_clearance = 0.0;             ///< over every checked sample, metres
  double mesh_clearance = 0.0;            ///< to the mesh obstacles themselves, over the same samples (+inf when none)
  double joint_length = 0.0;              ///< sum of |q_(k+1) - q_k|, radians
  double tool_length = 0.0;               ///< length of the tool tip's path, metres
  double plan_us = 0.0;                   ///< wall time of planning (IK of the goal and the blended trajectory included)
  double blend_us = 0.0;                  ///< of that, the blended trajectory's sampling and proof (0: not blended)
  int motion_samples = 0;                 ///< configurations measured on the final segments (certify_motion)
  int orientation_held = -1;              ///< waypoints with the held tool rotation (-1: none was asked for)
  int orientation_inner = 0;              ///< waypoints between the start and the goal
  double orientation_deviation = 0.0;     ///< mean over those of the angle to the held rotation, radians
  double orientation_planned_deviation = 0.0;  ///< the same before the wrist was turned
  double orientation_wrist_step = 0.0;    ///< radians: the largest turn of a wrist joint over one segment
  double orientation_wrist_rate = 0.0;    ///< the largest over a segment per metre the wrist moves, rad/m
  double orientation_planned_wrist_rate = 0.0;  ///< the same before the wrist was turned
  int pull_joint = 0;                     ///< the joint that pulled (PathOptions::pull_joint), 0: none
  double pull_joint_retraction = 0.0;     ///< metres of retraction it drove before the slide took over
  int pull_joint_steps = 0;               ///< its steps: the waypoints just before the goal
  std::string pull_joint_stop;            ///< why it stopped pulling
  int shortened_from = 0;                 ///< waypoints before the shortening (PathOptions::shorten) dropped some (0: none dropped)
  /// Waypoints pushed off the obstacles, or inserted pushed, where the planned path kept less
  /// than PathOptions::free_clearance (0: none), and the planned path's least clearance before.
  int clearance_pushed = 0;
  double clearance_before_push = 0.0;
  /// which attempt on its goal found the path: 0 the first; 1..R the pull-back's retries in their
  /// order (PathOptions::retry; R = 13, the last three by least motion, the very last steered); R + 1 the middle configurations after them
  /// (PathOptions::fallback_to_waypoints). When none did: the pull-back's attempt that `failure`
  /// describes, the one that came back furthest (0..R).
  int attempt = 0;
  Retraction retraction = Retraction::track;  ///< how that attempt drove the pull-back (PathOptions::retraction)
  double goal_extra_clearance = 0.0;      ///< metres beyond the scene's margin the goal was solved with (PathOptions::extra_goal_clearances; 0: the scene's own)
  /// Where a path to an earlier goal was found but came closest at that goal (under the free
  /// clearance) and this goal's path keeps more: the least clearance of the path it replaced,
  /// metres; -1 where it replaced none.
  double replaced_path_clearance = -1.0;
  std::string failure;                    ///< when not found: where it got stuck (expired: what it was doing)
  /// When no path was found, on the goal that `failure` describes (of the goals tried and their
  /// attempts, the one the method came back furthest from; `attempt`): the way back from that goal,
  /// goal first, up to where it got stuck. The pull-back's: the retraction it proved (its last
  /// waypoint where a step failed, or, when it came back through every wall but found no
  /// connection to the start, where that connection had to begin); with method waypoints, the
  /// middle configurations' chain back from the goal (MiddleConfigurationPath::back_from_goal).
  /// Empty when there is none (found, expired, no goal).
  std::vector<Eigen::VectorXd> stuck_retraction;
  /// Metres that way covers: of retraction along the body (pull-back), of the tool's route (waypoints).
  double stuck_retraction_length = 0.0;
  /// Why that way went no further: the pull-back's part of `failure` (with which of its attempts
  /// it was), or the middle configurations' way back from the goal ("back from the goal: ...").
  std::string stuck_reason;
};

/// Whether `attempt` is stuck and came back further than `reported` (stuck too): of two stuck
/// attempts, on one goal or on several, the failure describes the one that came back further.
inline bool came_back_further(const PathResult& attempt, const PathResult& reported) {
  return attempt.status == PathStatus::stuck && reported.status == PathStatus::stuck &&
         attempt.stuck_retraction_length > reported.stuck_retraction_length;
}

/// How the failure of plan_path(scene, options) begins to say which of the goals it tried it
/// describes (the text after it names them).
inline constexpr const char* kGoalsTried = " (from ";

/// A goal configuration that plan_path() tries.
struct PathGoal {
  Eigen::VectorXd q;             ///< radians
  double extra_clearance = 0.0;  ///< metres beyond the scene's margin it was solved with
};

/// The goals plan_path() tries, in its order.
struct PathGoals {
  std::vector<PathGoal> goals;
  std::size_t own = 0;   ///< the first `own` are the scene's own goal solutions
  bool expired = false;  ///< the deadline passed while solving: `failure` says where
  std::string failure;   ///< of the scene's own goal IK, when it found no solution
};

/// The goals of plan_path(scene, options), in its order: the scene's own goal solutions (solve_ik
/// with `all`, largest clearance first), then, for each of options.extra_goal_clearances, the
/// goal solved again keeping that much more clearance than the scene's margin, where its
/// solutions are new. None when the scene's own IK finds none.
PathGoals path_goals(const Scene& scene, const PathOptions& options = {});

/// Plans from scene.start to the goals of path_goals(), taking the first one a path reaches. The
/// pull-back first makes only its first attempt on each goal in turn (the goals with more
/// clearance are solved only when none of the scene's own is reached that way), and only where
/// none plans, its retries and the middle configurations on each goal in turn. Throws
/// std::invalid_argument when the scene has no start or no goal, or the start is not valid.
PathResult plan_path(const Scene& scene, const PathOptions& options = {});

/// Plans from scene.start to `goal_q` (a valid goal configuration).
PathResult plan_path(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options = {});

/// plan_path(scene, goal_q, options) given its first attempt, `first`: what plan_path() with
/// options.retry and options.fallback_to_waypoints off returns. The pull-back's retries and the
/// middle configurations follow where it is stuck, as plan_path() has them; its plan_us counts
/// the first attempt's too.
PathResult plan_path_after_first(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options,
                                 PathResult first);

}  // namespace rrsim
