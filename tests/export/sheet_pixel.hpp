#pragma once
// Test helper: the colour of a rendered sheet at an image point (pixels, x right, y down).

#include "rrsim/export/render_scene.hpp"

#include <cmath>

namespace rrsim::test {

inline Rgb pixel(const SceneSheet& sheet, const Eigen::Vector2d& p) {
  return sheet.image.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

}  // namespace rrsim::test
