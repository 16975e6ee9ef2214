#pragma once
// Test helper: minimal readers of ASCII STL (vertices welded by exact coordinates) and of
// OBJ (v, f and o lines) into TriangleMesh, so that the geometry tests need no import layer.

#include "rrsim/geometry/triangle_mesh.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace rrsim::test {

/// The folder of the geometry tests' meshes.
inline const std::string kMeshFolder = std::string(RRSIM_SOURCE_DIR) + "/tests/geometry/data/meshes/";

inline TriangleMesh read_ascii_stl(const std::string& file, double scale) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  TriangleMesh mesh;
  std::map<std::tuple<double, double, double>, int> index;
  std::vector<int> face;
  std::string word;
  while (in >> word) {
    if (word != "vertex") continue;
    double x = 0, y = 0, z = 0;
    in >> x >> y >> z;
    auto [it, fresh] = index.try_emplace({x, y, z}, static_cast<int>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(scale * Vec3(x, y, z));
    face.push_back(it->second);
    if (face.size() == 3) {
      mesh.triangles.push_back({face[0], face[1], face[2]});
      face.clear();
    }
  }
  return mesh;
}

inline std::vector<MeshObject> read_obj(const std::string& file, double scale) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::vector<Vec3> vertices;
  std::vector<MeshObject> objects;
  std::vector<std::map<int, int>> local;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 0;
      words >> x >> y >> z;
      vertices.push_back(scale * Vec3(x, y, z));
    } else if (tag == "o") {
      objects.emplace_back();
      words >> objects.back().name;
      local.emplace_back();
    } else if (tag == "f") {
      if (objects.empty()) {
        objects.push_back({"object", {}});
        local.emplace_back();
      }
      std::vector<int> ids;
      std::string w;
      while (words >> w) ids.push_back(std::stoi(w.substr(0, w.find('/'))) - 1);
      MeshObject& o = objects.back();
      auto id = [&](int global) {
        auto [it, fresh] = local.back().try_emplace(global, static_cast<int>(o.mesh.vertices.size()));
        if (fresh) o.mesh.vertices.push_back(vertices.at(global));
        return it->second;
      };
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) o.mesh.triangles.push_back({id(ids[0]), id(ids[k]), id(ids[k + 1])});
    }
  }
  return objects;
}

}  // namespace rrsim::test
