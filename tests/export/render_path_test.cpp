#include "rrsim/export/render_path.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/result_files.hpp"
#include "rrsim/import/scene_loader.hpp"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <fstream>

namespace rrsim {
namespace {

std::filesystem::path sample(const char* name) { return std::filesystem::path(RRSIM_SOURCE_DIR) / "samples" / name; }

// Linear interpolation from the scene's start to a bent configuration, with made-up events.
PathPicture test_path(const Scene& scene) {
  PathPicture path;
  Eigen::VectorXd goal = Eigen::VectorXd::Constant(scene.robot.dof(), 0.15);
  for (int k = 0; k <= 40; ++k) {
    path.t.push_back(0.1 * k);
    path.q.push_back(*scene.start + (k / 40.0) * (goal - *scene.start));
  }
  path.events = {{10, "J10 passed through wall2"}, {22, "J6 passed through wall1"}, {31, "tool passed through wall1"}};
  return path;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rrsim_render_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RenderPath, EveryEventHasItsFrame) {
  const Scene scene = load_scene(sample("paper14.yaml"));
  const PathPicture path = test_path(scene);
  const PathSheet sheet = render_path_sheet(scene, path, View::oblique);
  ASSERT_EQ(sheet.frames.size(), path.events.size() + 2);
  EXPECT_EQ(sheet.frames.front().caption, "(a) start");
  EXPECT_EQ(sheet.frames.front().waypoint, 0u);
  for (std::size_t k = 0; k < path.events.size(); ++k) {
    EXPECT_EQ(sheet.frames[k + 1].waypoint, path.events[k].index);
    EXPECT_EQ(sheet.frames[k + 1].caption, "(" + std::string(1, static_cast<char>('b' + k)) + ") " + path.events[k].text);
  }
  EXPECT_EQ(sheet.frames.back().caption, "(e) goal");
  EXPECT_EQ(sheet.frames.back().waypoint, path.q.size() - 1);
  EXPECT_GE(sheet.image.width, 1600);
  for (std::size_t i = 0; i < sheet.frames.size(); ++i) {
    const PixelRect& r = sheet.frames[i].rect;
    EXPECT_LE(r.x + r.width, sheet.image.width);
    EXPECT_LE(r.y + r.height, sheet.image.height);
    for (std::size_t j = i + 1; j < sheet.frames.size(); ++j) {
      const PixelRect& s = sheet.frames[j].rect;
      EXPECT_FALSE(r.x < s.x + s.width && s.x < r.x + r.width && r.y < s.y + s.height && s.y < r.y + r.height);
    }
  }
}

// A picture that names its ends otherwise (rrsim plan's stuck_sheet.png: the way back from the
// goal to where it stopped) has its first and last frames so captioned.
TEST(RenderPath, EndsAreCaptionedAsThePictureNamesThem) {
  const Scene scene = load_scene(sample("paper14.yaml"));
  PathPicture way = test_path(scene);
  way.first_caption = "goal";
  way.last_caption = "where it stopped";
  way.name = "the way back from the goal";
  const PathSheet sheet = render_path_sheet(scene, way, View::oblique);
  ASSERT_EQ(sheet.frames.size(), way.events.size() + 2);
  EXPECT_EQ(sheet.frames.front().caption, "(a) goal");
  EXPECT_EQ(sheet.frames[1].caption, "(b) " + way.events.front().text);
  EXPECT_EQ(sheet.frames.back().caption, "(e) where it stopped");
}

TEST(RenderPath, RejectsABadPath) {
  const Scene scene = load_scene(sample("paper14.yaml"));
  PathPicture path = test_path(scene);
  path.events.push_back({99, "beyond the end"});
  EXPECT_THROW(render_path_sheet(scene, path, View::front), std::invalid_argument);
}

TEST(RenderPath, VideoHasTheFramesItReports) {
  const Scene scene = load_scene(sample("paper14.yaml"));
  const auto dir = scratch("video");
  const PathVideo video = write_path_video(scene, test_path(scene), View::front, dir / "path");
  ASSERT_TRUE(std::filesystem::exists(video.file));
  EXPECT_GT(video.frames, 0);
  cv::VideoCapture capture(video.file.string());
  ASSERT_TRUE(capture.isOpened()) << video.file;
  int frames = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.cols, video.width);
    EXPECT_EQ(frame.rows, video.height);
    ++frames;
  }
  EXPECT_EQ(frames, video.frames) << video.codec;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path(), video.file) << "no temporary file is left behind";
  }
}

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(RenderResultFiles, ReadsPathsAndRejectsBadOnes) {
  const auto dir = scratch("files");
  write(dir / "ok.json", R"({"format": "rrsim-path/1", "scene": "s", "waypoints": [{"t": 0, "q": [0, 0, 0]},
      {"t": 1, "q": [0.1, 0.2, 0.3]}], "events": [{"index": 1, "text": "J2 passed through w"}]})");
  const PathFile path = read_path_file(dir / "ok.json", 3);
  EXPECT_EQ(path.q.size(), 2u);
  EXPECT_EQ(path.events.at(0).text, "J2 passed through w");
  EXPECT_THROW(read_path_file(dir / "ok.json", 4), InputError);  // q of the wrong length
  EXPECT_THROW(read_path_file(dir / "missing.json", 3), InputError);
  write(dir / "tag.json", R"({"format": "rrsim-solutions/1", "waypoints": []})");
  EXPECT_THROW(read_path_file(dir / "tag.json", 3), InputError);
  write(dir / "event.json", R"({"format": "rrsim-path/1", "waypoints": [{"t": 0, "q": [0, 0, 0]}],
      "events": [{"index": 3, "text": "x"}]})");
  EXPECT_THROW(read_path_file(dir / "event.json", 3), InputError);
}

TEST(RenderResultFiles, ReadsSolutionsAndRejectsBadOnes) {
  const auto dir = scratch("solutions");
  write(dir / "ok.json", R"({"format": "rrsim-solutions/1", "scene": "s", "solutions": [{"q": [0, 0.5, 1],
      "position_error": 1e-9, "iterations": 4}], "stats": {"method": "semi-analytic", "solve_us": 12.5}})");
  const SolutionsFile s = read_solutions_file(dir / "ok.json", 3);
  ASSERT_EQ(s.solutions.size(), 1u);
  EXPECT_DOUBLE_EQ(s.solutions[0].q[1], 0.5);
  EXPECT_EQ(s.method, "semi-analytic");
  EXPECT_THROW(read_solutions_file(dir / "ok.json", 2), InputError);
  write(dir / "tag.json", R"({"format": "rrsim-scene/1", "solutions": []})");
  EXPECT_THROW(read_solutions_file(dir / "tag.json", 3), InputError);
  write(dir / "junk.json", "not json");
  EXPECT_THROW(read_solutions_file(dir / "junk.json", 3), InputError);
}

}  // namespace
}  // namespace rrsim
