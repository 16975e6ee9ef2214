#include "rrsim/kinematics/middle_configurations.hpp"

#include "rrsim/kinematics/constraint_equations.hpp"
#include "rrsim/kinematics/newton_solver.hpp"
#include "rrsim/kinematics/tree_connect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace rrsim {
namespace {

/// A polyline with cumulative arc length.
struct Route {
  std::vector<Vec3> points;
  std::vector<double> arc;

  void add(const Vec3& p) {
    arc.push_back(points.empty() ? 0.0 : arc.back() + (p - points.back()).norm());
    points.push_back(p);
  }
  double length() const { return arc.back(); }
  Vec3 at(double s) const {
    if (s <= 0.0) return points.front();
    if (s >= arc.back()) return points.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    const double span = arc[k] - arc[k - 1];
    const double f = span > 0.0 ? (s - arc[k - 1]) / span : 0.0;
    return points[k - 1] + f * (points[k] - points[k - 1]);
  }
};

/// A wall the goal's body threads: where the tool route crosses its mid-plane, and from how
/// far before that crossing the tool link is held on the opening's line.
struct WallPass {
  std::size_t obstacle = 0;
  std::size_t opening = 0;
  double route_arc = 0.0;
  double lead = 0.0;
};

std::string format(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

/// The planner's state for one scene and one goal configuration.
class MiddlePlanner {
 public:
  MiddlePlanner(const Scene& scene, const Eigen::VectorXd& goal_q, const MiddleConfigurationOptions& options)
      : scene_(scene), options_(options), ws_(scene.robot) {
    const Chain& chain = scene.robot;
    const int n = chain.dof();
    // Arc length of each joint J_i (i = 1..n) from J1 along the body, and the body's length to the tip.
    body_arc_.assign(static_cast<std::size_t>(n) + 2, 0.0);
    for (int i = 2; i <= n + 1; ++i) {
      body_arc_[static_cast<std::size_t>(i)] = body_arc_[static_cast<std::size_t>(i) - 1] + chain.lengths[static_cast<std::size_t>(i) - 1];
    }
    body_length_ = body_arc_[static_cast<std::size_t>(n) + 1];
    build_route(goal_q);
    NewtonOptions newton;
    newton.max_iterations = options.max_iterations;
    newton.tolerance = {1e-9, 1e-9};
    newton.centre_passages = false;  // the body follows the route; centring would slide it along the openings
    newton.max_step = options.max_step;
    newton_ = newton;
  }

  const Route& route() const { return route_; }

  /// Route arc of the approach point: up to it the tool runs in free space, the whole body before the first wall.
  double free_end() const {
    return passes_.empty() ? route_.length() : passes_.front().route_arc - passes_.front().lead;
  }

  /// Tool route arcs of the middle configurations, the goal's (the route's end) last.
  std::vector<double> targets() const {
    std::vector<double> s;
    const double free_end = this->free_end();
    const int free_steps = std::max(1, static_cast<int>(std::ceil(free_end / options_.free_spacing)));
    for (int k = 1; k <= free_steps; ++k) s.push_back(free_end * k / free_steps);
    const double rest = route_.length() - free_end;
    if (rest > 1e-9) {
      const int steps = std::max(1, static_cast<int>(std::ceil(rest / options_.spacing)));
      for (int k = 1; k <= steps; ++k) s.push_back(free_end + rest * k / steps);
    }
    return s;
  }

  /// The middle configuration at route arc s, from q0; empty when it cannot be solved. The
  /// walls' own models first, then the thin model (the link's line through the opening's centre,
  /// free to tilt within its play) where that fails, as where the body must bend right behind a
  /// thick wall's far face.
  std::optional<Eigen::VectorXd> solve(double s, const Eigen::VectorXd& q0) {
    report(s);
    std::string first_problem;
    for (const bool thin : {options_.thin_passages, true}) {
      if (std::optional<Eigen::VectorXd> q = solve_with(s, q0, thin)) return q;
      if (first_problem.empty()) first_problem = last_problem_;
      if (options_.thin_passages) break;
    }
    last_problem_ = first_problem;
    return std::nullopt;
  }

  /// Connects (qa at route arc sa) to (qb at sb), appending the waypoints after qa (qb last).
  bool connect(const Eigen::VectorXd& qa, double sa, const Eigen::VectorXd& qb, double sb, int depth,
               std::vector<Eigen::VectorXd>& out) {
    if (expired()) return false;
    ++checks_;
    const MotionCheck check = check_motion(scene_, ws_, qa, qb, options_.motion);
    if (check.valid) {
      out.push_back(qb);
      return true;
    }
    if (depth <= 0) {
      failure_ = "the segment with the tool " + where(sa) + " .. " + where(sb) + " stays invalid after " +
                 std::to_string(options_.max_depth) + " subdivisions: " + check.problem;
      return false;
    }
    // What the segment ran into is kept off from now on (the midpoint solve is pushed clear of it).
    const Eigen::VectorXd stuck = qa + check.invalid_t * (qb - qa);
    add_touched_contacts(
        check_configuration(scene_, ws_, stuck, {.require_goal = false, .require_passages = false, .meshes = false}));
    const double sm = 0.5 * (sa + sb);
    const Eigen::VectorXd mid = 0.5 * (qa + qb);
    std::optional<Eigen::VectorXd> qm = solve(sm, mid);
    if (!qm) {
      if (expired()) return false;
      failure_ = "no middle configuration with the tool " + where(sm) + " (between waypoints that fail: " +
                 check.problem + "): " + last_problem_;
      return false;
    }
    return connect(qa, sa, *qm, sm, depth - 1, out) && connect(*qm, sm, qb, sb, depth - 1, out);
  }

  /// Where the tool is at route arc s, for messages: "0.42 m along its route, 0.03 m beyond wall1".
  std::string where(double s) const {
    std::string text = "at " + format(s) + " m of " + format(route_.length()) + " m along its route";
    const WallPass* last = nullptr;
    for (const WallPass& p : passes_) {
      if (p.route_arc <= s) last = &p;
    }
    if (last) return text + ", " + format(s - last->route_arc) + " m beyond " + scene_.obstacles[last->obstacle].name;
    if (!passes_.empty()) {
      return text + ", " + format(passes_.front().route_arc - s) + " m before " + scene_.obstacles[passes_.front().obstacle].name;
    }
    return text;
  }

  bool expired() {
    expired_ = expired_ || options_.deadline.expired();
    return expired_;
  }

  /// Tells options.progress where the tool is.
  void report(double s) {
    if (options_.progress) options_.progress("middle configurations, tool " + where(s));
  }
  bool was_expired() const { return expired_; }
  std::string failure() const { return failure_; }
  void set_failure(std::string text) { failure_ = std::move(text); }
  std::string last_problem() const { return last_problem_; }
  int solves() const { return solves_; }
  int checks() const { return checks_; }

 private:
  /// The tool route: start tool -> approach point -> first crossing -> the goal's body from there to its tip.
  void build_route(const Eigen::VectorXd& goal_q) {
    const Chain& chain = scene_.robot;
    const int n = chain.dof();
    forward_kinematics(chain, ws_, *scene_.start);
    const Vec3 start_tool = ws_.tool.translation();
    forward_kinematics(chain, ws_, goal_q);
    Route body;
    for (int i = 1; i <= n + 1; ++i) body.add(ws_.points[static_cast<std::size_t>(i)]);
    struct Crossing {
      std::size_t obstacle, opening, segment;
      double arc;
      Vec3 x;
    };
    std::vector<Crossing> crossings;
    for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
      const Wall* wall = std::get_if<Wall>(&scene_.obstacles[o].shape);
      if (!wall || wall->openings.empty()) continue;
      const MidPlaneCrossing first = first_mid_plane_crossing(*wall, body.points);
      if (!first.found) continue;
      const std::size_t k = first.segment;
      const double arc = body.arc[k] + first.fraction * (body.arc[k + 1] - body.arc[k]);
      crossings.push_back({o, nearest_opening(*wall, first.point), k, arc, first.point});
    }
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.arc < b.arc; });
    route_.add(start_tool);
    if (crossings.empty()) {
      route_.add(body.points.back());
      return;
    }
    const Crossing& first = crossings.front();
    const Vec3 axis = (body.points[first.segment + 1] - body.points[first.segment]).normalized();
    route_.add(first.x - options_.approach * axis);
    route_.add(first.x);
    const double first_route_arc = route_.length();
    for (std::size_t k = first.segment + 1; k < body.points.size(); ++k) {
      if (body.arc[k] > first.arc) route_.add(body.points[k]);
    }
    for (const Crossing& c : crossings) {
      WallPass pass;
      pass.obstacle = c.obstacle;
      pass.opening = c.opening;
      pass.route_arc = first_route_arc + (c.arc - first.arc);
      // The tool link is held on the opening's line while the tip runs a straight stretch into it.
      pass.lead = &c == &first ? options_.approach : std::min(options_.approach, c.arc - body.arc[c.segment]);
      passes_.push_back(pass);
    }
  }

  /// The link whose body lies at route arc r when the tool tip is at route arc s and the body
  /// follows the route (n for the tool link), or -1 when none does.
  int link_at(double r, double s) const {
    const double sigma = r - s + body_length_;
    const int n = scene_.robot.dof();
    if (sigma >= body_length_) return n;
    if (sigma < 0.0) return -1;
    const auto it = std::upper_bound(body_arc_.begin() + 1, body_arc_.end(), sigma);
    return std::clamp(static_cast<int>(it - body_arc_.begin()) - 1, 1, n);
  }

  /// Solves at route arc s from q0, each round from q0 again with the contacts the last one touched.
  std::optional<Eigen::VectorXd> solve_with(double s, const Eigen::VectorXd& q0, bool thin) {
    for (int round = 0; round < options_.contact_rounds; ++round) {
      if (expired()) return std::nullopt;
      const ConstraintEquations equations = equations_at(s, thin);
      NewtonWorkspace workspace(scene_.robot, equations);
      const SolveResult result = nearest_solution(equations, workspace, q0);
      const double residual = std::max(result.position_residual, result.orientation_residual);
      if (!(residual <= options_.ik_tolerance)) {
        last_problem_ = "IK residual " + format(residual) + " (largest in " + largest_row(equations, workspace) + ")";
        return std::nullopt;
      }
      const ValidityReport report =
          check_configuration(scene_, ws_, result.q, {.require_goal = false, .require_passages = false, .meshes = false});
      // Kept clear by half the gap at least: a segment between two grazing waypoints rarely is valid.
      const double clearance = std::min(report.min_clearance, report.self_clearance);
      if (report.valid && clearance >= 0.5 * options_.contact_gap) return result.q;
      last_problem_ = !report.problems.empty() ? report.problems.front()
                                               : "clearance " + format(clearance) + " m, under half the contact gap";
      if (!add_touched_contacts(report)) return std::nullopt;
    }
    return std::nullopt;
  }

  /// Newton from q0, then the solution moved along its own solution set towards q0: steps
  /// dq = (I - J^T (J J^T + eps I)^-1 J) (q0 - q), each followed by Newton again. Min-norm steps
  /// alone leave the redundant joints where the iteration happened to put them; between two
  /// middle configurations the solve from their joint-space midpoint must stay between them.
  SolveResult nearest_solution(const ConstraintEquations& equations, NewtonWorkspace& workspace, const Eigen::VectorXd& q0) {
    SolveResult result = solve_newton(scene_.robot, equations, workspace, q0, newton_);
    ++solves_;
    const Chain& chain = scene_.robot;
    for (int pass = 0; pass < options_.nearest_passes; ++pass) {
      if (!(std::max(result.position_residual, result.orientation_residual) <= options_.ik_tolerance)) break;
      forward_kinematics(chain, workspace.kinematics, result.q);
      evaluate_jacobian(equations, chain, workspace.kinematics, workspace.jacobian);
      workspace.normal_matrix.noalias() = workspace.jacobian * workspace.jacobian.transpose();
      workspace.normal_matrix.diagonal().array() += 1e-9;
      const Eigen::VectorXd towards = q0 - result.q;
      Eigen::VectorXd dq = towards - workspace.jacobian.transpose() *
                                         workspace.normal_matrix.ldlt().solve(workspace.jacobian * towards);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest < 1e-4) break;
      if (largest > 0.2) dq *= 0.2 / largest;
      Eigen::VectorXd q = result.q + dq;
      for (int i = 0; i < chain.dof(); ++i) q[i] = std::clamp(q[i], chain.limits[i].lower, chain.limits[i].upper);
      SolveResult moved = solve_newton(chain, equations, workspace, q, newton_);
      ++solves_;
      if (!(std::max(moved.position_residual, moved.orientation_residual) <=
            std::max(options_.ik_tolerance, std::max(result.position_residual, result.orientation_residual)))) {
        break;
      }
      result = std::move(moved);
    }
    return result;
  }

  ConstraintEquations equations_at(double s, bool thin) const {
    ConstraintEquations eq;
    eq.position = true;
    eq.goal_position = route_.at(s);
    const int n = scene_.robot.dof();
    for (const WallPass& pass : passes_) {
      if (s < pass.route_arc - pass.lead) continue;
      const int link = link_at(pass.route_arc, s);
      if (link < 1) continue;
      PassageEquations p;
      p.link = link;
      p.obstacle = pass.obstacle;
      p.wall = &std::get<Wall>(scene_.obstacles[pass.obstacle].shape);
      select_opening(p, pass.opening, scene_.robot.radius);
      if (thin) {
        if (p.model == PassageModel::thick_hole) p.model = PassageModel::thin_hole;
        if (p.model == PassageModel::thick_gap) p.model = PassageModel::thin_gap;
      }
      // The tool position fixes a point of the tool link's line: its point rows would be redundant.
      p.point_rows = link != n;
      eq.passages.push_back(p);
    }
    eq.contacts = contacts_.contacts;
    return eq;
  }

  /// Which equation holds the largest entry of the residual in `workspace` (set by the last solve).
  std::string largest_row(const ConstraintEquations& equations, const NewtonWorkspace& workspace) const {
    Eigen::Index row = 0;
    workspace.residual.cwiseAbs().maxCoeff(&row);
    if (row < 3) return "the tool position";
    for (std::size_t k = equations.passages.size(); k-- > 0;) {
      if (row >= equations.passage_row(k)) {
        if (row >= equations.passage_row(k) + equations.passages[k].rows()) break;
        std::ostringstream text;
        text << 'L' << equations.passages[k].link << " through " << scene_.obstacles[equations.passages[k].obstacle].name;
        return text.str();
      }
    }
    const ContactEquations& c = equations.contacts[static_cast<std::size_t>(row - equations.contact_row(0))];
    std::ostringstream text;
    text << "the contact of L" << c.link << " with ";
    if (c.obstacle) {
      text << scene_.obstacles[c.obstacle_index].name;
    } else {
      text << 'L' << c.other_link;
    }
    return text.str();
  }

  /// Adds a contact row for each link that came nearer than the gap to an obstacle or another
  /// link; false when there is none to add (the failure is not a contact).
  bool add_touched_contacts(const ValidityReport& report) {
    bool added = false;
    for (const ObstacleClearance& c : report.obstacles) {
      if (c.clearance < options_.contact_gap && c.link >= 1) {
        added = add_contact(contacts_, scene_, c.obstacle, c.link, options_.contact_gap) || added;
      }
    }
    if (report.self_clearance < options_.contact_gap && report.self_pair_first >= 0) {
      added = add_self_contact(contacts_, scene_, report.self_pair_first, report.self_pair_second, options_.contact_gap) || added;
    }
    return added;
  }

  const Scene& scene_;
  const MiddleConfigurationOptions& options_;
  KinematicsWorkspace ws_;
  NewtonOptions newton_;
  std::vector<double> body_arc_;  ///< arc of J_i from J1, i = 1..n, and of the tool tip at n + 1
  double body_length_ = 0.0;
  Route route_;
  std::vector<WallPass> passes_;
  ConstraintEquations contacts_;  ///< only its contacts are used
  std::string failure_, last_problem_;
  int solves_ = 0, checks_ = 0;
  bool expired_ = false;
};

}  // namespace

