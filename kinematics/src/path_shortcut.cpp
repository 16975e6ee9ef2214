#include "rrsim/kinematics/path_shortcut.hpp"

#include <algorithm>

namespace rrsim {

std::vector<Eigen::VectorXd> shortcut_path(const std::vector<Eigen::VectorXd>& path,
                                           const std::function<bool(std::size_t, std::size_t)>& joins) {
  if (path.size() <= 2) return path;
  const std::size_t last = path.size() - 1;
  std::vector<Eigen::VectorXd> kept{path.front()};
  std::size_t k = 0;
  while (k < last) {
    std::size_t good = k + 1;    // the path's own next waypoint
    std::size_t bad = last + 1;  // the nearest refused (none yet)
    for (std::size_t reach = 2; good < last; reach *= 2) {
      const std::size_t far = std::min(k + reach, last);
      if (!joins(k, far)) {
        bad = far;
        break;
      }
      good = far;
    }
    while (bad <= last && bad - good > 1) {
      const std::size_t middle = good + (bad - good) / 2;
      if (joins(k, middle)) {
        good = middle;
      } else {
        bad = middle;
      }
    }
    kept.push_back(path[good]);
    k = good;
  }
  return kept;
}

}  // namespace rrsim
