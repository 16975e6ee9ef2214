#include "path_search.hpp"

#include "dense_cholesky.hpp"
#include "normal_equations.hpp"

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace rrsim::detail {
namespace {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

Planner::Parking Planner::parking(const Polyline& reference, double lock, double d) const {
  Parking park;
  const Vec3 j1 = reference.points.front();
  const Vec3 base = scene_.robot.base.translation();
  const Vec3 up = (j1 - base).norm() > 1e-9 ? Vec3((j1 - base).normalized()) : Vec3(scene_.robot.base.linear().col(2));
  const Vec3 end = reference.at(std::max(lock, 0.0));
  const double height = up.dot(end - j1);
  const Vec3 across = (end - j1) - height * up;
  const double length = std::max(lock, 0.0) + d;
  // rise + |across| + (rise - height) = length.
  const double rise = std::max({0.5 * (length - across.norm() + height), height, 0.0});
  const std::vector<Vec3> corners{j1, j1 + rise * up, j1 + rise * up + across, end};
  for (const Vec3& c : corners) {
    park.curve.arc.push_back(park.curve.points.empty() ? 0.0 : park.curve.arc.back() + (c - park.curve.points.back()).norm());
    park.curve.points.push_back(c);
  }
  park.valid = across.norm() > 1e-9;
  return park;
}

/// The body-following cost at q (FK into ws_), and with `derivatives` its Gauss-Newton H and g.
double Planner::cost(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
            const Eigen::VectorXd& previous, double d, const Eigen::VectorXd& q, bool derivatives,
            Eigen::MatrixXd& H, Eigen::VectorXd& g, double start_pull, double previous_pull) {
  const Chain& chain = scene_.robot;
  const double nu2 = previous_pull * previous_pull;
  constexpr double kBlend = 0.1;  // metres over which a body point's weight fades
  forward_kinematics(chain, ws_, q);
  // A joint whose own point is no longer followed is free: it is pulled harder towards the start.
  const int n = chain.dof();
  for (int j = 0; j < n; ++j) {
    const std::size_t js = static_cast<std::size_t>(j);
    const double followed = body.empty() ? 1.0 : smoothstep((joint_arc_[js] - d - lock) / kBlend);
    pull_[j] = start_pull * start_pull + options_.free_pull * options_.free_pull * (1.0 - followed);
  }
  double f = (pull_.array() * (q - start).array().square()).sum() + nu2 * (q - previous).squaredNorm();
  if (derivatives) {
    H.setZero();
    H.diagonal() = pull_.array() + nu2;
    g = (pull_.array() * (q - start).array()).matrix() + nu2 * (q - previous);
  }
  const Parking park = body.empty() || options_.park_weight <= 0.0 ? Parking{} : parking(reference, lock, d);
  const double park_ramp = smoothstep(d / options_.park_ramp);
  for (const BodyPoint& b : body) {
    const double target_arc = b.arc - d;
    // The part beyond the last wall (the wrist and tool) trails: followed only weakly, so that it
    // can straighten to come back through the last opening.
    const double trailing = b.arc > trail_arc_ ? options_.trail_weight : 1.0;
    const double share = smoothstep((target_arc - lock) / kBlend);
    const double followed = options_.follow_weight * trailing * share;
    const double parked = park.valid ? options_.park_weight * park_ramp * (1.0 - share) : 0.0;
    const double w = followed + parked;
    if (w <= 0.0) continue;
    const std::size_t li = static_cast<std::size_t>(b.link);
    const Vec3 p = ws_.points[li] + b.offset * ws_.rotations[li].col(2);
    const Vec3 target = parked > 0.0 ? Vec3((followed * reference.at(target_arc) + parked * park.at(b.arc)) / w)
                                     : reference.at(target_arc);
    const Vec3 r = p - target;
    f += w * r.squaredNorm();
    if (!derivatives) continue;
    jacobian_.setZero();
    for (int j = 0; j < b.link; ++j) {
      jacobian_.col(j) = ws_.joint_axes[static_cast<std::size_t>(j)].cross(p - ws_.points[static_cast<std::size_t>(j) + 1]);
    }
    detail::add_normal_terms(H, g, jacobian_, r, w, b.link);
  }
  for (const WallCrossing& c : crossings_) {
    for (const double delta : window(c)) {
      Vec3 r;
      if (!opening_residual(reference, c, d, delta, r)) continue;
      const double w = options_.opening_weight;
      f += w * r.squaredNorm();
      if (!derivatives) continue;
      point_jacobian(window_link_, window_point_);
      for (int j = 0; j < window_link_; ++j) jacobian_.col(j) = Vec3(c.weighting * jacobian_.col(j));
      detail::add_normal_terms(H, g, jacobian_, r, w, window_link_);
    }
  }
  if (near_.rows() > 0) {
    evaluate_residual(near_, ws_, contact_residual_);
    const double wc = options_.contact_weight;
    f += wc * contact_residual_.squaredNorm();
    if (derivatives && contact_residual_.minCoeff() < 0.0) {
      evaluate_jacobian(near_, chain, ws_, contact_jacobian_);
      detail::add_normal_terms(H, g, contact_jacobian_, contact_residual_, wc, contact_jacobian_.cols());
    }
  }
  if (derivatives) detail::mirror_upper(H);
  return f;
}

/// At retraction d (FK of q in ws_), the residual of the body point that should be in the opening
/// of crossing c at arc offset delta: the body point at arc c.arc + d + delta against the goal
/// body's point at c.arc + delta, weighted by c.weighting. False when that body
/// point is beyond the tool tip (that part of the arm is back through). Sets window_link_ and
/// window_point_.
bool Planner::opening_residual(const Polyline& reference, const WallCrossing& c, double d, double delta, Vec3& r) {
  const double sigma = c.arc + d + delta;
  if (sigma > tip_arc_ || sigma < 0.0) return false;
  const int n = scene_.robot.dof();
  int link = 1;
  while (link < n && joint_arc_[static_cast<std::size_t>(link)] <= sigma) ++link;
  const std::size_t li = static_cast<std::size_t>(link);
  window_link_ = link;
  window_point_ = ws_.points[li] + (sigma - joint_arc_[li - 1]) * ws_.rotations[li].col(2);
  r = c.weighting * (window_point_ - reference.at(c.arc + delta));
  return true;
}

/// Into jacobian_: d p / d q of the point p on link `link` (columns beyond it zero).
void Planner::point_jacobian(int link, const Vec3& p) {
  jacobian_.setZero();
  for (int j = 0; j < link; ++j) {
    jacobian_.col(j) = ws_.joint_axes[static_cast<std::size_t>(j)].cross(p - ws_.points[static_cast<std::size_t>(j) + 1]);
  }
}

/// Largest distance at q of a body point that should be in an opening from the wall's plane
/// where it should cross it: how far the body lags behind its sliding.
double Planner::opening_lag(const Polyline& reference, double d, const Eigen::VectorXd& q) {
  forward_kinematics(scene_.robot, ws_, q);
  double worst = 0.0;
  for (const WallCrossing& c : crossings_) {
    for (const double delta : window(c)) {
      Vec3 r;
      const Vec3& normal = std::get<Wall>(scene_.obstacles[c.obstacle].shape).normal;
      if (opening_residual(reference, c, d, delta, r) && std::abs(normal.dot(r)) > worst) {
        worst = std::abs(normal.dot(r));
        lag_obstacle_ = c.obstacle;
      }
    }
  }
  return worst;
}

/// Into near_: the contact rows of contacts_ within kNearContact of their limit at q. One step
/// moves no link that far, and a row left out that would have been met only costs the step (its
/// motion is proven anyway), so the many far rows need not be evaluated at every iteration.
void Planner::select_near(const Eigen::VectorXd& q) {
  constexpr double kNearContact = 0.05;
  forward_kinematics(scene_.robot, ws_, q);
  near_.contacts.clear();
  for (const ContactEquations& c : contacts_.contacts) {
    const Segment link{ws_.points[static_cast<std::size_t>(c.link)], ws_.points[static_cast<std::size_t>(c.link) + 1]};
    const bool far =
        c.obstacle ? keeps_distance(link, *c.obstacle, c.distance + kNearContact)
                   : segment_segment_distance(link, Segment{ws_.points[static_cast<std::size_t>(c.other_link)],
                                                            ws_.points[static_cast<std::size_t>(c.other_link) + 1]})
                             .distance >= c.distance + kNearContact;
    if (!far) near_.contacts.push_back(c);
  }
  contact_residual_.resize(near_.rows());
  contact_jacobian_.resize(near_.rows(), scene_.robot.dof());
}

/// -A^-1 b for the symmetric positive definite A of track() (destroyed): Cholesky as plain loops
/// (dense_cholesky.hpp), Eigen's LDLT only should round-off leave A not positive definite.
Eigen::VectorXd Planner::solve_damped(Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  Eigen::VectorXd x = b;
  const Eigen::VectorXd diagonal = A.diagonal();
  if (detail::cholesky_factor(A)) {
    detail::cholesky_solve(A, x);
    return -x;
  }
  // The factor overwrote the diagonal and the upper triangle; LDLT reads the lower one.
  A.diagonal() = diagonal;
  return -A.ldlt().solve(b);
}

/// Levenberg-Marquardt on the body-following least squares at retraction d, from q (the held
/// joint stays where it is); returns the cost reached.
double Planner::track(const Polyline& reference, const std::vector<BodyPoint>& body, double lock, const Eigen::VectorXd& start,
           double d, Eigen::VectorXd& q, double start_pull, double previous_pull) {
  const int n = scene_.robot.dof();
  const Eigen::VectorXd previous = q;
  Eigen::MatrixXd H(n, n), unused_H;
  Eigen::VectorXd g(n), unused_g;
  // Levenberg damping, m^2 per rad^2; it may grow far: a one-sided contact row met at its edge
  // leaves only tiny steps that lower the cost.
  double lambda = 1e-4;
  select_near(q);
  double f = cost(reference, body, lock, start, previous, d, q, true, H, g, start_pull, previous_pull);
  for (int iteration = 0; iteration < 60 && lambda < 1e9; ++iteration) {
    Eigen::MatrixXd A = H;
    A.diagonal().array() += lambda;
    Eigen::VectorXd b = g;
    // A joint at a limit that the step would push beyond it is held (a bound-constrained step).
    for (int j = 0; j < n; ++j) {
      const JointLimit& l = scene_.robot.limits[static_cast<std::size_t>(j)];
      if (j == held_joint_ || (q[j] <= l.lower + 1e-12 && g[j] > 0.0) || (q[j] >= l.upper - 1e-12 && g[j] < 0.0)) {
        A.row(j).setZero();
        A.col(j).setZero();
        A(j, j) = 1.0;
        b[j] = 0.0;
      }
    }
    Eigen::VectorXd dq = solve_damped(A, b);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.2) dq *= 0.2 / largest;
    Eigen::VectorXd trial = q + dq;
    clamp_limits(trial);
    const double f_trial =
        cost(reference, body, lock, start, previous, d, trial, false, unused_H, unused_g, start_pull, previous_pull);
    if (f_trial < f) {
      q = trial;
      lambda = std::max(1e-7, lambda / 3.0);
      if (f - f_trial < 1e-14 || largest < 1e-9) break;
      f = cost(reference, body, lock, start, previous, d, q, true, H, g, start_pull, previous_pull);
    } else {
      lambda *= 4.0;
    }
  }
  return f;
}

}  // namespace rrsim::detail