MiddleConfigurationPath plan_middle_configurations(const Scene& scene, const Eigen::VectorXd& goal_q,
                                                   const MiddleConfigurationOptions& options) {
  if (!scene.start) throw std::invalid_argument("the scene has no start configuration");
  const int n = scene.robot.dof();
  if (goal_q.size() != n || scene.start->size() != n) {
    throw std::invalid_argument("goal configuration has " + std::to_string(goal_q.size()) + " angles, the robot " +
                                std::to_string(n) + " joints");
  }
  MiddleConfigurationPath result;
  MiddlePlanner planner(scene, goal_q, options);
  // Route arcs of the nodes: 0 the start, K the goal.
  std::vector<double> s{0.0};
  for (double t : planner.targets()) s.push_back(t);
  const std::size_t K = s.size() - 1;

  // Forward from the start: F_k solved from F_(k-1), the path so far in `forward`, F_k ending it
  // at forward_end[k].
  std::vector<Eigen::VectorXd> forward{*scene.start}, F{*scene.start};
  std::vector<std::size_t> forward_end{1};
  std::string forward_failure;
  for (std::size_t k = 1; k <= K; ++k) {
    std::optional<Eigen::VectorXd> next = k == K ? std::optional<Eigen::VectorXd>(goal_q) : planner.solve(s[k], F.back());
    if (!next) {
      forward_failure = "no middle configuration with the tool " + planner.where(s[k]) + ": " + planner.last_problem();
      break;
    }
    std::vector<Eigen::VectorXd> segment;
    if (!planner.connect(F.back(), s[k - 1], *next, s[k], options.max_depth, segment)) {
      forward_failure = planner.failure();
      break;
    }
    forward.insert(forward.end(), segment.begin(), segment.end());
    F.push_back(*next);
    forward_end.push_back(forward.size());
  }
  bool found = F.size() == K + 1;
  std::vector<Eigen::VectorXd> waypoints;
  if (found) waypoints = std::move(forward);

  // Else backward from the goal (G_k solved from G_(k+1): the arm pulled back along the route), and
  // at each G_k a seam F_k -> G_k where the forward nodes reach; when none holds, seams between the
  // last forward and the first backward nodes, nearest in joint space first.
  std::string backward_failure, seam_failure;
  std::vector<Eigen::VectorXd> G(K + 1);
  std::vector<std::vector<Eigen::VectorXd>> tail(K);  // tail[k]: the waypoints after G_k up to G_(k+1)
  G[K] = goal_q;
  std::size_t first = K;  // the earliest backward node
  if (!found && !planner.expired()) {
    const auto join = [&](std::size_t i, std::size_t j, const std::vector<Eigen::VectorXd>& seam) {
      waypoints.assign(forward.begin(), forward.begin() + static_cast<std::ptrdiff_t>(forward_end[i]));
      waypoints.insert(waypoints.end(), seam.begin(), seam.end());
      for (std::size_t k = j; k < K; ++k) waypoints.insert(waypoints.end(), tail[k].begin(), tail[k].end());
      found = true;
    };
    for (std::size_t k = K - 1; k >= 1 && !found && !planner.expired(); --k) {
      std::optional<Eigen::VectorXd> next = planner.solve(s[k], G[k + 1]);
      if (!next) {
        backward_failure = "no middle configuration with the tool " + planner.where(s[k]) + ": " + planner.last_problem();
        break;
      }
      if (!planner.connect(*next, s[k], G[k + 1], s[k + 1], options.max_depth, tail[k])) {
        backward_failure = planner.failure();
        break;
      }
      G[k] = *next;
      first = k;
      if (k >= F.size()) continue;
      std::vector<Eigen::VectorXd> seam;
      if (planner.connect(F[k], s[k], G[k], s[k], options.max_depth, seam)) {
        join(k, k, seam);
      } else {
        seam_failure = planner.failure();
      }
    }
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = F.size() > options.seam_nodes ? F.size() - options.seam_nodes : 0; i < F.size(); ++i) {
      for (std::size_t j = first; j < std::min(K, first + options.seam_nodes); ++j) {
        if (s[i] < s[j]) pairs.emplace_back(i, j);
      }
    }
    std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
      return (F[a.first] - G[a.second]).norm() < (F[b.first] - G[b.second]).norm();
    });
    for (const auto& [i, j] : pairs) {
      if (found || planner.expired()) break;
      std::vector<Eigen::VectorXd> seam;
      if (planner.connect(F[i], s[i], G[j], s[j], options.max_depth, seam)) {
        join(i, j, seam);
      } else {
        seam_failure = planner.failure();
      }
    }
  }
  // Else, when the arm came back out of every opening, random trees from the start to the earliest
  // backward node (the straight route through free space may run into a wall the arm must go around).
  std::string tree_failure;
  if (!found && !planner.expired() && options.tree_checks > 0 && first < K && s[first] <= planner.free_end() + 1e-9) {
    TreeConnectOptions tree;
    tree.max_checks = options.tree_checks;
    tree.motion = options.motion;
    tree.deadline = options.deadline;
    KinematicsWorkspace ws(scene.robot);
    TreeConnectResult joined = tree_connect(scene, ws, *scene.start, G[first], tree);
    result.segment_checks += joined.checks;
    if (joined.found) {
      waypoints = std::move(joined.waypoints);
      for (std::size_t k = first; k < K; ++k) waypoints.insert(waypoints.end(), tail[k].begin(), tail[k].end());
      found = true;
    } else {
      tree_failure = joined.failure;
    }
  }
  result.expired = planner.was_expired();
  if (result.expired) {
    found = false;
    result.failure = "time budget exhausted while planning middle configurations";
  } else if (!found) {
    result.back_from_goal.push_back(goal_q);
    for (std::size_t k = K; k-- > first;) {
      // tail[k] runs from after G_k to G_(k+1) (held already): back from there it is reversed, then G_k.
      for (std::size_t i = tail[k].size(); i > 1; --i) result.back_from_goal.push_back(tail[k][i - 2]);
      result.back_from_goal.push_back(G[k]);
    }
    result.back_from_goal_length = s[K] - s[first];
    result.back_from_goal_stop = backward_failure.empty() ? "reached the start's side" : backward_failure;
    result.failure = "from the start: " + forward_failure + "; back from the goal: " + result.back_from_goal_stop +
                     (seam_failure.empty() ? std::string() : "; no seam between them: " + seam_failure) +
                     (tree_failure.empty() ? std::string() : "; from the start to the arm come back: " + tree_failure);
  }
  result.found = found;
  if (found) {
    waypoints.front() = *scene.start;
    waypoints.back() = goal_q;
    result.waypoints = std::move(waypoints);
  }
  result.solves = planner.solves();
  result.segment_checks = planner.checks();
  return result;
}

}  // namespace rrsim
