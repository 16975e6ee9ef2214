#pragma once
// The reference scenes and the configurations they were made from, for tests.

#include "rrsim/import/scene_loader.hpp"

#include <string>
#include <vector>

namespace rrsim::testing {

inline Eigen::VectorXd degrees(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v * M_PI / 180.0;
  return q;
}

inline Scene load_sample(const std::string& name) {
  return load_scene(std::string(RRSIM_SOURCE_DIR) + "/samples/" + name + ".yaml");
}

struct Reference {
  std::string scene;
  Eigen::VectorXd q;
};

/// The configurations the reference scenes were made from (issue 2).
inline std::vector<Reference> references() {
  return {{"paper12", degrees({0, 0, 90, 25, 0, -25, 18, 0, -18, 20, -35, 10})},
          {"paper14", degrees({0, 0, 90, 25, 0, -25, 0, 18, 0, -18, 30, 0, -40, 15})},
          {"six", degrees({0, 0, 85, 10, -8, -12, 6, 9, -5, -10, 8, 12, -6, -9, 7, 10, 5, 20, -30, 10})}};
}

}  // namespace rrsim::testing
