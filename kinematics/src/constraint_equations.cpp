#include "rrsim/kinematics/constraint_equations.hpp"

#include "rrsim/geometry/clearance.hpp"

#include <cmath>
#include <stdexcept>
#include <variant>

namespace rrsim {
namespace {

Vec3 link_direction(const KinematicsWorkspace& ws, int link) { return ws.rotations[link].col(2); }

/// The crossing of link L_M's line with the wall's mid-plane: x = p + lambda d.
struct Crossing {
  Vec3 x;
  double lambda;
  double n_dot_d;
};

Crossing crossing(const PassageEquations& eq, const KinematicsWorkspace& ws) {
  const Vec3& p = ws.points[eq.link];
  const Vec3 d = link_direction(ws, eq.link);
  const Vec3& n = eq.wall->normal;
  double n_dot_d = n.dot(d);
  // A link lying in the wall's plane has no crossing; a tiny slope keeps the residual finite
  // and large, so the solver turns the link towards the wall's normal.
  if (std::abs(n_dot_d) < 1e-9) n_dot_d = std::copysign(1e-9, n_dot_d == 0.0 ? 1.0 : n_dot_d);
  const double lambda = n.dot(eq.center - p) / n_dot_d;
  return {p + lambda * d, lambda, n_dot_d};
}

void passage_residual(const PassageEquations& eq, const KinematicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> r) {
  const Wall& wall = *eq.wall;
  const Vec3& p = ws.points[eq.link];
  const Vec3 d = link_direction(ws, eq.link);
  switch (eq.model) {
    case PassageModel::thick_hole:
      if (eq.point_rows) r << wall.u.dot(p - eq.center), wall.v.dot(p - eq.center), wall.u.dot(d), wall.v.dot(d);
      else r << wall.u.dot(d), wall.v.dot(d);
      break;
    case PassageModel::thin_hole: {
      const Vec3 x = crossing(eq, ws).x;
      r << wall.u.dot(x - eq.center), wall.v.dot(x - eq.center);
      break;
    }
    case PassageModel::thick_gap:
      if (eq.point_rows) r << wall.u.dot(p - eq.center), wall.u.dot(d);
      else r << wall.u.dot(d);
      break;
    case PassageModel::thin_gap:
      r << wall.u.dot(crossing(eq, ws).x - eq.center);
      break;
  }
}

/// Columns of one passage's block: joint j (0-based) moves p_M when j < M and d_M when j <= M-1
/// in link terms, i.e. joints J1..J_(M-1) move the point and J1..J_M the direction.
void passage_jacobian(const PassageEquations& eq, const KinematicsWorkspace& ws, int dof,
                      Eigen::Ref<Eigen::MatrixXd> J) {
  const Wall& wall = *eq.wall;
  const int M = eq.link;
  const Vec3& p = ws.points[M];
  const Vec3 d = link_direction(ws, M);
  J.setZero();
  const Crossing cross = (eq.model == PassageModel::thin_hole || eq.model == PassageModel::thin_gap)
                             ? crossing(eq, ws)
                             : Crossing{p, 0.0, 1.0};
  for (int j = 0; j < dof && j < M; ++j) {
    const Vec3& w = ws.joint_axes[j];
    const Vec3& o = ws.points[j + 1];
    const Vec3 dp = j + 1 < M ? Vec3(w.cross(p - o)) : Vec3::Zero();  // J_M itself does not move p_M
    const Vec3 dd = w.cross(d);
    switch (eq.model) {
      case PassageModel::thick_hole:
        if (eq.point_rows) J.col(j) << wall.u.dot(dp), wall.v.dot(dp), wall.u.dot(dd), wall.v.dot(dd);
        else J.col(j) << wall.u.dot(dd), wall.v.dot(dd);
        break;
      case PassageModel::thick_gap:
        if (eq.point_rows) J.col(j) << wall.u.dot(dp), wall.u.dot(dd);
        else J.col(j) << wall.u.dot(dd);
        break;
      case PassageModel::thin_hole:
      case PassageModel::thin_gap: {
        const Vec3& n = wall.normal;
        const double dlambda = (-n.dot(dp) - cross.lambda * n.dot(dd)) / cross.n_dot_d;
        const Vec3 dx = dp + dlambda * d + cross.lambda * dd;
        if (eq.model == PassageModel::thin_hole) J.col(j) << wall.u.dot(dx), wall.v.dot(dx);
        else J.col(j) << wall.u.dot(dx);
        break;
      }
    }
  }
}

/// Velocity of point p under joint j (0-based) if the joint moves link `link`, else zero.
Vec3 point_velocity(const KinematicsWorkspace& ws, int j, int link, const Vec3& p) {
  return j < link ? Vec3(ws.joint_axes[j].cross(p - ws.points[j + 1])) : Vec3::Zero();
}

/// Gradient of a solid's signed distance at p, by central differences (the distance is exact
/// and smooth off the solid's medial set, which a contact keeps away from).
Vec3 distance_gradient(const Obstacle& obstacle, const Vec3& p) {
  constexpr double h = 1e-7;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 plus = p, minus = p;
    plus[k] += h;
    minus[k] -= h;
    g[k] = (signed_distance(plus, obstacle) - signed_distance(minus, obstacle)) / (2 * h);
  }
  return g;
}


double contact_residual(const ContactEquations& c, const KinematicsWorkspace& ws) {
  const Segment link = link_segment(ws, c.link);
  // A wall's distance is a branch-and-bound search; whether the link keeps clear of the limit
  // (with 1e-9 m to spare over the searches' tolerances) is settled sooner, and then the residual
  // below is 0 exactly as the distance would make it.
  constexpr double kSpare = 1e-9;
  if (c.obstacle && std::holds_alternative<Wall>(*c.obstacle) && keeps_distance(link, *c.obstacle, c.distance + kSpare)) {
    return 0.0;
  }
  const double d = c.obstacle ? signed_distance(link, *c.obstacle).distance
                              : segment_segment_distance(link, link_segment(ws, c.other_link)).distance;
  // One-sided: a contact only pushes while the link is nearer than its limit, so a contact that is
  // kept costs no degree of freedom (an active set, as the inequality it is).
  return std::min(0.0, d - c.distance);
}

void contact_jacobian(const ContactEquations& c, const KinematicsWorkspace& ws, int dof,
                      Eigen::Ref<Eigen::MatrixXd> J) {
  const Segment link = link_segment(ws, c.link);
  if (contact_residual(c, ws) >= 0.0) {
    J.setZero();
    return;
  }
  if (c.obstacle) {
    const Vec3 p = link.a + signed_distance(link, *c.obstacle).t * (link.b - link.a);
    const Vec3 g = distance_gradient(*c.obstacle, p);
    for (int j = 0; j < dof; ++j) J(0, j) = g.dot(point_velocity(ws, j, c.link, p));
    return;
  }
  const Segment other = link_segment(ws, c.other_link);
  const SegmentPairDistance d = segment_segment_distance(link, other);
  const Vec3 p = link.a + d.s * (link.b - link.a);
  const Vec3 o = other.a + d.t * (other.b - other.a);
  const Vec3 n = d.distance > 1e-12 ? Vec3((p - o) / d.distance) : Vec3::UnitZ();
  for (int j = 0; j < dof; ++j) {
    J(0, j) = n.dot(point_velocity(ws, j, c.link, p) - point_velocity(ws, j, c.other_link, o));
  }
}

/// Whether the wrist centre lies on link L_M's axis line whatever the joints do: an R P R wrist
/// centred at J_(n-1) and only R joints (turning about the line itself) between L_M and it.
/// Then the goal fixes a point of that line, and a thick passage's point rows follow from the
/// pose and direction rows: kept, they would make the Jacobian rank-deficient everywhere.
bool on_wrist_centre_line(const Scene& scene, const ConstraintEquations& eq, int link) {
  const auto& axes = scene.robot.axes;
  const int n = scene.robot.dof();
  if (!eq.orientation || n < 3 || axes[n - 3] != JointAxis::z || axes[n - 2] == JointAxis::z || axes[n - 1] != JointAxis::z) {
    return false;
  }
  if (link + 1 > n - 1) return false;
  for (int joint = link + 1; joint <= n - 2; ++joint) {  // joints J_(M+1) .. J_(n-2), 1-based
    if (axes[joint - 1] != JointAxis::z) return false;
  }
  return true;
}

}  // namespace

