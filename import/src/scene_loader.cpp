#include "rrsim/import/scene_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "rrsim/import/input_error.hpp"
#include "rrsim/import/urdf_import.hpp"
#include "scene_meshes.hpp"
#include "scene_obstacles.hpp"
#include "yaml_fields.hpp"

#include <yaml-cpp/eventhandler.h>

namespace rrsim {
namespace {

using detail::Field;
using detail::Mapping;

namespace fs = std::filesystem;

constexpr std::string_view kFormat = "rrsim-scene/1";
// rrcheck's slack when it tests joint limits, radians.
constexpr double kLimitSlack = 1e-9;

double to_degrees(double radians) { return radians / detail::kRadiansPerDegree; }

// yaml-cpp quotes the offending character; a control byte would garble the one-line message.
std::string printable(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 0xf];
    }
  }
  return out;
}

// Where each document of a stream starts, and where its root node is; nothing else.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts, roots;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (roots.size() < starts.size()) roots.push_back(mark);
  }
};

// The root node of each document of the stream, found without YAML::LoadAll: yaml-cpp 0.7's LoadAll never ends
// (and fills the memory) on streams such as a lone ',' (jbeder/yaml-cpp#1040), where each
// document it reads is empty and starts at the same token. Such a token is a syntax error here.
std::vector<YAML::Mark> document_roots(const std::string& text, const fs::path& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts documents;
  while (parser.HandleNextDocument(documents)) {
    const std::size_t n = documents.starts.size();
    if (n >= 2 && documents.starts[n - 1].pos == documents.starts[n - 2].pos) {
      const YAML::Mark& at = documents.starts.back();
      const std::size_t pos = static_cast<std::size_t>(std::max(at.pos, 0));
      const std::string what = pos < text.size() ? "'" + printable(text.substr(pos, 1)) + "'" : "end of file";
      throw InputError(file, at.line + 1, "", "YAML syntax error: unexpected " + what + " at column " +
                                                  std::to_string(at.column + 1));
    }
  }
  return documents.roots;
}

YAML::Node parse_document(std::string_view text, const fs::path& file) {
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n');
    throw InputError(file, static_cast<int>(line), "",
                     "not a text file (a NUL byte at offset " + std::to_string(nul) + "); expected YAML or JSON");
  }
  const std::string stream(text);
  std::vector<YAML::Mark> roots;
  YAML::Node document;
  try {
    roots = document_roots(stream, file);
    if (roots.size() == 1) document = YAML::Load(stream);
  } catch (const YAML::Exception& error) {
    throw InputError(file, error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML syntax error: " + printable(error.msg));
  }
  if (roots.size() > 1) {
    throw InputError(file, roots[1].line + 1, "", "expected one YAML document, found " + std::to_string(roots.size()));
  }
  if (roots.empty() || document.IsNull()) {
    throw InputError(file, 0, "", "the file is empty; expected a scene mapping starting with format: rrsim-scene/1");
  }
  return document;
}

JointLimit read_limit_pair(const Field& field) {
  if (!field.node().IsSequence() || field.node().size() != 2) field.expected("a pair [lower, upper] in degrees");
  const std::vector<double> pair = detail::numbers(field);
  if (!(pair[0] < pair[1])) {
    field.fail("expected lower < upper, found [" + format_number(pair[0]) + ", " + format_number(pair[1]) + "] deg");
  }
  return {pair[0] * detail::kRadiansPerDegree, pair[1] * detail::kRadiansPerDegree};
}

// One pair [lo, hi] for all joints, or a list of n pairs.
std::vector<JointLimit> read_limits(const Field& field, int dof) {
  const std::vector<Field> items = field.items("[lower, upper] in degrees, or one such pair per joint");
  if (items.empty() || !items.front().node().IsSequence()) return {read_limit_pair(field)};
  if (static_cast<int>(items.size()) != dof) {
    field.fail("expected one pair [lower, upper] or " + std::to_string(dof) + " pairs (one per joint), found " +
               std::to_string(items.size()) + (items.size() == 1 ? " pair" : " pairs"));
  }
  std::vector<JointLimit> limits;
  for (const Field& item : items) limits.push_back(read_limit_pair(item));
  return limits;
}

