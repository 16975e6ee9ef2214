#include "rrsim/export/render_model.hpp"

#include "sheet_pixel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace rrsim {
namespace {

using test::pixel;

// A cube of half-size `h` centred at `c`, as triangles.
TriangleMesh cube(const Vec3& c, double h) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.push_back(c + h * Vec3((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1));
  }
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

// A ball modeling nothing in particular and a cube mesh beside it (its primitive deliberately
// left out, so that the mesh's outline stands alone on the panel background).
Scene model_scene() {
  Scene scene;
  scene.name = "cube.stl";
  scene.obstacles.push_back({"cube_1", Ball{Vec3(-0.3, 0.0, 0.0), 0.1}});
  MeshObstacle mesh;
  mesh.name = "cube";
  mesh.mesh = std::make_shared<const TriangleMesh>(cube(Vec3(0.3, 0.0, 0.0), 0.1));
  scene.meshes.push_back(mesh);
  return scene;
}

const Projection& front_of(const SceneSheet& sheet) {
  for (const SheetPanel& p : sheet.panels) {
    if (p.view == View::front) return p.projection;
  }
  throw std::runtime_error("no front panel");
}

TEST(RenderModel, DrawsThePrimitivesAndOutlinesTheMesh) {
  const Scene scene = model_scene();
  const RenderStyle style;
  const SceneSheet sheet = render_model_sheet(scene, "cube.stl: 1 object", {"cube: coverage 100%"},
                                              {View::front, View::top, View::side, View::oblique}, style);
  ASSERT_EQ(sheet.panels.size(), 4u);
  const Projection& front = front_of(sheet);
  // The ball (a primitive) is filled.
  const Rgb ball = blend(style.panel_background, OkabeIto::yellow, style.obstacle_alpha);
  EXPECT_LE(colour_distance(pixel(sheet, front.to_pixel(Vec3(-0.3, 0.0, 0.0))), ball), 3);
  // The mesh: background inside and outside its silhouette, its outline at the edge x = 0.4.
  EXPECT_EQ(pixel(sheet, front.to_pixel(Vec3(0.3, 0.0, 0.0))), style.panel_background) << "inside the outline";
  EXPECT_EQ(pixel(sheet, front.to_pixel(Vec3(0.45, 0.0, 0.0))), style.panel_background) << "outside the outline";
  const Eigen::Vector2d edge = front.to_pixel(Vec3(0.4, 0.0, 0.0));
  int darkest = 1000;
  for (int dx = -2; dx <= 2; ++dx) {
    darkest = std::min(darkest, colour_distance(pixel(sheet, edge + Eigen::Vector2d(dx, 0.5)), style.mesh_outline));
  }
  EXPECT_LE(darkest, 60) << "the silhouette's edge is outlined";
}

TEST(RenderModel, NoTextOverlapsAndViewsAreChecked) {
  const Scene scene = model_scene();
  const SceneSheet sheet = render_model_sheet(scene, "cube.stl", {"a report line", "another"}, {View::front, View::top});
  EXPECT_EQ(sheet.panels.size(), 2u);
  ASSERT_GT(sheet.labels.size(), 8u);
  for (std::size_t i = 0; i < sheet.labels.size(); ++i) {
    for (std::size_t j = i + 1; j < sheet.labels.size(); ++j) {
      EXPECT_FALSE(sheet.labels[i].overlaps(sheet.labels[j])) << i << " and " << j;
    }
  }
  EXPECT_THROW(render_model_sheet(scene, "cube.stl", {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace rrsim
