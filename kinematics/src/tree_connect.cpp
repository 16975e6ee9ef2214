#include "rrsim/kinematics/tree_connect.hpp"

#include "rrsim/kinematics/motion_certificate.hpp"
#include "rrsim/kinematics/path_shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace rrsim {
namespace {

/// One tree: its nodes and each node's parent (-1 for the root).
struct Tree {
  std::vector<Eigen::VectorXd> nodes;
  std::vector<int> parent;

  int nearest(const Eigen::VectorXd& q) const {
    int best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double distance = (nodes[k] - q).squaredNorm();
      if (distance < best_distance) {
        best_distance = distance;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  /// The nodes from the root to node k.
  std::vector<Eigen::VectorXd> path_to(int k) const {
    std::vector<Eigen::VectorXd> path;
    for (; k >= 0; k = parent[static_cast<std::size_t>(k)]) path.push_back(nodes[static_cast<std::size_t>(k)]);
    std::reverse(path.begin(), path.end());
    return path;
  }
};

enum class Extension { reached, advanced, blocked };

class Connector {
 public:
  Connector(const Scene& scene, KinematicsWorkspace& ws, const TreeConnectOptions& options, TreeConnectResult& result)
      : scene_(scene), ws_(ws), options_(options), result_(result), levers_(motion_levers(scene.robot)) {}

  /// Whether the motion a -> b is proven; false also once the checks or the time are spent.
  bool proven(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    if (spent()) return false;
    ++result_.checks;
    const MotionCheck check = certify_motion(scene_, ws_, a, b, options_.motion);
    if (!check.valid) last_problem_ = check.problem;
    return check.valid;
  }

  bool spent() {
    if (options_.deadline.expired()) result_.expired = true;
    return result_.expired || result_.checks >= options_.max_checks;
  }

  /// One step of `tree` from its node nearest q towards q; sets `added` to the new node.
  Extension extend(Tree& tree, const Eigen::VectorXd& q, int& added) {
    const int from = tree.nearest(q);
    const Eigen::VectorXd& a = tree.nodes[static_cast<std::size_t>(from)];
    const double move = motion_bound(levers_, a, q);
    const bool reaches = move <= options_.max_move;
    const Eigen::VectorXd b = reaches ? q : Eigen::VectorXd(a + (options_.max_move / move) * (q - a));
    if (!proven(a, b)) return Extension::blocked;
    tree.nodes.push_back(b);
    tree.parent.push_back(from);
    added = static_cast<int>(tree.nodes.size()) - 1;
    return reaches ? Extension::reached : Extension::advanced;
  }

  std::string last_problem() const { return last_problem_; }

 private:
  const Scene& scene_;
  KinematicsWorkspace& ws_;
  const TreeConnectOptions& options_;
  TreeConnectResult& result_;
  std::vector<double> levers_;
  std::string last_problem_;
};

}  // namespace

TreeConnectResult tree_connect(const Scene& scene, KinematicsWorkspace& ws, const Eigen::VectorXd& qa,
                               const Eigen::VectorXd& qb, const TreeConnectOptions& options) {
  TreeConnectResult result;
  Connector connector(scene, ws, options, result);
  if (connector.proven(qa, qb)) {
    result.found = true;
    result.waypoints = {qa, qb};
    return result;
  }
  const Eigen::Index n = qa.size();
  Eigen::VectorXd lower(n), upper(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const JointLimit& limit = scene.robot.limits[static_cast<std::size_t>(i)];
    lower[i] = std::max(limit.lower, std::min(qa[i], qb[i]) - options.spread);
    upper[i] = std::min(limit.upper, std::max(qa[i], qb[i]) + options.spread);
  }
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double log_joints = std::log(static_cast<double>(n) + 1.0);
  Tree from_a{{qa}, {-1}}, from_b{{qb}, {-1}};
  bool a_grows = true;
  while (!connector.spent()) {
    Tree& grown = a_grows ? from_a : from_b;
    Tree& other = a_grows ? from_b : from_a;
    Eigen::VectorXd sample(n);
    for (Eigen::Index i = 0; i < n; ++i) sample[i] = lower[i] + (upper[i] - lower[i]) * unit(rng);
    if (unit(rng) < options.prefix_share) {
      // Only J1..Jk drawn, k log-uniform in 1..n; the joints beyond at one point of the line.
      const auto k = std::min<Eigen::Index>(n, static_cast<Eigen::Index>(std::exp(unit(rng) * log_joints)));
      const double along = unit(rng);
      for (Eigen::Index i = k; i < n; ++i) sample[i] = qa[i] + along * (qb[i] - qa[i]);
    }
    int added = -1;
    if (connector.extend(grown, sample, added) != Extension::blocked) {
      const Eigen::VectorXd target = grown.nodes[static_cast<std::size_t>(added)];
      int reached = -1;
      Extension step = Extension::advanced;
      while (step == Extension::advanced) step = connector.extend(other, target, reached);
      if (step == Extension::reached) {
        std::vector<Eigen::VectorXd> path = from_a.path_to(a_grows ? added : reached);
        std::vector<Eigen::VectorXd> rest = from_b.path_to(a_grows ? reached : added);
        path.insert(path.end(), rest.rbegin() + 1, rest.rend());
        result.waypoints = shortcut_path(path, [&](std::size_t a, std::size_t b) { return connector.proven(path[a], path[b]); });
        result.found = true;
        return result;
      }
    }
    a_grows = !a_grows;
  }
  result.failure = (result.expired ? std::string("the time ran out") : "no tree connection after " +
                                                                          std::to_string(result.checks) + " segment checks") +
                   (connector.last_problem().empty() ? "" : " (last: " + connector.last_problem() + ")");
  return result;
}

}  // namespace rrsim