// make_chain names the field first ("links[3]: ...", "limits[2] (J3): ..."); point at it in the file.
[[noreturn]] void fail_chain(const Mapping& robot, const std::string& message) {
  const std::string key = message.substr(0, message.find_first_of("[ :"));
  if (key != "joints" && key != "links" && key != "radius" && key != "limits" && key != "base") {
    robot.field().fail(message);
  }
  const std::size_t colon = message.find(": ");
  const std::string reason = colon == std::string::npos ? message : message.substr(colon + 2);
  const Field field = robot.get(key);
  if (key.size() < message.size() && message[key.size()] == '[' && field.node().IsSequence()) {
    std::size_t index = 0;
    const char* first = message.data() + key.size() + 1;
    const auto parsed = std::from_chars(first, message.data() + message.size(), index);
    if (parsed.ec == std::errc() && index < field.node().size()) field.items()[index].fail(reason);
  }
  field.fail(reason);
}

Chain read_urdf_robot(const Mapping& robot, const fs::path& folder) {
  robot.allow_only({"urdf", "radius"}, "is not allowed together with 'urdf', which gives the whole robot");
  const fs::path urdf = detail::existing_file(robot.get("urdf"), folder);
  std::optional<double> radius;
  if (const auto radius_field = robot.find("radius")) radius = detail::positive(*radius_field, "m");
  try {
    return load_urdf(urdf, radius);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& error) {
    robot.get("urdf").fail(error.what());
  }
}

Chain read_robot(const Field& field, const fs::path& folder) {
  const Mapping robot(field, "a mapping {joints, links, radius, limits, base} or {urdf, radius}");
  if (robot.find("urdf")) return read_urdf_robot(robot, folder);
  robot.allow_only({"joints", "links", "radius", "limits", "base", "urdf"});

  const Field joints = robot.get("joints");
  std::vector<JointAxis> axes;
  try {
    axes = parse_composition(detail::text(joints));
  } catch (const std::invalid_argument& error) {
    joints.fail(std::string(error.what()) + " (composition \"" + joints.node().Scalar() + "\")");
  }
  const int n = static_cast<int>(axes.size());

  const Field links = robot.get("links");
  if (!links.node().IsSequence() || static_cast<int>(links.node().size()) != n + 1) {
    links.expected("a list of " + std::to_string(n + 1) + " lengths L0..L" + std::to_string(n) + " for " +
                   std::to_string(n) + " joints");
  }
  std::vector<double> lengths;
  for (const Field& item : links.items()) lengths.push_back(detail::non_negative(item, "m"));

  const double radius = detail::positive(robot.get("radius"), "m");
  std::vector<JointLimit> limits{{-M_PI, M_PI}};  // rrcheck's default [-180, 180] deg
  if (const auto limits_field = robot.find("limits")) limits = read_limits(*limits_field, n);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  if (const auto base_field = robot.find("base")) base = detail::pose(*base_field);

  try {
    return make_chain(std::move(axes), std::move(lengths), radius, std::move(limits), base);
  } catch (const std::invalid_argument& error) {
    fail_chain(robot, error.what());
  }
}

Goal read_goal(const Field& field) {
  const Mapping goal(field, "a mapping {position: [x, y, z], rpy: [r, p, y]}");
  goal.allow_only({"position", "rpy"});
  Goal out;
  out.position = detail::vector3(goal.get("position"));
  if (const auto rpy = goal.find("rpy")) out.rotation = detail::rotation_from_rpy_degrees(*rpy);
  return out;
}

