#include "rrsim/kinematics/ik_solver.hpp"

#include "rrsim/kinematics/backbone.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace rrsim {
namespace {

/// The analytic initial value: the chain laid along the backbone through the openings.
Eigen::VectorXd initial_value(const Scene& scene, const ConstraintEquations& equations, KinematicsWorkspace& ws,
                              const Eigen::VectorXd& start) {
  const Chain& chain = scene.robot;
  Eigen::VectorXd q = start;
  forward_kinematics(chain, ws, q);
  if (!equations.position) return q;
  const SweepPlan reach = plan_sweep(chain, equations, ws);
  const Vec3 target = positioned_target(reach, equations);
  const auto keys = backbone_keys(chain, equations, ws, reach.positioned_point, target);
  const BackboneCurve curve = make_backbone(chain, keys);
  lay_along_backbone(chain, curve, reach.positioned_point - 2, q, ws);
  return q;
}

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
    case IkMethod::semi:
      sweep_options.anderson_depth = 0;
      sweep_options.max_sweeps = options.max_iterations;
      c.result = solve_semi_analytic(scene.robot, equations, plan, sweeps, q0, sweep_options);
      break;
    case IkMethod::newton:
      c.result = solve_newton(scene.robot, equations, newton, q0, newton_options);
      break;
    case IkMethod::automatic: {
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

IkResult solve_ik(const Scene& scene, const IkOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  IkResult out;
  const Chain& chain = scene.robot;
  const ConstraintEquations equations = make_equations(scene);
  SweepWorkspace sweeps(chain, equations);
  NewtonWorkspace newton(chain, equations);
  KinematicsWorkspace& ws = sweeps.kinematics;
  const Eigen::VectorXd start = scene.start ? *scene.start : Eigen::VectorXd::Zero(chain.dof());
  out.initial = initial_value(scene, equations, ws, start);
  forward_kinematics(chain, ws, out.initial);
  const SweepPlan plan = plan_sweep(chain, equations, ws);
  out.plan = describe(plan, equations, scene);
  out.method = options.method == IkMethod::semi     ? "semi-analytic"
               : options.method == IkMethod::newton ? "newton"
                                                    : "semi-analytic+newton";

  // Branch combinations of the first sweep: block b takes branch index digits[b].
  std::vector<int> counts(plan.blocks.size(), 1);
  if (options.all && options.method != IkMethod::newton) {
    for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
      counts[b] = std::max(1, branch_count(chain, equations, plan, b, ws, out.initial));
    }
  }
  std::vector<std::vector<int>> combinations;
  if (!options.all || options.method == IkMethod::newton) {
    combinations.push_back({});
  } else {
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

  double best_residual = std::numeric_limits<double>::infinity();
  std::string best_problem;
  for (const auto& branches : combinations) {
    Candidate c = converge(scene, equations, plan, sweeps, newton, out.initial, branches, options);
    ++out.candidates;
    if (out.candidates == 1) {
      out.iterations = c.result.iterations;
      out.history = c.result.history;
    }
    const double residual = std::max(c.result.position_residual, c.result.orientation_residual);
    if (c.result.status != SolveStatus::converged) {
      if (residual < best_residual) {
        best_residual = residual;
        std::ostringstream why;
        why.precision(3);
        why << "the equations did not converge (" << to_string(c.result.status) << "): best residual "
            << c.result.position_residual << " m, " << c.result.orientation_residual << " rad";
        best_problem = why.str();
      }
      continue;
    }
    IkSolution solution;
    solution.q = c.result.q;
    solution.report = check_configuration(scene, ws, c.result.q);
    solution.iterations = c.result.iterations;
    solution.branch = branch_text(plan, c.branches);
    if (!solution.report.valid) {
      if (best_residual > 0.0 || best_problem.empty()) {
        best_residual = 0.0;
        best_problem = "converged, but not valid: " + solution.report.problems.front();
      }
      continue;
    }
    const bool duplicate = std::any_of(out.solutions.begin(), out.solutions.end(),
                                       [&](const IkSolution& s) { return same_configuration(s.q, solution.q); });
    if (!duplicate) out.solutions.push_back(std::move(solution));
    if (!options.all) break;
  }
  std::stable_sort(out.solutions.begin(), out.solutions.end(), [](const IkSolution& a, const IkSolution& b) {
    return a.report.min_clearance > b.report.min_clearance;
  });
  if (out.solutions.empty()) {
    out.failure = (plan.failure.empty() ? "" : plan.failure + "; ") + best_problem;
  }
  out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace rrsim
