// Connected components of a triangle mesh: coincident vertices welded, then union-find over
// the triangles' vertices.

#include "mesh_model_parts.hpp"

#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace rrsim::mesh_model {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    // Unsigned arithmetic: far cells (huge coordinates) wrap instead of overflowing.
    const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
    return static_cast<std::size_t>(u(c[0]) * 73856093u ^ u(c[1]) * 19349663u ^ u(c[2]) * 83492791u);
  }
};

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void join(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

}  // namespace

std::vector<TriangleMesh> connected_components(const TriangleMesh& mesh, double weld) {
  // Weld: vertices that round to the same cell of size `weld` become one.
  const std::size_t n = mesh.vertices.size();
  std::vector<int> welded(n);
  std::unordered_map<std::array<std::int64_t, 3>, int, CellHash> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.vertices[i];
    const std::array<std::int64_t, 3> cell{std::llround(p.x() / weld), std::llround(p.y() / weld),
                                           std::llround(p.z() / weld)};
    welded[i] = cells.try_emplace(cell, static_cast<int>(i)).first->second;
  }
  UnionFind sets(n);
  for (const auto& t : mesh.triangles) {
    sets.join(welded[t[0]], welded[t[1]]);
    sets.join(welded[t[0]], welded[t[2]]);
  }
  std::unordered_map<int, std::size_t> component_of_root;
  std::vector<TriangleMesh> components;
  std::vector<int> local_index(n, -1);  // a welded vertex belongs to one component only
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> w{welded[t[0]], welded[t[1]], welded[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;  // collapsed by the weld
    const int root = sets.find(w[0]);
    auto [it, added] = component_of_root.try_emplace(root, components.size());
    if (added) components.emplace_back();
    TriangleMesh& c = components[it->second];
    std::array<int, 3> local{};
    for (int k = 0; k < 3; ++k) {
      int& index = local_index[w[k]];
      if (index < 0) {
        index = static_cast<int>(c.vertices.size());
        c.vertices.push_back(mesh.vertices[w[k]]);
      }
      local[k] = index;
    }
    c.triangles.push_back(local);
  }
  return components;
}

}  // namespace rrsim::mesh_model
