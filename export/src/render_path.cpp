#include "rrsim/export/render_path.hpp"

#include "render_canvas.hpp"
#include "rrsim/export/atomic_file.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rrsim {
namespace {

using render_detail::bgr;
using render_detail::draw_text;
using render_detail::text_box_at;
using render_detail::text_size;

void check_path(const Scene& scene, const PathPicture& path) {
  if (path.q.empty()) throw std::invalid_argument("the path has no waypoints");
  if (path.t.size() != path.q.size()) {
    throw std::invalid_argument("the path has " + std::to_string(path.t.size()) + " times for " +
                                std::to_string(path.q.size()) + " waypoints");
  }
  for (std::size_t k = 0; k < path.q.size(); ++k) {
    if (path.q[k].size() != scene.robot.dof()) {
      throw std::invalid_argument("waypoint " + std::to_string(k) + " has " + std::to_string(path.q[k].size()) +
                                  " angles, the robot " + std::to_string(scene.robot.dof()) + " joints");
    }
  }
  for (const PathPicture::Event& e : path.events) {
    if (e.index >= path.q.size()) {
      throw std::invalid_argument("event '" + e.text + "' at waypoint " + std::to_string(e.index) + " of " +
                                  std::to_string(path.q.size()));
    }
  }
}

// "(a)", "(b)", ... "(z)", then "(27)" onwards.
std::string tag(std::size_t k) {
  return k < 26 ? "(" + std::string(1, static_cast<char>('a' + k)) + ")" : "(" + std::to_string(k + 1) + ")";
}

// Captions in order: the start, every event, the goal (or as the picture names its ends).
std::vector<std::pair<std::size_t, std::string>> sheet_frames(const PathPicture& path) {
  std::vector<std::pair<std::size_t, std::string>> frames{{0, path.first_caption}};
  for (const PathPicture::Event& e : path.events) frames.emplace_back(e.index, e.text);
  frames.emplace_back(path.q.size() - 1, path.last_caption);
  for (std::size_t k = 0; k < frames.size(); ++k) frames[k].second = tag(k) + " " + frames[k].second;
  return frames;
}

Bounds3 path_bounds(const Scene& scene, const PathPicture& path) {
  std::vector<Eigen::VectorXd> sample;
  const std::size_t stride = std::max<std::size_t>(1, path.q.size() / 200);
  for (std::size_t k = 0; k < path.q.size(); k += stride) sample.push_back(path.q[k]);
  sample.push_back(path.q.back());
  return render_detail::scene_bounds(scene, sample);
}

// The configuration at time fraction u in [0, 1], linear in joint space between waypoints,
// and the waypoint position (index plus fraction) it lies at.
Eigen::VectorXd at_fraction(const PathPicture& path, double u, double& position) {
  const std::size_t n = path.q.size();
  if (n == 1) {
    position = 0.0;
    return path.q.front();
  }
  const double t0 = path.t.front(), t1 = path.t.back();
  if (t1 - t0 <= 0.0) {
    position = u * static_cast<double>(n - 1);
  } else {
    const double t = t0 + u * (t1 - t0);
    const std::size_t k = std::min<std::size_t>(
        n - 2, static_cast<std::size_t>(std::upper_bound(path.t.begin(), path.t.end(), t) - path.t.begin()) - 1);
    const double span = path.t[k + 1] - path.t[k];
    position = static_cast<double>(k) + (span > 0.0 ? std::clamp((t - path.t[k]) / span, 0.0, 1.0) : 1.0);
  }
  const std::size_t k = std::min<std::size_t>(n - 2, static_cast<std::size_t>(std::floor(position)));
  const double a = position - static_cast<double>(k);
  return (1.0 - a) * path.q[k] + a * path.q[k + 1];
}

}  // namespace

PathSheet render_path_sheet(const Scene& scene, const PathPicture& path, View view, const RenderStyle& style) {
  check_path(scene, path);
  const auto frames = sheet_frames(path);
  const std::size_t n = frames.size();
  const int cols = n <= 2 ? static_cast<int>(n) : n <= 4 ? 2 : n <= 9 ? 3 : 4;
  const int rows = static_cast<int>((n + cols - 1) / cols);
  const int width = std::max(1600, style.sheet_width), gap = 16, title = 64;
  const int panel_w = (width - (cols + 1) * gap) / cols;
  const int panel_h = std::min(static_cast<int>(panel_w * 0.72), 900);
  const int height = title + rows * (panel_h + gap) + gap;
  cv::Mat canvas(height, width, CV_8UC3, bgr(style.background));
  const Bounds3 bounds = path_bounds(scene, path);
  const PixelRect first{gap, title, panel_w, panel_h};
  const double scale = fit_scale(view, bounds, first, 40);
  const auto layers = render_detail::obstacle_layers(scene, centred_projection(view, bounds, first, scale), first, style);
  PathSheet sheet;
  for (std::size_t k = 0; k < n; ++k) {
    const int c = static_cast<int>(k) % cols, r = static_cast<int>(k) / cols;
    const PixelRect rect{gap + c * (panel_w + gap), title + r * (panel_h + gap), panel_w, panel_h};
    const Projection projection = centred_projection(view, bounds, rect, scale);
    if (k == 0) sheet.projection = projection;
    cv::rectangle(canvas, cv::Rect(rect.x, rect.y, rect.width, rect.height), bgr(style.panel_background), cv::FILLED);
    LabelPlacer placer(render_detail::to_box(rect));
    const std::string& caption = frames[k].second;
    const LabelBox cap = text_box_at(rect.x + 10, rect.y + 8, caption, 0.75, 2);
    placer.claim(cap);
    draw_text(canvas, caption, cap, 0.75, 2, style.ink);
    render_detail::draw_panel_frame(canvas, rect, projection, "", style, placer, view != View::oblique);
    render_detail::ConfigurationParts parts;
    parts.label_scale = 0.42;
    parts.obstacle_labels = k == 0;
    render_detail::draw_configuration(canvas, rect, scene, path.q[frames[k].first], projection, layers, style, placer,
                                      parts);
    sheet.frames.push_back({frames[k].first, caption, rect});
  }
  const std::string heading = scene.name + ": " + path.name + " in " + std::to_string(n) + " frames, " + view_caption(view) +
                              " (" + std::to_string(path.q.size()) + " waypoints)";
  draw_text(canvas, heading, text_box_at(gap, 14, heading, 0.9, 2), 0.9, 2, style.ink);
  sheet.image = render_detail::to_image(canvas);
  return sheet;
}

