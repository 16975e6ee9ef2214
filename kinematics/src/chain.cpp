#include "rrsim/kinematics/chain.hpp"

#include "rrsim/geometry/number_text.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rrsim {
namespace {

constexpr int kMinJoints = 3;
constexpr int kMaxJoints = 64;

std::string format_angle(double radians) {
  return format_number(radians) + " rad (" + format_number(radians * 180.0 / M_PI) + " deg)";
}

// Non-printable bytes are shown escaped so that the message stays on one line.
std::string quote_character(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x20 && byte < 0x7f) return std::string("\"") + c + "\"";
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("\"\\x") + kHex[byte >> 4] + kHex[byte & 0xf] + "\"";
}

void check_limit(const JointLimit& limit, const std::string& field) {
  if (!std::isfinite(limit.lower) || !std::isfinite(limit.upper)) {
    throw std::invalid_argument(field + ": limits must be finite, got [" + format_number(limit.lower) + ", " +
                                format_number(limit.upper) + "] rad");
  }
  if (!(limit.lower < limit.upper)) {
    throw std::invalid_argument(field + ": lower " + format_angle(limit.lower) + " >= upper " +
                                format_angle(limit.upper));
  }
}

void check_base(const Eigen::Isometry3d& base) {
  if (!base.matrix().allFinite()) throw std::invalid_argument("base: pose is not finite");
  const Eigen::Matrix3d R = base.linear();
  // Round-off of a rotation built from rpy is ~1e-16; anything this far off is not a rotation.
  constexpr double kTolerance = 1e-6;
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > kTolerance || R.determinant() < 0.0) {
    throw std::invalid_argument("base: rotation is not a proper rotation (|R^T R - I| = " +
                                format_number(orthogonality) + ", det = " + format_number(R.determinant()) + ")");
  }
}

}  // namespace

double Chain::reach() const { return std::accumulate(lengths.begin(), lengths.end(), 0.0); }

double Chain::arc_to(int link, double fraction) const {
  double arc = 0.0;
  for (int i = 1; i < link; ++i) arc += lengths[static_cast<std::size_t>(i)];
  return arc + fraction * lengths[static_cast<std::size_t>(link)];
}

std::vector<JointAxis> parse_composition(std::string_view text) {
  std::vector<JointAxis> axes;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ') continue;
    if (c == 'R') {
      axes.push_back(JointAxis::z);
    } else if (c == 'P') {
      if (i + 1 < text.size() && text[i + 1] == '\'') {
        axes.push_back(JointAxis::y);
        ++i;
      } else {
        axes.push_back(JointAxis::x);
      }
    } else {
      throw std::invalid_argument("unexpected " + quote_character(c) + " at position " + std::to_string(i + 1) +
                                  "; expected R, P or P'");
    }
  }
  if (axes.empty()) throw std::invalid_argument("empty composition; expected R, P or P'");
  return axes;
}

std::string composition_string(const std::vector<JointAxis>& axes) {
  std::string text;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (i > 0) text += ' ';
    text += joint_token(axes[i]);
  }
  return text;
}

const char* joint_token(JointAxis axis) {
  switch (axis) {
    case JointAxis::x:
      return "P";
    case JointAxis::y:
      return "P'";
    case JointAxis::z:
      return "R";
  }
  return "?";
}

Eigen::Vector3d axis_vector(JointAxis axis) {
  switch (axis) {
    case JointAxis::x:
      return Eigen::Vector3d::UnitX();
    case JointAxis::y:
      return Eigen::Vector3d::UnitY();
    case JointAxis::z:
      return Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::Zero();
}

Chain make_chain(std::vector<JointAxis> axes, std::vector<double> lengths, double radius,
                 std::vector<JointLimit> limits, const Eigen::Isometry3d& base) {
  const int n = static_cast<int>(axes.size());
  if (n < kMinJoints || n > kMaxJoints) {
    throw std::invalid_argument("joints: need " + std::to_string(kMinJoints) + " to " + std::to_string(kMaxJoints) +
                                " joints, got " + std::to_string(n));
  }
  if (static_cast<int>(lengths.size()) != n + 1) {
    throw std::invalid_argument("links: need " + std::to_string(n + 1) + " lengths (L0..L" + std::to_string(n) +
                                "), got " + std::to_string(lengths.size()));
  }
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (!std::isfinite(lengths[i]) || lengths[i] < 0.0) {
      throw std::invalid_argument("links[" + std::to_string(i) + "]: length of L" + std::to_string(i) +
                                  " must be finite and >= 0 m, got " + format_number(lengths[i]));
    }
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw std::invalid_argument("radius: must be finite and > 0 m, got " + format_number(radius));
  }
  if (limits.size() == 1) {
    check_limit(limits.front(), "limits");
    limits.assign(n, limits.front());
  } else if (static_cast<int>(limits.size()) == n) {
    for (int i = 0; i < n; ++i) {
      check_limit(limits[i], "limits[" + std::to_string(i) + "] (J" + std::to_string(i + 1) + ")");
    }
  } else {
    throw std::invalid_argument("limits: need one pair for all joints or " + std::to_string(n) + " pairs, got " +
                                std::to_string(limits.size()));
  }
  check_base(base);

  Chain chain;
  chain.axes = std::move(axes);
  chain.lengths = std::move(lengths);
  chain.radius = radius;
  chain.limits = std::move(limits);
  chain.base = base;
  return chain;
}

Eigen::Matrix3d rpy_to_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rotation_to_rpy(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r). Yaw comes from the first column, (cos p cos y, cos p sin y, -sin p).
  // Pitch and roll then come from M = Rz(y)^T R = Ry(p) Rx(r), whose entries stay well
  // conditioned, so Rz(y) Ry(p) Rx(r) reproduces R to round-off even when cos p ~ 0 makes y
  // itself ill-determined. At the lock (first column within round-off of +-z) yaw is set to 0,
  // which costs at most that round-off.
  constexpr double kLock = 4 * std::numeric_limits<double>::epsilon();
  const double yaw = std::hypot(R(0, 0), R(1, 0)) <= kLock ? 0.0 : std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d M = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const double pitch = std::atan2(-M(2, 0), M(0, 0));
  const double roll = std::atan2(-M(1, 2), M(1, 1));
  return {roll, pitch, yaw};
}

}  // namespace rrsim
