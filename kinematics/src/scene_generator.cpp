#include "rrsim/kinematics/scene_generator.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

namespace rrsim {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kMaxTilt = 15.0 * kDegree;       // wall normal against the threaded link
constexpr double kJointToFace = 0.005;            // threaded link's joints beyond the faces, beyond r
constexpr double kWallToLink = 0.001;             // least clearance of a placed wall to any link
constexpr double kWallToWall = 0.01;              // least gap between two walls' boxes
constexpr double kRoundToAnything = 0.01;         // least gap of a ball or pillar to links, walls, others
constexpr double kStartClearance = 0.005;         // preferred clearance of the start
// Drawn values are rounded to these many steps per unit, so that files and configurations read well.
constexpr double kLengthSteps = 1e4;              // per metre: link lengths, radii, thicknesses, free play
constexpr double kSizeSteps = 1e3;                // per metre: wall sizes, ball and pillar radii and lengths
constexpr double kAngleSteps = 1e2;               // per degree: joint angles of q_made_from
constexpr int kConfigurationTries = 50;           // q_made_from draws per robot
constexpr int kWallTries = 12;                    // placements per wall
constexpr int kRoundTries = 20;                   // placements per ball or pillar

/// Uniform draws from one std::mt19937_64. The conversions are written out (not the standard
/// distributions, whose algorithms are left to the library) so that a seed gives the same scene
/// with every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// Uniform integer in [lo, hi]; the modulo bias is below 2^-50 for the small ranges used here.
  int integer(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return unit() < p; }
  /// A uniformly random unit vector perpendicular to unit `d`.
  Vec3 perpendicular(const Vec3& d) {
    const Vec3 e1 = d.unitOrthogonal();
    const Vec3 e2 = d.cross(e1);
    const double phi = uniform(0.0, 2.0 * M_PI);
    return std::cos(phi) * e1 + std::sin(phi) * e2;
  }

 private:
  std::mt19937_64 engine_;
};

/// `value` rounded to 1 / steps; the division makes it the double nearest the decimal it names.
double rounded(double value, double steps) { return std::round(value * steps) / steps; }

/// A joint angle drawn in degrees, rounded, in radians as the scene loader converts it.
double angle(Random& rng, double lo_degrees, double hi_degrees) {
  return rounded(rng.uniform(lo_degrees, hi_degrees), kAngleSteps) * kDegree;
}

void check_options(const GeneratorOptions& o) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("generate_feasible_scene: " + what);
  };
  if (o.min_joints < 8 || o.max_joints > 64 || o.min_joints > o.max_joints) {
    fail("joints must satisfy 8 <= min_joints <= max_joints <= 64, got " + std::to_string(o.min_joints) + " and " +
         std::to_string(o.max_joints));
  }
  if (o.min_walls < 0 || o.min_walls > o.max_walls) {
    fail("walls must satisfy 0 <= min_walls <= max_walls, got " + std::to_string(o.min_walls) + " and " +
         std::to_string(o.max_walls));
  }
  if (o.min_link_spacing < 1) fail("min_link_spacing must be >= 1, got " + std::to_string(o.min_link_spacing));
  if (o.max_round_obstacles < 0) fail("max_round_obstacles must be >= 0, got " + std::to_string(o.max_round_obstacles));
  for (const double p : {o.extra_revolute_probability, o.hole_probability, o.thick_probability}) {
    if (!(p >= 0.0 && p <= 1.0)) fail("probabilities must be in [0, 1], got " + std::to_string(p));
  }
  if (!(o.self_clearance >= 0.0)) fail("self_clearance must be >= 0, got " + std::to_string(o.self_clearance));
  if (o.max_attempts < 1) fail("max_attempts must be >= 1, got " + std::to_string(o.max_attempts));
}

Chain random_robot(Random& rng, const GeneratorOptions& options) {
  const int n = rng.integer(options.min_joints, options.max_joints);
  const int bending = n - 4;  // J2..J(n-3)
  // Slot 0 is J2 (P) and slot 1 is J3 (P', the forward bend); an extra R goes after them.
  const int extra_revolute = rng.chance(options.extra_revolute_probability) ? rng.integer(2, bending - 1) : -1;
  std::vector<JointAxis> axes{JointAxis::z};
  bool about_x = true;
  for (int slot = 0; slot < bending; ++slot) {
    if (slot == extra_revolute) {
      axes.push_back(JointAxis::z);
      continue;
    }
    axes.push_back(about_x ? JointAxis::x : JointAxis::y);
    about_x = !about_x;
  }
  axes.insert(axes.end(), {JointAxis::z, JointAxis::x, JointAxis::z});

  std::vector<double> lengths;
  const auto draw = [&rng](double lo, double hi) { return rounded(rng.uniform(lo, hi), kLengthSteps); };
  lengths.push_back(draw(0.15, 0.25));
  for (int i = 1; i <= n - 3; ++i) lengths.push_back(draw(0.08, 0.2));
  lengths.push_back(draw(0.04, 0.06));
  lengths.push_back(draw(0.04, 0.06));
  lengths.push_back(draw(0.08, 0.12));
  const double radius = draw(0.015, 0.02);
  return make_chain(std::move(axes), std::move(lengths), radius, {{-170.0 * kDegree, 170.0 * kDegree}});
}