Eigen::VectorXd read_start(const Field& field, const Chain& robot) {
  const Mapping start(field, "a mapping {q: [angles in degrees]}");
  start.allow_only({"q"});
  const Field q = start.get("q");
  const int n = robot.dof();
  if (!q.node().IsSequence() || static_cast<int>(q.node().size()) != n) {
    q.expected("a list of " + std::to_string(n) + " joint angles in degrees (one per joint)");
  }
  const std::vector<Field> items = q.items();
  Eigen::VectorXd angles(n);
  for (int i = 0; i < n; ++i) {
    const double degrees = detail::number(items[i]);
    angles[i] = degrees * detail::kRadiansPerDegree;
    const JointLimit& limit = robot.limits[i];
    if (angles[i] < limit.lower - kLimitSlack || angles[i] > limit.upper + kLimitSlack) {
      items[i].fail("joint J" + std::to_string(i + 1) + " at " + format_number(degrees) +
                    " deg is outside its limits [" + format_number(to_degrees(limit.lower)) + ", " +
                    format_number(to_degrees(limit.upper)) + "] deg");
    }
  }
  return angles;
}

const char* shape_name(const Obstacle& shape) {
  if (std::holds_alternative<Ball>(shape)) return "ball";
  if (std::holds_alternative<Pillar>(shape)) return "pillar";
  return "wall";
}

std::size_t find_wall(const Field& field, const Scene& scene) {
  const std::string name = detail::text(field);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (scene.obstacles[k].name != name) continue;
    const auto* wall = std::get_if<Wall>(&scene.obstacles[k].shape);
    if (wall == nullptr) {
      field.fail("obstacle '" + name + "' is a " + shape_name(scene.obstacles[k].shape) +
                 "; a passage needs a wall (type hole, gap or wall)");
    }
    if (wall->openings.empty()) field.fail("wall '" + name + "' has no opening to pass through");
    return k;
  }
  for (const MeshObstacle& mesh : scene.meshes) {
    if (mesh.name != name) continue;
    std::string walls;
    for (const std::size_t k : mesh.primitives) {
      const auto* wall = std::get_if<Wall>(&scene.obstacles[k].shape);
      if (wall != nullptr && !wall->openings.empty()) walls += (walls.empty() ? "" : ", ") + scene.obstacles[k].name;
    }
    field.fail("obstacle '" + name + "' is a mesh; a passage names one of its modeled walls with an opening: " +
               (walls.empty() ? "(it has none)" : walls));
  }
  std::string names;
  for (const NamedObstacle& obstacle : scene.obstacles) names += (names.empty() ? "" : ", ") + obstacle.name;
  for (const MeshObstacle& mesh : scene.meshes) names += (names.empty() ? "" : ", ") + mesh.name;
  field.fail("no obstacle named '" + name + "'; the obstacles are: " + (names.empty() ? "(none)" : names));
}

// A link of radius r (plus the margin) cannot cross an opening narrower than that at the
// wall's mid-plane, however it tilts: such a passage can never hold.
void require_room(const Field& field, const Scene& scene, const Passage& p) {
  const Wall& wall = std::get<Wall>(scene.obstacles[p.obstacle].shape);
  const double needed = scene.robot.radius + std::max(scene.solver.margin, 0.0);
  double widest = 0.0;
  for (const Opening& o : wall.openings) widest = std::max(widest, o.half_width);
  if (widest >= needed) return;
  const bool hole = wall.openings.size() == 1 && wall.openings.front().type == OpeningType::hole;
  field.fail("link L" + std::to_string(p.link) + " (radius " + format_number(scene.robot.radius) + " m" +
             (scene.solver.margin > 0.0 ? " plus margin " + format_number(scene.solver.margin) + " m" : "") +
             ") cannot pass through '" + scene.obstacles[p.obstacle].name + "': its " +
             (wall.openings.size() > 1 ? "widest opening has half-width "
                                       : hole ? "hole has radius " : "gap has half-width ") +
             format_number(widest) + " m");
}

std::vector<Passage> read_passages(const Field& field, const Scene& scene) {
  std::vector<Passage> passages;
  for (const Field& item : field.items("a list of {obstacle: name, link: index}")) {
    const Mapping passage(item, "a mapping {obstacle: name, link: index}");
    passage.allow_only({"obstacle", "link"});
    Passage p;
    p.obstacle = find_wall(passage.get("obstacle"), scene);
    p.link = static_cast<int>(detail::integer(passage.get("link"), 0, scene.robot.dof()));
    require_room(item, scene, p);
    passages.push_back(p);
  }
  return passages;
}

