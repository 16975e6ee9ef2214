#include "rrsim/kinematics/validity.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/geometry/number_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <variant>

namespace rrsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_limits(const Scene& scene, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const ValidityOptions& options, ValidityReport& report) {
  const auto& limits = scene.robot.limits;
  for (int i = 0; i < scene.robot.dof(); ++i) {
    if (q[i] < limits[i].lower - options.limit_slack || q[i] > limits[i].upper + options.limit_slack) {
      report.joints_out_of_limits.push_back(i);
      report.problems.push_back("J" + std::to_string(i + 1) + " = " + format_number(q[i] * 180.0 / M_PI) +
                                " deg outside its limits [" + format_number(limits[i].lower * 180.0 / M_PI) +
                                ", " + format_number(limits[i].upper * 180.0 / M_PI) + "]");
    }
  }
}

void check_obstacles(const Scene& scene, const KinematicsWorkspace& ws, ValidityReport& report) {
  const double radius = scene.robot.radius;
  const int links = scene.robot.dof() + 1;
  report.min_clearance = kInf;
  // Links in order of a proven lower bound of their distance (a wall's solid lies inside its
  // slab, so a segment wholly on one side is at least its nearer end's height above the slab):
  // once the bound exceeds the tightest distance found, no further link can be tighter.
  std::array<std::pair<double, int>, 66> order;
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    ObstacleClearance tightest{k, kInf, 0, 0.0};
    const auto* wall = std::get_if<Wall>(&scene.obstacles[k].shape);
    for (int link = 0; link < links; ++link) {
      double bound = -kInf;
      if (wall != nullptr) {
        const double sa = wall->normal.dot(ws.points[link] - wall->center);
        const double sb = wall->normal.dot(ws.points[link + 1] - wall->center);
        if (sa * sb > 0.0) bound = std::min(std::abs(sa), std::abs(sb)) - 0.5 * wall->thickness;
      }
      order[link] = {bound, link};
    }
    std::sort(order.begin(), order.begin() + links);
    for (int i = 0; i < links && order[i].first - radius < tightest.clearance; ++i) {
      const int link = order[i].second;
      const SegmentDistance d = signed_distance(link_segment(ws, link), scene.obstacles[k].shape);
      if (d.distance - radius < tightest.clearance ||
          (d.distance - radius == tightest.clearance && link < tightest.link)) {
        tightest = {k, d.distance - radius, link, d.t};
      }
    }
    report.obstacles.push_back(tightest);
    if (tightest.clearance < report.min_clearance) {
      report.min_clearance = tightest.clearance;
      report.min_clearance_obstacle = static_cast<int>(k);
    }
    if (tightest.clearance < scene.solver.margin) {
      report.problems.push_back("L" + std::to_string(tightest.link) + " vs " + scene.obstacles[k].name +
                                ": clearance " + format_number(tightest.clearance) + " m below margin " +
                                format_number(scene.solver.margin) + " m");
    }
  }
}

// The final word on a mesh obstacle is the mesh itself, not its (conservative) model.
void check_meshes(const Scene& scene, const KinematicsWorkspace& ws, ValidityReport& report) {
  const double radius = scene.robot.radius;
  const int links = scene.robot.dof() + 1;
  report.mesh_clearance = kInf;
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    const MeshObstacle& mesh = scene.meshes[k];
    if (!mesh.surface) continue;
    ObstacleClearance tightest{k, kInf, 0, 0.0};
    for (int link = 0; link < links; ++link) {
      const double clearance = mesh.surface->distance(link_segment(ws, link)) - radius;
      if (clearance < tightest.clearance) tightest = {k, clearance, link, 0.0};
    }
    report.meshes.push_back(tightest);
    report.mesh_clearance = std::min(report.mesh_clearance, tightest.clearance);
    if (tightest.clearance < scene.solver.margin) {
      report.problems.push_back("L" + std::to_string(tightest.link) + " vs mesh " + mesh.name + ": clearance " +
                                format_number(tightest.clearance) + " m below margin " +
                                format_number(scene.solver.margin) + " m");
    }
  }
}

