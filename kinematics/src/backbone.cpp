#include "rrsim/kinematics/backbone.hpp"

#include "rrsim/kinematics/analytic/joint_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrsim {
namespace {

constexpr int kSamplesPerPiece = 96;

Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  const double n = v.norm();
  return n > 1e-12 ? Vec3(v / n) : fallback;
}

/// Any unit vector perpendicular to a unit vector.
Vec3 perpendicular(const Vec3& a) {
  const Vec3 helper = std::abs(a.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  return a.cross(helper).cross(a).normalized();
}

struct Piece {
  Vec3 p0, p1, p2, p3;  // Bezier control points
  Vec3 side;            // bulge direction
  double bulge = 0.0;

  Vec3 at(double s) const {
    const double r = 1.0 - s;
    return r * r * r * p0 + 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s * p3 +
           bulge * std::sin(M_PI * s) * side;
  }
  double length() const {
    double total = 0.0;
    Vec3 last = p0;
    for (int k = 1; k <= kSamplesPerPiece; ++k) {
      const Vec3 p = at(static_cast<double>(k) / kSamplesPerPiece);
      total += (p - last).norm();
      last = p;
    }
    return total;
  }
};

Piece make_piece(const BackboneKey& a, const BackboneKey& b, double wanted_length) {
  Piece piece;
  const Vec3 chord = b.position - a.position;
  const double distance = chord.norm();
  const Vec3 along = unit_or(chord, Vec3::UnitZ());
  const Vec3 ta = a.tangent.squaredNorm() > 0 ? Vec3(a.tangent) : along;
  const Vec3 tb = b.tangent.squaredNorm() > 0 ? Vec3(b.tangent) : along;
  const double handle = 0.35 * distance;
  piece.p0 = a.position;
  piece.p1 = a.position + handle * ta;
  piece.p2 = b.position - handle * tb;
  piece.p3 = b.position;
  // Bulge towards where the tangents point away from the chord: the natural way the chain bends.
  const Vec3 lateral = (ta - tb) - (ta - tb).dot(along) * along;
  piece.side = lateral.norm() > 1e-6 ? Vec3(lateral.normalized()) : perpendicular(along);
  if (piece.length() >= wanted_length) return piece;
  double lo = 0.0, hi = std::max(wanted_length, 1e-3);
  for (int iteration = 0; iteration < 40; ++iteration) {
    piece.bulge = 0.5 * (lo + hi);
    (piece.length() < wanted_length ? lo : hi) = piece.bulge;
  }
  piece.bulge = 0.5 * (lo + hi);
  return piece;
}

/// Index of the first curve point at or beyond arc length s.
std::size_t index_at(const BackboneCurve& curve, double s) {
  return static_cast<std::size_t>(std::lower_bound(curve.arc.begin(), curve.arc.end(), s) - curve.arc.begin());
}

/// Arc length of the curve point nearest to p, searched forward from arc length `from`.
double project_forward(const BackboneCurve& curve, const Vec3& p, double from, double window) {
  double best_s = from, best = std::numeric_limits<double>::infinity();
  for (std::size_t k = index_at(curve, from); k < curve.points.size() && curve.arc[k] <= from + window; ++k) {
    const double d = (curve.points[k] - p).squaredNorm();
    if (d < best) {
      best = d;
      best_s = curve.arc[k];
    }
  }
  return best_s;
}

/// The first curve point beyond arc length `from` at distance `reach` from p (or the end).
Vec3 point_at_distance(const BackboneCurve& curve, const Vec3& p, double from, double reach) {
  for (std::size_t k = index_at(curve, from); k < curve.points.size(); ++k) {
    if ((curve.points[k] - p).norm() >= reach) {
      if (k == 0) return curve.points[0];
      // Refine between the two samples that bracket the sphere of radius `reach`.
      Vec3 lo = curve.points[k - 1], hi = curve.points[k];
      for (int i = 0; i < 30; ++i) {
        const Vec3 mid = 0.5 * (lo + hi);
        ((mid - p).norm() < reach ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  // The curve ends within reach: aim past its end along its last direction.
  const std::size_t m = curve.points.size();
  const Vec3 tail = m >= 2 ? unit_or(curve.points[m - 1] - curve.points[m - 2], Vec3::UnitZ()) : Vec3::UnitZ();
  return curve.points.back() + tail * reach;
}

}  // namespace

Vec3 BackboneCurve::at(double s) const {
  const std::size_t k = std::min(index_at(*this, s), points.size() - 1);
  if (k == 0) return points[0];
  const double span = arc[k] - arc[k - 1];
  const double t = span > 0 ? std::clamp((s - arc[k - 1]) / span, 0.0, 1.0) : 1.0;
  return points[k - 1] + t * (points[k] - points[k - 1]);
}

std::vector<BackboneKey> backbone_keys(const Chain& chain, const ConstraintEquations& equations,
                                       const KinematicsWorkspace& ws, int end_point_index, const Vec3& end_target) {
  std::vector<BackboneKey> keys;
  keys.push_back({1, ws.points[1], ws.rotations[0].col(2)});
  std::vector<const PassageEquations*> passages;
  for (const PassageEquations& p : equations.passages) {
    if (p.link >= 1 && p.link + 1 < end_point_index) passages.push_back(&p);
  }
  std::sort(passages.begin(), passages.end(), [](auto* a, auto* b) { return a->link < b->link; });
  for (const PassageEquations* p : passages) {
    if (p->link <= keys.back().point_index) continue;  // two passages cannot share links
    const Vec3& previous = keys.back().position;
    Vec3 n = p->wall->normal;
    if (n.dot(p->center - previous) < 0.0) n = -n;  // travel from the side the chain comes from
    const double half = 0.5 * chain.lengths[p->link];
    keys.push_back({p->link, p->center - half * n, n});
    keys.push_back({p->link + 1, p->center + half * n, n});
  }
  keys.push_back({end_point_index, end_target, Vec3::Zero()});
  return keys;
}

BackboneCurve make_backbone(const Chain& chain, const std::vector<BackboneKey>& keys) {
  BackboneCurve curve;
  curve.points.push_back(keys.front().position);
  curve.arc.push_back(0.0);
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const BackboneKey& a = keys[k - 1];
    const BackboneKey& b = keys[k];
    double links = 0.0;
    for (int i = a.point_index; i < b.point_index; ++i) links += chain.lengths[i];
    // A one-link piece (a passage) is the straight link itself; longer ones hold chords, slightly shorter than arcs.
    const Piece piece = make_piece(a, b, b.point_index - a.point_index == 1 ? 0.0 : links * 1.02);
    for (int s = 1; s <= kSamplesPerPiece; ++s) {
      const Vec3 p = piece.at(static_cast<double>(s) / kSamplesPerPiece);
      curve.arc.push_back(curve.arc.back() + (p - curve.points.back()).norm());
      curve.points.push_back(p);
    }
  }
  return curve;
}

double lay_along_backbone(const Chain& chain, const BackboneCurve& curve, int last_joint, Eigen::Ref<Eigen::VectorXd> q,
                          KinematicsWorkspace& ws) {
  const int n = chain.dof();
  last_joint = std::min(last_joint, n - 1);
  double arc = 0.0;
  double worst = 0.0;
  for (int i = 0; i <= last_joint; ++i) {
    forward_kinematics(chain, ws, q);
    const Vec3& joint = ws.points[i + 1];
    const Vec3 axis = ws.joint_axes[i];
    const Vec3 direction = ws.rotations[i + 1].col(2);
    const double length = chain.lengths[i + 1];
    arc = project_forward(curve, joint, arc, 2.0 * length + 0.05);
    worst = std::max(worst, (curve.at(arc) - joint).norm());
    const Vec3 target = point_at_distance(curve, joint, arc, std::max(length, 1e-6));
    double delta = 0.0;
    if (std::abs(axis.dot(direction)) < 0.99) {
      delta = analytic::rotation_onto(axis, direction, target - joint);
    } else if (i + 1 < n && length > 0.0) {
      // An R joint does not turn its link: aim the next joint's plane of motion at the point after.
      const Vec3 next_joint = joint + length * direction;
      const Vec3 next_target = point_at_distance(curve, next_joint, project_forward(curve, next_joint, arc, 2.0 * length + 0.05),
                                                 std::max(chain.lengths[std::min(i + 2, n)], 1e-6));
      const Vec3 want = next_target - next_joint;
      const Vec3 next_axis = ws.joint_axes[i + 1];
      // Choose delta with Rot(axis, delta) next_axis perpendicular to `want`: a cos + b sin = 0.
      const Vec3 e = next_axis - axis * axis.dot(next_axis);
      const double a = e.dot(want), b = axis.cross(e).dot(want);
      if (std::hypot(a, b) > 1e-12) {
        const double base = std::atan2(-a, b);
        const double other = base > 0 ? base - M_PI : base + M_PI;
        delta = std::abs(base) <= std::abs(other) ? base : other;
      }
    }
    q[i] = std::clamp(q[i] + delta, chain.limits[i].lower, chain.limits[i].upper);
  }
  forward_kinematics(chain, ws, q);
  return worst;
}

}  // namespace rrsim
