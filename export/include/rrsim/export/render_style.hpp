#pragma once
/// @file
/// Colours and sizes of every picture: the Okabe-Ito palette, which stays distinct
/// for the common colour-vision deficiencies.

#include "rrsim/export/render_image.hpp"

namespace rrsim {

/// The eight Okabe-Ito colours.
struct OkabeIto {
  static constexpr Rgb black{0, 0, 0};
  static constexpr Rgb orange{230, 159, 0};
  static constexpr Rgb sky_blue{86, 180, 233};
  static constexpr Rgb bluish_green{0, 158, 115};
  static constexpr Rgb yellow{240, 228, 66};
  static constexpr Rgb blue{0, 114, 178};
  static constexpr Rgb vermillion{213, 94, 0};
  static constexpr Rgb reddish_purple{204, 121, 167};
};

/// What every renderer draws with.
struct RenderStyle {
  int sheet_width = 1800;        ///< pixels of scene.png and path_sheet.png (>= 1600)
  int video_width = 1280;        ///< pixels of the video frames
  int video_height = 720;
  double video_fps = 30.0;
  Rgb background{255, 255, 255};
  Rgb panel_background{250, 250, 247};
  Rgb ink{30, 30, 30};           ///< text, axes, outlines
  Rgb grid{225, 225, 220};
  Rgb link = OkabeIto::orange;
  Rgb joint = OkabeIto::blue;
  Rgb wall = OkabeIto::sky_blue;
  double wall_alpha = 0.55;          ///< opacity of wall solid where a ray meets it
  double hidden_opening_alpha = 0.28; ///< where the ray passes an opening but meets solid too
  Rgb ball = OkabeIto::reddish_purple;
  Rgb pillar = OkabeIto::bluish_green;
  double obstacle_alpha = 0.6;
  Rgb axis_x = OkabeIto::vermillion;  ///< frame arrows
  Rgb axis_y = OkabeIto::bluish_green;
  Rgb axis_z = OkabeIto::blue;
  Rgb clearance = OkabeIto::reddish_purple;
  Rgb mesh_outline{90, 90, 90};       ///< silhouette of a mesh obstacle itself, over its model
  Rgb semi_curve = OkabeIto::blue;
  Rgb newton_curve = OkabeIto::vermillion;
  Rgb other_curve = OkabeIto::bluish_green;
};

}  // namespace rrsim
