#include "rrsim/export/render_model.hpp"

#include "render_canvas.hpp"
#include "render_sheet_layout.hpp"

#include <opencv2/imgproc.hpp>

namespace rrsim {

SceneSheet render_model_sheet(const Scene& scene, const std::string& title, const std::vector<std::string>& report,
                              const std::vector<View>& views, const RenderStyle& style) {
  using namespace render_detail;
  SceneSheet sheet;
  const SheetLayout layout = layout_sheet(views, obstacle_bounds(scene), style);
  cv::Mat canvas(layout.height, layout.width, CV_8UC3, bgr(style.background));
  for (const SheetPanel& panel : layout.panels) {
    const PixelRect& rect = panel.rect;
    cv::rectangle(canvas, cv::Rect(rect.x, rect.y, rect.width, rect.height), bgr(style.panel_background), cv::FILLED);
    LabelPlacer placer(to_box(rect));
    draw_panel_frame(canvas, rect, panel.projection, view_caption(panel.view), style, placer, panel.view != View::oblique);
    draw_obstacles(canvas, rect, scene, panel.projection, obstacle_layers(scene, panel.projection, rect, style), style,
                   placer, 0.5);
    sheet.labels.insert(sheet.labels.end(), placer.labels().begin(), placer.labels().end());
    sheet.panels.push_back(panel);
  }
  const LabelBox heading = text_box_at(20, 14, title, 1.0, 2);
  draw_text(canvas, title, heading, 1.0, 2, style.ink);
  sheet.labels.push_back(heading);

  const double x = layout.column_x, width = layout.column_width;
  double y = write_lines(canvas, sheet.labels, x, layout.title + 20.0, width, "Model", 0.7, 2, style.ink) + 4.0;
  for (const std::string& paragraph : report) y = write_lines(canvas, sheet.labels, x, y, width, paragraph, 0.5, 1, style.ink) + 2.0;
  draw_legend(canvas, sheet.labels, x, y + 18.0, width, 0.0, scene, style, false);
  sheet.image = to_image(canvas);
  return sheet;
}

}  // namespace rrsim
