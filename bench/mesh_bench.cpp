// The mesh-modeling benchmark of issue 6 (plain main, prints a table): the desk of the paper's
// Fig. 2 modeled object by object (median of repetitions, target under 100 ms), and meshes of
// at least 200,000 triangles made here by tessellating the desk and a plate with holes finely
// (target under 1 s each). Each time is the whole of model_mesh: components, fitting, openings,
// splitting, coverage and the Hausdorff gap. Pass/miss is judged on the wall time (median);
// the processor time beside it shows how much of it the other jobs of a loaded machine took.

#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/import/mesh_import.hpp"

#include "bench_stats.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using rrsim::MeshObject;
using rrsim::TriangleMesh;
using rrsim::Vec3;

/// Each triangle cut into k x k triangles; points on an edge computed from the edge's lower
/// vertex index, so that neighbouring triangles share them exactly (the mesh stays closed).
TriangleMesh tessellate(const TriangleMesh& mesh, int k) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  std::map<std::pair<int, int>, std::vector<int>> edge_points;  // (lo, hi) -> k+1 indices from lo
  auto edge = [&](int a, int b) {
    const int lo = std::min(a, b);
    const int hi = std::max(a, b);
    auto [it, fresh] = edge_points.try_emplace({lo, hi});
    if (fresh) {
      it->second.push_back(lo);
      for (int i = 1; i < k; ++i) {
        it->second.push_back(static_cast<int>(out.vertices.size()));
        out.vertices.push_back(mesh.vertices[lo] + (mesh.vertices[hi] - mesh.vertices[lo]) * (static_cast<double>(i) / k));
      }
      it->second.push_back(hi);
    }
    std::vector<int> points = it->second;
    if (a != lo) std::reverse(points.begin(), points.end());
    return points;  // from a to b
  };
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    const std::vector<int> ab = edge(t[0], t[1]);
    const std::vector<int> ac = edge(t[0], t[2]);
    const std::vector<int> bc = edge(t[1], t[2]);
    // grid(i, j): the point a + i/k (b - a) + j/k (c - a), i + j <= k.
    std::vector<std::vector<int>> grid(k + 1);
    for (int i = 0; i <= k; ++i) {
      grid[i].resize(k + 1 - i);
      for (int j = 0; i + j <= k; ++j) {
        if (j == 0) {
          grid[i][j] = ab[i];
        } else if (i == 0) {
          grid[i][j] = ac[j];
        } else if (i + j == k) {
          grid[i][j] = bc[j];
        } else {
          grid[i][j] = static_cast<int>(out.vertices.size());
          out.vertices.push_back(a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k));
        }
      }
    }
    for (int i = 0; i < k; ++i) {
      for (int j = 0; i + j < k; ++j) {
        out.triangles.push_back({grid[i][j], grid[i + 1][j], grid[i][j + 1]});
        if (i + j + 1 < k) out.triangles.push_back({grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
      }
    }
  }
  return out;
}

/// All objects of a file as one mesh.
TriangleMesh merged(const std::vector<MeshObject>& objects) {
  TriangleMesh out;
  for (const MeshObject& o : objects) {
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), o.mesh.vertices.begin(), o.mesh.vertices.end());
    for (const auto& t : o.mesh.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

/// The smallest k whose k x k tessellation reaches `triangles`.
int divisions_for(const TriangleMesh& mesh, std::size_t triangles) {
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(triangles) / static_cast<double>(mesh.triangles.size()))));
}

struct Row {
  std::string what;
  std::size_t triangles = 0;
  std::size_t primitives = 0;
  double coverage = 1.0;
  double gap = 0.0;
  double median_ms = 0.0;
  double median_cpu_ms = 0.0;  // processor time of this process: what the load of other jobs leaves out
  double target_ms = 0.0;
};

Row run(const std::string& what, const std::vector<TriangleMesh>& objects, int repetitions, double target_ms) {
  Row row{what};
  std::vector<double> times;
  std::vector<double> cpu;
  for (int r = 0; r < repetitions; ++r) {
    const std::clock_t cpu_start = std::clock();
    row.primitives = 0;
    row.coverage = 1.0;
    row.gap = 0.0;
    const double us = rrsim::bench::time_us([&] {
      for (const TriangleMesh& mesh : objects) {
        const rrsim::MeshModel model = rrsim::model_mesh(mesh);
        row.primitives += model.primitives.size();
        row.coverage = std::min(row.coverage, model.coverage);
        row.gap = std::max(row.gap, model.hausdorff_gap);
      }
    });
    times.push_back(us / 1000.0);
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  }
  for (const TriangleMesh& mesh : objects) row.triangles += mesh.triangles.size();
  row.median_ms = rrsim::bench::median(times);
  row.median_cpu_ms = rrsim::bench::median(cpu);
  row.target_ms = target_ms;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rrsim_bench_mesh: automatic modeling of meshes by walls, pillars and balls"};
  std::string desk_file = RRSIM_SOURCE_DIR "/../shared/meshes/desk.obj";
  std::string plate_file = RRSIM_SOURCE_DIR "/tests/geometry/data/meshes/plate_holes.stl";
  int repetitions = 21;
  int large_repetitions = 5;
  std::size_t large = 200'000;
  app.add_option("--desk", desk_file, "the desk mesh (millimetres)");
  app.add_option("--plate", plate_file, "a plate with holes (millimetres), tessellated for the large case");
  app.add_option("--repetitions", repetitions, "runs of the desk (median)")->check(CLI::PositiveNumber);
  app.add_option("--large-repetitions", large_repetitions, "runs of each large mesh (median)")->check(CLI::PositiveNumber);
  app.add_option("--triangles", large, "least triangle count of the large meshes")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  rrsim::MeshImportOptions mm;
  mm.scale = 0.001;
  const auto desk = rrsim::import_mesh(desk_file, mm).objects;
  std::vector<TriangleMesh> desk_objects;
  for (const MeshObject& o : desk) desk_objects.push_back(o.mesh);
  const TriangleMesh desk_whole = merged(desk);
  const TriangleMesh plate = merged(rrsim::import_mesh(plate_file, mm).objects);

  std::vector<Row> rows;
  rows.push_back(run("desk (4 objects)", desk_objects, repetitions, 100.0));
  rows.push_back(run("desk tessellated, one object", {tessellate(desk_whole, divisions_for(desk_whole, large))},
                     large_repetitions, 1000.0));
  rows.push_back(run("plate with 3 holes tessellated", {tessellate(plate, divisions_for(plate, large))},
                     large_repetitions, 1000.0));

  std::printf("%-32s %9s %10s %9s %8s %10s %8s %7s %5s\n", "mesh", "triangles", "primitives", "coverage", "gap mm",
              "median ms", "cpu ms", "target", "");
  bool all = true;
  for (const Row& r : rows) {
    const bool pass = r.median_ms < r.target_ms;
    all = all && pass;
    std::printf("%-32s %9zu %10zu %9.6f %8.3f %10.1f %8.1f %7.0f %5s\n", r.what.c_str(), r.triangles, r.primitives,
                r.coverage, r.gap * 1000.0, r.median_ms, r.median_cpu_ms, r.target_ms, pass ? "pass" : "MISS");
  }
  return all ? 0 : 1;
}
