#pragma once
// Small mesh files written by the tests themselves: a cube (outward, counter-clockwise) in
// several formats, so that every expectation follows from the same few numbers.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rrsim::test {

struct SoupMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The box [lo, hi], its 12 triangles counter-clockwise seen from outside.
inline SoupMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SoupMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

inline SoupMesh unit_cube() { return box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()); }

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

inline std::string stl_ascii(const SoupMesh& m, const std::string& name = "cube") {
  std::ostringstream s;
  s.precision(17);
  s << "solid " << name << "\n";
  for (const auto& t : m.triangles) {
    s << "facet normal 0 0 0\nouter loop\n";
    for (int c : t) s << "vertex " << m.vertices[c].x() << " " << m.vertices[c].y() << " " << m.vertices[c].z() << "\n";
    s << "endloop\nendfacet\n";
  }
  s << "endsolid " << name << "\n";
  return s.str();
}

inline void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
inline void put_f32(std::string& out, float f) {
  std::uint32_t v;
  static_assert(sizeof v == sizeof f);
  std::memcpy(&v, &f, sizeof v);
  put_u32(out, v);
}

/// A binary STL; `declared` overrides the triangle count of the header.
inline std::string stl_binary(const SoupMesh& m, std::int64_t declared = -1) {
  std::string out(80, ' ');
  put_u32(out, static_cast<std::uint32_t>(declared >= 0 ? declared : static_cast<std::int64_t>(m.triangles.size())));
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put_f32(out, 0.0f);
    for (int c : t)
      for (int k = 0; k < 3; ++k) put_f32(out, static_cast<float>(m.vertices[c][k]));
    out += std::string(2, '\0');
  }
  return out;
}

inline std::string obj_object(const SoupMesh& m, const std::string& name, int& offset) {
  std::ostringstream s;
  s.precision(17);
  s << "o " << name << "\n";
  for (const auto& v : m.vertices) s << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : m.triangles) s << "f " << t[0] + offset << " " << t[1] + offset << " " << t[2] + offset << "\n";
  offset += static_cast<int>(m.vertices.size());
  return s.str();
}

inline std::string ply_ascii(const SoupMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

inline std::string off_text(const SoupMesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << m.vertices.size() << " " << m.triangles.size() << " 0\n";
  for (const auto& v : m.vertices) s << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : m.triangles) s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return s.str();
}

/// Collada with one geometry per entry, each instanced by a node with the given row-major matrix.
struct ColladaNode {
  std::string name;
  SoupMesh mesh;
  std::string matrix = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
};

inline std::string collada(const std::vector<ColladaNode>& nodes, const std::string& up_axis) {
  std::ostringstream s;
  s.precision(17);
  s << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>)"
    << up_axis << "</up_axis></asset>\n  <library_geometries>\n";
  for (const ColladaNode& n : nodes) {
    const std::string g = n.name + "-mesh";
    s << "    <geometry id=\"" << g << "\" name=\"" << g << "\"><mesh>\n      <source id=\"" << g
      << "-pos\"><float_array id=\"" << g << "-arr\" count=\"" << 3 * n.mesh.vertices.size() << "\">";
    for (const auto& v : n.mesh.vertices) s << v.x() << " " << v.y() << " " << v.z() << " ";
    s << "</float_array><technique_common><accessor source=\"#" << g << "-arr\" count=\"" << n.mesh.vertices.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
      << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
      << "      <vertices id=\"" << g << "-vtx\"><input semantic=\"POSITION\" source=\"#" << g << "-pos\"/></vertices>\n"
      << "      <triangles count=\"" << n.mesh.triangles.size() << "\"><input semantic=\"VERTEX\" source=\"#" << g
      << "-vtx\" offset=\"0\"/><p>";
    for (const auto& t : n.mesh.triangles) s << t[0] << " " << t[1] << " " << t[2] << " ";
    s << "</p></triangles>\n    </mesh></geometry>\n";
  }
  s << "  </library_geometries>\n  <library_visual_scenes><visual_scene id=\"scene\">\n";
  for (const ColladaNode& n : nodes)
    s << "    <node id=\"" << n.name << "\" name=\"" << n.name << "\"><matrix>" << n.matrix
      << "</matrix><instance_geometry url=\"#" << n.name << "-mesh\"/></node>\n";
  s << "  </visual_scene></library_visual_scenes>\n  <scene><instance_visual_scene url=\"#scene\"/></scene>\n"
    << "</COLLADA>\n";
  return s.str();
}

}  // namespace rrsim::test
