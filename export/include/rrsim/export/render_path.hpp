#pragma once
/// @file
/// Pictures of a path (spec section 4): the sequence sheet in the manner of the paper's
/// Fig. 12 (path_sheet.png), one frame at the start, one at each event and one at the
/// goal; and a video of the motion with the caption of the current event.

#include "rrsim/export/render_image.hpp"
#include "rrsim/export/render_projection.hpp"
#include "rrsim/export/render_style.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rrsim {

/// A path as the renderers need it: waypoints at times, events at waypoint indices.
struct PathPicture {
  std::vector<double> t;                 ///< seconds, non-decreasing
  std::vector<Eigen::VectorXd> q;        ///< radians, one per time
  struct Event {
    std::size_t index = 0;               ///< waypoint index
    std::string text;                    ///< "J10 passed through wall2"
  };
  std::vector<Event> events;
  /// What the pictures call it: the first and the last frame, and the whole in the sheet's heading
  /// ("six: path in 9 frames, ...").
  std::string first_caption = "start", last_caption = "goal", name = "path";
};

/// One frame of the sheet.
struct PathSheetFrame {
  std::size_t waypoint = 0;
  std::string caption;  ///< "(b) J10 passed through wall2"
  PixelRect rect;
};

/// The sheet and its layout.
struct PathSheet {
  Image image;
  std::vector<PathSheetFrame> frames;  ///< start, every event in order, goal
  Projection projection;               ///< of the first frame; the others are shifted copies
};

/// Draws the sheet in `view`, every frame at one scale. Throws std::invalid_argument when the
/// path is empty, a q does not fit the robot, t and q differ in length or an event index is
/// out of range.
PathSheet render_path_sheet(const Scene& scene, const PathPicture& path, View view, const RenderStyle& style = {});

/// What write_path_video() wrote.
struct PathVideo {
  std::filesystem::path file;  ///< path.mp4 (H.264) or path.avi (MJPG)
  std::string codec;           ///< "H.264" or "MJPG"
  int frames = 0;
  int width = 0, height = 0;
  double fps = 0.0;
};

/// Writes the motion as a video at `stem` plus an extension (DIR/path gives DIR/path.mp4 with
/// H.264 when the OpenCV build can, else DIR/path.avi with MJPG), atomically; the robot moves
/// linearly in joint space between waypoints, sampled uniformly in t. Throws std::runtime_error
/// when no codec opens.
PathVideo write_path_video(const Scene& scene, const PathPicture& path, View view,
                           const std::filesystem::path& stem, const RenderStyle& style = {});

}  // namespace rrsim
