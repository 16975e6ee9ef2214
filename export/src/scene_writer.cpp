#include "rrsim/export/scene_writer.hpp"

#include "rrsim/export/atomic_file.hpp"
#include "rrsim/geometry/number_text.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <variant>

namespace rrsim {
namespace {

// The same constant load_scene multiplies degrees by, so that angles read back bit for bit.
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

// PyYAML (rrcheck) reads "1e-06" as a string: YAML 1.1 floats need a dot in the mantissa.
std::string yaml_1_1_float(std::string text) {
  const std::size_t e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

/// Fixed-point text of `value` with `decimals` digits after the point.
std::string fixed_number(double value, int decimals) {
  std::array<char, 64> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, decimals);
  return std::string(buffer.data(), result.ptr);
}

double parse(const std::string& text) {
  double value = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

void check_finite(double value, std::string_view field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument("scene_to_yaml: " + std::string(field) + " is not finite (" +
                                std::to_string(value) + ")");
  }
}

/// The shortest text that reads back to `value` exactly.
std::string exact_number(double value, std::string_view field) {
  check_finite(value, field);
  if (value == 0.0) return "0";
  return yaml_1_1_float(shortest_number(value));
}

/// Degrees of `radians`, with the fewest decimals whose reading times kRadiansPerDegree gives
/// `radians` back exactly ("90", not "90.00000000000001"); the shortest text of the degree
/// value when no fixed-point text up to 16 decimals does.
std::string degrees(double radians, std::string_view field) {
  check_finite(radians, field);
  if (radians == 0.0) return "0";
  const double value = radians / kRadiansPerDegree;
  for (int decimals = 0; decimals <= 16; ++decimals) {
    const std::string text = fixed_number(value, decimals);
    if (parse(text) * kRadiansPerDegree == radians) return text;
  }
  return yaml_1_1_float(shortest_number(value));
}

template <typename Vector>
void emit_numbers(YAML::Emitter& out, const Vector& v, std::string_view field) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << exact_number(v[i], field);
  out << YAML::EndSeq;
}

template <typename Vector>
void emit_degrees(YAML::Emitter& out, const Vector& v, std::string_view field) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << degrees(v[i], field);
  out << YAML::EndSeq;
}

void emit_pose(YAML::Emitter& out, const Eigen::Isometry3d& X, std::string_view field) {
  out << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value;
  emit_numbers(out, Eigen::Vector3d(X.translation()), field);
  out << YAML::Key << "rpy" << YAML::Value;
  emit_degrees(out, rotation_to_rpy(X.linear()), field);
  out << YAML::EndMap;
}

bool same_limits(const std::vector<JointLimit>& limits) {
  for (const JointLimit& limit : limits) {
    if (limit.lower != limits.front().lower || limit.upper != limits.front().upper) return false;
  }
  return true;
}

void emit_limit(YAML::Emitter& out, const JointLimit& limit) {
  out << YAML::Flow << YAML::BeginSeq << degrees(limit.lower, "robot.limits")
      << degrees(limit.upper, "robot.limits") << YAML::EndSeq;
}

void emit_robot(YAML::Emitter& out, const Chain& robot) {
  out << YAML::BeginMap;
  out << YAML::Key << "joints" << YAML::Value << composition_string(robot.axes);
  out << YAML::Key << "links" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double length : robot.lengths) out << exact_number(length, "robot.links");
  out << YAML::EndSeq;
  out << YAML::Key << "radius" << YAML::Value << exact_number(robot.radius, "robot.radius");
  out << YAML::Key << "limits" << YAML::Value;
  if (!robot.limits.empty() && same_limits(robot.limits)) {
    emit_limit(out, robot.limits.front());
  } else {
    out << YAML::BeginSeq;
    for (const JointLimit& limit : robot.limits) emit_limit(out, limit);
    out << YAML::EndSeq;
  }
  out << YAML::Key << "base" << YAML::Value;
  emit_pose(out, robot.base, "robot.base");
  out << YAML::EndMap;
}

const char* model_name(WallModel model) {
  switch (model) {
    case WallModel::thin:
      return "thin";
    case WallModel::thick:
      return "thick";
    case WallModel::automatic:
      break;
  }
  return "auto";
}

// A wall with a single opening at its centre has the short forms `hole` and `gap`.
bool single_central_opening(const Wall& wall) {
  if (wall.openings.size() != 1) return false;
  const Opening& o = wall.openings.front();
  return o.type == OpeningType::hole ? o.at.isZero(0.0) : o.at.x() == 0.0;
}

