#include "render_sheet_layout.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace rrsim::render_detail {
namespace {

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

}  // namespace

SheetLayout layout_sheet(const std::vector<View>& views, const Bounds3& bounds, const RenderStyle& style) {
  if (views.empty() || views.size() > 4) throw std::invalid_argument("a sheet shows 1 to 4 views");
  SheetLayout layout;
  layout.width = std::max(1600, style.sheet_width);
  const int column = 440, gap = 20;
  layout.title = 78;
  const int cols = views.size() == 1 ? 1 : 2;
  const int rows = views.size() <= 2 ? 1 : 2;
  const int panel_w = (layout.width - column - (cols + 1) * gap) / cols;
  const int panel_h = rows == 1 ? 820 : 560;
  layout.height = layout.title + rows * panel_h + (rows + 1) * gap;
  layout.column_x = layout.width - column + 4;
  layout.column_width = column - 2 * gap;

  // The four standard views go where their shared axes line up: front above top (x), front beside side (z).
  const std::vector<View> standard{View::front, View::side, View::top, View::oblique};
  const bool aligned = views.size() == 4;
  layout.scale = 1e300;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const int slot = aligned ? static_cast<int>(std::find(standard.begin(), standard.end(), views[k]) - standard.begin())
                             : static_cast<int>(k);
    const PixelRect rect{gap + (slot % cols) * (panel_w + gap), layout.title + gap + (slot / cols) * (panel_h + gap),
                         panel_w, panel_h};
    layout.panels.push_back({views[k], Projection{}, rect});
    layout.scale = std::min(layout.scale, fit_scale(views[k], bounds, rect, 48));
  }
  for (SheetPanel& panel : layout.panels) {
    panel.projection = centred_projection(panel.view, bounds, panel.rect, layout.scale);
  }
  return layout;
}

std::string format_number(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

double write_lines(cv::Mat& canvas, std::vector<LabelBox>& labels, double x, double y, double width,
                   const std::string& text, double scale, int thickness, Rgb colour) {
  for (const std::string& line : wrap(text, scale, width)) {
    const LabelBox box = text_box_at(x, y, line, scale, thickness);
    draw_text(canvas, line, box, scale, thickness, colour);
    labels.push_back(box);
    y = box.y1 + 4.0;
  }
  return y;
}

void draw_legend(cv::Mat& canvas, std::vector<LabelBox>& labels, double x, double y, double width, double link_px,
                 const Scene& scene, const RenderStyle& style, bool robot) {
  y = write_lines(canvas, labels, x, y, width, "Legend", 0.7, 2, style.ink) + 6.0;
  auto entry = [&](const std::string& text, auto&& swatch) {
    swatch(cv::Point(static_cast<int>(x + 30), static_cast<int>(y + 11)));
    y = write_lines(canvas, labels, x + 70, y, width - 70, text, 0.5, 1, style.ink) + 8.0;
  };
  const double w = std::clamp(link_px, 3.0, 18.0);
  if (robot) {
    entry("link: capsule of true radius " + format_number("%.0f mm", scene.robot.radius * 1000.0), [&](cv::Point c) {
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
  }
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
  if (!robot) return;
  entry("tightest clearance: ring of link radius + clearance", [&](cv::Point c) {
    cv::circle(canvas, c, 9, bgr(style.clearance), 3, cv::LINE_AA);
  });
  entry("link behind a wall or obstacle: seen through it", [&](cv::Point c) {
    cv::line(canvas, c - cv::Point(20, 0), c + cv::Point(20, 0),
             bgr(blend(style.link, style.wall, style.wall_alpha)), static_cast<int>(w), cv::LINE_AA);
  });
}

}  // namespace rrsim::render_detail
