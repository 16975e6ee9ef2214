#include "rrsim/export/render_convergence.hpp"

#include "render_canvas.hpp"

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

using render_detail::pt;

// Residuals below this are drawn at it: an exact zero has no logarithm.
constexpr double kFloor = 1e-16;

}  // namespace

Eigen::Vector2d ConvergencePlot::to_pixel(double iteration, double residual) const {
  const double lx = iteration / std::max(1, max_iteration);
  const double ly = (std::log10(std::max(residual, kFloor)) - log10_min) / (log10_max - log10_min);
  return {area.x + lx * area.width, area.y + (1.0 - ly) * area.height};
}

ConvergencePlot render_convergence_plot(const std::string& title, const std::vector<ConvergenceCurve>& curves,
                                        double tolerance, const RenderStyle& style) {
  if (curves.empty()) throw std::invalid_argument("a convergence plot needs at least one curve");
  ConvergencePlot plot;
  const int width = std::max(1600, style.sheet_width), height = 1000;
  cv::Mat canvas(height, width, CV_8UC3, bgr(style.background));
  plot.area = {150, 110, width - 150 - 520, height - 110 - 120};
  double lo = std::log10(std::max(tolerance, kFloor)), hi = lo;
  std::size_t longest = 1;
  for (const ConvergenceCurve& c : curves) {
    longest = std::max(longest, c.residuals.size());
    for (double r : c.residuals) {
      const double l = std::log10(std::max(r, kFloor));
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
  }
  plot.log10_min = std::floor(lo) - 1.0;
  plot.log10_max = std::ceil(hi) + 1.0;
  plot.max_iteration = std::max<int>(1, static_cast<int>(longest) - 1);
  const PixelRect& a = plot.area;
  cv::rectangle(canvas, cv::Rect(a.x, a.y, a.width, a.height), bgr(style.panel_background), cv::FILLED);

  LabelPlacer labels(LabelBox{0, 0, static_cast<double>(width), static_cast<double>(height)});
  auto text = [&](const std::string& s, double x, double y, double scale, int thickness, Rgb colour) {
    const LabelBox box = text_box_at(x, y, s, scale, thickness);
    if (labels.claim(box)) draw_text(canvas, s, box, scale, thickness, colour);
  };
  text(title, a.x, 28, 1.0, 2, style.ink);
  // Decades on the residual axis, with a light grid.
  const int decades = static_cast<int>(plot.log10_max - plot.log10_min);
  const int decade_step = decades > 12 ? 2 : 1;
  for (int d = 0; d <= decades; d += decade_step) {
    const double l = plot.log10_min + d;
    const double y = plot.to_pixel(0, std::pow(10.0, l)).y();
    cv::line(canvas, {a.x, static_cast<int>(y)}, {a.x + a.width, static_cast<int>(y)}, bgr(style.grid), 1, cv::LINE_AA);
    char s[16];
    std::snprintf(s, sizeof s, "1e%+d", static_cast<int>(l));
    text(s, a.x - 12 - text_size(s, 0.55, 1).x(), y - 10, 0.55, 1, style.ink);
  }
  // Iterations on the horizontal axis.
  const int step = std::max(1, static_cast<int>(nice_length(plot.max_iteration / 8.0 + 1e-9)));
  for (int i = 0; i <= plot.max_iteration; i += step) {
    const double x = plot.to_pixel(i, 1.0).x();
    cv::line(canvas, {static_cast<int>(x), a.y + a.height}, {static_cast<int>(x), a.y + a.height + 8}, bgr(style.ink), 1,
             cv::LINE_AA);
    const std::string s = std::to_string(i);
    text(s, x - 0.5 * text_size(s, 0.55, 1).x(), a.y + a.height + 12, 0.55, 1, style.ink);
  }
  text("iteration (0: the analytic initial value)", a.x + 0.5 * a.width - 180, a.y + a.height + 48, 0.65, 1, style.ink);
  text("largest residual (m or rad), log scale", a.x, a.y - 40, 0.65, 1, style.ink);
  // Tolerance.
  const double ty = plot.to_pixel(0, tolerance).y();
  for (int x = a.x; x < a.x + a.width; x += 18) {
    cv::line(canvas, {x, static_cast<int>(ty)}, {std::min(x + 10, a.x + a.width), static_cast<int>(ty)}, bgr(style.ink), 1,
             cv::LINE_AA);
  }
  char tol[48];
  std::snprintf(tol, sizeof tol, "tolerance %.0e", tolerance);
  text(tol, a.x + a.width - text_size(tol, 0.55, 1).x() - 6, ty - 24, 0.55, 1, style.ink);

  // Curves with markers: circles for the first, squares for the second, triangles after.
  double ly = a.y + 10;
  const double lx = a.x + a.width + 40;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const ConvergenceCurve& c = curves[k];
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < c.residuals.size(); ++i) points.push_back(pt(plot.to_pixel(double(i), c.residuals[i])));
    if (points.size() > 1) cv::polylines(canvas, points, false, bgr(c.colour), 3, cv::LINE_AA);
    auto marker = [&](cv::Point p) {
      if (k == 0) cv::circle(canvas, p, 7, bgr(c.colour), cv::FILLED, cv::LINE_AA);
      else if (k == 1) cv::rectangle(canvas, p - cv::Point(6, 6), p + cv::Point(6, 6), bgr(c.colour), cv::FILLED, cv::LINE_AA);
      else {
        std::vector<cv::Point> tri{p + cv::Point(0, -8), p + cv::Point(7, 6), p + cv::Point(-7, 6)};
        cv::fillConvexPoly(canvas, tri, bgr(c.colour), cv::LINE_AA);
      }
    };
    const std::size_t every = std::max<std::size_t>(1, points.size() / 40);
    for (std::size_t i = 0; i < points.size(); i += every) marker(points[i]);
    if (!c.converged && !points.empty()) {
      cv::drawMarker(canvas, points.back(), bgr(style.ink), cv::MARKER_TILTED_CROSS, 22, 3, cv::LINE_AA);
    }
    marker(cv::Point(static_cast<int>(lx + 15), static_cast<int>(ly + 12)));
    cv::line(canvas, {static_cast<int>(lx), static_cast<int>(ly + 12)}, {static_cast<int>(lx + 30), static_cast<int>(ly + 12)},
             bgr(c.colour), 3, cv::LINE_AA);
    char detail[160];
    const int iterations = c.residuals.empty() ? 0 : static_cast<int>(c.residuals.size()) - 1;
    if (c.converged) {
      std::snprintf(detail, sizeof detail, "converged in %d iterations, %.0f us", iterations, c.solve_us);
    } else {
      const double last = c.residuals.empty() ? NAN : c.residuals.back();
      std::snprintf(detail, sizeof detail, "FAILED: stopped at %.1e after %d (x)", last, iterations);
    }
    text(c.method, lx + 42, ly, 0.65, 2, style.ink);
    text(detail, lx + 42, ly + 28, 0.5, 1, c.converged ? style.ink : OkabeIto::vermillion);
    ly += 74;
  }
  cv::rectangle(canvas, cv::Rect(a.x, a.y, a.width, a.height), bgr(style.ink), 1, cv::LINE_AA);
  plot.image = render_detail::to_image(canvas);
  return plot;
}

}  // namespace rrsim
