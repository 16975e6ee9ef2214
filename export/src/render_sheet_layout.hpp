#pragma once
// Internal to export/: what the scene sheet and the model sheet share: the grid of views with a
// text column at the right, wrapped text lines and the legend.

#include "render_canvas.hpp"
#include "rrsim/export/render_scene.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace rrsim::render_detail {

/// Where a sheet's parts go: 1 to 4 views in a 2 x 2 grid, all to one scale (the four standard
/// views placed so that their shared axes line up), a title band and a text column.
struct SheetLayout {
  int width = 0, height = 0;
  int title = 0;                   ///< height of the title band, pixels
  double column_x = 0.0;           ///< left edge of the text column
  double column_width = 0.0;
  double scale = 0.0;              ///< pixels per metre, every panel
  std::vector<SheetPanel> panels;  ///< in the order of the views asked for
};

/// The layout of `views` (1 to 4) showing `bounds`. Throws std::invalid_argument otherwise.
SheetLayout layout_sheet(const std::vector<View>& views, const Bounds3& bounds, const RenderStyle& style);

/// printf of one number.
std::string format_number(const char* pattern, double value);

/// Writes `text` wrapped to `width` pixels, top-down from (x, y); records the boxes in
/// `labels`; returns the y below the last line.
double write_lines(cv::Mat& canvas, std::vector<LabelBox>& labels, double x, double y, double width,
                   const std::string& text, double scale, int thickness, Rgb colour);

/// The legend from (x, y) down: the robot's entries when `robot`, then the obstacles' (walls,
/// balls, pillars, and mesh outlines when the scene has meshes). `link_px` is the drawn link width.
void draw_legend(cv::Mat& canvas, std::vector<LabelBox>& labels, double x, double y, double width, double link_px,
                 const Scene& scene, const RenderStyle& style, bool robot);

}  // namespace rrsim::render_detail
