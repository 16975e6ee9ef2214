#include "rrsim/export/path_files.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace rrsim {

namespace {

const char* retraction_name(Retraction retraction) {
  switch (retraction) {
    case Retraction::track:
      return "track";
    case Retraction::least_motion:
      return "least-motion";
    case Retraction::steered_least_motion:
      return "steered-least-motion";
  }
  return "track";
}

}  // namespace

std::string path_json(const Scene& scene, const PathResult& path) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    nlohmann::json q = nlohmann::json::array();
    for (Eigen::Index i = 0; i < path.waypoints[k].size(); ++i) q.push_back(path.waypoints[k][i]);
    waypoints.push_back({{"t", k < path.t.size() ? path.t[k] : 0.0}, {"q", q}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const PathEvent& e : path.events) events.push_back({{"index", e.index}, {"text", e.text}});
  nlohmann::json doc = {
      {"format", "rrsim-path/1"},
      {"scene", scene.name},
      {"method", path.method},
      {"waypoints", waypoints},
      {"events", events},
      {"min_clearance", std::isfinite(path.min_clearance) ? nlohmann::json(path.min_clearance) : nlohmann::json(nullptr)},
      {"stats",
       {{"plan_us", path.plan_us},
        {"blend_us", path.blend_us},
        {"joint_length", path.joint_length},
        {"tool_length", path.tool_length},
        {"duration", path.t.empty() ? 0.0 : path.t.back()},
        {"motion_samples", path.motion_samples},
        {"attempt", path.attempt},
        {"goal_extra_clearance", path.goal_extra_clearance},
        {"shortened_from", path.shortened_from},
        {"clearance_pushed", path.clearance_pushed},
        {"planned_waypoints", path.planned_waypoints},
        {"corners", path.corners},
        {"stops", path.stops},
        {"slowed_corners", path.slowed_corners}}}};
  if (path.orientation_held >= 0) {
    doc["stats"]["orientation_held"] = path.orientation_held;
    doc["stats"]["orientation_inner"] = path.orientation_inner;
    doc["stats"]["orientation_mean_deviation_deg"] = path.orientation_deviation * 180.0 / M_PI;
    doc["stats"]["orientation_planned_mean_deviation_deg"] = path.orientation_planned_deviation * 180.0 / M_PI;
    doc["stats"]["orientation_wrist_step_deg"] = path.orientation_wrist_step * 180.0 / M_PI;
    doc["stats"]["orientation_wrist_rad_per_m"] = path.orientation_wrist_rate;
    doc["stats"]["orientation_planned_wrist_rad_per_m"] = path.orientation_planned_wrist_rate;
  }
  if (path.method == "pull-back")
    doc["stats"]["retraction"] = retraction_name(path.retraction);
  if (path.clearance_pushed > 0) doc["stats"]["clearance_before_push"] = path.clearance_before_push;
  if (!path.blend_skipped.empty()) doc["stats"]["blend_skipped"] = path.blend_skipped;
  if (path.blend_expired) doc["stats"]["blend_expired"] = true;
  if (!path.pull_joint_stop.empty()) {
    doc["stats"]["pull_joint"] = path.pull_joint;
    doc["stats"]["pull_joint_retraction"] = path.pull_joint_retraction;
    doc["stats"]["pull_joint_steps"] = path.pull_joint_steps;
    doc["stats"]["pull_joint_stop"] = path.pull_joint_stop;
  }
  if (!scene.meshes.empty()) {
    doc["mesh_clearance"] =
        std::isfinite(path.mesh_clearance) ? nlohmann::json(path.mesh_clearance) : nlohmann::json(nullptr);
  }
  return doc.dump(2) + "\n";
}

std::string path_csv(const PathResult& path) {
  std::ostringstream out;
  out << std::setprecision(17);
  const Eigen::Index n = path.waypoints.empty() ? 0 : path.waypoints.front().size();
  out << "t";
  for (Eigen::Index i = 0; i < n; ++i) out << ",q" << i + 1;
  out << "\n";
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    out << (k < path.t.size() ? path.t[k] : 0.0);
    for (Eigen::Index i = 0; i < n; ++i) out << "," << path.waypoints[k][i];
    out << "\n";
  }
  return out.str();
}