int ConstraintEquations::contact_row(std::size_t k) const {
  int row = passage_row(passages.size());
  return row + static_cast<int>(k);
}

bool add_contact(ConstraintEquations& equations, const Scene& scene, std::size_t obstacle, int link, double gap) {
  for (const ContactEquations& c : equations.contacts) {
    if (c.obstacle && c.obstacle_index == obstacle && c.link == link) return false;
  }
  ContactEquations c;
  c.link = link;
  c.obstacle = &scene.obstacles[obstacle].shape;
  c.obstacle_index = obstacle;
  c.distance = scene.robot.radius + gap;
  equations.contacts.push_back(c);
  return true;
}

bool add_self_contact(ConstraintEquations& equations, const Scene& scene, int link, int other_link, double gap) {
  if (link > other_link) std::swap(link, other_link);
  for (const ContactEquations& c : equations.contacts) {
    if (!c.obstacle && c.link == link && c.other_link == other_link) return false;
  }
  ContactEquations c;
  c.link = link;
  c.other_link = other_link;
  c.distance = 2.0 * scene.robot.radius + gap;
  equations.contacts.push_back(c);
  return true;
}

int PassageEquations::rows() const {
  switch (model) {
    case PassageModel::thick_hole: return point_rows ? 4 : 2;
    case PassageModel::thin_hole: return 2;
    case PassageModel::thick_gap: return point_rows ? 2 : 1;
    case PassageModel::thin_gap: return 1;
  }
  return 0;
}

