#include "rrsim/kinematics/ik_solver.hpp"

#include "goal_repair.hpp"

#include "rrsim/kinematics/backbone.hpp"
#include "rrsim/kinematics/passage_choice.hpp"
#include "rrsim/kinematics/pose_solver.hpp"
#include "rrsim/geometry/clearance.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <sstream>

namespace rrsim {
namespace {

/// The analytic initial value: the chain laid along the backbone through the openings.
Eigen::VectorXd initial_value(const Scene& scene, const ConstraintEquations& equations, KinematicsWorkspace& ws,
                              const Eigen::VectorXd& start, int bulge_turn) {
  const Chain& chain = scene.robot;
  Eigen::VectorXd q = start;
  forward_kinematics(chain, ws, q);
  if (!equations.position) return q;
  const SweepPlan reach = plan_sweep(chain, equations, ws);
  const Vec3 target = positioned_target(reach, equations);
  const auto keys = backbone_keys(chain, equations, ws, reach.positioned_point, target);
  const BackboneCurve curve = make_backbone(chain, keys, bulge_turn);
  lay_along_backbone(chain, curve, reach.positioned_point - 2, q, ws);
  return q;
}

/// How many initial values solve_ik() tries: the backbone, the start, three other bulges, and the
/// backbone laid from the zero configuration.
constexpr int kSeeds = 6;

/// How many other position triples the pure sweeps try before giving up.
constexpr int kPositionAlternatives = 6;

struct Candidate {
  SolveResult result;
  std::vector<int> branches;
};

Candidate converge(const Scene& scene, const ConstraintEquations& equations, const SweepPlan& plan,
                   SweepWorkspace& sweeps, NewtonWorkspace& newton, const Eigen::VectorXd& q0,
                   const std::vector<int>& branches, const IkOptions& options) {
  Candidate c;
  c.branches = branches;
  SweepOptions sweep_options;
  sweep_options.tolerance = options.tolerance;
  sweep_options.first_branches = branches;
  sweep_options.record_history = options.record_history;
  NewtonOptions newton_options;
  newton_options.tolerance = options.tolerance;
  newton_options.max_iterations = options.max_iterations;
  newton_options.record_history = options.record_history;
  switch (options.method) {
    case IkMethod::semi: {
      sweep_options.anderson_depth = 0;
      sweep_options.max_sweeps = options.max_iterations;
      c.result = solve_semi_analytic(scene.robot, equations, plan, sweeps, q0, sweep_options);
      // The paper's Fig. 10: when the sweeps do not converge, change the position joints and sweep again.
      for (int choice = 1; choice <= kPositionAlternatives && c.result.status != SolveStatus::converged; ++choice) {
        forward_kinematics(scene.robot, sweeps.kinematics, q0);
        const SweepPlan other = plan_sweep(scene.robot, equations, sweeps.kinematics, choice);
        if (!other.failure.empty()) break;
        SolveResult retry = solve_semi_analytic(scene.robot, equations, other, sweeps, q0, sweep_options);
        retry.iterations += c.result.iterations;
        c.result = std::move(retry);
      }
      break;
    }
    case IkMethod::newton:
      c.result = solve_newton(scene.robot, equations, newton, q0, newton_options);
      break;
    case IkMethod::automatic: {
      // Measured fastest (bench/ik_bench): Newton straight from the analytic initial value; the
      // sweeps first only when they must pick branches (--all) or Newton alone did not converge.
      if (branches.empty()) {
        c.result = solve_newton(scene.robot, equations, newton, q0, newton_options);
        if (c.result.status == SolveStatus::converged) break;
      }
      sweep_options.max_sweeps = 2;
      const SolveResult first = solve_semi_analytic(scene.robot, equations, plan, sweeps, q0, sweep_options);
      c.result = solve_newton(scene.robot, equations, newton, first.q, newton_options);
      c.result.iterations += first.iterations;
      if (options.record_history) {
        c.result.history.insert(c.result.history.begin(), first.history.begin(), first.history.end() - 1);
      }
      break;
    }
  }
  return c;
}

/// The constraint with the largest residual at q, in words: "the goal position", "the passage of L6
/// through wall1", "the contact of L3 with wall1".
std::string worst_constraint(const Scene& scene, const ConstraintEquations& equations, KinematicsWorkspace& ws,
                             const Eigen::VectorXd& q) {
  forward_kinematics(scene.robot, ws, q);
  Eigen::VectorXd r(equations.rows());
  evaluate_residual(equations, ws, r);
  std::string worst = "the equations";
  double largest = -1.0;
  auto consider = [&](int row, int rows, const std::string& what) {
    const double size = r.segment(row, rows).norm();
    if (size > largest) {
      largest = size;
      worst = what;
    }
  };
  int row = 0;
  if (equations.position) consider(row, 3, "the goal position"), row += 3;
  if (equations.orientation) consider(row, 3, "the goal orientation"), row += 3;
  for (const PassageEquations& p : equations.passages) {
    consider(row, p.rows(), "the passage of L" + std::to_string(p.link) + " through " + scene.obstacles[p.obstacle].name);
    row += p.rows();
  }
  for (const ContactEquations& c : equations.contacts) {
    consider(row++, 1, "the contact of L" + std::to_string(c.link) + " with " +
                           (c.obstacle ? scene.obstacles[c.obstacle_index].name : "L" + std::to_string(c.other_link)));
  }
  return worst;
}

/// The method as solutions files name it.
const char* method_name(IkMethod method) {
  return method == IkMethod::semi ? "semi-analytic" : method == IkMethod::newton ? "newton" : "semi-analytic+newton";
}

std::string branch_text(const SweepPlan& plan, const std::vector<int>& branches) {
  std::ostringstream out;
  for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
    out << (b ? ", " : "") << to_string(plan.blocks[b].kind) << " " << (b < branches.size() ? branches[b] : 0);
  }
  return out.str();
}

bool same_configuration(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() < 1e-3;
}

}  // namespace