void emit_wall(YAML::Emitter& out, const Wall& wall) {
  const bool short_form = single_central_opening(wall);
  const Opening* single = short_form ? &wall.openings.front() : nullptr;
  out << YAML::Key << "type" << YAML::Value
      << (single == nullptr ? "wall" : single->type == OpeningType::hole ? "hole" : "gap");
  out << YAML::Key << "center" << YAML::Value;
  emit_numbers(out, wall.center, "wall.center");
  out << YAML::Key << "normal" << YAML::Value;
  emit_numbers(out, wall.normal, "wall.normal");
  out << YAML::Key << "up" << YAML::Value;
  emit_numbers(out, wall.v, "wall.up");
  out << YAML::Key << "thickness" << YAML::Value << exact_number(wall.thickness, "wall.thickness");
  out << YAML::Key << "size" << YAML::Value;
  emit_numbers(out, wall.size, "wall.size");
  if (single != nullptr && single->type == OpeningType::hole) {
    out << YAML::Key << "radius" << YAML::Value << exact_number(single->half_width, "wall.radius");
  } else if (single != nullptr) {
    out << YAML::Key << "width" << YAML::Value << exact_number(2.0 * single->half_width, "wall.width");
  } else {
    out << YAML::Key << "openings" << YAML::Value << YAML::BeginSeq;
    for (const Opening& o : wall.openings) {
      out << YAML::Flow << YAML::BeginMap;
      if (o.type == OpeningType::hole) {
        out << YAML::Key << "type" << YAML::Value << "hole" << YAML::Key << "at" << YAML::Value;
        emit_numbers(out, o.at, "wall.openings.at");
        out << YAML::Key << "radius" << YAML::Value << exact_number(o.half_width, "wall.openings.radius");
      } else {
        out << YAML::Key << "type" << YAML::Value << "gap" << YAML::Key << "at" << YAML::Value
            << exact_number(o.at.x(), "wall.openings.at");
        out << YAML::Key << "width" << YAML::Value << exact_number(2.0 * o.half_width, "wall.openings.width");
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (wall.model != WallModel::automatic) out << YAML::Key << "model" << YAML::Value << model_name(wall.model);
}

void emit_obstacle(YAML::Emitter& out, const NamedObstacle& obstacle) {
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << obstacle.name;
  if (const auto* ball = std::get_if<Ball>(&obstacle.shape)) {
    out << YAML::Key << "type" << YAML::Value << "ball" << YAML::Key << "center" << YAML::Value;
    emit_numbers(out, ball->center, "ball.center");
    out << YAML::Key << "radius" << YAML::Value << exact_number(ball->radius, "ball.radius");
  } else if (const auto* pillar = std::get_if<Pillar>(&obstacle.shape)) {
    out << YAML::Key << "type" << YAML::Value << "pillar" << YAML::Key << "point" << YAML::Value;
    emit_numbers(out, pillar->point, "pillar.point");
    out << YAML::Key << "direction" << YAML::Value;
    emit_numbers(out, pillar->direction, "pillar.direction");
    out << YAML::Key << "radius" << YAML::Value << exact_number(pillar->radius, "pillar.radius");
    if (pillar->length) out << YAML::Key << "length" << YAML::Value << exact_number(*pillar->length, "pillar.length");
  } else {
    emit_wall(out, std::get<Wall>(obstacle.shape));
  }
  out << YAML::EndMap;
}

void emit_mesh(YAML::Emitter& out, const MeshObstacle& mesh, const std::filesystem::path& folder) {
  const std::filesystem::path file = folder.empty() ? mesh.file : mesh.file.lexically_proximate(folder);
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << mesh.name;
  out << YAML::Key << "type" << YAML::Value << "mesh";
  out << YAML::Key << "file" << YAML::Value << file.generic_string();
  out << YAML::Key << "scale" << YAML::Value << exact_number(mesh.scale, "mesh.scale");
  out << YAML::Key << "pose" << YAML::Value;
  emit_pose(out, mesh.pose, "mesh.pose");
  out << YAML::EndMap;
}

}  // namespace

std::string scene_to_yaml(const Scene& scene, const std::filesystem::path& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "rrsim-scene/1";
  if (!scene.name.empty()) out << YAML::Key << "name" << YAML::Value << scene.name;
  if (!scene.description.empty()) out << YAML::Key << "description" << YAML::Value << scene.description;
  out << YAML::Key << "robot" << YAML::Value;
  emit_robot(out, scene.robot);
  if (!scene.obstacles.empty() || !scene.meshes.empty()) {
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const NamedObstacle& obstacle : scene.obstacles) emit_obstacle(out, obstacle);
    for (const MeshObstacle& mesh : scene.meshes) emit_mesh(out, mesh, folder);
    out << YAML::EndSeq;
  }
  if (scene.goal) {
    out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "position" << YAML::Value;
    emit_numbers(out, scene.goal->position, "goal.position");
    if (scene.goal->rotation) {
      out << YAML::Key << "rpy" << YAML::Value;
      emit_degrees(out, rotation_to_rpy(*scene.goal->rotation), "goal.rpy");
    }
    out << YAML::EndMap;
  }
  if (scene.start) {
    out << YAML::Key << "start" << YAML::Value << YAML::BeginMap << YAML::Key << "q" << YAML::Value;
    emit_degrees(out, *scene.start, "start.q");
    out << YAML::EndMap;
  }
  if (!scene.passages.empty()) {
    out << YAML::Key << "passages" << YAML::Value << YAML::BeginSeq;
    for (const Passage& passage : scene.passages) {
      if (passage.obstacle >= scene.obstacles.size()) {
        throw std::invalid_argument("scene_to_yaml: a passage names obstacle " + std::to_string(passage.obstacle) +
                                    " of " + std::to_string(scene.obstacles.size()));
      }
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "obstacle" << YAML::Value
          << scene.obstacles[passage.obstacle].name << YAML::Key << "link" << YAML::Value << passage.link
          << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "margin" << YAML::Value << exact_number(scene.solver.margin, "solver.margin");
  out << YAML::Key << "tolerance" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value << exact_number(scene.solver.position_tolerance, "solver.tolerance");
  out << YAML::Key << "orientation" << YAML::Value
      << exact_number(scene.solver.orientation_tolerance, "solver.tolerance");
  out << YAML::EndMap << YAML::EndMap;
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("scene_to_yaml: YAML emitter error: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

std::string obstacles_to_yaml(const std::vector<NamedObstacle>& obstacles) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const NamedObstacle& obstacle : obstacles) emit_obstacle(out, obstacle);
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good()) throw std::logic_error("obstacles_to_yaml: YAML emitter error: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void write_scene(const std::filesystem::path& file, const Scene& scene) {
  write_file_atomically(file, scene_to_yaml(scene, file.parent_path()));
}

}  // namespace rrsim
