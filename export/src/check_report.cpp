#include "rrsim/export/check_report.hpp"

#include "rrsim/geometry/clearance.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <variant>

namespace rrsim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string vec_text(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

std::string opening_text(const Opening& opening, bool thick) {
  std::ostringstream out;
  out.precision(6);
  out << (thick ? "thick " : "thin ");
  if (opening.type == OpeningType::hole) {
    out << "hole r " << opening.half_width << " m at (" << opening.at.x() << ", " << opening.at.y() << ")";
  } else {
    out << "gap width " << 2.0 * opening.half_width << " m at u " << opening.at.x();
  }
  return out.str();
}

const char* elementary_kind(const NamedObstacle& obstacle) {
  if (std::holds_alternative<Ball>(obstacle.shape)) return "ball";
  if (std::holds_alternative<Pillar>(obstacle.shape)) return "pillar";
  return "wall";
}

/// JSON-safe number: infinities (no obstacle, no pair) become null.
nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json report_json(const Scene& scene, const ValidityReport& report) {
  nlohmann::json clearances = nlohmann::json::array();
  for (const ObstacleClearance& c : report.obstacles) {
    clearances.push_back({{"obstacle", scene.obstacles[c.obstacle].name}, {"clearance", json_number(c.clearance)},
                          {"link", c.link}, {"t", c.t}});
  }
  for (const ObstacleClearance& c : report.meshes) {
    clearances.push_back({{"obstacle", scene.meshes[c.obstacle].name}, {"mesh", true}, {"clearance", json_number(c.clearance)},
                          {"link", c.link}});
  }
  nlohmann::json passages = nlohmann::json::array();
  for (const PassageCheck& p : report.passages) {
    passages.push_back({{"obstacle", scene.obstacles[p.passage.obstacle].name}, {"link", p.passage.link},
                        {"crosses", p.crosses}, {"inside", p.inside}, {"at", {p.at.x(), p.at.y()}}});
  }
  nlohmann::json limits = nlohmann::json::array();
  for (int j : report.joints_out_of_limits) limits.push_back(j + 1);
  return {{"valid", report.valid},
          {"position_error", report.position_error},
          {"orientation_error", report.orientation_error},
          {"min_clearance", json_number(report.min_clearance)},
          {"clearances", clearances},
          {"self_clearance", json_number(report.self_clearance)},
          {"self_pair", {report.self_pair_first, report.self_pair_second}},
          {"joints_out_of_limits", limits},
          {"passages", passages},
          {"problems", report.problems}};
}

void append_report_text(std::ostringstream& out, const Scene& scene, const ValidityReport& report, bool with_goal) {
  out.precision(6);
  if (with_goal && scene.goal) {
    out << "  pose error: " << report.position_error << " m, " << report.orientation_error << " rad\n";
  }
  for (const ObstacleClearance& c : report.obstacles) {
    out << "  clearance to " << scene.obstacles[c.obstacle].name << ": " << c.clearance << " m (L" << c.link
        << ")\n";
  }
  for (const ObstacleClearance& c : report.meshes) {
    out << "  clearance to the mesh " << scene.meshes[c.obstacle].name << " itself: " << c.clearance << " m (L"
        << c.link << ")\n";
  }
  if (report.self_pair_first >= 0) {
    out << "  self-clearance: " << report.self_clearance << " m (L" << report.self_pair_first << ", L"
        << report.self_pair_second << ")\n";
  }
  out << "  joint limits: "
      << (report.joints_out_of_limits.empty() ? "kept" : std::to_string(report.joints_out_of_limits.size()) + " exceeded")
      << "\n";
  for (const PassageCheck& p : report.passages) {
    out << "  passage L" << p.passage.link << " through " << scene.obstacles[p.passage.obstacle].name << ": ";
    if (!p.crosses) out << "does not cross\n";
    else out << "crosses at (" << p.at.x() << ", " << p.at.y() << ") " << (p.inside ? "inside" : "OUTSIDE") << "\n";
  }
  if (report.valid) {
    out << "  verdict: valid\n";
  } else {
    out << "  verdict: INVALID\n";
    for (const std::string& problem : report.problems) out << "    - " << problem << "\n";
  }
}

}  // namespace

std::string describe_obstacle(const NamedObstacle& obstacle, double link_radius) {
  std::ostringstream out;
  out.precision(6);
  if (const auto* ball = std::get_if<Ball>(&obstacle.shape)) {
    out << (ball->radius > 0 ? "ball r " : "point r ") << ball->radius << " m at " << vec_text(ball->center);
  } else if (const auto* pillar = std::get_if<Pillar>(&obstacle.shape)) {
    out << "pillar r " << pillar->radius << " m through " << vec_text(pillar->point) << " along "
        << vec_text(pillar->direction);
    if (pillar->length) out << ", " << *pillar->length << " m long";
    else out << ", infinite";
  } else {
    const Wall& wall = std::get<Wall>(obstacle.shape);
    out << wall.size.x() << " x " << wall.size.y() << " x " << wall.thickness << " m wall at "
        << vec_text(wall.center) << " normal " << vec_text(wall.normal) << " with ";
    for (std::size_t k = 0; k < wall.openings.size(); ++k) {
      if (k > 0) out << ", ";
      out << opening_text(wall.openings[k], is_thick(wall, wall.openings[k], link_radius));
    }
    if (wall.openings.empty()) out << "no opening";
  }
  return out.str();
}