const char* to_string(IkMethod method) {
  switch (method) {
    case IkMethod::automatic: return "auto";
    case IkMethod::semi: return "semi";
    case IkMethod::newton: return "newton";
  }
  return "unknown";
}

namespace {

/// Solves with the scene's passages as they are; fills everything of `out` but the time.
/// When no candidate converged: the passage rows put each link through its opening's centre
/// (the thin model) or on its axis (the thick one), which together with the pose may have no exact
/// solution on a robot with no redundancy to spare, although the openings' play allows one. The
/// nearest candidate is then converged on the goal pose alone (Newton, from where it stopped; it
/// moves little) and kept when the whole validity test passes (threading included).
void polish_on_pose(const Scene& scene, const ConstraintEquations& pose, const Eigen::VectorXd& nearest,
                    const IkOptions& options, IkResult& out, std::vector<Eigen::VectorXd>& refused) {
  NewtonWorkspace newton(scene.robot, pose);
  NewtonOptions newton_options;
  newton_options.tolerance = options.tolerance;
  newton_options.max_iterations = options.max_iterations;
  const SolveResult polished = solve_newton(scene.robot, pose, newton, nearest, newton_options);
  ++out.candidates;
  if (polished.status != SolveStatus::converged) return;
  KinematicsWorkspace ws(scene.robot);
  IkSolution solution;
  solution.q = polished.q;
  solution.report = check_configuration(scene, ws, polished.q);
  solution.iterations = polished.iterations;
  solution.branch = "the nearest candidate converged on the pose alone";
  if (solution.report.valid) out.solutions.push_back(std::move(solution));
  else refused.push_back(polished.q);
}

void solve_with_passages(const Scene& scene, const IkOptions& options, IkResult& out) {
  const Chain& chain = scene.robot;
  const ConstraintEquations exact = make_equations(scene);
  // The goal's rows alone, for the candidates that converged only on the pose or must be repaired.
  ConstraintEquations pose = exact;
  pose.passages.clear();
  pose.contacts.clear();
  // The paper's thick model puts a link exactly on the opening's axis; when the goal does not allow
  // that (the opening has play), the thin model (the link's line through the centre) is tried next.
  ConstraintEquations relaxed = exact;
  bool relaxable = false;
  for (PassageEquations& p : relaxed.passages) {
    if (p.model == PassageModel::thick_hole || p.model == PassageModel::thick_gap) {
      p.model = p.model == PassageModel::thick_hole ? PassageModel::thin_hole : PassageModel::thin_gap;
      p.point_rows = true;
      relaxable = true;
    }
  }
  KinematicsWorkspace ws(chain);
  const Eigen::VectorXd start = scene.start ? *scene.start : Eigen::VectorXd::Zero(chain.dof());
  out.method = method_name(options.method);
  double best_residual = std::numeric_limits<double>::infinity();
  std::string best_problem;
  auto note_failure = [&](double residual, const std::string& why) {
    if (residual < best_residual || best_problem.empty()) {
      best_residual = residual;
      best_problem = why;
    }
  };
  // The candidate that came nearest to the pose without converging (see polish_on_pose()).
  double nearest_residual = std::numeric_limits<double>::infinity();
  Eigen::VectorXd nearest;
  // An obstacle or link that a candidate touches becomes a contact limit (II.B.1-2), kept at a
  // quarter of the link radius beyond touching; the candidate is converged again from where it is.
  const double contact_gap = std::max(scene.solver.margin, 0.0) + 0.25 * chain.radius;
  constexpr int kContactRounds = 4;
  std::string plan_failure;
  // Candidates on the goal pose that the validity test refused, for repair_on_goal().
  std::vector<Eigen::VectorXd> refused;

  // Initial values, tried in turn until one converges to a valid solution:
  // the backbone through the openings, the user's start itself, then the backbone bulged the
  // other ways (turned about each piece's chord by 90, 180 and 270 degrees), and last the backbone
  // laid from the zero configuration instead of the start: the laying keeps each joint on the
  // side of its start, and a start bent back (generated seed 234: J3 at -90 degrees, the arm made
  // bent forward at +95) lays the arm folded, from which no candidate comes out valid.
  // Without --all, where none of them gave a valid solution, one more attempt: the first initial
  // value with every branch combination of its analytic blocks, as --all tries them (each
  // candidate otherwise takes the branch of the smallest increments; generated seeds 2346 and 4637
  // had no solution but with --all). Not for the paper's pure sweeps, whose success the IK bench
  // measures as the paper has it, nor for Newton alone, which takes no branches.
  const Eigen::VectorXd zeros = Eigen::VectorXd::Zero(chain.dof());
  const int plain_attempts = (relaxable ? 2 : 1) * kSeeds;
  const bool branch_pass = !options.all && options.method == IkMethod::automatic;
  for (int attempt = 0; attempt < plain_attempts + (branch_pass ? 1 : 0); ++attempt) {
    if (options.deadline.expired()) out.expired = true;
    if (out.expired) break;
    const bool every_branch = attempt == plain_attempts;
    const int seed = every_branch ? 0 : attempt % kSeeds;
    const bool from_zeros = seed == kSeeds - 1;
    if (from_zeros && start.isZero()) continue;  // the first seed laid it so already
    const bool thin = !every_branch && attempt >= kSeeds;
    const ConstraintEquations& equations = thin ? relaxed : exact;
    SweepWorkspace sweeps(chain, equations);
    NewtonWorkspace newton(chain, equations);
    // The last attempt's initial value is the first's, laid already.
    const Eigen::VectorXd initial = every_branch ? out.initial
                                    : seed == 1  ? start
                                    : from_zeros ? initial_value(scene, equations, ws, zeros, 0)
                                                 : initial_value(scene, equations, ws, start, seed == 0 ? 0 : seed - 1);
    if (attempt == 0) out.initial = initial;
    // initial_value() leaves ws at its result; the others need their FK.
    if (seed == 1 || every_branch) forward_kinematics(chain, ws, initial);
    const SweepPlan plan = plan_sweep(chain, equations, ws);
    if (attempt == 0) {
      out.plan = describe(plan, equations, scene);
      plan_failure = plan.failure;
    }
    // Branch combinations of the first sweep (first seed: with --all, or in the last attempt): block
    // b takes branch digits[b].
    std::vector<std::vector<int>> combinations;
    if (options.method == IkMethod::newton || !((options.all && attempt == 0) || every_branch)) {
      combinations.push_back({});
    } else {
      std::vector<int> counts(plan.blocks.size(), 1);
      for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
        counts[b] = std::max(1, branch_count(chain, equations, plan, b, ws, initial));
      }
      std::vector<int> digits(plan.blocks.size(), 0);
      while (static_cast<int>(combinations.size()) < options.max_candidates) {
        combinations.push_back(digits);
        std::size_t b = 0;
        for (; b < digits.size(); ++b) {
          if (++digits[b] < counts[b]) break;
          digits[b] = 0;
        }
        if (b == digits.size()) break;
      }
    }
    for (const auto& branches : combinations) {
      if (options.deadline.expired()) {
        out.expired = true;
        break;
      }
      ConstraintEquations eq = equations;
      Eigen::VectorXd q_start = initial;
      for (int round = 0; round < kContactRounds; ++round) {
        SweepPlan round_plan = plan;
        std::vector<int> round_branches = branches;
        std::optional<SweepWorkspace> round_sweeps;
        std::optional<NewtonWorkspace> round_newton;
        if (round > 0) {
          forward_kinematics(chain, ws, q_start);
          round_plan = plan_sweep(chain, eq, ws);
          round_branches.clear();
          round_sweeps.emplace(chain, eq);
          round_newton.emplace(chain, eq);
        }
        Candidate c = converge(scene, eq, round_plan, round > 0 ? *round_sweeps : sweeps,
                               round > 0 ? *round_newton : newton, q_start, round_branches, options);
        ++out.candidates;
        if (out.candidates == 1) {
          out.iterations = c.result.iterations;
          out.history = c.result.history;
        }
        const double residual = std::max(c.result.position_residual, c.result.orientation_residual);
        if (c.result.status != SolveStatus::converged) {
          std::ostringstream why;
          why.precision(3);
          why << worst_constraint(scene, eq, ws, c.result.q) << " could not be met (" << to_string(c.result.status)
              << "): best residual " << c.result.position_residual << " m, " << c.result.orientation_residual << " rad";
          note_failure(residual, why.str());
          if (residual < nearest_residual) {
            nearest_residual = residual;
            nearest = c.result.q;
          }
          break;
        }
        IkSolution solution;
        solution.q = c.result.q;
        solution.report = check_configuration(scene, ws, c.result.q);
        solution.iterations = c.result.iterations;
        solution.branch = (attempt == 0 ? "" : every_branch ? "every branch of start 0: " : "start " + std::to_string(seed) + (thin ? " (thin model)" : "") + ": ") +
                        branch_text(plan, branches);
        if (solution.report.valid) {
          const bool duplicate = std::any_of(out.solutions.begin(), out.solutions.end(),
                                             [&](const IkSolution& s) { return same_configuration(s.q, solution.q); });
          if (!duplicate) out.solutions.push_back(std::move(solution));
          break;
        }
        bool added = false;
        for (const ObstacleClearance& o : solution.report.obstacles) {
          if (o.clearance < scene.solver.margin) added |= add_contact(eq, scene, o.obstacle, o.link, contact_gap);
        }
        if (solution.report.self_clearance < 0.0) {
          added |= add_self_contact(eq, scene, solution.report.self_pair_first, solution.report.self_pair_second,
                                    contact_gap);
        }
        if (!added || round + 1 == kContactRounds) refused.push_back(c.result.q);
        if (!added) {
          note_failure(0.0, "converged, but not valid: " + solution.report.problems.front());
          break;
        }
        note_failure(0.0, "converged, but not valid after " + std::to_string(round + 1) +
                              " contact rounds: " + solution.report.problems.front());
        q_start = c.result.q;
      }
      if (!options.all && !out.solutions.empty()) break;
    }
    // --all enumerates the branches of the first initial value; the others are only fallbacks.
    if (!out.solutions.empty()) break;
  }
  if (out.solutions.empty() && !out.expired && nearest.size() > 0) polish_on_pose(scene, pose, nearest, options, out, refused);
  // The last resort: the refused candidates moved, keeping the pose, until the test passes (not
  // for the paper's pure sweeps, whose success the IK bench measures as the paper has it).
  const bool repair = options.method != IkMethod::semi;
  for (std::size_t r = 0; repair && r < refused.size() && out.solutions.empty() && !options.deadline.expired(); ++r) {
    const std::optional<detail::GoalRepair> repaired = detail::repair_on_goal(scene, pose, refused[r]);
    ++out.candidates;
    if (!repaired) continue;
    IkSolution solution;
    solution.q = repaired->q;
    solution.iterations = repaired->iterations;
    solution.report = check_configuration(scene, ws, repaired->q);
    solution.branch = "a refused candidate repaired on the goal pose";
    out.solutions.push_back(std::move(solution));
  }
  std::stable_sort(out.solutions.begin(), out.solutions.end(), [](const IkSolution& a, const IkSolution& b) {
    return a.report.min_clearance > b.report.min_clearance;
  });
  if (out.expired) {
    out.failure = "solving the inverse kinematics (" + std::to_string(out.candidates) + (out.candidates == 1 ? " candidate" : " candidates") + " converged)";
  } else if (out.solutions.empty()) {
    out.failure = (plan_failure.empty() ? "" : plan_failure + "; ") + best_problem;
  }
}

