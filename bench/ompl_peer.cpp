#include "ompl_peer.hpp"

#include "rrsim/kinematics/path_validity.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace rrsim::bench {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

JointLimit limit_of(const Chain& chain, int joint) {
  return chain.limits.size() == 1 ? chain.limits.front() : chain.limits.at(static_cast<std::size_t>(joint));
}

Eigen::Map<const Eigen::VectorXd> as_vector(const ob::State* state, int n) {
  return {state->as<ob::RealVectorStateSpace::StateType>()->values, n};
}

/// rrsim's validity test along a path. PRM checks for solutions on a second thread, hence the lock
/// around the one workspace (uncontended, it costs nothing next to the test).
struct SharedValidity {
  explicit SharedValidity(const Scene& s) : scene(s), ws(s.robot) {}
  bool valid(const ob::State* state) {
    const std::lock_guard<std::mutex> lock(mutex);
    return check_configuration(scene, ws, as_vector(state, scene.robot.dof()),
                               {.require_goal = false, .require_passages = false})
        .valid;
  }
  const Scene& scene;
  KinematicsWorkspace ws;
  std::mutex mutex;
};

}  // namespace

const char* to_string(OmplPlanner planner) {
  switch (planner) {
    case OmplPlanner::rrt_connect: return "RRTConnect";
    case OmplPlanner::prm: return "PRM";
  }
  return "?";
}

double ompl_resolution(const Chain& chain, double max_move) {
  double diagonal_squared = 0.0;
  for (int j = 0; j < chain.dof(); ++j) {
    const JointLimit limit = limit_of(chain, j);
    diagonal_squared += (limit.upper - limit.lower) * (limit.upper - limit.lower);
  }
  double levers_squared = 0.0;
  for (const double lever : motion_levers(chain)) levers_squared += lever * lever;
  return max_move / (std::sqrt(diagonal_squared) * std::sqrt(levers_squared));
}

OmplRun plan_with_ompl(const Scene& scene, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                       const OmplOptions& options) {
  const int n = scene.robot.dof();
  if (start.size() != n || goal.size() != n) {
    throw std::invalid_argument("plan_with_ompl: start has " + std::to_string(start.size()) + " and goal " +
                                std::to_string(goal.size()) + " values, the chain " + std::to_string(n) + " joints");
  }
  // OMPL's warning that seeding after the first draw is not deterministic for RNGs already made
  // does not apply: every run builds its planner, samplers and RNGs after setSeed.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed == 0 ? 1U : options.seed);

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(n));
  for (int j = 0; j < n; ++j) {
    const JointLimit limit = limit_of(scene.robot, j);
    bounds.setLow(static_cast<unsigned int>(j), limit.lower);
    bounds.setHigh(static_cast<unsigned int>(j), limit.upper);
  }
  space->setBounds(bounds);

  og::SimpleSetup setup(space);
  auto validity = std::make_shared<SharedValidity>(scene);
  setup.setStateValidityChecker([validity](const ob::State* state) { return validity->valid(state); });
  OmplRun run;
  run.resolution = ompl_resolution(scene.robot, options.max_move);
  setup.getSpaceInformation()->setStateValidityCheckingResolution(run.resolution);

  ob::ScopedState<> from(space);
  ob::ScopedState<> to(space);
  for (int j = 0; j < n; ++j) {
    from[static_cast<unsigned int>(j)] = start[j];
    to[static_cast<unsigned int>(j)] = goal[j];
  }
  setup.setStartAndGoalStates(from, to);

  const auto si = setup.getSpaceInformation();
  if (options.planner == OmplPlanner::prm) {
    setup.setPlanner(std::make_shared<og::PRM>(si));
    // Any path satisfies the objective, so PRM stops at its first solution as RRTConnect does.
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(objective->infiniteCost());
    setup.setOptimizationObjective(objective);
  } else {
    setup.setPlanner(std::make_shared<og::RRTConnect>(si));
  }

  const auto started = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(options.seconds);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath();
  if (!run.solved) return run;

  const og::PathGeometric& path = setup.getSolutionPath();
  for (unsigned int k = 0; k < path.getStateCount(); ++k) run.path.emplace_back(as_vector(path.getState(k), n));

  // The independent check, outside the clock.
  KinematicsWorkspace ws(scene.robot);
  run.verified = true;
  if (run.path.empty() || (run.path.front() - start).norm() > 1e-9 || (run.path.back() - goal).norm() > 1e-9) {
    run.verified = false;
    run.problem = "the path does not run from the start to the goal";
    return run;
  }
  const MotionOptions motion{.max_move = options.max_move};
  for (std::size_t k = 0; k + 1 < run.path.size(); ++k) {
    const MotionCheck check = check_motion(scene, ws, run.path[k], run.path[k + 1], motion);
    if (!check.valid) {
      run.verified = false;
      run.problem = "segment " + std::to_string(k) + " fails at t = " + std::to_string(check.invalid_t) + ": " +
                    check.problem;
      return run;
    }
  }
  return run;
}

}  // namespace rrsim::bench
