// The pose-only solver: on random reachable targets (the tool pose of random valid configurations)
// of paper14's chain and of random chains, its solutions hit the target within the tolerances,
// keep the joint limits and pass check_configuration; position-only goals; unreachable targets
// fail cleanly; the iteration allocates nothing; solve_ik answers pose-only scenes with it.

#include "rrsim/kinematics/ik_solver.hpp"
#include "rrsim/kinematics/pose_solver.hpp"

#include "sample_scenes.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

// The iteration makes no allocation: operator new is counted (allocation_counter.hpp), and malloc
// too (Eigen's dynamic types call it directly), by forwarding to glibc's __libc_malloc, except
// under a sanitizer, which owns malloc.
#include "allocation_counter.hpp"

using rrsim::test::allocation_count;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RRSIM_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define RRSIM_SANITIZED 1
#endif
#endif
#if defined(__GLIBC__) && !defined(RRSIM_SANITIZED)
#define RRSIM_COUNT_MALLOC 1
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  ++allocation_count;
  return __libc_malloc(size);
}
#endif

namespace rrsim {
namespace {

Eigen::VectorXd random_configuration(std::mt19937_64& rng, const Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    std::uniform_real_distribution<double> in_limits(chain.limits[i].lower, chain.limits[i].upper);
    q[i] = in_limits(rng);
  }
  return q;
}

/// paper14's robot alone, with a pose goal, starting from zeros.
Scene pose_scene(const Chain& chain) {
  Scene scene;
  scene.name = "pose";
  scene.robot = chain;
  scene.start = Eigen::VectorXd::Zero(chain.dof());
  scene.goal = Goal{};
  return scene;
}

/// Sets the goal to the tool pose of a random valid configuration (so that a valid solution exists).
void random_reachable_goal(std::mt19937_64& rng, Scene& scene, bool with_rotation) {
  KinematicsWorkspace ws(scene.robot);
  for (;;) {
    const Eigen::VectorXd q = random_configuration(rng, scene.robot);
    forward_kinematics(scene.robot, ws, q);
    scene.goal->position = ws.tool.translation();
    scene.goal->rotation = ws.tool.linear();
    if (check_configuration(scene, ws, q).valid) break;
  }
  if (!with_rotation) scene.goal->rotation.reset();
}

/// The relations every solution must satisfy, checked independently of the solver's own report.
void expect_hits_goal(const Scene& scene, const PoseSolution& s, const std::string& what) {
  const Chain& chain = scene.robot;
  for (int i = 0; i < chain.dof(); ++i) {
    EXPECT_GE(s.q[i], chain.limits[i].lower) << what << " J" << i + 1;
    EXPECT_LE(s.q[i], chain.limits[i].upper) << what << " J" << i + 1;
  }
  const Eigen::Isometry3d tool = tool_pose(chain, s.q);
  EXPECT_LE((tool.translation() - scene.goal->position).norm(), scene.solver.position_tolerance) << what;
  if (scene.goal->rotation) {
    EXPECT_LE(rotation_angle_between(*scene.goal->rotation, tool.linear()), scene.solver.orientation_tolerance) << what;
  }
  KinematicsWorkspace ws(chain);
  const ValidityReport report = check_configuration(scene, ws, s.q);
  EXPECT_TRUE(report.valid) << what << ": " << (report.problems.empty() ? "" : report.problems.front());
}

/// Solves `targets` random reachable goals; returns how many the pose solver solved.
int solve_random_targets(Scene& scene, std::mt19937_64& rng, int targets, bool with_rotation, const std::string& what) {
  PoseWorkspace ws(scene.robot);
  int solved = 0;
  for (int k = 0; k < targets; ++k) {
    random_reachable_goal(rng, scene, with_rotation);
    const PoseSolution s = solve_pose_scene(scene, ws);
    if (!s.solved) {
      EXPECT_FALSE(s.failure.empty()) << what;
      continue;
    }
    ++solved;
    expect_hits_goal(scene, s, what + " target " + std::to_string(k));
  }
  return solved;
}

TEST(PoseSolver, Paper14ChainReachesRandomPoses) {
  Scene scene = pose_scene(testing::load_sample("paper14").robot);
  std::mt19937_64 rng(14);
  const int targets = 400;
  const int solved = solve_random_targets(scene, rng, targets, true, "paper14");
  // Some targets only have self-colliding solutions near the start's branch; the rest are solved.
  EXPECT_GE(solved, targets * 97 / 100);
}

TEST(PoseSolver, Paper14ChainReachesRandomPositions) {
  Scene scene = pose_scene(testing::load_sample("paper14").robot);
  std::mt19937_64 rng(3);
  const int targets = 300;
  const int solved = solve_random_targets(scene, rng, targets, false, "paper14 position only");
  EXPECT_GE(solved, targets * 98 / 100);
}

TEST(PoseSolver, RandomChainsReachRandomPoses) {
  std::mt19937_64 rng(2024);
  int targets = 0;
  int solved = 0;
  for (int c = 0; c < 40; ++c) {
    const int n = std::uniform_int_distribution<int>(7, 20)(rng);
    std::vector<JointAxis> axes(n);
    std::vector<double> lengths(n + 1);
    std::vector<JointLimit> limits(n);
    for (int i = 0; i < n; ++i) {
      axes[i] = static_cast<JointAxis>(std::uniform_int_distribution<int>(0, 2)(rng));
      const double half = std::uniform_real_distribution<double>(1.0, 3.0)(rng);
      limits[i] = {-half, half};
    }
    for (double& l : lengths) l = std::uniform_real_distribution<double>(0.05, 0.3)(rng);
    // A pose needs two different axes among the last three joints (a wrist), as a robot has.
    axes[n - 3] = JointAxis::z;
    axes[n - 2] = JointAxis::x;
    axes[n - 1] = JointAxis::z;
    Scene scene = pose_scene(make_chain(axes, lengths, 0.01, limits));
    solved += solve_random_targets(scene, rng, 10, true, "chain " + std::to_string(c) + " " + composition_string(axes));
    targets += 10;
  }
  EXPECT_GE(solved, targets * 95 / 100);
}

TEST(PoseSolver, PositionOnlyIgnoresTheOrientation) {
  Scene scene = pose_scene(testing::load_sample("paper14").robot);
  scene.goal->position = Eigen::Vector3d(0.4, -0.3, 0.9);
  PoseWorkspace ws(scene.robot);
  const PoseSolution s = solve_pose_scene(scene, ws);
  ASSERT_TRUE(s.solved) << s.failure;
  expect_hits_goal(scene, s, "position only");
  EXPECT_EQ(s.report.orientation_error, 0.0);
}

TEST(PoseSolver, UnreachableTargetFailsCleanly) {
  // Within the reach sphere, but at full stretch along z the tool cannot point sideways.
  Scene scene = pose_scene(testing::load_sample("paper14").robot);
  scene.goal->position = Eigen::Vector3d(0.0, 0.0, 2.0);
  scene.goal->rotation = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  PoseWorkspace ws(scene.robot);
  const PoseOptions options;
  const PoseSolution s = solve_pose_scene(scene, ws, options);
  EXPECT_FALSE(s.solved);
  EXPECT_EQ(s.starts, options.restarts + 1);
  EXPECT_NE(s.failure.find("could not be met"), std::string::npos) << s.failure;
  ASSERT_EQ(s.q.size(), scene.robot.dof());
  for (int i = 0; i < scene.robot.dof(); ++i) {
    EXPECT_GE(s.q[i], scene.robot.limits[i].lower);
    EXPECT_LE(s.q[i], scene.robot.limits[i].upper);
  }
  // solve_ik then falls back to the general path, which fails as well and says why.
  const IkResult result = solve_ik(scene);
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_FALSE(result.failure.empty());
}

TEST(PoseSolver, LimitsAreKeptWhenTheTargetPullsBeyondThem) {
  // Narrow limits: the straight-line step towards the goal leaves them; every iterate is clamped.
  const Chain wide = testing::load_sample("paper14").robot;
  const Chain chain = make_chain(wide.axes, wide.lengths, wide.radius, {{-0.6, 0.6}});
  Scene scene = pose_scene(chain);
  std::mt19937_64 rng(99);
  const int solved = solve_random_targets(scene, rng, 100, true, "narrow limits");
  EXPECT_GE(solved, 90);
}

TEST(PoseSolver, TheIterationAllocatesNothing) {
  // An unreachable goal runs the iteration to its cap: the allocations of one call do not
  // depend on how many iterations it makes.
  const Chain chain = testing::load_sample("paper14").robot;
  Goal goal;
  goal.position = Eigen::Vector3d(0.0, 0.0, 2.0);
  goal.rotation = Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const SolverSettings settings;
  PoseWorkspace ws(chain);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(chain.dof(), 0.1);
  auto allocations = [&](int iterations) {
    PoseOptions options;
    options.max_iterations = iterations;
    options.stall_iterations = 1000;
    const long before = allocation_count.load();
    const SolveResult r = solve_pose(chain, goal, settings, ws, q0, options);
    const long made = allocation_count.load() - before;
    EXPECT_EQ(r.iterations, iterations);
    EXPECT_EQ(r.status, SolveStatus::max_iterations);
    return made;
  };
#ifdef RRSIM_COUNT_MALLOC
  {  // The count sees Eigen's allocations too.
    const long before = allocation_count.load();
    Eigen::VectorXd scratch(chain.dof());
    scratch.setZero();
    EXPECT_GE(allocation_count.load() - before, 1);
  }
#endif
  const long few = allocations(2);
  const long many = allocations(60);
  EXPECT_EQ(many, few);
  EXPECT_LE(few, 1);  // the result's q
}

TEST(PoseSolver, SolveIkAnswersPoseOnlyScenesWithIt) {
  Scene scene = pose_scene(testing::load_sample("paper14").robot);
  std::mt19937_64 rng(5);
  random_reachable_goal(rng, scene, true);
  const IkResult result = solve_ik(scene);
  ASSERT_FALSE(result.solutions.empty()) << result.failure;
  EXPECT_EQ(result.method, "pose-newton");
  KinematicsWorkspace ws(scene.robot);
  EXPECT_TRUE(check_configuration(scene, ws, result.solutions.front().q).valid);
  // With an obstacle the general path answers, as before.
  const Scene paper14 = testing::load_sample("paper14");
  EXPECT_NE(solve_ik(paper14).method, "pose-newton");
}

TEST(PoseSolver, ItsKinematicsAgreeWithForwardKinematics) {
  // The iteration turns each joint's cosine and sine by the step taken and runs its own frame
  // recursion; the errors it reports after k iterations are those of forward_kinematics at its q.
  const Chain chain = testing::load_sample("paper14").robot;
  Scene scene = pose_scene(chain);
  std::mt19937_64 rng(77);
  PoseWorkspace ws(chain);
  for (int k = 0; k < 60; ++k) {
    random_reachable_goal(rng, scene, true);
    PoseOptions options;
    options.max_iterations = k % 12;
    options.max_step = k % 2 == 0 ? 0.6 : 2.0;  // also steps beyond the series' range
    const Eigen::VectorXd q0 = random_configuration(rng, chain);
    const SolveResult r = solve_pose(chain, *scene.goal, scene.solver, ws, q0, options);
    const Eigen::Isometry3d tool = tool_pose(chain, r.q);
    EXPECT_NEAR(r.position_residual, (tool.translation() - scene.goal->position).norm(), 1e-12) << k;
    EXPECT_NEAR(r.orientation_residual, rotation_angle_between(*scene.goal->rotation, tool.linear()), 1e-11) << k;
  }
}

TEST(PoseSolver, RejectsMismatchedSizes) {
  const Chain chain = testing::load_sample("paper14").robot;
  PoseWorkspace ws(chain);
  Goal goal;
  EXPECT_THROW(solve_pose(chain, goal, SolverSettings{}, ws, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
