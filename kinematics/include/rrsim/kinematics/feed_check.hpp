#pragma once
/// @file
/// Whether the joints before the first wall can feed the arm back through it: a search over a
/// lattice of their angles. Where the pull-back is stuck at that wall, a blocked verdict is
/// evidence that the goal has no path at all, and blocked from every goal the planner tries
/// (path_goals()) that the scene has none (the plan benchmark reports it for the generated scenes
/// it cannot plan).
///
/// To come back out, the arm must slide through the first wall it threads: the point where its
/// body crosses that wall's mid-plane (inside the wall's extent, so through an opening) has to
/// move continuously along the body from where it is at the goal to the tool tip. Until that
/// crossing reaches joint J(K+1), only J1..JK (K = the threading link + 1) place the links that
/// matter, L1..LK, so this is a question about K angles alone. The check walks a lattice of
/// those angles, `step` apart and anchored at the goal, over the whole joint range: a node counts
/// when L1..LK keep `clearance` from every obstacle and from each other (non-adjacent pairs);
/// neighbours differ by one step in one angle. Best first (furthest crossing first) from the
/// goal's node, it stops when the crossing reaches J(K+1) to within 1 cm, or L1..LK no longer
/// cross the wall inside its extent (past J(K+1), or out by the open end of a gap): the joints can
/// feed the arm that far, and the check says no more. Or it stops when the goal's connected part
/// of the lattice is exhausted: blocked, the crossing never gets further than `furthest_arc`.
///
/// Blocked, a lattice of half the step looks again for a bounded number of nodes
/// (FeedCheckOptions::refine_nodes); where it finds the way, the joints feed.
///
/// Blocked is evidence, not proof: a way through gaps narrower than the lattice step is missed,
/// and the more angles the lattice has, the thinner the set it must follow (on generated seeds
/// 1..400 the 2-degree lattice blocked one scene the pull-back plans, seed 225, whose wall is
/// threaded by L9: ten angles; the 1-degree lattice feeds it). The mesh obstacles themselves are not checked (their primitives are, in
/// Scene::obstacles). Not blocked proves nothing about the rest of the path.

#include "rrsim/kinematics/scene.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rrsim {

/// Options of check_first_wall_feed().
struct FeedCheckOptions {
  /// Radians between lattice nodes; each angle's range is walked in at most 32767 steps either way
  /// from the goal (so the whole range down to a step of about 0.011 degrees).
  double step = 2.0 * 3.14159265358979323846 / 180.0;
  double clearance = 0.0;   ///< metres the links L1..LK keep from obstacles and each other at a node
  long max_nodes = 20000000;  ///< nodes it may evaluate before it gives up (then neither verdict)
  /// Blocked at `step`: nodes a lattice of half the step may evaluate to find a way after all
  /// (it feeds: the verdict is feeds; else blocked stands); 0: no second look.
  long refine_nodes = 2000000;
};

/// What check_first_wall_feed() found.
struct FeedCheck {
  enum class Verdict { no_wall, feeds, blocked, gave_up };
  Verdict verdict = Verdict::no_wall;
  std::size_t wall = 0;        ///< index into Scene::obstacles of the first wall the goal threads
  int link = 0;                ///< the link threading it at the goal (1..n)
  int joints = 0;              ///< K: the lattice is over J1..JK
  double goal_arc = 0.0;       ///< metres from J1 along the body where the goal crosses the wall
  double furthest_arc = 0.0;   ///< the furthest crossing the lattice reaches from the goal
  double needed_arc = 0.0;     ///< where J(K+1) is: reaching it, the joints feed the arm that far
  long nodes = 0;              ///< lattice nodes evaluated (over every goal checked)
  double step = 0.0;           ///< radians: the lattice step of the verdict
  /// Blocked at the options' step: what the lattice of half that step found within refine_nodes
  /// (feeds: the verdict is feeds, at that step; no_wall: it was not tried).
  Verdict finer = Verdict::no_wall;
  int goals = 1;               ///< goals the verdict covers (the check over several goals below)
  int goal = 0;                ///< the goal the other fields are from (0-based)
  /// Feeds: the lattice nodes from the goal's to the one where it feeds, each node's angles of
  /// J1..JK (radians); neighbours differ by one step in one angle.
  std::vector<Eigen::VectorXd> path;
};

/// The lattice search above from goal configuration `goal` (radians) of `scene`.
FeedCheck check_first_wall_feed(const Scene& scene, const Eigen::VectorXd& goal, const FeedCheckOptions& options = {});

/// The check from each of `goals` in turn (those plan_path() tries: path_goals()) until one is
/// not blocked, whose result it returns; where every one is blocked, the first one's. So blocked
/// means blocked from every goal. No goals: Verdict::no_wall with `goals` 0.
FeedCheck check_first_wall_feed(const Scene& scene, const std::vector<Eigen::VectorXd>& goals,
                                const FeedCheckOptions& options = {});

/// One line for a user: which wall and joints, and what the lattice found.
std::string describe(const Scene& scene, const FeedCheck& check, const FeedCheckOptions& options);

}  // namespace rrsim
