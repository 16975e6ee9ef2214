#include "rrsim/kinematics/backbone.hpp"

#include "rrsim/kinematics/analytic/joint_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rrsim {
namespace {

constexpr int kSamplesPerPiece = 16;

/// Bernstein weights and the bulge profile sin(pi s) at the piece's sample parameters.
struct SampleTable {
  std::array<std::array<double, 5>, kSamplesPerPiece + 1> w{};
  SampleTable() {
    for (int k = 0; k <= kSamplesPerPiece; ++k) {
      const double t = static_cast<double>(k) / kSamplesPerPiece, r = 1.0 - t;
      w[k] = {r * r * r, 3 * r * r * t, 3 * r * t * t, t * t * t, std::sin(M_PI * t)};
    }
  }
};
const SampleTable& samples() {
  static const SampleTable table;
  return table;
}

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
  std::array<Vec3, kSamplesPerPiece + 1> bezier;  // the samples without the bulge
  std::array<Vec3, kSamplesPerPiece + 1> step;    // bezier[k] - bezier[k - 1]

  /// Fills bezier and step from the control points (before length()).
  void prepare() {
    for (int k = 0; k <= kSamplesPerPiece; ++k) {
      const auto& w = samples().w[k];
      bezier[k] = w[0] * p0 + w[1] * p1 + w[2] * p2 + w[3] * p3;
      if (k > 0) step[k] = bezier[k] - bezier[k - 1];
    }
  }
  Vec3 sample(int k) const { return bezier[k] + bulge * samples().w[k][4] * side; }
  /// Length of the sampled polyline; with the bulge-free steps precomputed, one bulge costs a
  /// multiply-add and a norm per sample (the search below calls this up to 25 times per piece).
  double length() const {
    const auto& w = samples().w;
    double total = 0.0;
    for (int k = 1; k <= kSamplesPerPiece; ++k) total += (step[k] + (bulge * (w[k][4] - w[k - 1][4])) * side).norm();
    return total;
  }
};