std::string check_report_text(const CheckResult& result) {
  const Scene& scene = *result.scene;
  const Chain& robot = scene.robot;
  std::ostringstream out;
  out.precision(6);
  out << "scene " << scene.name << " (" << scene.source.string() << ")\n";
  if (!scene.description.empty()) out << "  " << scene.description << "\n";
  out << "robot: " << robot.dof() << " joints " << composition_string(robot.axes) << ", radius " << robot.radius
      << " m, reach " << robot.reach() << " m\n";
  out << "obstacles: " << scene.obstacles.size() << (scene.meshes.empty() ? "" : " primitives") << "\n";
  for (const NamedObstacle& obstacle : scene.obstacles) {
    out << "  " << obstacle.name << ": " << describe_obstacle(obstacle, robot.radius) << "\n";
  }
  for (const MeshObstacle& mesh : scene.meshes) {
    out << "  " << mesh.name << ": mesh " << mesh.file.string() << " (scale " << mesh.scale << "), "
        << (mesh.mesh ? mesh.mesh->triangles.size() : 0) << " triangles modeled by " << mesh.primitives.size()
        << " primitives in " << mesh.model.seconds * 1000.0 << " ms: coverage " << mesh.model.coverage * 100.0
        << "%, worst point outside " << mesh.model.worst_outside << " m, Hausdorff gap " << mesh.model.hausdorff_gap
        << " m\n";
    for (const std::string& warning : mesh.model.warnings) out << "    warning: " << warning << "\n";
  }
  if (scene.goal) {
    out << "goal: position " << vec_text(scene.goal->position);
    if (scene.goal->rotation) out << ", rpy " << vec_text(rotation_to_rpy(*scene.goal->rotation) * kDeg) << " deg";
    else out << " (position only)";
    out << ", " << (scene.goal->position - robot.base.translation()).norm() << " m from the base\n";
  } else {
    out << "goal: none\n";
  }
  for (const Passage& p : scene.passages) {
    out << "passage: L" << p.link << " through " << scene.obstacles[p.obstacle].name << "\n";
  }
  if (result.start) {
    out << "start: " << (result.start->valid ? "collision-free" : "NOT collision-free")
        << "\n";
    if (!result.start->valid) {
      for (const std::string& problem : result.start->problems) out << "    - " << problem << "\n";
    }
  }
  if (result.q && result.configuration) {
    out << "configuration (deg):";
    for (int i = 0; i < result.q->size(); ++i) out << (i ? "," : " ") << (*result.q)[i] * kDeg;
    out << "\n";
    append_report_text(out, scene, *result.configuration, true);
  }
  return out.str();
}

std::string check_report_json(const CheckResult& result) {
  const Scene& scene = *result.scene;
  nlohmann::json obstacles = nlohmann::json::array();
  for (const NamedObstacle& obstacle : scene.obstacles) {
    obstacles.push_back({{"name", obstacle.name}, {"type", elementary_kind(obstacle)},
                         {"description", describe_obstacle(obstacle, scene.robot.radius)}});
  }
  for (const MeshObstacle& mesh : scene.meshes) {
    nlohmann::json primitives = nlohmann::json::array();
    for (const std::size_t k : mesh.primitives) primitives.push_back(scene.obstacles[k].name);
    obstacles.push_back({{"name", mesh.name},
                         {"type", "mesh"},
                         {"file", mesh.file.string()},
                         {"triangles", mesh.mesh ? mesh.mesh->triangles.size() : 0},
                         {"primitives", primitives},
                         {"coverage", mesh.model.coverage},
                         {"worst_outside", mesh.model.worst_outside},
                         {"hausdorff_gap", mesh.model.hausdorff_gap},
                         {"warnings", mesh.model.warnings}});
  }
  nlohmann::json doc = {{"format", "rrsim-check/1"},
                        {"scene", scene.name},
                        {"joints", scene.robot.dof()},
                        {"composition", composition_string(scene.robot.axes)},
                        {"reach", scene.robot.reach()},
                        {"obstacles", obstacles}};
  if (result.start) doc["start"] = report_json(scene, *result.start);
  if (result.q && result.configuration) {
    nlohmann::json q_deg = nlohmann::json::array();
    for (int i = 0; i < result.q->size(); ++i) q_deg.push_back((*result.q)[i] * kDeg);
    doc["configuration"] = report_json(scene, *result.configuration);
    doc["configuration"]["q_deg"] = q_deg;
  }
  return doc.dump(2) + "\n";
}

}  // namespace rrsim
