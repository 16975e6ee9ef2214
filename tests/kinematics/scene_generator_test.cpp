// The scene generator: every generated scene is feasible (its configuration passes the validity
// test), obeys the recipe's ranges, survives the YAML writer and the loader, is the same for the
// same seed, has a collision-free start, and rrcheck agrees that it is feasible.

#include "rrsim/export/scene_writer.hpp"
#include "rrsim/geometry/clearance.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/scene_generator.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <variant>

namespace rrsim {
namespace {

namespace fs = std::filesystem;

constexpr int kSeeds = 200;
constexpr double kRoundTrip = 1e-9;
constexpr double kDegree = M_PI / 180.0;

class SceneGenerator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenes_ = new std::vector<GeneratedScene>();
    for (int seed = 0; seed < kSeeds; ++seed) scenes_->push_back(generate_feasible_scene(static_cast<std::uint64_t>(seed)));
    folder_ = new fs::path(fs::temp_directory_path() / ("rrsim_scene_generator_" + std::to_string(::getpid())));
    fs::create_directories(*folder_);
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(*folder_, ignored);
    delete folder_;
    delete scenes_;
  }
  static const std::vector<GeneratedScene>& scenes() { return *scenes_; }
  static const fs::path& folder() { return *folder_; }

 private:
  static inline std::vector<GeneratedScene>* scenes_ = nullptr;
  static inline fs::path* folder_ = nullptr;
};


void expect_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), kRoundTrip) << what;
}

void expect_same_obstacle(const Obstacle& a, const Obstacle& b, const std::string& what) {
  ASSERT_EQ(a.index(), b.index()) << what;
  if (const auto* ball = std::get_if<Ball>(&a)) {
    const Ball& other = std::get<Ball>(b);
    expect_near(ball->center, other.center, what + " center");
    EXPECT_NEAR(ball->radius, other.radius, kRoundTrip) << what;
  } else if (const auto* pillar = std::get_if<Pillar>(&a)) {
    const Pillar& other = std::get<Pillar>(b);
    expect_near(pillar->point, other.point, what + " point");
    expect_near(pillar->direction, other.direction, what + " direction");
    EXPECT_NEAR(pillar->radius, other.radius, kRoundTrip) << what;
    ASSERT_EQ(pillar->length.has_value(), other.length.has_value()) << what;
    if (pillar->length) {
      EXPECT_NEAR(*pillar->length, *other.length, kRoundTrip) << what;
    }
  } else {
    const Wall& wall = std::get<Wall>(a);
    const Wall& other = std::get<Wall>(b);
    expect_near(wall.center, other.center, what + " center");
    expect_near(wall.normal, other.normal, what + " normal");
    expect_near(wall.u, other.u, what + " u");
    expect_near(wall.v, other.v, what + " v");
    EXPECT_NEAR(wall.thickness, other.thickness, kRoundTrip) << what;
    expect_near(wall.size, other.size, what + " size");
    EXPECT_EQ(wall.model, other.model) << what;
    ASSERT_EQ(wall.openings.size(), other.openings.size()) << what;
    for (std::size_t k = 0; k < wall.openings.size(); ++k) {
      EXPECT_EQ(wall.openings[k].type, other.openings[k].type) << what;
      expect_near(wall.openings[k].at, other.openings[k].at, what + " opening at");
      EXPECT_NEAR(wall.openings[k].half_width, other.openings[k].half_width, kRoundTrip) << what;
    }
  }
}