int ConstraintEquations::rows() const {
  int n = (position ? 3 : 0) + (orientation ? 3 : 0);
  for (const PassageEquations& p : passages) n += p.rows();
  return n + static_cast<int>(contacts.size());
}

int ConstraintEquations::passage_row(std::size_t k) const {
  int row = (position ? 3 : 0) + (orientation ? 3 : 0);
  for (std::size_t i = 0; i < k; ++i) row += passages[i].rows();
  return row;
}

void select_opening(PassageEquations& passage, std::size_t index, double link_radius) {
  const Wall& wall = *passage.wall;
  if (index >= wall.openings.size()) throw std::invalid_argument("select_opening: no opening " + std::to_string(index));
  const Opening& opening = wall.openings[index];
  passage.opening = index;
  const bool thick = is_thick(wall, opening, link_radius);
  if (opening.type == OpeningType::hole) {
    passage.model = thick ? PassageModel::thick_hole : PassageModel::thin_hole;
    passage.center = wall.center + opening.at.x() * wall.u + opening.at.y() * wall.v;
  } else {
    passage.model = thick ? PassageModel::thick_gap : PassageModel::thin_gap;
    passage.center = wall.center + opening.at.x() * wall.u;
  }
}

ConstraintEquations make_equations(const Scene& scene) {
  ConstraintEquations eq;
  if (scene.goal) {
    eq.position = true;
    eq.goal_position = scene.goal->position;
    if (scene.goal->rotation) {
      eq.orientation = true;
      eq.goal_rotation = *scene.goal->rotation;
    }
  }
  for (const Passage& passage : scene.passages) {
    const auto* wall = std::get_if<Wall>(&scene.obstacles[passage.obstacle].shape);
    if (wall == nullptr || wall->openings.empty()) continue;  // the loader only lets walls through
    PassageEquations p;
    p.link = passage.link;
    p.obstacle = passage.obstacle;
    p.wall = wall;
    select_opening(p, 0, scene.robot.radius);
    p.point_rows = !on_wrist_centre_line(scene, eq, passage.link);
    eq.passages.push_back(p);
  }
  return eq;
}

