#include "rrsim/import/urdf_import.hpp"

#include "rrsim/geometry/number_text.hpp"
#include "rrsim/import/input_error.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace rrsim {
namespace {

// Files written by hand or by xacro carry values like 0.1 * sin(pi) ~ 1e-17 where they mean 0:
// a sideways offset or a rotation this small is taken as none.
constexpr double kTolerance = 1e-9;

// Appends rather than chaining operator+, which trips GCC 12's false -Wrestrict warning.
std::string format_triple(double a, double b, double c) {
  std::string text = "(";
  text += format_number(a);
  text += ' ';
  text += format_number(b);
  text += ' ';
  text += format_number(c);
  text += ')';
  return text;
}

std::string format_vector(const urdf::Vector3& v) { return format_triple(v.x, v.y, v.z); }

std::string format_rpy(const urdf::Rotation& r) {
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  r.getRPY(roll, pitch, yaw);
  return format_triple(roll, pitch, yaw);
}

// urdfdom reports what it refuses through console_bridge, which prints to standard error;
// the reasons belong in the one-line InputError instead. console_bridge keeps one
// process-wide handler, so this swaps it only for the duration of one parse.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::useOutputHandler(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors_.empty()) errors_ += "; ";
    errors_ += text;
  }
  const std::string& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string errors_;
};

// 1-based line of the character at `offset`, 0 for npos.
int line_at(std::string_view xml, std::size_t offset) {
  if (offset == std::string_view::npos) return 0;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// urdfdom keeps no line numbers; the start tag of the named element is found in the text.
int line_of(std::string_view xml, std::string_view element, std::string_view name) {
  const std::string open = "<" + std::string(element);
  for (std::size_t at = xml.find(open); at != std::string_view::npos; at = xml.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= xml.size() || !(std::isspace(static_cast<unsigned char>(xml[after])) || xml[after] == '>')) continue;
    const std::size_t end = xml.find('>', after);
    const std::string_view tag = xml.substr(after, end == std::string_view::npos ? end : end - after);
    for (const char quote : {'"', '\''}) {
      const std::string attribute = "name=" + std::string(1, quote) + std::string(name) + quote;
      const std::size_t hit = tag.find(attribute);
      if (hit != std::string_view::npos && hit > 0 && std::isspace(static_cast<unsigned char>(tag[hit - 1]))) {
        return line_at(xml, at);
      }
    }
  }
  return 0;
}