void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.robot.axes, b.robot.axes);
  expect_near(Eigen::Map<const Eigen::VectorXd>(a.robot.lengths.data(), static_cast<Eigen::Index>(a.robot.lengths.size())),
              Eigen::Map<const Eigen::VectorXd>(b.robot.lengths.data(), static_cast<Eigen::Index>(b.robot.lengths.size())),
              "links");
  EXPECT_NEAR(a.robot.radius, b.robot.radius, kRoundTrip);
  ASSERT_EQ(a.robot.limits.size(), b.robot.limits.size());
  for (std::size_t i = 0; i < a.robot.limits.size(); ++i) {
    EXPECT_NEAR(a.robot.limits[i].lower, b.robot.limits[i].lower, kRoundTrip);
    EXPECT_NEAR(a.robot.limits[i].upper, b.robot.limits[i].upper, kRoundTrip);
  }
  expect_near(a.robot.base.matrix(), b.robot.base.matrix(), "base");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    EXPECT_EQ(a.obstacles[k].name, b.obstacles[k].name);
    expect_same_obstacle(a.obstacles[k].shape, b.obstacles[k].shape, a.obstacles[k].name);
  }
  ASSERT_TRUE(a.goal && b.goal);
  expect_near(a.goal->position, b.goal->position, "goal position");
  ASSERT_TRUE(a.goal->rotation && b.goal->rotation);
  expect_near(*a.goal->rotation, *b.goal->rotation, "goal rotation");
  ASSERT_EQ(a.start.has_value(), b.start.has_value());
  if (a.start) {
    expect_near(*a.start, *b.start, "start");
  }
  ASSERT_EQ(a.passages.size(), b.passages.size());
  for (std::size_t k = 0; k < a.passages.size(); ++k) {
    EXPECT_EQ(a.passages[k].obstacle, b.passages[k].obstacle);
    EXPECT_EQ(a.passages[k].link, b.passages[k].link);
  }
  EXPECT_EQ(a.solver.margin, b.solver.margin);
}

std::string degrees_list(const Eigen::VectorXd& q) {
  std::ostringstream text;
  text.precision(17);
  for (Eigen::Index i = 0; i < q.size(); ++i) text << (i ? "," : "") << q[i] / kDegree;
  return text.str();
}