Piece make_piece(const BackboneKey& a, const BackboneKey& b, double wanted_length, int bulge_turn) {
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
  piece.side = Eigen::AngleAxisd(M_PI / 2 * bulge_turn, along) * piece.side;
  piece.prepare();
  double lo = 0.0, f_lo = piece.length() - wanted_length;
  if (f_lo >= 0.0) return piece;
  // The length grows monotonically with the bulge: bracket, then regula falsi (Illinois).
  double hi = std::max(wanted_length, 1e-3), f_hi = 0.0;
  piece.bulge = hi;
  f_hi = piece.length() - wanted_length;
  for (int doubling = 0; doubling < 20 && f_hi * f_lo > 0; ++doubling) {
    hi *= 2;
    piece.bulge = hi;
    f_hi = piece.length() - wanted_length;
  }
  // An initial value needs the length to a per cent, not more.
  for (int iteration = 0; iteration < 5 && hi - lo > 1e-6; ++iteration) {
    piece.bulge = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    const double f = piece.length() - wanted_length;
    if (std::abs(f) < 1e-2 * wanted_length) break;
    if ((f < 0) == (f_lo < 0)) {
      lo = piece.bulge;
      f_lo = f;
      f_hi *= 0.5;
    } else {
      hi = piece.bulge;
      f_hi = f;
      f_lo *= 0.5;
    }
  }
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

/// R Rot(axis, angle) for a joint about a local coordinate axis: only the two other columns turn.
Eigen::Matrix3d turned(const Eigen::Matrix3d& R, JointAxis axis, double angle) {
  const int k = axis == JointAxis::x ? 0 : axis == JointAxis::y ? 1 : 2;
  const int a = (k + 1) % 3, b = (k + 2) % 3;  // (k, a, b) cyclic: e_a -> c e_a + s e_b, e_b -> c e_b - s e_a
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d out = R;
  out.col(a) = R.col(a) * c + R.col(b) * s;
  out.col(b) = R.col(b) * c - R.col(a) * s;
  return out;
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

BackboneCurve make_backbone(const Chain& chain, const std::vector<BackboneKey>& keys, int bulge_turn) {
  BackboneCurve curve;
  curve.points.reserve(1 + kSamplesPerPiece * keys.size());
  curve.arc.reserve(1 + kSamplesPerPiece * keys.size());
  curve.points.push_back(keys.front().position);
  curve.arc.push_back(0.0);
  curve.planned_arc.assign(keys.back().point_index + 1, 0.0);
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const BackboneKey& a = keys[k - 1];
    const BackboneKey& b = keys[k];
    double links = 0.0;
    for (int i = a.point_index; i < b.point_index; ++i) links += chain.lengths[i];
    const double piece_start = curve.arc.back();
    // A one-link piece (a passage) is the straight link itself; longer ones hold chords, slightly shorter than arcs.
    const Piece piece = make_piece(a, b, b.point_index - a.point_index == 1 ? 0.0 : links * 1.02, bulge_turn);
    for (int s = 1; s <= kSamplesPerPiece; ++s) {
      const Vec3 p = piece.sample(s);
      curve.arc.push_back(curve.arc.back() + (p - curve.points.back()).norm());
      curve.points.push_back(p);
    }
    double along = 0.0;
    for (int i = a.point_index; i < b.point_index; ++i) {
      along += chain.lengths[i];
      curve.planned_arc[i + 1] = piece_start + (curve.arc.back() - piece_start) * (links > 0 ? along / links : 1.0);
    }
  }
  return curve;
}

double lay_along_backbone(const Chain& chain, const BackboneCurve& curve, int last_joint, Eigen::Ref<Eigen::VectorXd> q,
                          KinematicsWorkspace& ws) {
  const int n = chain.dof();
  last_joint = std::min(last_joint, n - 1);
  // Frames are carried along joint by joint (one FK at the end, not one per joint), from the
  // base's, which no joint moves.
  Eigen::Matrix3d R = chain.base.linear();  // R_WL(i), before joint i turns
  Vec3 joint = chain.base.translation() + R.col(2) * chain.lengths[0];
  double arc = 0.0;
  double worst = 0.0;
  for (int i = 0; i <= last_joint; ++i) {
    const Vec3 axis = R * axis_vector(chain.axes[i]);
    const Eigen::Matrix3d R_turned = turned(R, chain.axes[i], q[i]);
    const Vec3 direction = R_turned.col(2);
    const double length = chain.lengths[i + 1];
    const bool planned = i + 2 < static_cast<int>(curve.planned_arc.size());
    // With planned arc positions the joint's own planned point measures the lag; without, the
    // nearest curve point ahead (a search along the curve).
    if (i + 1 < static_cast<int>(curve.planned_arc.size())) {
      arc = curve.planned_arc[i + 1];
    } else {
      arc = project_forward(curve, joint, arc, 2.0 * length + 0.05);
    }
    worst = std::max(worst, (curve.at(arc) - joint).norm());
    const Vec3 target = planned ? curve.at(curve.planned_arc[i + 2]) : point_at_distance(curve, joint, arc, std::max(length, 1e-6));
    double delta = 0.0;
    if (std::abs(axis.dot(direction)) < 0.99) {
      delta = analytic::rotation_onto(axis, direction, target - joint);
    } else if (i + 1 < n && length > 0.0) {
      // An R joint does not turn its link: aim the next joint's plane of motion at the point after.
      const Vec3 next_joint = joint + length * direction;
      const double next_length = std::max(chain.lengths[i + 2], 1e-6);
      const Vec3 next_target =
          i + 3 < static_cast<int>(curve.planned_arc.size())
              ? curve.at(curve.planned_arc[i + 3])
              : point_at_distance(curve, next_joint, project_forward(curve, next_joint, arc, 2.0 * length + 0.05),
                                  next_length);
      const Vec3 want = next_target - next_joint;
      const Vec3 next_axis = R_turned * axis_vector(chain.axes[i + 1]);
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
    R = turned(R, chain.axes[i], q[i]);
    joint += length * R.col(2);
  }
  forward_kinematics(chain, ws, q);
  return worst;
}

}  // namespace rrsim