void check_self_clearance(const Scene& scene, const KinematicsWorkspace& ws, ValidityReport& report) {
  const int links = scene.robot.dof() + 1;
  report.self_clearance = kInf;
  const auto& lengths = scene.robot.lengths;
  const double diameter = 2.0 * scene.robot.radius;
  // Each segment lies within half its length of its midpoint: |m_i - m_j| - (l_i + l_j) / 2 is a
  // lower bound of the pair's distance. The pair of least bound is measured first, so that the
  // bound then settles nearly every other pair; the rest go in index order as before. The result
  // is the least distance and, among equal ones, the first pair in index order (as one pass in
  // index order finds it); kSlack keeps round-off in the bound from dropping a pair.
  constexpr double kSlack = 1e-12;
  constexpr int kMaxLinks = 66;
  std::array<Vec3, kMaxLinks> mid;
  for (int i = 0; i < links; ++i) mid[i] = 0.5 * (ws.points[i] + ws.points[i + 1]);
  std::array<double, kMaxLinks * (kMaxLinks - 1) / 2> bound;
  double least = kInf;
  int least_i = -1, least_j = -1;
  for (int i = 0, k = 0; i < links; ++i) {
    for (int j = i + 2; j < links; ++j, ++k) {
      bound[k] = (mid[i] - mid[j]).norm() - 0.5 * (lengths[i] + lengths[j]) - diameter;
      if (bound[k] < least) {
        least = bound[k];
        least_i = i;
        least_j = j;
      }
    }
  }
  if (least_i < 0) return;
  report.self_clearance =
      segment_segment_distance(link_segment(ws, least_i), link_segment(ws, least_j)).distance - diameter;
  report.self_pair_first = least_i;
  report.self_pair_second = least_j;
  for (int i = 0, k = 0; i < links; ++i) {
    for (int j = i + 2; j < links; ++j, ++k) {
      if (bound[k] - kSlack > report.self_clearance || (i == least_i && j == least_j)) continue;
      const double d = segment_segment_distance(link_segment(ws, i), link_segment(ws, j)).distance - diameter;
      const bool earlier = i < report.self_pair_first || (i == report.self_pair_first && j < report.self_pair_second);
      if (d < report.self_clearance || (d == report.self_clearance && earlier)) {
        report.self_clearance = d;
        report.self_pair_first = i;
        report.self_pair_second = j;
      }
    }
  }
  if (report.self_clearance < 0.0) {
    report.problems.push_back("self-collision of L" + std::to_string(report.self_pair_first) + " and L" +
                              std::to_string(report.self_pair_second) + ": overlap " +
                              format_number(-report.self_clearance) + " m");
  }
}

void check_goal(const Scene& scene, const KinematicsWorkspace& ws, const ValidityOptions& options,
                ValidityReport& report) {
  if (!scene.goal) return;
  report.position_error = (ws.tool.translation() - scene.goal->position).norm();
  if (scene.goal->rotation) report.orientation_error = rotation_angle_between(*scene.goal->rotation, ws.tool.linear());
  if (!options.require_goal) return;
  if (report.position_error > scene.solver.position_tolerance) {
    report.problems.push_back("position error " + format_number(report.position_error, 3) + " m above tolerance " +
                              format_number(scene.solver.position_tolerance, 3) + " m");
  }
  if (report.orientation_error > scene.solver.orientation_tolerance) {
    report.problems.push_back("orientation error " + format_number(report.orientation_error, 3) +
                              " rad above tolerance " + format_number(scene.solver.orientation_tolerance, 3) + " rad");
  }
}

bool inside_opening(const Wall& wall, const Eigen::Vector2d& at) {
  for (const Opening& opening : wall.openings) {
    const double off = opening.type == OpeningType::hole ? (at - opening.at).norm() : std::abs(at.x() - opening.at.x());
    if (off <= opening.half_width) return true;
  }
  return false;
}

void check_passages(const Scene& scene, const KinematicsWorkspace& ws, ValidityReport& report) {
  for (const Passage& passage : scene.passages) {
    PassageCheck result{passage, false, false, false, Eigen::Vector2d::Zero()};
    const NamedObstacle& obstacle = scene.obstacles[passage.obstacle];
    const std::string link_name = "L" + std::to_string(passage.link);
    if (const auto* wall = std::get_if<Wall>(&obstacle.shape)) {
      const Vec3 a = wall_coordinates(*wall, ws.points[passage.link]);
      const Vec3 b = wall_coordinates(*wall, ws.points[passage.link + 1]);
      if (a.z() * b.z() <= 0.0 && a.z() != b.z()) {
        const double t = a.z() / (a.z() - b.z());
        result.crosses = true;
        result.at = (a + t * (b - a)).head<2>();
        result.inside = inside_opening(*wall, result.at);
      }
      // The chain comes from its base's side: a link turned end for end also lies along the
      // opening's axis (the equations vanish), but crosses from the far side.
      const double base_side = wall_coordinates(*wall, ws.points[0]).z();
      result.forward = result.crosses && (base_side == 0.0 || a.z() * base_side >= 0.0);
      if (!result.crosses) report.problems.push_back(link_name + " does not cross " + obstacle.name);
      else if (!result.inside) report.problems.push_back(link_name + " crosses " + obstacle.name + " outside its openings");
      else if (!result.forward) report.problems.push_back(link_name + " crosses " + obstacle.name + " backwards, from the far side");
    }
    report.passages.push_back(result);
  }
}

}  // namespace

double rotation_angle_between(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // atan2 of the rotation's sine and cosine keeps full accuracy near 0 and pi, unlike acos of the trace.
  const Eigen::Matrix3d M = R_a.transpose() * R_b;
  const Eigen::Vector3d axis_sin(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  return std::atan2(0.5 * axis_sin.norm(), 0.5 * (M.trace() - 1.0));
}

ValidityReport check_configuration(const Scene& scene, KinematicsWorkspace& ws,
                                   const Eigen::Ref<const Eigen::VectorXd>& q, const ValidityOptions& options) {
  ValidityReport report;
  if (q.size() != scene.robot.dof()) {
    report.problems.push_back("configuration has " + std::to_string(q.size()) + " values, the robot has " +
                              std::to_string(scene.robot.dof()) + " joints");
    return report;
  }
  forward_kinematics(scene.robot, ws, q);
  check_limits(scene, q, options, report);
  check_obstacles(scene, ws, report);
  if (options.meshes) check_meshes(scene, ws, report);
  check_self_clearance(scene, ws, report);
  check_goal(scene, ws, options, report);
  if (options.require_passages) check_passages(scene, ws, report);
  report.valid = report.problems.empty();
  return report;
}

}  // namespace rrsim