bool is_identity(const urdf::Rotation& r) {
  return std::abs(r.x) <= kTolerance && std::abs(r.y) <= kTolerance && std::abs(r.z) <= kTolerance;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

/// Walks the chain from the root link to its leaf and collects the model of spec section 1.
///
/// Conventions, in the URDF link frames (which for links 1..n are rrsim's link frames):
/// - fixed joints before J1 compose into the frame X_WP of J1's parent link;
/// - J1's origin (R_o, t_o) is general: L0 = max(0, t_o . R_o e_z), base = X_WP (R_o, t_o - L0 R_o e_z),
///   so the base pose keeps any offset exactly and J1 sits at the tip of L0;
/// - every later joint's origin is (0 0 l) with identity rotation, l >= 0; fixed joints after J1
///   must be such translations too, and add their l to the current link;
/// - Ln is the sum of the fixed joints after Jn, or with none, the length of Ln's collision
///   cylinder (along z, centred at (0 0 Ln/2));
/// - the radius is the largest collision cylinder or sphere radius over L0 (J1's parent) and
///   every link after it.
class ChainReader {
 public:
  ChainReader(std::string_view xml, const std::filesystem::path& file) : xml_(xml), file_(file) {}

  Chain read(const urdf::ModelInterface& model, std::optional<double> radius) {
    urdf::LinkConstSharedPtr link = model.getRoot();
    if (!link) fail_robot("no root link");
    std::set<std::string> visited;
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    double pending = 0.0;  // length of the current link collected so far
    bool fixed_after_last = false;
    for (;;) {
      // Links fixed to the world before L0 (a world link, a mount) are not part of the chain.
      if (!axes_.empty()) collect_radius(*link);
      if (link->child_joints.size() > 1) {
        std::string names;
        for (const auto& j : link->child_joints) names += (names.empty() ? "'" : ", '") + j->name + "'";
        fail("link", link->name, "branches into joints " + names + "; rrsim needs a serial chain without branches");
      }
      if (link->child_joints.empty()) break;
      const urdf::Joint& joint = *link->child_joints.front();
      // urdfdom accepts a joint whose child is an ancestor (even its own parent): a loop.
      if (!visited.insert(joint.name).second) {
        fail("joint", joint.name, "closes a kinematic loop back to link '" + joint.child_link_name +
                                      "'; rrsim needs a serial chain");
      }
      if (joint.mimic) {
        fail("joint", joint.name, "mimics joint '" + joint.mimic->joint_name + "'; rrsim's joints are independent");
      }
      const urdf::Pose& origin = joint.parent_to_joint_origin_transform;
      switch (joint.type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          if (axes_.empty()) {
            Eigen::Isometry3d X_PB = to_isometry(origin);
            const Eigen::Vector3d z = X_PB.linear().col(2);
            const double l0 = std::max(0.0, X_PB.translation().dot(z));
            X_PB.translation() -= l0 * z;
            base_ = X_WP * X_PB;
            lengths_.push_back(l0);
            collect_radius(*link);
          } else {
            lengths_.push_back(pending + along_z(joint, "sit at the tip of its parent link"));
          }
          pending = 0.0;
          fixed_after_last = false;
          axes_.push_back(axis_of(joint));
          limits_.push_back(limit_of(joint));
          break;
        case urdf::Joint::FIXED:
          if (axes_.empty()) {
            X_WP = X_WP * to_isometry(origin);
          } else {
            pending += along_z(joint, "extend its parent link");
            fixed_after_last = true;
          }
          break;
        default:
          fail("joint", joint.name,
               std::string("type ") + type_name(joint.type) + " is not supported; rrsim's joints are revolute");
      }
      link = model.getLink(joint.child_link_name);
      if (!link) fail("joint", joint.name, "child link '" + joint.child_link_name + "' does not exist");
    }
    // Every joint of the file is on the chain: a part hanging off a loop would be dropped unseen.
    for (const auto& [name, joint] : model.joints_) {
      if (visited.count(name) == 0) {
        fail("joint", name, "is not on the chain from the root link '" + model.getRoot()->name +
                                "' to its leaf '" + link->name + "' (a detached part or a kinematic loop)");
      }
    }
    if (axes_.empty()) fail_robot("has no revolute joints; rrsim needs a serial chain of 3 to 64 of them");
    lengths_.push_back(fixed_after_last ? pending : tool_length_from_cylinder(*link));
    if (!radius) {
      if (!largest_radius_) {
        fail_robot("no collision cylinder or sphere gives the link radius; give the radius explicitly");
      }
      radius = largest_radius_;
    }
    try {
      return make_chain(axes_, lengths_, *radius, limits_, base_);
    } catch (const std::invalid_argument& e) {
      throw InputError(file_, robot_line(), "robot", e.what());
    }
  }

 private:
  [[noreturn]] void fail(std::string_view element, const std::string& name, const std::string& message) const {
    throw InputError(file_, line_of(xml_, element, name), std::string(element) + " '" + name + "'", message);
  }

  [[noreturn]] void fail_robot(const std::string& message) const {
    throw InputError(file_, robot_line(), "robot", message);
  }

  int robot_line() const { return line_at(xml_, xml_.find("<robot")); }

  // The l of an origin that must be the pure translation (0 0 l), l >= 0, in the parent link frame.
  double along_z(const urdf::Joint& joint, const std::string& purpose) const {
    const urdf::Pose& origin = joint.parent_to_joint_origin_transform;
    if (!is_identity(origin.rotation)) {
      fail("joint", joint.name,
           "origin is rotated by rpy " + format_rpy(origin.rotation) +
               "; after J1 every joint origin must be a pure translation (0 0 l), only J1 and the fixed joints "
               "before it may carry the base rotation");
    }
    const urdf::Vector3& t = origin.position;
    if (std::abs(t.x) > kTolerance || std::abs(t.y) > kTolerance) {
      fail("joint", joint.name,
           "origin xyz " + format_vector(t) + " is offset sideways; it must be (0 0 l) to " + purpose +
               " on its axis (no offsets)");
    }
    if (t.z < -kTolerance) {
      fail("joint", joint.name,
           "origin xyz " + format_vector(t) + " points backwards along the parent's z; l must be >= 0");
    }
    return std::max(0.0, t.z);
  }

  JointAxis axis_of(const urdf::Joint& joint) const {
    const urdf::Vector3& a = joint.axis;
    const Eigen::Vector3d v(a.x, a.y, a.z);
    for (const JointAxis axis : {JointAxis::x, JointAxis::y, JointAxis::z}) {
      if ((v - axis_vector(axis)).cwiseAbs().maxCoeff() <= kTolerance) return axis;
    }
    fail("joint", joint.name,
         "axis " + format_vector(a) +
             " is not +x, +y or +z of the link frame (rrsim's joints: P about x, P' about y, R about z)");
  }

  JointLimit limit_of(const urdf::Joint& joint) const {
    if (joint.type == urdf::Joint::CONTINUOUS) return {-M_PI, M_PI};
    if (!joint.limits) fail("joint", joint.name, "revolute joint without <limit lower upper>");
    const double lower = joint.limits->lower;
    const double upper = joint.limits->upper;
    if (!std::isfinite(lower) || !std::isfinite(upper) || !(lower < upper)) {
      fail("joint", joint.name,
           "limit lower " + format_number(lower) + " >= upper " + format_number(upper) +
               " (radians); a revolute joint needs lower < upper");
    }
    return {lower, upper};
  }

  void collect_radius(const urdf::Link& link) {
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      double r = -1.0;
      if (collision->geometry->type == urdf::Geometry::CYLINDER) {
        r = static_cast<const urdf::Cylinder&>(*collision->geometry).radius;
      } else if (collision->geometry->type == urdf::Geometry::SPHERE) {
        r = static_cast<const urdf::Sphere&>(*collision->geometry).radius;
      }
      if (r >= 0.0 && (!largest_radius_ || r > *largest_radius_)) largest_radius_ = r;
    }
  }

  double tool_length_from_cylinder(const urdf::Link& last) const {
    const std::string what = "no fixed tool joint after J" + std::to_string(axes_.size()) + " gives the tool length L" +
                             std::to_string(axes_.size()) + ", so it must come from a collision cylinder along z ";
    for (const auto& collision : last.collision_array) {
      if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::CYLINDER) continue;
      const double length = static_cast<const urdf::Cylinder&>(*collision->geometry).length;
      const urdf::Pose& origin = collision->origin;
      if (!is_identity(origin.rotation) || std::abs(origin.position.x) > kTolerance ||
          std::abs(origin.position.y) > kTolerance || std::abs(origin.position.z - length / 2) > kTolerance) {
        fail("link", last.name,
             what + "centred at (0 0 length/2); its cylinder of length " + format_number(length) + " sits at xyz " +
                 format_vector(origin.position) + " rpy " + format_rpy(origin.rotation));
      }
      return length;
    }
    fail("link", last.name, what + "but the link has none");
  }

  std::string_view xml_;
  const std::filesystem::path& file_;
  std::vector<JointAxis> axes_;
  std::vector<double> lengths_;
  std::vector<JointLimit> limits_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  std::optional<double> largest_radius_;
};

}  // namespace

