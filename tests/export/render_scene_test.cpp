#include "rrsim/export/render_convergence.hpp"
#include "rrsim/export/render_scene.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include "sheet_pixel.hpp"

#include <gtest/gtest.h>

namespace rrsim {
namespace {

using test::pixel;

// A straight arm up the z axis, a hole wall behind it (seen from +x) off to the side, a ball.
Scene test_scene() {
  return parse_scene(R"(format: rrsim-scene/1
name: pixels
robot:
  joints: "R P P' P P' R"
  links: [0.2, 0.15, 0.15, 0.15, 0.15, 0.1, 0.1]
  radius: 0.02
  limits: [-170, 170]
obstacles:
  - {name: w, type: hole, center: [-0.3, 0.45, 0.5], normal: [1, 0, 0], up: [0, 0, 1],
     thickness: 0.05, size: [0.5, 0.6], radius: 0.08}
  - {name: b, type: ball, center: [0.3, -0.45, 0.3], radius: 0.06}
goal: {position: [0.3, 0.0, 0.6]}
start: {q: [0, 0, 0, 0, 0, 0]}
)",
                     "pixels.yaml");
}

const SheetPanel& panel_of(const SceneSheet& sheet, View view) {
  for (const SheetPanel& p : sheet.panels) {
    if (p.view == view) return p;
  }
  throw std::runtime_error("no panel");
}

TEST(RenderScene, SheetIsWideAndHasEveryView) {
  const Scene scene = test_scene();
  const SceneSheet sheet = render_scene_sheet(scene, *scene.start, {}, {View::front, View::top, View::side, View::oblique});
  EXPECT_GE(sheet.image.width, 1600);
  EXPECT_EQ(sheet.image.rgb.size(), 3u * sheet.image.width * sheet.image.height);
  EXPECT_EQ(sheet.panels.size(), 4u);
}

TEST(RenderScene, JointCentresHaveTheJointColour) {
  const Scene scene = test_scene();
  const RenderStyle style;
  const SceneSheet sheet = render_scene_sheet(scene, *scene.start, {}, {View::front, View::top, View::side, View::oblique});
  KinematicsWorkspace ws(scene.robot);
  forward_kinematics(scene.robot, ws, *scene.start);
  for (View view : {View::front, View::side, View::oblique}) {
    for (int j = 1; j <= 4; ++j) {
      const Eigen::Vector2d p = panel_of(sheet, view).projection.to_pixel(ws.points[j]);
      EXPECT_LE(colour_distance(pixel(sheet, p), style.joint), 10) << to_string(view) << " J" << j;
    }
  }
}

TEST(RenderScene, HoleIsCutOutFaceOnAndItsEdgeIsDrawn) {
  const Scene scene = test_scene();
  const RenderStyle style;
  const SceneSheet sheet = render_scene_sheet(scene, *scene.start, {}, {View::front, View::top, View::side, View::oblique});
  const Projection& side = panel_of(sheet, View::side).projection;  // looks along -x: the wall face-on
  const Eigen::Vector3d hole(-0.3, 0.45, 0.5);
  const double r_px = 0.08 * side.scale;
  const Eigen::Vector2d c = side.to_pixel(hole);
  EXPECT_EQ(pixel(sheet, c), style.panel_background) << "hole centre";
  EXPECT_EQ(pixel(sheet, c + Eigen::Vector2d(0.0, 0.7 * r_px)), style.panel_background) << "inside the hole";
  const Rgb solid = blend(style.panel_background, style.wall, style.wall_alpha);
  EXPECT_LE(colour_distance(pixel(sheet, c + Eigen::Vector2d(0.0, r_px + 6.0)), solid), 3) << "wall beside the hole";
  const Rgb edge = pixel(sheet, c + Eigen::Vector2d(0.0, r_px));
  EXPECT_GT(colour_distance(edge, style.panel_background), 20) << "the hole's edge is outlined";
  EXPECT_GT(colour_distance(edge, solid), 20) << "the hole's edge is outlined";
  // Edge-on (front view), the hole shows as the lighter band of an opening along the line of sight.
  const Projection& front = panel_of(sheet, View::front).projection;
  const Rgb hidden = blend(style.panel_background, style.wall, style.hidden_opening_alpha);
  EXPECT_LE(colour_distance(pixel(sheet, front.to_pixel(hole)), hidden), 3);
  EXPECT_LE(colour_distance(pixel(sheet, front.to_pixel(hole + Eigen::Vector3d(0, 0, 0.2))), solid), 3);
}

TEST(RenderScene, BallCentreHasTheBallColour) {
  const Scene scene = test_scene();
  const RenderStyle style;
  const SceneSheet sheet = render_scene_sheet(scene, *scene.start, {}, {View::front, View::top, View::side, View::oblique});
  const Rgb ball = blend(style.panel_background, OkabeIto::yellow, style.obstacle_alpha);
  for (View view : {View::front, View::top, View::side}) {
    const Eigen::Vector2d p = panel_of(sheet, view).projection.to_pixel(Eigen::Vector3d(0.3, -0.45, 0.3));
    EXPECT_LE(colour_distance(pixel(sheet, p), ball), 3) << to_string(view);
  }
}

TEST(RenderScene, NoTextOverlapsText) {
  const Scene scene = test_scene();
  const SceneSheet sheet = render_scene_sheet(scene, *scene.start, {}, {View::front, View::top, View::side, View::oblique});
  ASSERT_GT(sheet.labels.size(), 20u);
  for (std::size_t i = 0; i < sheet.labels.size(); ++i) {
    for (std::size_t j = i + 1; j < sheet.labels.size(); ++j) {
      EXPECT_FALSE(sheet.labels[i].overlaps(sheet.labels[j])) << i << " and " << j;
    }
  }
}

// Remarks (rrsim plan --render's stuck.png: why the pull-back stopped there) wrap in the notes
// column, lines of their own that overlap no other text; with remarks and no method the method
// line is left out.
TEST(RenderScene, RemarksWrapInTheNotesColumnAndOverlapNothing) {
  const Scene scene = test_scene();
  const std::vector<View> views{View::front, View::top, View::side, View::oblique};
  const SceneSheet plain = render_scene_sheet(scene, *scene.start, {}, views);
  ConfigurationNotes notes;
  notes.remarks.push_back("pull-back stuck after 0.0341 m of retraction with the tool tip beyond thick_gap: the body "
                          "lags 0.0202 m behind its own track in thin_hole, and this sentence goes on to need several lines");
  const SceneSheet remarked = render_scene_sheet(scene, *scene.start, notes, views);
  EXPECT_GE(remarked.labels.size(), plain.labels.size() + 2);  // one line fewer (method), three or more more
  for (std::size_t i = 0; i < remarked.labels.size(); ++i) {
    EXPECT_LE(remarked.labels[i].x1, remarked.image.width) << i;
    for (std::size_t j = i + 1; j < remarked.labels.size(); ++j) {
      EXPECT_FALSE(remarked.labels[i].overlaps(remarked.labels[j])) << i << " and " << j;
    }
  }
}

TEST(RenderScene, ParsesViewsAndRejectsUnknownOnes) {
  EXPECT_EQ(parse_views("top,front").size(), 2u);
  EXPECT_THROW(parse_views("front,back"), std::invalid_argument);
  EXPECT_THROW(parse_views("front,front"), std::invalid_argument);
}

TEST(RenderConvergence, CurvesArePlottedWhereTheirPointsAre) {
  const RenderStyle style;
  const std::vector<ConvergenceCurve> curves{{"semi-analytic", {1e-1, 1e-4, 1e-8, 1e-12}, true, 30.0, style.semi_curve},
                                             {"Newton", {1e-1, 5e-2, 1e-3, 1e-6, 1e-11}, true, 90.0, style.newton_curve}};
  const ConvergencePlot plot = render_convergence_plot("test", curves, 1e-9, style);
  EXPECT_GE(plot.image.width, 1600);
  const Eigen::Vector2d p = plot.to_pixel(2, 1e-8);
  EXPECT_EQ(plot.image.at(static_cast<int>(p.x()), static_cast<int>(p.y())), style.semi_curve);
  const Eigen::Vector2d q = plot.to_pixel(3, 1e-6);
  EXPECT_EQ(plot.image.at(static_cast<int>(q.x()), static_cast<int>(q.y())), style.newton_curve);
}

}  // namespace
}  // namespace rrsim