double self_clearance(const Chain& chain, const KinematicsWorkspace& ws) {
  double least = std::numeric_limits<double>::infinity();
  const int links = chain.dof() + 1;
  for (int i = 0; i < links; ++i) {
    for (int j = i + 2; j < links; ++j) {
      const double d = segment_segment_distance({ws.points[i], ws.points[i + 1]}, {ws.points[j], ws.points[j + 1]}).distance;
      least = std::min(least, d - 2.0 * chain.radius);
    }
  }
  return least;
}

/// A snake-like configuration free of self-collision, or none within kConfigurationTries draws.
std::optional<Eigen::VectorXd> random_configuration(Random& rng, const Chain& chain, KinematicsWorkspace& ws,
                                                    const GeneratorOptions& options) {
  for (int attempt = 0; attempt < kConfigurationTries; ++attempt) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) q[i] = angle(rng, -35.0, 35.0);
    q[2] = angle(rng, 60.0, 100.0);
    forward_kinematics(chain, ws, q);
    if (self_clearance(chain, ws) >= options.self_clearance) return q;
  }
  return std::nullopt;
}

/// Links of the walls: `count` links among L4..L(n-3), `spacing` apart, in chain order.
std::vector<int> threaded_links(Random& rng, const Chain& chain, int count, int spacing) {
  std::vector<int> candidates;
  for (int link = 4; link <= chain.dof() - 3; ++link) candidates.push_back(link);
  // Fisher-Yates with our own draws, then greedy picking in that random order.
  for (int i = static_cast<int>(candidates.size()) - 1; i > 0; --i) std::swap(candidates[i], candidates[rng.integer(0, i)]);
  std::vector<int> chosen;
  for (const int link : candidates) {
    if (static_cast<int>(chosen.size()) == count) break;
    const bool apart = std::all_of(chosen.begin(), chosen.end(), [&](int other) { return std::abs(other - link) >= spacing; });
    if (apart) chosen.push_back(link);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// Whether two walls, taken as solid boxes, are more than `gap` apart (separating axis test).
bool boxes_apart(const Wall& a, const Wall& b, double gap) {
  const std::array<Vec3, 3> axes_a{a.u, a.v, a.normal};
  const std::array<Vec3, 3> axes_b{b.u, b.v, b.normal};
  const Vec3 half_a(a.size.x() / 2, a.size.y() / 2, a.thickness / 2);
  const Vec3 half_b(b.size.x() / 2, b.size.y() / 2, b.thickness / 2);
  const Vec3 between = b.center - a.center;
  const auto separates = [&](const Vec3& axis) {
    const double norm = axis.norm();
    if (norm < 1e-9) return false;
    const Vec3 l = axis / norm;
    double reach = 0.0;
    for (int k = 0; k < 3; ++k) reach += half_a[k] * std::abs(axes_a[k].dot(l)) + half_b[k] * std::abs(axes_b[k].dot(l));
    return std::abs(between.dot(l)) > reach + gap;
  };
  for (const Vec3& axis : axes_a) if (separates(axis)) return true;
  for (const Vec3& axis : axes_b) if (separates(axis)) return true;
  for (const Vec3& x : axes_a) {
    for (const Vec3& y : axes_b) if (separates(x.cross(y))) return true;
  }
  return false;
}

bool keeps_from_links(const Obstacle& obstacle, const Chain& chain, const KinematicsWorkspace& ws, double clearance) {
  for (int link = 0; link <= chain.dof(); ++link) {
    if (!keeps_distance({ws.points[link], ws.points[link + 1]}, obstacle, chain.radius + clearance)) return false;
  }
  return true;
}

/// A wall threaded by `link` at q_made_from (frames in `ws`), clear of every link and of the
/// walls placed before it; none within kWallTries draws.
std::optional<Wall> place_wall(Random& rng, const Chain& chain, const KinematicsWorkspace& ws, int link,
                               const GeneratorOptions& options, const std::vector<Wall>& placed) {
  const double r = chain.radius;
  const double length = chain.lengths[link];
  const Vec3 a = ws.points[link];
  const Vec3 d = (ws.points[link + 1] - a) / length;
  // The thickest wall whose faces leave both joints kJointToFace clear at the steepest tilt.
  const double thickest = length * std::cos(kMaxTilt) - 2.0 * (r + kJointToFace);
  for (int attempt = 0; attempt < kWallTries; ++attempt) {
    const bool hole = rng.chance(options.hole_probability);
    bool thick = rng.chance(options.thick_probability);
    const double thick_limit = std::min(0.09, thickest);
    if (thick && thick_limit < 2.2 * 0.01) thick = false;
    double play = 0.0;
    double thickness = 0.0;
    if (thick) {
      // Thick by is_thick(): thickness > 2 play, with a tenth to spare.
      play = rounded(rng.uniform(0.01, std::min(0.03, thick_limit / 2.2)), kLengthSteps);
      thickness = rounded(rng.uniform(2.2 * play, thick_limit), kLengthSteps);
    } else {
      play = rounded(rng.uniform(0.01, 0.03), kLengthSteps);
      thickness = rounded(rng.uniform(0.006, std::min({0.02, 1.8 * play, thickest})), kLengthSteps);
    }
    // The opening's centre is this far from the link's crossing of the mid-plane (in u for a gap).
    const double offset = rng.uniform(0.0, 0.003);
    // A thick wall leaves the link room for a tilt of about atan(free play / half thickness):
    // keep its axis within 0.8 p of the opening's centre across the whole thickness, allowing
    // for the wider cross-section r / cos(tilt) of a tilted link.
    double max_tilt = kMaxTilt;
    if (thick) {
      const double room = 0.8 * play - offset - r * (1.0 / std::cos(kMaxTilt) - 1.0);
      max_tilt = room > 0.0 ? std::min(kMaxTilt, std::atan(room / (thickness / 2.0))) : 0.0;
    }
    const double tilt = rng.uniform(0.0, max_tilt);
    const Vec3 normal = Eigen::AngleAxisd(tilt, rng.perpendicular(d)) * d;

    const double along = length * d.dot(normal);  // the link's extent along the normal
    const double end_fraction = (thickness / 2.0 + r + kJointToFace) / along;
    double lo = std::max(0.3, end_fraction);
    double hi = std::min(0.7, 1.0 - end_fraction);
    if (lo > hi) std::tie(lo, hi) = std::pair(end_fraction, 1.0 - end_fraction);
    if (lo > hi) continue;
    const Vec3 crossing = a + rng.uniform(lo, hi) * length * d;

    const Vec3 world_up = std::abs(normal.z()) >= 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
    const Vec3 projected_up = (world_up - normal * world_up.dot(normal)).normalized();
    const Vec3 up = Eigen::AngleAxisd(rng.uniform(-90.0, 90.0) * kDegree, normal) * projected_up;
    const Vec3 across = up.cross(normal);  // the wall's u
    const double offset_angle = rng.uniform(0.0, 2.0 * M_PI);
    Vec3 center = Vec3::Zero();
    if (hole) {
      center = crossing + offset * (std::cos(offset_angle) * across + std::sin(offset_angle) * up);
    } else {
      center = crossing + (offset_angle < M_PI ? offset : -offset) * across + rng.uniform(-0.1, 0.1) * up;
    }
    // Two draws in sequence (the order of a call's arguments is left to the compiler: in one
    // expression gcc drew the height first and clang the width, so a seed gave other scenes).
    const double height = rounded(rng.uniform(0.8, 1.2), kSizeSteps);
    const double width = rounded(rng.uniform(0.8, 1.2), kSizeSteps);
    const Vec2 size(width, height);
    const Opening opening{hole ? OpeningType::hole : OpeningType::gap, Vec2::Zero(), rounded(r + play, kLengthSteps)};
    const Wall wall = make_wall(center, normal, up, thickness, size, {opening},
                                thick ? WallModel::thick : WallModel::thin);

    Wall automatic = wall;
    automatic.model = WallModel::automatic;
    if (is_thick(automatic, opening, r) != thick) continue;  // cannot happen with the margins above
    if (!keeps_from_links(wall, chain, ws, kWallToLink)) continue;
    const bool apart = std::all_of(placed.begin(), placed.end(),
                                   [&](const Wall& other) { return boxes_apart(wall, other, kWallToWall); });
    if (apart) return wall;
  }
  return std::nullopt;
}

/// Gap between two round obstacles (balls and finite pillars), both taken as capsules.
double round_gap(const Obstacle& first, const Obstacle& second) {
  const auto capsule = [](const Obstacle& o) -> std::pair<Segment, double> {
    if (const auto* ball = std::get_if<Ball>(&o)) return {{ball->center, ball->center}, ball->radius};
    const Pillar& pillar = std::get<Pillar>(o);
    const Vec3 half = pillar.direction * (pillar.length.value_or(0.0) / 2.0);
    return {{pillar.point - half, pillar.point + half}, pillar.radius};
  };
  const auto [segment_a, radius_a] = capsule(first);
  const auto [segment_b, radius_b] = capsule(second);
  return segment_segment_distance(segment_a, segment_b).distance - radius_a - radius_b;
}

double wall_gap(const Obstacle& round, const Wall& wall) {
  if (const auto* ball = std::get_if<Ball>(&round)) return signed_distance(ball->center, wall) - ball->radius;
  const Pillar& pillar = std::get<Pillar>(round);
  const Vec3 half = pillar.direction * (*pillar.length / 2.0);
  return signed_distance(Segment{pillar.point - half, pillar.point + half}, wall).distance - pillar.radius;
}

/// A ball or pillar beside a random link, within [0.01, 0.05] m of it and kRoundToAnything of
/// everything else; none within kRoundTries draws.
std::optional<Obstacle> place_round(Random& rng, const Chain& chain, const KinematicsWorkspace& ws,
                                    const std::vector<Wall>& walls, const std::vector<Obstacle>& rounds) {
  for (int attempt = 0; attempt < kRoundTries; ++attempt) {
    const bool ball = rng.chance(0.5);
    const int link = rng.integer(1, chain.dof());
    const Vec3 a = ws.points[link];
    const Vec3 d = (ws.points[link + 1] - a).normalized();
    const Vec3 beside = a + rng.uniform(0.2, 0.8) * chain.lengths[link] * d;
    const Vec3 side = rng.perpendicular(d);
    const double clearance = rng.uniform(0.01, 0.05);
    Obstacle shape;
    if (ball) {
      const double radius = rounded(rng.uniform(0.02, 0.06), kSizeSteps);
      shape = Ball{beside + (chain.radius + clearance + radius) * side, radius};
    } else {
      const double radius = rounded(rng.uniform(0.01, 0.03), kSizeSteps);
      const double length = rounded(rng.uniform(0.5, 1.2), kSizeSteps);
      // The axis is perpendicular to the offset, so its distance to the link's axis is the offset.
      shape = Pillar{beside + (chain.radius + clearance + radius) * side, rng.perpendicular(side), radius, length};
    }
    // The link it was placed by keeps `clearance` >= kRoundToAnything; every link must keep as much.
    if (!keeps_from_links(shape, chain, ws, kRoundToAnything - 1e-9)) continue;
    const bool clear_of_walls = std::all_of(walls.begin(), walls.end(),
                                            [&](const Wall& wall) { return wall_gap(shape, wall) >= kRoundToAnything; });
    const bool clear_of_rounds = std::all_of(rounds.begin(), rounds.end(),
                                             [&](const Obstacle& other) { return round_gap(shape, other) >= kRoundToAnything; });
    if (clear_of_walls && clear_of_rounds) return shape;
  }
  return std::nullopt;
}

/// Candidate starts in the order they are tried: straight up, then the arm laid down away from
/// the goal (J3 bent back), sideways (J1 = +-90 deg), half raised, and curled back.
std::vector<Eigen::VectorXd> start_candidates(const Chain& chain) {
  const int n = chain.dof();
  const auto pose = [n](std::initializer_list<std::pair<int, double>> joints_degrees) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    for (const auto& [joint, degrees] : joints_degrees) q[joint] = degrees * kDegree;
    return q;
  };
  std::vector<Eigen::VectorXd> candidates{
      pose({}),
      pose({{2, -90.0}}),
      pose({{0, 90.0}, {2, 90.0}}),
      pose({{0, -90.0}, {2, 90.0}}),
      pose({{2, -45.0}}),
      pose({{0, 90.0}, {2, 45.0}}),
      pose({{0, -90.0}, {2, 45.0}}),
      pose({{0, 135.0}, {2, 90.0}}),
      pose({{0, -135.0}, {2, 90.0}}),
  };
  // Curled back over the base: J3 and every further P' joint bent back a little.
  Eigen::VectorXd curled = Eigen::VectorXd::Zero(n);
  for (int i = 2; i < n - 3; ++i) {
    if (chain.axes[i] == JointAxis::y) curled[i] = -25.0 * kDegree;
  }
  candidates.push_back(curled);
  return candidates;
}

/// The first candidate start that keeps kStartClearance from every obstacle, else the first that
/// is collision-free at all; limits, obstacles and self-collision only (no goal, no passages).
std::optional<Eigen::VectorXd> find_start(const Scene& scene, KinematicsWorkspace& ws) {
  Scene probe = scene;
  probe.goal.reset();
  probe.passages.clear();
  const std::vector<Eigen::VectorXd> candidates = start_candidates(scene.robot);
  std::optional<Eigen::VectorXd> fallback;
  for (const Eigen::VectorXd& q : candidates) {
    const ValidityReport report = check_configuration(probe, ws, q, {.require_goal = false});
    if (!report.valid) continue;
    if (report.min_clearance >= kStartClearance) return q;
    if (!fallback) fallback = q;
  }
  return fallback;
}

std::string describe(std::uint64_t seed, const Scene& scene) {
  std::ostringstream text;
  text << "generated by generate_feasible_scene(seed " << seed << "): " << scene.robot.dof() << " joints ("
       << composition_string(scene.robot.axes) << ")";
  for (const Passage& passage : scene.passages) {
    const Wall& wall = std::get<Wall>(scene.obstacles[passage.obstacle].shape);
    text << ", L" << passage.link << " through a " << (wall.model == WallModel::thick ? "thick " : "thin ")
         << (wall.openings.front().type == OpeningType::hole ? "hole" : "gap");
  }
  int balls = 0;
  int pillars = 0;
  for (const NamedObstacle& obstacle : scene.obstacles) {
    balls += std::holds_alternative<Ball>(obstacle.shape) ? 1 : 0;
    pillars += std::holds_alternative<Pillar>(obstacle.shape) ? 1 : 0;
  }
  text << ", " << balls << (balls == 1 ? " ball, " : " balls, ") << pillars << (pillars == 1 ? " pillar" : " pillars");
  return text.str();
}

/// One attempt: the whole recipe of the header, or none when a step does not fit.
std::optional<GeneratedScene> attempt_scene(Random& rng, std::uint64_t seed, const GeneratorOptions& options) {
  Scene scene;
  scene.robot = random_robot(rng, options);
  const Chain& chain = scene.robot;
  KinematicsWorkspace ws(chain);
  const std::optional<Eigen::VectorXd> q = random_configuration(rng, chain, ws, options);
  if (!q) return std::nullopt;
  forward_kinematics(chain, ws, *q);

  const int wall_count = rng.integer(options.min_walls, options.max_walls);
  const std::vector<int> links = threaded_links(rng, chain, wall_count, options.min_link_spacing);
  if (static_cast<int>(links.size()) < options.min_walls) return std::nullopt;
  std::vector<Wall> walls;
  for (const int link : links) {
    std::optional<Wall> wall = place_wall(rng, chain, ws, link, options, walls);
    if (!wall) return std::nullopt;
    scene.passages.push_back({walls.size(), link});
    scene.obstacles.push_back({"wall" + std::to_string(walls.size() + 1), *wall});
    walls.push_back(std::move(*wall));
  }

  const int round_count = rng.integer(0, options.max_round_obstacles);
  std::vector<Obstacle> rounds;
  int balls = 0;
  int pillars = 0;
  for (int k = 0; k < round_count; ++k) {
    const std::optional<Obstacle> shape = place_round(rng, chain, ws, walls, rounds);
    if (!shape) continue;
    const bool ball = std::holds_alternative<Ball>(*shape);
    scene.obstacles.push_back({ball ? "ball" + std::to_string(++balls) : "pillar" + std::to_string(++pillars), *shape});
    rounds.push_back(*shape);
  }

  scene.goal = Goal{ws.tool.translation(), Eigen::Matrix3d(ws.tool.linear())};
  scene.name = "generated_" + std::to_string(seed);
  scene.description = describe(seed, scene);

  if (!check_configuration(scene, ws, *q).valid) return std::nullopt;
  scene.start = find_start(scene, ws);
  if (options.require_start && !scene.start) return std::nullopt;
  return GeneratedScene{std::move(scene), *q, 0};
}

}  // namespace

GeneratedScene generate_feasible_scene(std::uint64_t seed, const GeneratorOptions& options) {
  check_options(options);
  Random rng(seed);
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    std::optional<GeneratedScene> generated = attempt_scene(rng, seed, options);
    if (!generated) continue;
    generated->attempts = attempt;
    return std::move(*generated);
  }
  throw std::runtime_error("generate_feasible_scene: no feasible scene for seed " + std::to_string(seed) + " in " +
                           std::to_string(options.max_attempts) + " attempts");
}

}  // namespace rrsim