std::string path_summary(const Scene& scene, const PathResult& path) {
  std::ostringstream out;
  out.precision(4);
  out << "scene " << scene.name << ": ";
  if (path.status != PathStatus::found) {
    out << "no path (" << path.method << ", " << path.plan_us / 1000.0 << " ms)\n";
    return out.str();
  }
  out << "path of " << path.waypoints.size() << " waypoints (" << path.method;
  if (path.shortened_from > 0) out << ", shortened from " << path.shortened_from;
  out << ", " << path.plan_us / 1000.0 << " ms";
  if (path.planned_waypoints > 0) out << ", of which the blended trajectory " << path.blend_us / 1000.0 << " ms";
  out << ")\n";
  out << "  joint-space length " << path.joint_length << " rad, tool path " << path.tool_length << " m\n";
  out << "  min clearance " << path.min_clearance << " m measured at " << path.motion_samples
      << " configurations; the motion between them is proven to keep the margin of " << scene.solver.margin << " m\n";
  if (path.clearance_pushed > 0) {
    out << "  " << path.clearance_pushed << (path.clearance_pushed == 1 ? " waypoint" : " waypoints")
        << " pushed off the obstacles where the path kept less than the "
        << "free clearance asked: " << path.clearance_before_push << " m as planned\n";
  }
  if (!scene.meshes.empty()) out << "  min clearance to the meshes themselves " << path.mesh_clearance << " m\n";
  if (path.orientation_held >= 0) {
    out << "  tool orientation held at " << path.orientation_held << " of the " << path.orientation_inner
        << " waypoints between the start and the goal; elsewhere turned towards it as far as the obstacles allow: "
        << "mean deviation " << path.orientation_deviation * 180.0 / M_PI << " deg ("
        << path.orientation_planned_deviation * 180.0 / M_PI << " deg as planned); a wrist joint turns at most "
        << path.orientation_wrist_rate << " rad per metre the wrist moves (" << path.orientation_planned_wrist_rate
        << " as planned), " << path.orientation_wrist_step * 180.0 / M_PI << " deg over one segment\n";
  }
  if (path.attempt > 0 && path.method == "pull-back") {
    out << "  found by the pull-back's retry " << path.attempt
        << (path.retraction == Retraction::least_motion ? ", by least motion with no track followed"
            : path.retraction == Retraction::steered_least_motion
                ? ", by least motion steered along the feed check's way through the first wall"
                : "")
        << " (stats.attempt): the attempts before it were stuck\n";
  } else if (path.attempt > 0) {
    out << "  found by the middle configurations after every attempt of the pull-back was stuck\n";
  }
  if (path.goal_extra_clearance > 0.0 && path.replaced_path_clearance >= 0.0) {
    out << "  to the goal solved again keeping " << 1000.0 * path.goal_extra_clearance
        << " mm more clearance than the margin: the path found before came closest at or near its goal, "
        << path.replaced_path_clearance << " m\n";
  } else if (path.goal_extra_clearance > 0.0 && path.attempt == 0 && path.method == "pull-back") {
    out << "  to the goal solved again keeping " << 1000.0 * path.goal_extra_clearance
        << " mm more clearance than the margin: the pull-back's first attempt came back from none of the scene's own goal "
           "solutions (nor from those with less room)\n";
  } else if (path.goal_extra_clearance > 0.0) {
    out << "  to the goal solved again keeping " << 1000.0 * path.goal_extra_clearance
        << " mm more clearance than the margin: no path came back from the scene's own goal solutions\n";
  }
  if (!path.pull_joint_stop.empty() && path.pull_joint == 0) {
    out << "  no joint pulled: " << path.pull_joint_stop << "\n";
  } else if (!path.pull_joint_stop.empty()) {
    out << "  J" << path.pull_joint << " pulled " << path.pull_joint_retraction << " m of the retraction in "
        << path.pull_joint_steps << " steps, the slide the rest (it stopped: " << path.pull_joint_stop << ")\n";
  }
  out << "  duration " << (path.t.empty() ? 0.0 : path.t.back()) << " s";
  if (path.planned_waypoints > 0) {
    out << " (blended: the " << path.planned_waypoints << " planned waypoints sampled as a trajectory that stops at "
        << path.stops << " of its " << path.corners << " corners";
    if (path.blend_expired) out << " (the time ran out while blending the others)";
    if (path.slowed_corners > 0) out << " and slows for " << path.slowed_corners;
    out << ", every chord between the samples proven)\n";
  } else {
    out << " (trapezoidal per segment, stopping at each waypoint";
    if (!path.blend_skipped.empty()) out << ", not blended: " << path.blend_skipped;
    out << ")\n";
  }
  for (const PathEvent& e : path.events) out << "  @" << e.index << ": " << e.text << "\n";
  return out.str();
}

}  // namespace rrsim
