#pragma once
/// @file
/// Path generation by middle configurations (the paper's section IV, method 1): inverse
/// kinematics at intermediate goals, and linear joint-space motion between them.
///
/// The tool tip's route follows the goal solution's threading: from the start's tool position
/// straight to a point `approach` in front of the first opening on the goal's threading link
/// line, along that line into the opening, then along the goal's own body polyline
/// (J1 .. tool tip) through every further opening to the goal (follow the leader: the body
/// behind the tip is to come where the tip has been). The middle configuration at route arc s
/// solves (damped Newton, newton_solver.hpp):
///   - the tool position at the route point R(s);
///   - for each wall whose crossing (route arc r_w) the tip has passed, the passage rows
///     (constraint_equations.hpp, the wall's own thin / thick model, or the thin one where that
///     fails) for the link that lies at r_w when the body follows the route: link L_i covers
///     route arcs [s - B + c_i, s - B + c_i + l_i], B the body length J1 .. tip, c_i the arc of
///     J_i; for the first wall also for the tool link L_n while the tip runs the approach line;
///   - one-sided contact rows, added where a solution (or a failed segment) touched an obstacle
///     or itself and kept for the rest of the route (zero while clear, so they cost no freedom).
/// Each solve is moved along its solution set towards its warm start (null-space steps), and a
/// middle configuration keeps half the contact gap of clearance.
/// The middle configurations are solved forward from the start, each warm-started from the one
/// before; where that gets stuck, backward from the goal solution (the arm pulled back along the
/// route), and the two are joined at the first route arc, seen from the goal, where the segment
/// between the forward and the backward configuration is valid; when they do not meet, the last
/// few forward nodes are tried against the first few backward ones, nearest in joint space first;
/// when the backward nodes came back out of every opening (the tool at or before the approach
/// point), two random trees (tree_connect.hpp) join the start to the earliest of them.
/// Between consecutive middle configurations the robot moves linearly in joint space; a segment
/// that check_motion() (path_validity.hpp) does not prove valid gets a middle configuration at
/// the mid route arc, solved from the joint-space midpoint, and both halves are checked again,
/// to a bounded depth. The first waypoint is the start, the last the goal solution itself.

#include "rrsim/kinematics/deadline.hpp"
#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/progress.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rrsim {

/// Options of plan_middle_configurations().
struct MiddleConfigurationOptions {
  double spacing = 0.03;         ///< metres of tool route between middle configurations from the approach point on
  double free_spacing = 0.15;    ///< metres of tool route between them on the way from the start to the approach point
  double approach = 0.2;         ///< metres in front of the first opening where the tool lines up with it
  double contact_gap = 0.004;    ///< metres of clearance the contact rows keep
  int contact_rounds = 6;        ///< solves per middle configuration, each adding the contacts the last one touched
  std::size_t seam_nodes = 3;    ///< last forward and first backward nodes paired for seams when they do not overlap
  int max_depth = 6;             ///< subdivisions of a segment that fails the motion check
  int max_iterations = 80;       ///< Newton iterations per solve
  double max_step = 0.1;         ///< radians per joint per Newton iteration (small: a contact row is met before a link is through)
  int nearest_passes = 1;        ///< steps along the solution set towards the warm start after each solve
  double ik_tolerance = 0.01;    ///< metres (and radians): the largest residual a middle configuration may keep
  bool thin_passages = false;    ///< hold every wall's link by the thin model (its line through the opening's centre)
  int tree_checks = 20000;       ///< segment proofs of the random trees from the start to the arm come back (0: none)
  MotionOptions motion;          ///< the motion check between waypoints
  Deadline deadline;             ///< checked before every solve and every segment check
  /// Called with what the planner is doing each time it moves on (often: wrap a user's callback
  /// in at_most_every(), progress.hpp); plan_path() names the goal and the attempt in each line.
  ProgressReport progress;
};

/// What plan_middle_configurations() found.
struct MiddleConfigurationPath {
  bool found = false;
  bool expired = false;                    ///< the deadline stopped it
  std::vector<Eigen::VectorXd> waypoints;  ///< radians: scene.start first, goal_q last (when found)
  std::string failure;                     ///< one line when not found: where it got stuck
  /// When not found: the checked chain back from the goal, goal_q first, to the earliest middle
  /// configuration it reached (only goal_q when it reached none), the metres of the tool's route
  /// that chain covers, and why it went no further (the part of `failure` after "back from the goal: ").
  std::vector<Eigen::VectorXd> back_from_goal;
  double back_from_goal_length = 0.0;
  std::string back_from_goal_stop;
  int solves = 0;                          ///< Newton solves run
  int segment_checks = 0;                  ///< check_motion() calls
};

/// A path from scene.start to `goal_q` (a valid goal configuration) through middle configurations.
/// Throws std::invalid_argument when the scene has no start or goal_q does not fit the robot.
MiddleConfigurationPath plan_middle_configurations(const Scene& scene, const Eigen::VectorXd& goal_q,
                                                   const MiddleConfigurationOptions& options = {});

}  // namespace rrsim