void evaluate_centering(const ConstraintEquations& equations, const Chain& chain, const KinematicsWorkspace& ws,
                        Eigen::Ref<Eigen::VectorXd> c, Eigen::Ref<Eigen::MatrixXd> J) {
  const int n = chain.dof();
  J.setZero();
  for (std::size_t k = 0; k < equations.passages.size(); ++k) {
    const PassageEquations& p = equations.passages[k];
    const Vec3 middle = 0.5 * (ws.points[p.link] + ws.points[p.link + 1]);
    const Vec3& normal = p.wall->normal;
    const double offset = normal.dot(middle - p.center);
    const double h = std::max(0.0, 0.5 * chain.lengths[p.link] - chain.radius);
    c[static_cast<Eigen::Index>(k)] = offset - std::clamp(offset, -h, h);
    if (std::abs(offset) <= h) continue;
    for (int j = 0; j < n; ++j) J(static_cast<Eigen::Index>(k), j) = normal.dot(point_velocity(ws, j, p.link, middle));
  }
}

Vec3 rotation_log(const Eigen::Matrix3d& R) {
  const Vec3 axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) axis
  const double s = 0.5 * axis_sin.norm();
  const double c = 0.5 * (R.trace() - 1.0);
  const double theta = std::atan2(s, c);
  if (theta < 1e-6) return 0.5 * axis_sin * (1.0 + theta * theta / 6.0);
  if (M_PI - theta > 1e-6) return axis_sin * (theta / (2.0 * s));
  // Near pi the skew part vanishes: the axis comes from the symmetric part, R + I = 2 a a^T (approximately).
  const Eigen::Matrix3d B = 0.5 * (R + Eigen::Matrix3d::Identity());
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 axis = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  if (axis.dot(axis_sin) < 0.0) axis = -axis;
  return axis.normalized() * theta;
}

void evaluate_residual(const ConstraintEquations& equations, const KinematicsWorkspace& ws,
                       Eigen::Ref<Eigen::VectorXd> r) {
  int row = 0;
  if (equations.position) {
    r.segment<3>(row) = ws.tool.translation() - equations.goal_position;
    row += 3;
  }
  if (equations.orientation) {
    r.segment<3>(row) = rotation_log(ws.tool.linear() * equations.goal_rotation.transpose());
    row += 3;
  }
  for (const PassageEquations& p : equations.passages) {
    passage_residual(p, ws, r.segment(row, p.rows()));
    row += p.rows();
  }
  for (const ContactEquations& c : equations.contacts) r[row++] = contact_residual(c, ws);
}

void evaluate_jacobian(const ConstraintEquations& equations, const Chain& chain, const KinematicsWorkspace& ws,
                       Eigen::Ref<Eigen::MatrixXd> J) {
  const int n = chain.dof();
  if (J.rows() != equations.rows() || J.cols() != n) throw std::invalid_argument("evaluate_jacobian: wrong size");
  int row = 0;
  const Vec3& tip = ws.tool.translation();
  if (equations.position) {
    for (int j = 0; j < n; ++j) J.block<3, 1>(row, j) = ws.joint_axes[j].cross(tip - ws.points[j + 1]);
    row += 3;
  }
  if (equations.orientation) {
    // d log(R R_g^T) = omega to first order; exact at the solution, which keeps Newton quadratic.
    for (int j = 0; j < n; ++j) J.block<3, 1>(row, j) = ws.joint_axes[j];
    row += 3;
  }
  for (const PassageEquations& p : equations.passages) {
    passage_jacobian(p, ws, n, J.block(row, 0, p.rows(), n));
    row += p.rows();
  }
  for (const ContactEquations& c : equations.contacts) contact_jacobian(c, ws, n, J.block(row++, 0, 1, n));
}

}  // namespace rrsim
