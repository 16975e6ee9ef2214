#include "least_motion.hpp"
#include "path_search.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/feed_check.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <sstream>
#include <variant>

namespace rrsim::detail {
namespace {

constexpr double kFeed = 0.004;              // metres of feed asked of a step at most
constexpr double kLeastFeed = kFeed / 128.0; // below this a step that finds no motion means stuck
constexpr double kPointMove = 0.02;          // metres of robot motion per step at most (motion_bound())
constexpr double kRoom = 0.002;              // metres above the margin every link keeps, at first
constexpr double kLeastRoom = 0.001;         // and at least, where no motion keeps more
constexpr double kNear = 0.01;               // rows for what is nearer than this to that room
constexpr double kLift = 0.002;              // metres a row below the room is asked to rise per step at most
constexpr double kLimitRoom = 0.01;          // radians every joint keeps from its limits
constexpr double kMergedMove = 0.1;          // metres of robot motion a merged segment may span at most
constexpr int kMaxSteps = 20000;
constexpr long kGuideNodes = 500000;         // lattice nodes the steered retraction's search may take
constexpr std::size_t kGuideWindow = 40;     // guide nodes ahead searched for the nearest one
constexpr std::size_t kGuideAhead = 3;       // nodes ahead of the nearest one the joints aim at
constexpr int kGuideStall = 60;              // steps without coming further before the guide is left
constexpr double kGuideMove = 0.01;          // metres of robot motion the steer asks of a step at most

/// Where the body (FK in ws) first crosses a wall's mid-plane inside its extent, from J1 on: the
/// arc from J1 there and the rate of that arc along the joints; found false when it does not.
struct FeedRow {
  bool found = false;
  std::size_t obstacle = 0;
  double arc = 0.0;
  Eigen::RowVectorXd rate;
};

FeedRow feed_row(const Scene& scene, const KinematicsWorkspace& ws, std::size_t obstacle, Eigen::MatrixXd& jacobian) {
  const Chain& chain = scene.robot;
  const Wall& wall = std::get<Wall>(scene.obstacles[obstacle].shape);
  FeedRow row;
  row.obstacle = obstacle;
  const MidPlaneCrossing crossing = first_mid_plane_crossing(wall, std::span<const Vec3>(ws.points).subspan(1));
  if (!crossing.found) return row;
  const int link = static_cast<int>(crossing.segment) + 1;
  const Vec3& a = ws.points[static_cast<std::size_t>(link)];
  const Vec3& b = ws.points[static_cast<std::size_t>(link) + 1];
  const double length = chain.lengths[static_cast<std::size_t>(link)];
  const double sa = crossing.height_a, sb = crossing.height_b;
  // f = sa / (sa - sb): df = (sa dsb - sb dsa) / (sa - sb)^2, with ds the normal rate of each end.
  const Eigen::RowVectorXd rate_a = rate_along(chain, ws, link, a, wall.normal, jacobian);
  const Eigen::RowVectorXd rate_b = rate_along(chain, ws, link, b, wall.normal, jacobian);
  row.found = true;
  row.arc = chain.arc_to(link, crossing.fraction);
  row.rate = length * (sa * rate_b - sb * rate_a) / ((sa - sb) * (sa - sb));
  return row;
}

}  // namespace

bool Planner::slide_back(const Eigen::VectorXd& goal, std::vector<Eigen::VectorXd>& out) {
  const Chain& chain = scene_.robot;
  const int n = chain.dof();
  const double margin = std::max(scene_.solver.margin, 0.0);
  double room = kRoom;  // above the margin
  Eigen::MatrixXd jacobian(6, n);
  std::vector<std::size_t> walls;
  for (std::size_t o = 0; o < scene_.obstacles.size(); ++o) {
    if (std::holds_alternative<Wall>(scene_.obstacles[o].shape)) walls.push_back(o);
  }
  out.push_back(goal);
  Eigen::VectorXd q = goal;
  double fed = 0.0;  // metres the first crossing has moved back along the body, summed over the steps
  std::string problem;
  stuck_retraction_ = 0.0;
  // Steered: the way the lattice feeds the first wall, keeping the least room, which the joints
  // before it aim along (empty where it finds none within its nodes).
  std::vector<Eigen::VectorXd> guide;
  if (options_.retraction == Retraction::steered_least_motion) {
    FeedCheckOptions lattice;
    lattice.clearance = kLeastRoom;
    lattice.max_nodes = kGuideNodes;
    lattice.refine_nodes = 0;
    const FeedCheck way = check_first_wall_feed(scene_, goal, lattice);
    if (way.path.empty()) {  // steered by nothing it would be the least motion alone again
      std::ostringstream why;
      why << "pull-back by least motion not steered: " << describe(scene_, way, lattice);
      stuck_ = why.str();
      return false;
    }
    guide = way.path;
  }
  std::size_t along = 0;  // the guide's node the joints before the wall are nearest
  int stalled = 0;        // steps since they came to a further one
  for (int step = 0; step < kMaxSteps; ++step) {
    report("sliding back, " + std::to_string(step) + " steps");
    if (out_of_time()) return false;
    forward_kinematics(chain, ws_, q);
    std::vector<FeedRow> feeds;
    for (const std::size_t o : walls) {
      FeedRow row = feed_row(scene_, ws_, o, jacobian);
      if (row.found) feeds.push_back(std::move(row));
    }
    if (feeds.empty()) {
      stuck_retraction_ = fed;
      return true;  // the body crosses no wall any more
    }
    std::sort(feeds.begin(), feeds.end(), [](const FeedRow& a, const FeedRow& b) { return a.arc < b.arc; });
    // rows * dq >= lower: every link keeps the room (or rises towards it), every joint its room
    // from its limits, the first crossing moves back along the body by `feed` and the later ones
    // by later_feed of it.
    const std::vector<ClearanceRow> clearances = clearance_rows(scene_, ws_, margin + room + kNear);
    const auto m = static_cast<Eigen::Index>(clearances.size() + 2 * static_cast<std::size_t>(n) + feeds.size());
    Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(m, n);
    Eigen::VectorXd lower(m);
    Eigen::Index r = 0;
    for (const ClearanceRow& row : clearances) {
      rows.row(r) = row.rate;
      lower[r++] = std::min(margin + room - row.clearance, kLift);
    }
    for (int i = 0; i < n; ++i) {
      const JointLimit& limit = chain.limits[static_cast<std::size_t>(i)];
      rows(r, i) = 1.0;
      lower[r++] = limit.lower + kLimitRoom - q[i];
      rows(r, i) = -1.0;
      lower[r++] = q[i] - limit.upper + kLimitRoom;
    }
    const Eigen::Index first_feed = r;
    for (const FeedRow& feed : feeds) rows.row(r++) = feed.rate;
    // Along the guide: the joints before the wall aim a few nodes ahead of the nearest one.
    Eigen::VectorXd steer = Eigen::VectorXd::Zero(n);
    if (!guide.empty()) {
      const auto K = guide.front().size();
      std::size_t nearest = along;
      for (std::size_t g = along; g < std::min(guide.size(), along + kGuideWindow); ++g) {
        if ((guide[g] - q.head(K)).squaredNorm() < (guide[nearest] - q.head(K)).squaredNorm()) nearest = g;
      }
      stalled = nearest > along ? 0 : stalled + 1;
      along = nearest;
      if (along + 1 >= guide.size() || stalled > kGuideStall) {
        guide.clear();  // it has fed the wall as far as the lattice went, or cannot follow it: on alone
      } else {
        steer.head(K) = guide[std::min(guide.size() - 1, along + kGuideAhead)] - q.head(K);
        const double reach = motion_bound(levers_, Eigen::VectorXd::Zero(n), steer);
        if (reach > kGuideMove) steer *= kGuideMove / reach;
      }
    }
    // The least motion meeting the rows, off the steer where there is one (rows * (steer + y) >=
    // lower, the first crossing feeding at least as the steer does, less than `feed` where the way
    // goes round); where none meets them off the steer, the least motion alone.
    Eigen::VectorXd dq;
    bool met = false;
    for (const bool steered : {true, false}) {
      if (steered && steer.isZero()) continue;
      const double steered_feed = steered ? rows.row(first_feed).dot(steer) : kFeed;
      for (double feed = kFeed; feed >= kLeastFeed && !met; feed *= 0.5) {
        // Steered, a feed above the steer's asks the same as the one before: solved once.
        if (steered && feed < kFeed && feed >= steered_feed) continue;
        lower[first_feed] = steered ? std::min(feed, steered_feed) : feed;
        for (Eigen::Index k = first_feed + 1; k < m; ++k) lower[k] = options_.later_feed * std::max(0.0, lower[first_feed]);
        if (!steered) {
          met = least_motion_meeting(rows, lower, dq);
        } else if (Eigen::VectorXd off; least_motion_meeting(rows, lower - rows * steer, off)) {
          dq = steer + off;
          met = true;
        }
      }
      if (met) break;
    }
    if (!met && room > kLeastRoom) {
      room = kLeastRoom;  // the same step again, keeping less from here on
      --step;
      continue;
    }
    if (!met) {
      std::ostringstream what;
      what << "no joint motion feeds the body back through " << scene_.obstacles[feeds.front().obstacle].name
           << " while every link keeps " << 1000.0 * room << " mm of clearance";
      problem = what.str();
      break;
    }
    const double reach = motion_bound(levers_, Eigen::VectorXd::Zero(n), dq);
    if (!std::isfinite(reach) || reach <= 0.0) {
      problem = "the least motion that feeds it is no motion";
      break;
    }
    if (reach > kPointMove) dq *= kPointMove / reach;
    bool moved = false;
    for (int halving = 0; halving < 4 && !moved; ++halving, dq *= 0.5) {
      Eigen::VectorXd next = q + dq;
      clamp_limits(next);
      const MotionCheck check = proofs_.certify(scene_, ws_, next, q, search_motion_);  // as the final path runs it
      if (!check.valid) {
        problem = check.problem;
        continue;
      }
      fed += feeds.front().rate.dot(next - q);
      // The step replaces the last waypoint where the straight motion from the one before it is
      // proven too, keeping half the room (and moves no robot point more than kMergedMove): fewer,
      // longer segments.
      const std::size_t k = out.size();
      MotionOptions keeping = search_motion_;
      keeping.clearance = 0.5 * room;
      const bool merged = k >= 2 && motion_bound(levers_, out[k - 2], next) <= kMergedMove &&
                          proofs_.certify(scene_, ws_, next, out[k - 2], keeping).valid;
      if (merged) {
        out.back() = next;
      } else {
        out.push_back(next);
      }
      q = next;
      moved = true;
    }
    if (!moved) break;
  }
  if (problem.empty()) problem = "it took " + std::to_string(kMaxSteps) + " steps without leaving the walls";
  forward_kinematics(chain, ws_, q);
  std::ostringstream why;
  why.precision(3);
  why << "pull-back stuck after " << fed << " m of retraction by least motion, the body still through";
  const char* separator = " ";
  for (const std::size_t o : walls) {
    if (!feed_row(scene_, ws_, o, jacobian).found) continue;
    why << separator << scene_.obstacles[o].name;
    separator = ", ";
  }
  why << ": " << problem;
  stuck_ = why.str();
  stuck_retraction_ = fed;
  return false;
}

}  // namespace rrsim::detail