PathVideo write_path_video(const Scene& scene, const PathPicture& path, View view, const std::filesystem::path& stem,
                           const RenderStyle& style) {
  check_path(scene, path);
  const auto frames = sheet_frames(path);
  PathVideo video;
  video.width = style.video_width;
  video.height = style.video_height;
  video.fps = style.video_fps;
  const int band = 64;
  const PixelRect panel{0, 0, video.width, video.height - band};
  const Bounds3 bounds = path_bounds(scene, path);
  const Projection projection = centred_projection(view, bounds, panel, fit_scale(view, bounds, panel, 30));
  const auto layers = render_detail::obstacle_layers(scene, projection, panel, style);

  cv::VideoWriter writer;
  std::filesystem::path temp;
  struct Choice { const char* codec; const char* extension; int fourcc; };
  for (const Choice& choice : {Choice{"H.264", ".mp4", cv::VideoWriter::fourcc('a', 'v', 'c', '1')},
                               Choice{"MJPG", ".avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G')}}) {
    video.file = stem;
    video.file += choice.extension;
    temp = stem.parent_path() / ("." + stem.filename().string() + ".partial" + choice.extension);
    if (writer.open(temp.string(), cv::CAP_FFMPEG, choice.fourcc, video.fps, cv::Size(video.width, video.height))) {
      video.codec = choice.codec;
      break;
    }
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  }
  if (!writer.isOpened()) throw std::runtime_error("no video codec opens for " + stem.string() + ".mp4");

  // Hold the start and the goal for a moment; the motion itself takes two frames per waypoint,
  // between 3 and 20 seconds.
  const int hold_start = static_cast<int>(0.5 * video.fps), hold_goal = static_cast<int>(1.0 * video.fps);
  const int motion = std::clamp(static_cast<int>(2 * path.q.size()), static_cast<int>(3 * video.fps),
                                static_cast<int>(20 * video.fps));
  const int total = hold_start + motion + hold_goal;
  cv::Mat canvas(video.height, video.width, CV_8UC3);
  for (int f = 0; f < total; ++f) {
    const double u = std::clamp(static_cast<double>(f - hold_start) / (motion - 1), 0.0, 1.0);
    double position = 0.0;
    const Eigen::VectorXd q = at_fraction(path, u, position);
    canvas.setTo(bgr(style.panel_background));
    LabelPlacer placer(render_detail::to_box(panel));
    render_detail::draw_panel_frame(canvas, panel, projection, scene.name + ": " + path.name + ", " + view_caption(view), style, placer,
                                    view != View::oblique);
    render_detail::ConfigurationParts parts;
    parts.joint_labels = false;
    render_detail::draw_configuration(canvas, panel, scene, q, projection, layers, style, placer, parts);
    // The caption of the latest frame of the sheet reached, and a progress bar with the events.
    std::string caption = frames.front().second;
    for (const auto& [index, text] : frames) {
      if (static_cast<double>(index) <= position + 1e-9) caption = text;
    }
    if (u < 1.0 && caption == frames.back().second) caption = frames[frames.size() - 2].second;
    cv::rectangle(canvas, cv::Rect(0, video.height - band, video.width, band), bgr(style.background), cv::FILLED);
    draw_text(canvas, caption, text_box_at(16, video.height - band + 8, caption, 0.8, 2), 0.8, 2, style.ink);
    const int x0 = 16, x1 = video.width - 16, y = video.height - 12;
    cv::line(canvas, {x0, y}, {x1, y}, bgr(style.grid), 6, cv::LINE_AA);
    cv::line(canvas, {x0, y}, {x0 + static_cast<int>(u * (x1 - x0)), y}, bgr(style.joint), 6, cv::LINE_AA);
    const double last = std::max<double>(1.0, static_cast<double>(path.q.size() - 1));
    for (const auto& [index, text] : frames) {
      const int x = x0 + static_cast<int>(std::lround(static_cast<double>(index) / last * (x1 - x0)));
      cv::line(canvas, {x, y - 8}, {x, y + 6}, bgr(style.ink), 2, cv::LINE_AA);
    }
    writer.write(canvas);
  }
  writer.release();
  video.frames = total;
  std::ifstream in(temp, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  in.close();
  std::error_code ignored;
  std::filesystem::remove(temp, ignored);
  if (bytes.str().empty()) throw std::runtime_error("the video writer produced nothing for " + video.file.string());
  write_file_atomically(video.file, bytes.str());
  return video;
}

}  // namespace rrsim