/// Without obstacles, meshes or passages the lean pose-only solver (pose_solver.hpp) answers first;
/// true when it found a valid solution, which then fills `out` but the time.
bool solve_pose_first(const Scene& scene, const IkOptions& options, IkResult& out) {
  if (options.method != IkMethod::automatic || options.all || options.record_history || !pose_only(scene)) return false;
  PoseWorkspace ws(scene.robot);
  PoseSolution pose = solve_pose_scene(scene, ws);
  if (!pose.solved) return false;
  out.method = "pose-newton";
  out.plan = "all joints on the goal pose rows";
  out.iterations = pose.iterations;
  out.candidates = pose.starts;
  out.initial = scene.start ? *scene.start : Eigen::VectorXd::Zero(scene.robot.dof());
  IkSolution& solution = out.solutions.emplace_back();
  solution.q = std::move(pose.q);
  solution.report = std::move(pose.report);
  solution.branch = "pose-only, start " + std::to_string(pose.starts - 1);
  solution.iterations = pose.iterations;
  return true;
}

}  // namespace

IkResult solve_ik(const Scene& scene, const IkOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  IkResult out;
  if (scene.goal) {
    const double distance = (scene.goal->position - scene.robot.base.translation()).norm();
    if (distance > scene.robot.reach()) {
      std::ostringstream why;
      why.precision(4);
      why << "the goal position is " << distance << " m from the base, beyond the robot's reach of "
          << scene.robot.reach() << " m";
      out.failure = why.str();
      out.method = method_name(options.method);
      out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
      return out;
    }
  }
  if (scene.goal) {
    // The tool tip carries a ball of the link radius: no solution can put it nearer an obstacle.
    for (const NamedObstacle& obstacle : scene.obstacles) {
      const double distance = signed_distance(scene.goal->position, obstacle.shape);
      if (distance >= scene.robot.radius + scene.solver.margin) continue;
      std::ostringstream why;
      why.precision(4);
      why << "L" << scene.robot.dof() << " vs " << obstacle.name << ": the goal position lies "
          << (distance < 0.0 ? "inside it, " + std::to_string(-distance) + " m deep" : std::to_string(distance) + " m from it")
          << ", closer than the link radius " << scene.robot.radius << " m plus the margin " << scene.solver.margin << " m";
      out.failure = why.str();
      out.method = method_name(options.method);
      out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
      return out;
    }
  }
  if (solve_pose_first(scene, options, out)) {
    out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
    return out;
  }
  const std::vector<Passage> chosen = choose_passages(scene);
  if (!scene.passages.empty() || chosen.empty()) {
    solve_with_passages(scene, options, out);
  } else {
    // Without declared passages the walls between base and goal get theirs automatically; the
    // proportional choice lags (a chain winds more than the straight polyline), so first every
    // passage one link later than proportional, then as proportional, two later, one earlier.
    Scene with_passages = scene;
    for (int shift : {1, 0, 2, -1}) {
      with_passages.passages = chosen;
      bool fits = true;
      for (Passage& p : with_passages.passages) {
        p.link += shift;
        fits = fits && p.link >= 1 && p.link <= scene.robot.dof() - 3;
      }
      if (!fits) continue;
      IkResult attempt;
      solve_with_passages(with_passages, options, attempt);
      attempt.passages = "chosen automatically: " + describe_passages(scene, with_passages.passages);
      const bool solved = !attempt.solutions.empty();
      if (solved || out.passages.empty() || attempt.expired) out = std::move(attempt);
      if (solved || out.expired) break;
    }
  }
  out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  return out;
}


}  // namespace rrsim
