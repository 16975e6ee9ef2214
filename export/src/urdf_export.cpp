#include "rrsim/export/urdf_export.hpp"

#include "rrsim/geometry/number_text.hpp"

#include <sstream>

namespace rrsim {
namespace {

std::string triple(const Eigen::Vector3d& v) {
  return shortest_number(v.x()) + " " + shortest_number(v.y()) + " " + shortest_number(v.z());
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A link of length 0 is a sphere: the capsule of a zero-length segment.
std::string link_geometry(double length, double radius) {
  if (length > 0.0) {
    return "<origin xyz=\"0 0 " + shortest_number(length / 2) + "\" rpy=\"0 0 0\"/><geometry><cylinder radius=\"" +
           shortest_number(radius) + "\" length=\"" + shortest_number(length) + "\"/></geometry>";
  }
  return "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><geometry><sphere radius=\"" + shortest_number(radius) + "\"/></geometry>";
}

void write_link(std::ostream& out, int i, double length, double radius) {
  const std::string geometry = link_geometry(length, radius);
  out << "  <link name=\"link" << i << "\">\n"
      << "    <visual>" << geometry << "<material name=\"rrsim_link\"/></visual>\n"
      << "    <collision>" << geometry << "</collision>\n"
      << "  </link>\n";
}

void write_fixed_joint(std::ostream& out, const std::string& name, const std::string& parent,
                       const std::string& child, const Eigen::Isometry3d& X_PC) {
  out << "  <joint name=\"" << name << "\" type=\"fixed\">\n"
      << "    <parent link=\"" << parent << "\"/>\n"
      << "    <child link=\"" << child << "\"/>\n"
      << "    <origin xyz=\"" << triple(X_PC.translation()) << "\" rpy=\"" << triple(rotation_to_rpy(X_PC.linear()))
      << "\"/>\n"
      << "  </joint>\n";
}

}  // namespace

std::string chain_to_urdf(const Chain& chain, const std::string& robot_name) {
  const int n = chain.dof();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- Written by rrsim: " << n << " joints, " << composition_string(chain.axes) << " -->\n"
      << "<robot name=\"" << escaped(robot_name) << "\">\n"
      << "  <material name=\"rrsim_link\"><color rgba=\"0.7 0.7 0.75 1\"/></material>\n"
      << "  <link name=\"base\"/>\n";
  write_fixed_joint(out, "base_joint", "base", "link0", chain.base);
  write_link(out, 0, chain.lengths[0], chain.radius);
  for (int i = 1; i <= n; ++i) {
    const JointLimit& limit = chain.limits[i - 1];
    out << "  <joint name=\"joint" << i << "\" type=\"revolute\">\n"
        << "    <parent link=\"link" << i - 1 << "\"/>\n"
        << "    <child link=\"link" << i << "\"/>\n"
        << "    <origin xyz=\"0 0 " << shortest_number(chain.lengths[i - 1]) << "\" rpy=\"0 0 0\"/>\n"
        << "    <axis xyz=\"" << triple(axis_vector(chain.axes[i - 1])) << "\"/>\n"
        // URDF requires effort and velocity; rrsim has no dynamics, so these are placeholders.
        << "    <limit lower=\"" << shortest_number(limit.lower) << "\" upper=\"" << shortest_number(limit.upper)
        << "\" effort=\"100\" velocity=\"1\"/>\n"
        << "  </joint>\n";
    write_link(out, i, chain.lengths[i], chain.radius);
  }
  write_fixed_joint(out, "tool_joint", "link" + std::to_string(n), "tool",
                    Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, chain.lengths[n])));
  out << "  <link name=\"tool\"/>\n"
      << "</robot>\n";
  return out.str();
}

}  // namespace rrsim