Chain load_urdf(const std::filesystem::path& file, std::optional<double> radius) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(file, 0, "", "cannot open the URDF file: " + std::generic_category().message(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file, 0, "", "cannot read the URDF file");
  return parse_urdf(text.str(), file, radius);
}

Chain parse_urdf(std::string_view xml, const std::filesystem::path& file, std::optional<double> radius) {
  urdf::ModelInterfaceSharedPtr model;
  std::string reasons;
  {
    CapturedLog log;
    try {
      // tinyxml (under urdfdom) steps over a UTF-8 character by its lead byte's length without
      // looking for the end, so a file ending in a lead byte (or one before a NUL) is read up to
      // three bytes past its terminator: those are padded with NULs, which it reads as the end.
      std::string padded(xml);
      padded.append(3, '\0');
      model = urdf::parseURDF(padded);
    } catch (const std::exception& e) {
      reasons = e.what();
    }
    if (reasons.empty()) reasons = log.errors();
  }
  if (!model) {
    throw InputError(file, 0, "", "not a valid URDF" + (reasons.empty() ? std::string() : ": " + reasons));
  }
  // A loop in the file is a cycle of shared_ptrs between urdfdom's links (child_links): cut
  // them when done, or the model is never freed.
  struct CutLinks {
    urdf::ModelInterface& model;
    ~CutLinks() {
      for (auto& [name, link] : model.links_) {
        link->child_links.clear();
        link->child_joints.clear();
        link->parent_joint.reset();
      }
    }
  } cut{*model};
  return ChainReader(xml, file).read(*model, radius);
}

}  // namespace rrsim
