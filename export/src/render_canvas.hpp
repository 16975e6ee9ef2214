#pragma once
// Internal to export/: the OpenCV drawing shared by the scene sheet, the path sheet,
// the video and the convergence plot. cv::Mat never leaves export/src.

#include "rrsim/export/render_image.hpp"
#include "rrsim/export/render_labels.hpp"
#include "rrsim/export/render_projection.hpp"
#include "rrsim/export/render_style.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rrsim::render_detail {

/// OpenCV's BGR order of a colour.
cv::Scalar bgr(Rgb c);

/// The pixel nearest to an image point.
cv::Point pt(const Eigen::Vector2d& p);

/// The canvas as an rrsim image.
Image to_image(const cv::Mat& canvas);

/// Pixel size (width, height including the descender) of a text line.
Eigen::Vector2d text_size(const std::string& text, double scale, int thickness);

/// Draws text inside `box` (as returned for its text_size), with a halo of `halo` when given.
void draw_text(cv::Mat& canvas, const std::string& text, const LabelBox& box, double scale, int thickness,
               Rgb colour, std::optional<Rgb> halo = std::nullopt);

/// The box of text whose top-left corner is at (x, y).
LabelBox text_box_at(double x, double y, const std::string& text, double scale, int thickness);

/// A pixel rectangle as a label box.
LabelBox to_box(const PixelRect& rect);

/// One obstacle seen in one panel: per-pixel opacity and outline strength over the panel.
struct ObstacleLayer {
  std::size_t obstacle = 0;
  cv::Mat alpha;  ///< CV_32F, panel-sized
  cv::Mat edge;   ///< CV_32F, panel-sized, 0..1
  Rgb fill, outline;
  double depth = 0.0;  ///< of its centre: layers are composited far first
};

/// The layers of every obstacle of `scene` in the panel, sorted far to near.
std::vector<ObstacleLayer> obstacle_layers(const Scene& scene, const Projection& projection, const PixelRect& panel,
                                           const RenderStyle& style);

/// What draw_configuration() adds beyond links and joints.
struct ConfigurationParts {
  bool joint_labels = true;
  bool obstacle_labels = true;
  bool goal = true;
  bool clearance = true;
  double label_scale = 0.5;
};

/// Draws `q` with the obstacle layers interleaved by depth, then the frames, the tightest
/// clearance and the labels (through `placer`) into the panel of `canvas`.
void draw_configuration(cv::Mat& canvas, const PixelRect& panel, const Scene& scene, const Eigen::VectorXd& q,
                        const Projection& projection, const std::vector<ObstacleLayer>& layers,
                        const RenderStyle& style, LabelPlacer& placer, const ConfigurationParts& parts);

/// Draws the obstacle layers far to near, the outline of each mesh obstacle and every
/// obstacle's name (through `placer`) into the panel of `canvas`: the picture without a robot.
void draw_obstacles(cv::Mat& canvas, const PixelRect& panel, const Scene& scene, const Projection& projection,
                    const std::vector<ObstacleLayer>& layers, const RenderStyle& style, LabelPlacer& placer,
                    double label_scale);

/// Draws `text` with a halo where `placer` finds room near `anchor` (panel pixels; `origin` is
/// the panel's corner on the sheet), `gap` pixels away; nothing when there is no room.
void place_label(cv::Mat& view, const Eigen::Vector2d& origin, LabelPlacer& placer, const std::string& text,
                 const Eigen::Vector2d& anchor, double gap, Rgb colour, double scale, const RenderStyle& style);

/// Ticks with coordinates along the bottom and left edges (orthographic views) or a world
/// triad (oblique), a scale bar at the bottom right, the caption at the top left.
void draw_panel_frame(cv::Mat& canvas, const PixelRect& panel, const Projection& projection, const std::string& caption,
                      const RenderStyle& style, LabelPlacer& placer, bool ticks);

/// A box holding the robot at every configuration of `qs`, the goal and the obstacles.
Bounds3 scene_bounds(const Scene& scene, const std::vector<Eigen::VectorXd>& qs);

/// A box holding the obstacles and the mesh obstacles' vertices.
Bounds3 obstacle_bounds(const Scene& scene);

}  // namespace rrsim::render_detail
