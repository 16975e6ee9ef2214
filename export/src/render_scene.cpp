#include "rrsim/export/render_scene.hpp"

#include "render_canvas.hpp"
#include "render_sheet_layout.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rrsim {

using render_detail::draw_text;
using render_detail::format_number;
using render_detail::text_box_at;

SceneSheet render_scene_sheet(const Scene& scene, const Eigen::VectorXd& q, const ConfigurationNotes& notes,
                              const std::vector<View>& views, const RenderStyle& style) {
  if (q.size() != scene.robot.dof()) {
    throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " angles, the robot " +
                                std::to_string(scene.robot.dof()) + " joints");
  }
  SceneSheet sheet;
  const render_detail::SheetLayout layout =
      render_detail::layout_sheet(views, render_detail::scene_bounds(scene, {q}), style);
  const int width = layout.width, gap = 20;
  cv::Mat canvas(layout.height, layout.width, CV_8UC3, render_detail::bgr(style.background));
  const double link_px = 2.0 * scene.robot.radius * layout.scale;
  for (const SheetPanel& panel : layout.panels) {
    const PixelRect& rect = panel.rect;
    cv::rectangle(canvas, cv::Rect(rect.x, rect.y, rect.width, rect.height), render_detail::bgr(style.panel_background),
                  cv::FILLED);
    LabelPlacer placer(render_detail::to_box(rect));
    render_detail::draw_panel_frame(canvas, rect, panel.projection, view_caption(panel.view), style, placer,
                                    panel.view != View::oblique);
    const auto layers = render_detail::obstacle_layers(scene, panel.projection, rect, style);
    render_detail::draw_configuration(canvas, rect, scene, q, panel.projection, layers, style, placer, {});
    sheet.labels.insert(sheet.labels.end(), placer.labels().begin(), placer.labels().end());
    sheet.panels.push_back(panel);
  }

  // Title band.
  const std::string heading = scene.name + ": " + notes.source;
  const LabelBox h = text_box_at(gap, 14, heading, 1.0, 2);
  draw_text(canvas, heading, h, 1.0, 2, style.ink);
  sheet.labels.push_back(h);
  if (!scene.description.empty()) {
    render_detail::write_lines(canvas, sheet.labels, h.x1 + 24, 24, width - h.x1 - 48, scene.description, 0.5, 1, blend(style.ink, style.background, 0.3));
  }

  // Annotations of the configuration.
  KinematicsWorkspace ws(scene.robot);
  ValidityOptions options;
  options.require_goal = scene.goal.has_value() && !notes.method.empty();
  options.require_passages = !notes.method.empty();
  const ValidityReport report = check_configuration(scene, ws, q, options);
  const double x = layout.column_x, cw = layout.column_width;
  double y = layout.title + gap;
  y = render_detail::write_lines(canvas, sheet.labels, x, y, cw, "Configuration", 0.7, 2, style.ink) + 4;
  auto line = [&](const std::string& text) { y = render_detail::write_lines(canvas, sheet.labels, x, y, cw, text, 0.5, 1, style.ink) + 2; };
  line("robot: " + std::to_string(scene.robot.dof()) + " joints " + composition_string(scene.robot.axes));
  if (!notes.method.empty() || notes.remarks.empty()) {
    line("method: " + (notes.method.empty() ? std::string("none (not solved)") : notes.method));
  }
  if (notes.iterations) line("iterations: " + std::to_string(*notes.iterations));
  if (notes.solve_us) line("solve time: " + format_number("%.1f us", *notes.solve_us));
  for (const std::string& remark : notes.remarks) line(remark);
  if (scene.goal) {
    line("position error: " + format_number("%.2e m", report.position_error));
    if (scene.goal->rotation) line("orientation error: " + format_number("%.2e rad", report.orientation_error));
  }
  if (report.min_clearance_obstacle >= 0) {
    const ObstacleClearance& c = report.obstacles[static_cast<std::size_t>(report.min_clearance_obstacle)];
    line("tightest clearance: " + format_number("%.1f mm", c.clearance * 1000.0) + ", link L" + std::to_string(c.link) +
         " to " + scene.obstacles[c.obstacle].name + " (ring)");
  }
  if (std::isfinite(report.self_clearance)) {
    line("self clearance: " + format_number("%.1f mm", report.self_clearance * 1000.0) + " (L" +
         std::to_string(report.self_pair_first) + "-L" + std::to_string(report.self_pair_second) + ")");
  }
  for (const PassageCheck& p : report.passages) {
    line("passage: L" + std::to_string(p.passage.link) + " through " + scene.obstacles[p.passage.obstacle].name + ": " +
         (p.inside ? "yes" : "no"));
  }
  line(report.valid ? std::string("valid") : "not valid: " + report.problems.front());
  y += 18;
  render_detail::draw_legend(canvas, sheet.labels, x, y, cw, link_px, scene, style, true);
  sheet.image = render_detail::to_image(canvas);
  return sheet;
}

}  // namespace rrsim