// A joint speed limit in degrees per second (or per second squared): one number for every joint,
// or one per joint. Returns radians; `common` gets the single number, `own` the list.
void read_joint_rates(const Field& field, int dof, std::string_view unit, double& common, std::vector<double>& own) {
  if (!field.node().IsSequence()) {
    common = detail::positive(field, unit) * detail::kRadiansPerDegree;
    return;
  }
  const std::vector<Field> items = field.items("a number, or one per joint");
  if (static_cast<int>(items.size()) != dof) {
    field.fail("expected one number or " + std::to_string(dof) + " (one per joint), found " +
               std::to_string(items.size()));
  }
  own.clear();
  for (const Field& item : items) own.push_back(detail::positive(item, unit) * detail::kRadiansPerDegree);
}

SolverSettings read_solver(const Field& field, int dof) {
  const Mapping solver(field, "a mapping {margin, tolerance: {position, orientation}, velocity, acceleration}");
  solver.allow_only({"margin", "tolerance", "velocity", "acceleration"});
  SolverSettings out;
  if (const auto velocity = solver.find("velocity")) {
    read_joint_rates(*velocity, dof, "deg/s", out.timing.max_velocity, out.timing.velocity);
  }
  if (const auto acceleration = solver.find("acceleration")) {
    read_joint_rates(*acceleration, dof, "deg/s^2", out.timing.max_acceleration, out.timing.acceleration);
  }
  if (const auto margin = solver.find("margin")) out.margin = detail::non_negative(*margin, "m");
  if (const auto tolerance_field = solver.find("tolerance")) {
    const Mapping tolerance(*tolerance_field, "a mapping {position: metres, orientation: radians}");
    tolerance.allow_only({"position", "orientation"});
    if (const auto p = tolerance.find("position")) out.position_tolerance = detail::positive(*p, "m");
    if (const auto o = tolerance.find("orientation")) out.orientation_tolerance = detail::positive(*o, "rad");
  }
  return out;
}

}  // namespace

Scene load_scene(const fs::path& file) {
  std::error_code error;
  if (!fs::exists(file, error)) throw InputError(file, 0, "", "cannot read the scene: no such file");
  if (fs::is_directory(file, error)) throw InputError(file, 0, "", "cannot read the scene: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "", "cannot open the scene file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file, 0, "", "error while reading the scene file");
  return parse_scene(text.str(), file);
}

Scene parse_scene(std::string_view text, const fs::path& file) {
  const YAML::Node root = parse_document(text, file);
  const Field top(root, file, "", detail::line_of(root, 0));
  const Mapping scene_map(top, "a mapping of scene fields (format, robot, obstacles, ...)");
  const Field format = scene_map.get("format");
  if (!format.node().IsScalar()) format.expected(std::string(kFormat));
  if (format.node().Scalar() != kFormat) {
    format.fail("expected " + std::string(kFormat) + ", found '" + format.node().Scalar() + "'");
  }
  scene_map.allow_only({"format", "name", "description", "robot", "obstacles", "goal", "start", "passages", "solver"});

  const fs::path folder = file.parent_path();
  Scene scene;
  scene.source = file;
  scene.name = file.stem().string();
  if (const auto name = scene_map.find("name")) {
    scene.name = detail::text(*name);
    if (scene.name.empty()) name->expected("a non-empty name");
  }
  if (const auto description = scene_map.find("description")) scene.description = detail::text(*description);
  scene.robot = read_robot(scene_map.get("robot"), folder);
  if (const auto obstacles = scene_map.find("obstacles")) {
    detail::SceneObstacles read = detail::read_obstacles(*obstacles, folder);
    scene.obstacles = std::move(read.solids);
    scene.meshes = std::move(read.meshes);
    detail::model_scene_meshes(scene);
  }
  if (const auto goal = scene_map.find("goal")) scene.goal = read_goal(*goal);
  if (const auto start = scene_map.find("start")) scene.start = read_start(*start, scene.robot);
  if (const auto solver = scene_map.find("solver")) scene.solver = read_solver(*solver, scene.robot.dof());  // passages need the margin
  if (const auto passages = scene_map.find("passages")) scene.passages = read_passages(*passages, scene);
  return scene;
}

}  // namespace rrsim