/// Output and exit status of a shell command.
std::pair<std::string, int> run(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {"", -1};
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) output += buffer.data();
  const int status = ::pclose(pipe);
  return {output, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

TEST_F(SceneGenerator, ConfigurationMadeFromIsValid) {
  for (const GeneratedScene& generated : scenes()) {
    KinematicsWorkspace ws(generated.scene.robot);
    const ValidityReport report = check_configuration(generated.scene, ws, generated.q_made_from);
    std::string problems;
    for (const std::string& problem : report.problems) problems += problem + "; ";
    EXPECT_TRUE(report.valid) << generated.scene.name << ": " << problems;
    EXPECT_LE(report.position_error, 1e-12) << generated.scene.name;
    EXPECT_LE(report.orientation_error, 1e-12) << generated.scene.name;
    EXPECT_EQ(report.passages.size(), generated.scene.passages.size());
  }
}

TEST_F(SceneGenerator, FollowsTheRecipe) {
  for (const GeneratedScene& generated : scenes()) {
    const Scene& scene = generated.scene;
    const Chain& robot = scene.robot;
    const int n = robot.dof();
    SCOPED_TRACE(scene.name + ": " + scene.description);
    EXPECT_GE(n, 10);
    EXPECT_LE(n, 24);
    EXPECT_GE(generated.attempts, 1);
    EXPECT_EQ(robot.axes.front(), JointAxis::z);
    EXPECT_EQ(robot.axes[1], JointAxis::x);
    EXPECT_EQ(robot.axes[2], JointAxis::y);
    EXPECT_EQ(robot.axes[n - 3], JointAxis::z);
    EXPECT_EQ(robot.axes[n - 2], JointAxis::x);
    EXPECT_EQ(robot.axes[n - 1], JointAxis::z);
    EXPECT_GE(robot.radius, 0.015);
    EXPECT_LE(robot.radius, 0.02);
    // Snake-like: every joint within 35 degrees but J3, which bends the arm forward by 60 to 100.
    for (int i = 0; i < n; ++i) {
      const double angle = generated.q_made_from[i] / kDegree;
      EXPECT_GE(angle, i == 2 ? 60.0 - 1e-9 : -35.0 - 1e-9) << "J" << i + 1;
      EXPECT_LE(angle, i == 2 ? 100.0 + 1e-9 : 35.0 + 1e-9) << "J" << i + 1;
    }

    KinematicsWorkspace ws(robot);
    forward_kinematics(robot, ws, generated.q_made_from);
    ASSERT_GE(scene.passages.size(), 1u);
    ASSERT_LE(scene.passages.size(), 3u);
    for (std::size_t k = 0; k < scene.passages.size(); ++k) {
      const Passage& passage = scene.passages[k];
      if (k > 0) {
        EXPECT_GE(passage.link - scene.passages[k - 1].link, 3);
      }
      const Wall& wall = std::get<Wall>(scene.obstacles[passage.obstacle].shape);
      ASSERT_EQ(wall.openings.size(), 1u);
      const Opening& opening = wall.openings.front();
      const double play = opening.half_width - robot.radius;
      EXPECT_GE(play, 0.01 - 1e-12);
      EXPECT_LE(play, 0.03 + 1e-12);
      EXPECT_GE(wall.thickness, 0.006);
      EXPECT_LE(wall.thickness, 0.09);
      EXPECT_GE(wall.size.minCoeff(), 0.8);
      EXPECT_LE(wall.size.maxCoeff(), 1.2);
      EXPECT_LT(wall.thickness + 2.0 * robot.radius, robot.lengths[passage.link]);
      // The declared model is what `model: auto` would decide.
      Wall automatic = wall;
      automatic.model = WallModel::automatic;
      EXPECT_NE(wall.model, WallModel::automatic);
      EXPECT_EQ(is_thick(automatic, opening, robot.radius), wall.model == WallModel::thick);
      // Perpendicular to the threaded link within 15 degrees.
      const Vec3 a = ws.points[passage.link];
      const Vec3 d = (ws.points[passage.link + 1] - a).normalized();
      EXPECT_GE(std::abs(d.dot(wall.normal)), std::cos(15.0 * kDegree) - 1e-12);
      // The opening is centred within 3 mm of where the link's axis crosses the mid-plane.
      const Vec3 from = wall_coordinates(wall, a);
      const Vec3 to = wall_coordinates(wall, ws.points[passage.link + 1]);
      const Vec3 crossing = from + from.z() / (from.z() - to.z()) * (to - from);
      const double off = opening.type == OpeningType::hole ? crossing.head<2>().norm() : std::abs(crossing.x());
      EXPECT_LE(off, 0.003 + 1e-12);
      if (opening.type == OpeningType::gap) {
        EXPECT_LE(std::abs(crossing.y()), 0.1 + 1e-12);
      }
    }
    int rounds = 0;
    for (const NamedObstacle& obstacle : scene.obstacles) {
      if (std::holds_alternative<Wall>(obstacle.shape)) continue;
      ++rounds;
      double nearest = std::numeric_limits<double>::infinity();
      for (int link = 0; link <= n; ++link) {
        nearest = std::min(nearest, signed_distance(link_segment(ws, link), obstacle.shape).distance - robot.radius);
      }
      EXPECT_GE(nearest, 0.01 - 1e-9) << obstacle.name;
      EXPECT_LE(nearest, 0.05 + 1e-9) << obstacle.name;
    }
    EXPECT_LE(rounds, 2);
  }
}

TEST_F(SceneGenerator, StartIsCollisionFreeForAlmostEverySeed) {
  int with_start = 0;
  for (const GeneratedScene& generated : scenes()) {
    if (!generated.scene.start) continue;
    Scene probe = generated.scene;
    probe.passages.clear();
    KinematicsWorkspace ws(probe.robot);
    const ValidityReport report = check_configuration(probe, ws, *probe.start, {.require_goal = false});
    EXPECT_TRUE(report.valid) << generated.scene.name;
    with_start += report.valid ? 1 : 0;
  }
  EXPECT_GE(with_start, kSeeds * 95 / 100);
}

TEST_F(SceneGenerator, RoundTripsThroughTheYamlWriterAndTheLoader) {
  for (const GeneratedScene& generated : scenes()) {
    const fs::path file = folder() / (generated.scene.name + ".yaml");
    write_scene(file, generated.scene);
    const Scene loaded = load_scene(file);
    SCOPED_TRACE(generated.scene.name);
    expect_same_scene(generated.scene, loaded);
    KinematicsWorkspace ws(loaded.robot);
    EXPECT_TRUE(check_configuration(loaded, ws, generated.q_made_from).valid);
  }
}

TEST_F(SceneGenerator, SameSeedGivesTheSameScene) {
  for (int seed = 0; seed < 20; ++seed) {
    const GeneratedScene again = generate_feasible_scene(static_cast<std::uint64_t>(seed));
    const GeneratedScene& first = scenes()[static_cast<std::size_t>(seed)];
    EXPECT_EQ(scene_to_yaml(again.scene), scene_to_yaml(first.scene)) << seed;
    EXPECT_EQ(again.q_made_from, first.q_made_from) << seed;
    EXPECT_EQ(again.attempts, first.attempts) << seed;
  }
  EXPECT_NE(scene_to_yaml(scenes()[0].scene), scene_to_yaml(scenes()[1].scene));
}

// A seed names one scene whatever the compiler: these are the walls gcc 12 and clang 14 both
// generate for seeds 1 and 334 (each wall's two size draws were once one call's arguments, whose
// order is the compiler's: clang drew other scenes from seed 334 on, with other kinds of walls).
TEST_F(SceneGenerator, SeedGivesTheSameWallsWithEveryCompiler) {
  const auto sizes = [](const Scene& scene) {
    std::vector<Vec2> found;
    for (const NamedObstacle& obstacle : scene.obstacles) {
      if (const Wall* wall = std::get_if<Wall>(&obstacle.shape)) found.push_back(wall->size);
    }
    return found;
  };
  const std::vector<Vec2> first = sizes(scenes()[1].scene);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0], Vec2(1.031, 1.165));
  EXPECT_EQ(first[1], Vec2(1.091, 0.998));
  EXPECT_EQ(first[2], Vec2(1.147, 0.817));
  const GeneratedScene later = generate_feasible_scene(334);
  EXPECT_NE(later.scene.description.find("L4 through a thin hole, L7 through a thick hole, 0 balls, 1 pillar"),
            std::string::npos)
      << later.scene.description;
  const std::vector<Vec2> walls = sizes(later.scene);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0], Vec2(1.071, 1.197));
  EXPECT_EQ(walls[1], Vec2(1.081, 0.954));
}

