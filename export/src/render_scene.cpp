#include "rrsim/export/render_scene.hpp"

#include "render_canvas.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rrsim {
namespace {

using render_detail::bgr;
using render_detail::draw_text;
using render_detail::text_box_at;
using render_detail::text_size;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Splits `text` into lines no wider than `width` pixels at `scale`.
std::vector<std::string> wrap(const std::string& text, double scale, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_size(candidate, scale, 1).x() > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// Writes lines top-down from (x, y) inside the column; returns the next y.
double write_lines(cv::Mat& canvas, SceneSheet& sheet, double x, double y, double width, const std::string& text,
                   double scale, int thickness, Rgb colour) {
  for (const std::string& line : wrap(text, scale, width)) {
    const LabelBox box = text_box_at(x, y, line, scale, thickness);
    draw_text(canvas, line, box, scale, thickness, colour);
    sheet.labels.push_back(box);
    y = box.y1 + 4.0;
  }
  return y;
}

void legend(cv::Mat& canvas, SceneSheet& sheet, double x, double y, double width, double link_px,
            const Scene& scene, const RenderStyle& style) {
  y = write_lines(canvas, sheet, x, y, width, "Legend", 0.7, 2, style.ink) + 6.0;
  auto entry = [&](const std::string& text, auto&& swatch) {
    swatch(cv::Point(static_cast<int>(x + 30), static_cast<int>(y + 11)));
    y = write_lines(canvas, sheet, x + 70, y, width - 70, text, 0.5, 1, style.ink) + 8.0;
  };
  const double w = std::clamp(link_px, 3.0, 18.0);
  entry("link: capsule of true radius " + format("%.0f mm", scene.robot.radius * 1000.0), [&](cv::Point c) {
    cv::line(canvas, c - cv::Point(20, 0), c + cv::Point(20, 0), bgr(blend(style.link, Rgb{}, 0.55)),
             static_cast<int>(w) + 3, cv::LINE_AA);
    cv::line(canvas, c - cv::Point(20, 0), c + cv::Point(20, 0), bgr(style.link), static_cast<int>(w), cv::LINE_AA);
  });
  entry("joint Ji (J1 at the base)", [&](cv::Point c) { cv::circle(canvas, c, 6, bgr(style.joint), cv::FILLED, cv::LINE_AA); });
  entry("tool frame x, y, z (solid)", [&](cv::Point c) {
    cv::arrowedLine(canvas, c - cv::Point(20, 0), c + cv::Point(0, 0), bgr(style.axis_x), 3, cv::LINE_AA, 0, 0.3);
    cv::arrowedLine(canvas, c + cv::Point(2, 0), c + cv::Point(22, 0), bgr(style.axis_y), 3, cv::LINE_AA, 0, 0.3);
    cv::arrowedLine(canvas, c + cv::Point(-10, 8), c + cv::Point(-10, -10), bgr(style.axis_z), 3, cv::LINE_AA, 0, 0.3);
  });
  entry("goal frame (ring, light long arrows)", [&](cv::Point c) {
    cv::circle(canvas, c, 7, bgr(style.ink), 2, cv::LINE_AA);
    cv::arrowedLine(canvas, c, c + cv::Point(24, 0), bgr(blend(style.axis_x, style.background, 0.45)), 2, cv::LINE_AA);
  });
  auto block = [&](Rgb fill, double alpha, Rgb edge) {
    return [&canvas, &style, fill, alpha, edge](cv::Point c) {
      cv::rectangle(canvas, c - cv::Point(20, 9), c + cv::Point(20, 9), bgr(blend(style.panel_background, fill, alpha)),
                    cv::FILLED);
      cv::rectangle(canvas, c - cv::Point(20, 9), c + cv::Point(20, 9), bgr(edge), 1, cv::LINE_AA);
    };
  };
  entry("wall material (openings seen through are cut out)", block(style.wall, style.wall_alpha, OkabeIto::blue));
  entry("wall with an opening along the line of sight", block(style.wall, style.hidden_opening_alpha, OkabeIto::blue));
  entry("ball", block(OkabeIto::yellow, style.obstacle_alpha, blend(OkabeIto::yellow, Rgb{}, 0.45)));
  entry("pillar (band of its diameter)", block(style.pillar, style.obstacle_alpha, blend(style.pillar, Rgb{}, 0.4)));
  if (!scene.meshes.empty()) {
    entry("mesh obstacle itself: outline of its silhouette (its primitives drawn as above)", [&](cv::Point c) {
      cv::rectangle(canvas, c - cv::Point(20, 9), c + cv::Point(20, 9), bgr(style.mesh_outline), 1, cv::LINE_AA);
    });
  }
  entry("tightest clearance: ring of link radius + clearance", [&](cv::Point c) {
    cv::circle(canvas, c, 9, bgr(style.clearance), 3, cv::LINE_AA);
  });
  entry("link behind a wall or obstacle: seen through it", [&](cv::Point c) {
    cv::line(canvas, c - cv::Point(20, 0), c + cv::Point(20, 0),
             bgr(blend(style.link, style.wall, style.wall_alpha)), static_cast<int>(w), cv::LINE_AA);
  });
}

}  // namespace

SceneSheet render_scene_sheet(const Scene& scene, const Eigen::VectorXd& q, const ConfigurationNotes& notes,
                              const std::vector<View>& views, const RenderStyle& style) {
  if (q.size() != scene.robot.dof()) {
    throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " angles, the robot " +
                                std::to_string(scene.robot.dof()) + " joints");
  }
  if (views.empty() || views.size() > 4) throw std::invalid_argument("a sheet shows 1 to 4 views");
  SceneSheet sheet;
  const int width = std::max(1600, style.sheet_width);
  const int column = 440, gap = 20, title = 78;
  const int cols = views.size() == 1 ? 1 : 2;
  const int rows = views.size() <= 2 ? 1 : 2;
  const int panel_w = (width - column - (cols + 1) * gap) / cols;
  const int panel_h = rows == 1 ? 820 : 560;
  const int height = title + rows * panel_h + (rows + 1) * gap;
  cv::Mat canvas(height, width, CV_8UC3, bgr(style.background));

