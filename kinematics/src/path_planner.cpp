#include "rrsim/kinematics/path_planner.hpp"

#include "rrsim/kinematics/middle_configurations.hpp"
#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/tool_orientation_hold.hpp"

#include "path_search.hpp"
#include "segment_proofs.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rrsim {
namespace {

using detail::Clock;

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

/// The path's waypoints pushed off the obstacles where they keep less than
/// PathOptions::free_clearance (Planner::raise_clearance()), measured again; left as planned
/// should that final check refuse them (it does not: every motion changed was proven).
void raise_clearance(const Scene& scene, const PathOptions& options, detail::Planner& planner, PathResult& result) {
  std::vector<Eigen::VectorXd> raised = result.waypoints;
  const int pushed = planner.raise_clearance(raised);
  if (pushed == 0) return;
  PathResult before = result;
  result.waypoints = std::move(raised);
  if (!measure(scene, result, options.motion, planner.proofs()).empty()) {
    result = std::move(before);
    return;
  }
  result.clearance_pushed = pushed;
  result.clearance_before_push = before.min_clearance;
}

/// Whether PathOptions::shorten asks to shorten the paths planned with `options`.
bool shortens(const PathOptions& options) {
  return options.shorten == Shortening::always ||
         (options.shorten == Shortening::unless_along_track &&
          (options.method != PathMethod::pull_back || options.retraction != Retraction::track));
}

/// Of the time left when the shortening begins, the share it may take: the rest is the blend's
/// (a path shortened in part and blended stops at fewer corners than one shortened further and
/// not blended at all).
constexpr double kShorteningShareOfTimeLeft = 0.5;

/// The path's waypoints shortened (Planner::shortened(): it keeps the least clearance of the path
/// it is given, so after raise_clearance() the pushed one), measured again; left as they were
/// should that final check refuse them (it does not: every segment kept was proven).
void shorten(const Scene& scene, const PathOptions& options, detail::Planner& planner, PathResult& result) {
  const std::size_t planned = result.waypoints.size();
  const Deadline stop = Deadline::after(kShorteningShareOfTimeLeft * options.deadline.seconds_left());
  std::vector<Eigen::VectorXd> shorter = planner.shortened(result.waypoints, stop);
  if (shorter.size() == planned) return;
  PathResult before = result;
  result.waypoints = std::move(shorter);
  if (!measure(scene, result, options.motion, planner.proofs()).empty()) {
    result = std::move(before);
    return;
  }
  result.shortened_from = static_cast<int>(planned);
}

/// The wrist turned to PathOptions::hold_orientation along the path's waypoints where the motion
/// stays proven (tool_orientation_hold.hpp), and what that achieved.
void hold_orientation(const Scene& scene, const PathOptions& options, PathResult& result) {
  OrientationHoldOptions hold_options;
  hold_options.motion = options.motion;
  hold_options.max_wrist_turn_per_metre = options.hold_wrist_turn_per_metre;
  const OrientationHold hold = hold_tool_orientation(scene, result.waypoints, *options.hold_orientation, hold_options);
  result.orientation_held = hold.held_count;
  result.orientation_inner = hold.inner_count;
  result.orientation_wrist_step = hold.wrist_step;
  result.orientation_wrist_rate = hold.wrist_rate;
  result.orientation_planned_wrist_rate = hold.planned_wrist_rate;
  for (std::size_t k = 1; k + 1 < result.waypoints.size(); ++k) {
    result.orientation_deviation += hold.deviation[k] / hold.inner_count;
    result.orientation_planned_deviation += hold.planned_deviation[k] / hold.inner_count;
  }
}

/// The path's time stamps passing its corners at speed (path_blending.hpp): its waypoints, proven
/// by measure(), become the blended trajectory's samples. The blends are proven afresh, keeping
/// PathOptions::blend_clearance_share of the planned path's clearance; the other chords lie on the
/// path's segments, so the path's proof holds for them, and its least clearance and configurations
/// measured count with the blends'. Where the deadline passes, the blends proven by then are kept
/// and the robot stops at the other corners (blend_corners()); unchanged where none was proven.
void blend(const Scene& scene, const PathOptions& options, detail::Planner& planner, PathResult& result) {
  const auto started = Clock::now();
  BlendOptions blending = options.blending;
  blending.deadline = options.deadline;
  const double floor =
      std::max(0.0, options.blend_clearance_share *
                        std::min(result.min_clearance - scene.solver.margin, options.free_clearance));
  const BlendedTrajectory blended = blend_corners(
      result.waypoints, options.timing,
      [&](const std::vector<Eigen::VectorXd>& run) { return planner.certify_final(run, floor); }, blending);
  // Every corner a stop because the time ran out before any blend was proven: the waypoints as
  // planned say the same with fewer samples.
  if (!blended.proven || (blended.expired && blended.stops == blended.corners)) {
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
  sampled.blend_expired = blended.expired;
  sampled.blend_us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  result = std::move(sampled);
}

}  // namespace

const char* to_string(PathMethod method) {
  return method == PathMethod::pull_back ? "pull-back" : "waypoints";
}

const char* method_phrase(PathMethod method) {
  return method == PathMethod::pull_back ? "pull-back" : "middle configurations";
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
  result.retraction = options.retraction;
  detail::Planner planner(scene, options);
  if (!planner.valid(*scene.start)) throw std::invalid_argument("the start configuration is not valid");
  const Eigen::VectorXd& start = *scene.start;
  std::vector<Eigen::VectorXd> forward;
  bool found = false;
  if (options.method == PathMethod::pull_back) {
    std::vector<Eigen::VectorXd> retraction;
    const bool back = options.retraction != Retraction::track ? planner.slide_back(goal_q, retraction)
                                                                     : planner.pull_back(goal_q, retraction);
    if (back) {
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
        result.stuck_retraction = std::move(retraction);
        result.stuck_retraction_length = planner.stuck_retraction();
        result.stuck_reason = result.failure;
      }
    } else {
      result.failure = planner.stuck();
      result.stuck_retraction = std::move(retraction);
      result.stuck_retraction_length = planner.stuck_retraction();
      result.stuck_reason = result.failure;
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
      result.stuck_retraction = std::move(m.back_from_goal);
      result.stuck_retraction_length = m.back_from_goal_length;
      result.stuck_reason = "back from the goal: " + m.back_from_goal_stop;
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
    result.stuck_retraction.clear();
    result.stuck_reason.clear();
  } else if (found) {
    forward.front() = start;
    forward.back() = goal_q;
    // Every path handed out has passed the exact validity test end to end, whatever built it.
    result.waypoints = forward;
    std::string problem = measure(scene, result, options.motion, planner.proofs());
    // The middle configurations check their segments by 1 mm samples; one the proof refuses is
    // replaced by a proven connection between its ends.
    if (!problem.empty() && options.method == PathMethod::waypoints && planner.prove_segments(forward)) {
      result.waypoints = forward;
      problem = measure(scene, result, options.motion, planner.proofs());
    }
    if (problem.empty() && result.min_clearance < scene.solver.margin + options.free_clearance) {
      raise_clearance(scene, options, planner, result);
    }
    if (problem.empty() && shortens(options)) shorten(scene, options, planner, result);
    if (problem.empty() && options.hold_orientation) {
      hold_orientation(scene, options, result);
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
/// weighted far above the track; last, three letting the body lag further in them and sliding
/// slower.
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
  // Last, the openings first with the body let lag twice as far behind its track there, sliding
  // a ninth of the step: a body that leaves its track a little more where the wall lies near the
  // base can still be fed through (every step is still proven; the lag only decides when the
  // slide counts as stuck). Then that with the openings only ten times above the track, and with
  // every joint pulled harder towards the last waypoint (previous_pull at least 0.1 m/rad): the slide
  // is chaotic there, and each of these feeds scenes the others do not (generated seeds 727, 230
  // and 405 of 1..900, on which they were chosen).
  PathOptions lagging = openings_first;
  lagging.max_lag = 2.0 * options.max_lag;
  lagging.step = options.step / 9.0;
  retries.push_back(lagging);
  PathOptions lagging_balanced = lagging;
  lagging_balanced.opening_weight = 10.0 * options.opening_weight;
  retries.push_back(lagging_balanced);
  PathOptions lagging_steady = lagging;
  lagging_steady.previous_pull = std::max(0.1, options.previous_pull);
  retries.push_back(lagging_steady);
  // Last, no track at all: the least joint motion that feeds the body back through every wall it
  // crosses, keeping its clearance, and then that feeding the first wall alone. Where the few
  // joints before a wall near the base cannot feed the body along its track, the body beyond can
  // often make way by moves no track would allow (generated seeds 1023, 1355 and 1807).
  if (!options.retry_by_least_motion) return retries;
  PathOptions least_motion = options;
  least_motion.retraction = Retraction::least_motion;
  least_motion.pull_joint = 0;  // every joint feeds; none pulls by itself
  least_motion.later_feed = 1.0;
  retries.push_back(least_motion);
  least_motion.later_feed = 0.0;
  retries.push_back(least_motion);
  // Then the least motion with the joints before the first wall steered along the way the feed
  // check's lattice finds through it: where the least motion alone pinches a link between a rim
  // and an obstacle within centimetres, that way can lead round (generated long-arm seed 156).
  least_motion.retraction = Retraction::steered_least_motion;
  least_motion.later_feed = 1.0;
  retries.push_back(least_motion);
  return retries;
}

}  // namespace

PathResult plan_path(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options) {
  return plan_path_after_first(scene, goal_q, options, plan_once(scene, goal_q, options));
}

PathResult plan_path_after_first(const Scene& scene, const Eigen::VectorXd& goal_q, const PathOptions& options,
                                 PathResult first) {
  const auto started = Clock::now();
  const double first_us = first.plan_us;
  PathResult result = std::move(first);
  if (options.method == PathMethod::pull_back) {
    // The retries keep the pulling joint the first attempt chose, rather than choose again.
    PathOptions retried = options;
    if (options.pull_joint < 0 && result.pull_joint > 0) retried.pull_joint = result.pull_joint;
    const std::vector<PathOptions> retries = retry_options(retried);
    for (std::size_t k = 0; k < retries.size() && result.status == PathStatus::stuck; ++k) {
      PathOptions retry = retries[k];
      retry.progress = within(retries[k].progress, "retry " + std::to_string(k + 1) + " of " + std::to_string(retries.size()));
      PathResult again = plan_once(scene, goal_q, retry);
      // Stuck again: the failure reported is the attempt's that came back furthest.
      if (again.status == PathStatus::stuck && !came_back_further(again, result)) continue;
      result = std::move(again);
      result.attempt = static_cast<int>(k) + 1;
    }
    if (result.status == PathStatus::stuck && !retries.empty()) {
      const std::string which = " (the furthest of the pull-back's " + std::to_string(retries.size() + 1) +
                                " attempts on this goal: " +
                                (result.attempt == 0 ? std::string("the first") : "retry " + std::to_string(result.attempt)) + ")";
      result.failure += which;
      result.stuck_reason += which;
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
        result.attempt = static_cast<int>(retries.size()) + 1;
      }
    }
  }
  result.plan_us = first_us + std::chrono::duration<double, std::micro>(Clock::now() - started).count();
  return result;
}

}  // namespace rrsim