TEST_F(SceneGenerator, OptionsAreHonoured) {
  GeneratorOptions options;
  options.min_joints = options.max_joints = 14;
  options.min_walls = options.max_walls = 2;
  options.max_round_obstacles = 0;
  for (std::uint64_t seed = 1000; seed < 1010; ++seed) {
    const GeneratedScene generated = generate_feasible_scene(seed, options);
    EXPECT_EQ(generated.scene.robot.dof(), 14);
    EXPECT_EQ(generated.scene.obstacles.size(), 2u);
    EXPECT_EQ(generated.scene.passages.size(), 2u);
  }
  GeneratorOptions bad;
  bad.min_joints = 30;
  bad.max_joints = 20;
  EXPECT_THROW(generate_feasible_scene(0, bad), std::invalid_argument);
}

TEST_F(SceneGenerator, RrcheckAgreesTheConfigurationIsValid) {
  const fs::path python = "/usr/bin/python3";
  const fs::path rrcheck = fs::path(RRSIM_SHARED_DIR) / "tools" / "rrcheck.py";
  if (!fs::exists(python)) GTEST_SKIP() << "no " << python;
  if (!fs::exists(rrcheck)) GTEST_SKIP() << "no " << rrcheck;
  if (run(python.string() + " -c 'import yaml' 2>&1").second != 0) GTEST_SKIP() << "python3 has no PyYAML";
  for (const std::size_t index : {0u, 1u, 2u}) {
    const GeneratedScene& generated = scenes()[index];
    const fs::path file = folder() / ("rrcheck_" + generated.scene.name + ".yaml");
    write_scene(file, generated.scene);
    const auto [output, status] =
        run(python.string() + " " + rrcheck.string() + " " + file.string() + " --q=" + degrees_list(generated.q_made_from) + " 2>&1");
    EXPECT_EQ(status, 0) << output;
    EXPECT_NE(output.find("OK"), std::string::npos) << output;
    const auto [scene_output, scene_status] = run(python.string() + " " + rrcheck.string() + " " + file.string() + " 2>&1");
    EXPECT_EQ(scene_status, 0) << scene_output;
  }
}

}  // namespace
}  // namespace rrsim