  // The four standard views go where their shared axes line up: front above top (x), front beside side (z).
  std::vector<std::pair<View, int>> placed;
  const std::vector<View> standard{View::front, View::side, View::top, View::oblique};
  const bool aligned = views.size() == 4;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const int slot = aligned ? static_cast<int>(std::find(standard.begin(), standard.end(), views[k]) - standard.begin())
                             : static_cast<int>(k);
    placed.emplace_back(views[k], slot);
  }
  const Bounds3 bounds = render_detail::scene_bounds(scene, {q});
  double scale = 1e300;
  std::vector<PixelRect> rects;
  for (const auto& [view, slot] : placed) {
    const PixelRect rect{gap + (slot % cols) * (panel_w + gap), title + gap + (slot / cols) * (panel_h + gap), panel_w,
                         panel_h};
    rects.push_back(rect);
    scale = std::min(scale, fit_scale(view, bounds, rect, 48));
  }
  const double link_px = 2.0 * scene.robot.radius * scale;
  for (std::size_t k = 0; k < placed.size(); ++k) {
    const View view = placed[k].first;
    const PixelRect& rect = rects[k];
    const Projection projection = centred_projection(view, bounds, rect, scale);
    cv::rectangle(canvas, cv::Rect(rect.x, rect.y, rect.width, rect.height), bgr(style.panel_background), cv::FILLED);
    LabelPlacer placer(render_detail::to_box(rect));
    render_detail::draw_panel_frame(canvas, rect, projection, view_caption(view), style, placer, view != View::oblique);
    const auto layers = render_detail::obstacle_layers(scene, projection, rect, style);
    render_detail::draw_configuration(canvas, rect, scene, q, projection, layers, style, placer, {});
    sheet.labels.insert(sheet.labels.end(), placer.labels().begin(), placer.labels().end());
    sheet.panels.push_back({view, projection, rect});
  }

  // Title band.
  const std::string heading = scene.name + ": " + notes.source;
  const LabelBox h = text_box_at(gap, 14, heading, 1.0, 2);
  draw_text(canvas, heading, h, 1.0, 2, style.ink);
  sheet.labels.push_back(h);
  if (!scene.description.empty()) {
    write_lines(canvas, sheet, h.x1 + 24, 24, width - h.x1 - 48, scene.description, 0.5, 1, blend(style.ink, style.background, 0.3));
  }

  // Annotations of the configuration.
  KinematicsWorkspace ws(scene.robot);
  ValidityOptions options;
  options.require_goal = scene.goal.has_value() && !notes.method.empty();
  options.require_passages = !notes.method.empty();
  const ValidityReport report = check_configuration(scene, ws, q, options);
  const double x = width - column + 4, cw = column - 2 * gap;
  double y = title + gap;
  y = write_lines(canvas, sheet, x, y, cw, "Configuration", 0.7, 2, style.ink) + 4;
  auto line = [&](const std::string& text) { y = write_lines(canvas, sheet, x, y, cw, text, 0.5, 1, style.ink) + 2; };
  line("robot: " + std::to_string(scene.robot.dof()) + " joints " + composition_string(scene.robot.axes));
  line("method: " + (notes.method.empty() ? std::string("none (not solved)") : notes.method));
  if (notes.iterations) line("iterations: " + std::to_string(*notes.iterations));
  if (notes.solve_us) line("solve time: " + format("%.1f us", *notes.solve_us));
  if (scene.goal) {
    line("position error: " + format("%.2e m", report.position_error));
    if (scene.goal->rotation) line("orientation error: " + format("%.2e rad", report.orientation_error));
  }
  if (report.min_clearance_obstacle >= 0) {
    const ObstacleClearance& c = report.obstacles[static_cast<std::size_t>(report.min_clearance_obstacle)];
    line("tightest clearance: " + format("%.1f mm", c.clearance * 1000.0) + ", link L" + std::to_string(c.link) +
         " to " + scene.obstacles[c.obstacle].name + " (ring)");
  }
  if (std::isfinite(report.self_clearance)) {
    line("self clearance: " + format("%.1f mm", report.self_clearance * 1000.0) + " (L" +
         std::to_string(report.self_pair_first) + "-L" + std::to_string(report.self_pair_second) + ")");
  }
  for (const PassageCheck& p : report.passages) {
    line("passage: L" + std::to_string(p.passage.link) + " through " + scene.obstacles[p.passage.obstacle].name + ": " +
         (p.inside ? "yes" : "no"));
  }
  line(report.valid ? std::string("valid") : "not valid: " + report.problems.front());
  y += 18;
  legend(canvas, sheet, x, y, cw, link_px, scene, style);
  sheet.image = render_detail::to_image(canvas);
  return sheet;
}

}  // namespace rrsim
