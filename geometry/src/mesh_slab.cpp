// A slab-like part as a wall with the openings that go all the way through: slices of the
// closed mesh parallel to the mid-plane (loops traced through the crossed edges), inner loops as
// holes (centre from a circle fit, radius the exact distance from the hole's axis to the mesh,
// so never larger), slots open at an edge as gaps (free in every slice), verified at the end.

#include "mesh_model_parts.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <variant>

namespace rrsim::mesh_model {
namespace {

using Loop = std::vector<Vec2>;

/// Loops of the section of a closed mesh by the plane s = level (s: third local coordinate);
/// empty when an edge of the section does not close (an open or non-manifold mesh).
std::optional<std::vector<Loop>> section(const TriangleMesh& mesh, const std::vector<Vec3>& local, double level) {
  std::unordered_map<std::uint64_t, int> node_of_edge;
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 2>> links;  // two neighbours per node, -1 when missing
  auto node = [&](int i, int j) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(i, j)) << 32) | static_cast<std::uint32_t>(std::max(i, j));
    auto [it, fresh] = node_of_edge.try_emplace(key, static_cast<int>(nodes.size()));
    if (fresh) {
      const double t = (level - local[i].z()) / (local[j].z() - local[i].z());
      nodes.push_back(local[i].head<2>() + t * (local[j].head<2>() - local[i].head<2>()));
      links.push_back({-1, -1});
    }
    return it->second;
  };
  bool ok = true;
  auto link = [&](int a, int b) {
    auto& la = links[a];
    if (la[0] < 0) la[0] = b; else if (la[1] < 0) la[1] = b; else ok = false;
  };
  for (const auto& t : mesh.triangles) {
    int crossing[2];
    int count = 0;
    for (int e = 0; e < 3; ++e) {
      const int i = t[e];
      const int j = t[(e + 1) % 3];
      if ((local[i].z() > level) != (local[j].z() > level)) {
        if (count < 2) crossing[count] = node(i, j);
        ++count;
      }
    }
    if (count == 2) {
      link(crossing[0], crossing[1]);
      link(crossing[1], crossing[0]);
    }
  }
  if (!ok) return std::nullopt;
  std::vector<Loop> loops;
  std::vector<char> seen(nodes.size(), 0);
  for (std::size_t start = 0; start < nodes.size(); ++start) {
    if (seen[start]) continue;
    Loop loop;
    int previous = -1;
    int current = static_cast<int>(start);
    while (!seen[current]) {
      seen[current] = 1;
      loop.push_back(nodes[current]);
      const auto& l = links[current];
      if (l[0] < 0 || l[1] < 0) return std::nullopt;
      const int next = l[0] != previous ? l[0] : l[1];
      previous = current;
      current = next;
    }
    if (current != static_cast<int>(start) || loop.size() < 3) return std::nullopt;
    loops.push_back(std::move(loop));
  }
  return loops;
}

double signed_area(const Loop& loop) {
  double a = 0.0;
  for (std::size_t i = 0, n = loop.size(); i < n; ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool inside(const Loop& loop, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

/// Least-squares circle through the loop's points (algebraic fit): centre and mean radius.
std::pair<Vec2, double> fit_circle(const Loop& loop) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : loop) mean += p;
  mean /= static_cast<double>(loop.size());
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Vec2& p0 : loop) {
    const Vec2 p = p0 - mean;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    a += row * row.transpose();
    b += row * -(p.squaredNorm());
  }
  const Eigen::Vector3d x = a.ldlt().solve(b);
  const Vec2 c = Vec2(-0.5 * x[0], -0.5 * x[1]);
  double r = 0.0;
  for (const Vec2& p : loop) r += (p - mean - c).norm();
  return {c + mean, r / static_cast<double>(loop.size())};
}

/// A slot open at the low edge v = -h/2 (coordinates already turned so), as u-interval and depth.
struct Slot {
  double left = 0.0;
  double right = 0.0;
  double depth = 0.0;
};

using Segments = std::vector<std::array<Vec2, 2>>;

/// Slots open at v = -h/2 between material on both sides, free in every section.
std::vector<Slot> slots_at_low_edge(const Segments& segments, double w, double h, double min_size) {
  constexpr int kColumns = 512;
  if (!(w > 0.0)) return {};  // a section without width (a degenerate, flat box) has no slots
  const double step = w / kColumns;
  std::vector<double> lowest(kColumns, std::numeric_limits<double>::infinity());
  for (const auto& [p, q] : segments) {
    const double u0 = std::min(p.x(), q.x());
    const double u1 = std::max(p.x(), q.x());
    const int c0 = std::max(0, static_cast<int>(std::ceil((u0 + 0.5 * w) / step - 0.5)));
    const int c1 = std::min(kColumns - 1, static_cast<int>(std::floor((u1 + 0.5 * w) / step - 0.5)));
    for (int c = c0; c <= c1; ++c) {
      const double u = -0.5 * w + (c + 0.5) * step;
      const double t = u1 > u0 ? (u - p.x()) / (q.x() - p.x()) : 0.0;
      const double v = u1 > u0 ? p.y() + t * (q.y() - p.y()) : std::min(p.y(), q.y());
      lowest[c] = std::min(lowest[c], v);
    }
  }
  std::vector<Slot> slots;
  auto depth = [&](int c) { return std::min(lowest[c], 0.5 * h) + 0.5 * h; };
  int c = 0;
  while (c < kColumns && depth(c) > min_size) ++c;  // a notch at the wall's end is no slot
  while (c < kColumns) {
    if (depth(c) <= min_size) {
      ++c;
      continue;
    }
    const int run_first = c;
    while (c < kColumns && depth(c) > min_size) ++c;
    if (c == kColumns) break;  // open to the wall's end
    const int run_last = c - 1;
    // The columns of the run whose rectangle (width x least depth) is the largest: a wedge-shaped
    // slot gets the largest rectangle it holds.
    int first = run_first;
    int last = run_first;
    double d0 = 0.0;
    double best_area = -1.0;
    for (int i = run_first; i <= run_last; ++i) {
      double least = std::numeric_limits<double>::infinity();
      for (int j = i; j <= run_last; ++j) {
        least = std::min(least, depth(j));
        const double area = (j - i + 1) * least;
        if (area > best_area) {
          best_area = area;
          first = i;
          last = j;
          d0 = least;
        }
      }
    }
    const double ua = -0.5 * w + (first + 0.5) * step;
    const double ub = -0.5 * w + (last + 0.5) * step;
    const double band = -0.5 * h + d0;
    // Exact sides: the nearest material in the band on each side; then the exact floor between.
    double left = -0.5 * w;
    double right = 0.5 * w;
    for (const auto& [p0, q0] : segments) {
      Vec2 p = p0;
      Vec2 q = q0;
      if (p.y() > q.y()) std::swap(p, q);
      if (p.y() >= band) continue;  // the slot's own floor, at the band's top, is no side
      if (q.y() > band) q = p + (band - p.y()) / (q.y() - p.y()) * (q - p);
      const double lo = std::min(p.x(), q.x());
      const double hi = std::max(p.x(), q.x());
      if (lo <= ua) left = std::max(left, std::min(ua, hi));
      if (hi >= ub) right = std::min(right, std::max(ub, lo));
    }
    double floor = band;
    for (const auto& [p, q] : segments) {
      const double lo = std::min(p.x(), q.x());
      const double hi = std::max(p.x(), q.x());
      if (hi <= left || lo >= right) continue;
      // Lowest v of the part of the segment strictly between the sides.
      const double du = q.x() - p.x();
      double v_min = std::numeric_limits<double>::infinity();
      for (const double u_end : {std::max(lo, left), std::min(hi, right)}) {
        const double t = std::abs(du) > 0.0 ? std::clamp((u_end - p.x()) / du, 0.0, 1.0) : 0.0;
        v_min = std::min(v_min, p.y() + t * (q.y() - p.y()));
      }
      if (std::abs(du) == 0.0) v_min = std::min(p.y(), q.y());
      floor = std::min(floor, v_min);
    }
    const Slot slot{left, right, floor + 0.5 * h};
    if (slot.right - slot.left > min_size && slot.depth > min_size) slots.push_back(slot);
  }
  return slots;
}

/// One wall of the candidate in the slab's frame: a band v in [v0, v1] with its openings.
struct Band {
  double v0 = 0.0;
  double v1 = 0.0;
  std::vector<Opening> openings;  // at in band-local coordinates
  std::string role;
};

bool hole_fits(const Opening& hole, double w, double v0, double v1, const std::vector<Opening>& others) {
  const double u = hole.at.x();
  const double v = hole.at.y();
  const double r = hole.half_width;
  if (std::abs(u) + r >= 0.5 * w || v - r <= v0 || v + r >= v1) return false;
  for (const Opening& o : others) {
    if (o.type == OpeningType::gap) {
      if (std::abs(u - o.at.x()) < r + o.half_width) return false;
    } else if ((hole.at - o.at).norm() < r + o.half_width) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<Candidate> fit_slab(const TriangleMesh& mesh, const Box& box, int normal_axis,
                                  const MeshSurface& surface, const MeshModelOptions& options) {
  const int ia = (normal_axis + 1) % 3;
  const int ib = (normal_axis + 2) % 3;
  const Vec3 axis_a = box.axes.col(ia);
  const Vec3 axis_b = box.axes.col(ib);
  const Vec3 normal = box.axes.col(normal_axis);
  const double t = 2.0 * box.half[normal_axis];
  if (t <= 0.0) return std::nullopt;
  std::vector<Vec3> local(mesh.vertices.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    const Vec3 q = mesh.vertices[i] - box.center;
    local[i] = Vec3(q.dot(axis_a), q.dot(axis_b), q.dot(normal));
  }
  // Sections just off the mid-plane and near both faces (fractions chosen to miss vertices).
  std::vector<std::vector<Loop>> sections;
  for (const double f : {0.0123457, -0.4012345, 0.4087654}) {
    auto loops = section(mesh, local, f * t);
    if (!loops) return std::nullopt;
    sections.push_back(std::move(*loops));
  }
  const double wa = 2.0 * box.half[ia];
  const double wb = 2.0 * box.half[ib];
  const double min_size = std::max(4.0 * options.coverage_tolerance, 1e-3 * std::max(wa, wb));

  // Holes: loops of the mid section inside another loop (odd nesting), radius from the axis.
  const std::vector<Loop>& mid = sections.front();
  std::vector<Opening> holes_ab;  // at = (a, b) coordinates
  std::vector<std::string> hole_roles;
  for (std::size_t i = 0; i < mid.size(); ++i) {
    int depth = 0;
    for (std::size_t j = 0; j < mid.size(); ++j) {
      if (j != i && std::abs(signed_area(mid[j])) > std::abs(signed_area(mid[i])) && inside(mid[j], mid[i].front())) ++depth;
    }
    if (depth % 2 == 0) continue;
    auto [centre, fitted] = fit_circle(mid[i]);
    double spread = 0.0;
    for (const Vec2& p : mid[i]) spread = std::max(spread, std::abs((p - centre).norm() - fitted));
    const bool round = spread <= 0.05 * fitted;
    if (!inside(mid[i], centre)) {
      centre = Vec2::Zero();
      for (const Vec2& p : mid[i]) centre += p;
      centre /= static_cast<double>(mid[i].size());
      if (!inside(mid[i], centre)) continue;
    }
    const Vec3 axis_point = box.center + centre.x() * axis_a + centre.y() * axis_b;
    const double r = surface.distance(Segment{axis_point - 0.5 * t * normal, axis_point + 0.5 * t * normal});
    if (r <= min_size) continue;  // closed somewhere: not a through-hole
    holes_ab.push_back({OpeningType::hole, centre, r});
    hole_roles.push_back(round ? "hole" : "inscribed hole");
  }

  Segments segments;
  for (const auto& loops : sections) {
    for (const Loop& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) segments.push_back({loop[i], loop[(i + 1) % loop.size()]});
    }
  }

  std::optional<Candidate> best;
  // Two frames: up along b (u = a) or up along a (u = -b); gaps run along up.
  for (int orientation = 0; orientation < 2; ++orientation) {
    const Vec3 up = orientation == 0 ? axis_b : axis_a;
    auto to_uv = [&](const Vec2& ab) { return orientation == 0 ? ab : Vec2(-ab.y(), ab.x()); };
    const double w = orientation == 0 ? wa : wb;
    const double h = orientation == 0 ? wb : wa;
    Segments uv_low;
    Segments uv_high;  // flipped so that the high edge is the low one
    for (const auto& [p, q] : segments) {
      const Vec2 a = to_uv(p);
      const Vec2 b = to_uv(q);
      uv_low.push_back({a, b});
      uv_high.push_back({Vec2(a.x(), -a.y()), Vec2(b.x(), -b.y())});
    }
    std::vector<Slot> low = slots_at_low_edge(uv_low, w, h, min_size);
    std::vector<Slot> high = slots_at_low_edge(uv_high, w, h, min_size);
    double low_depth = h;
    double high_depth = h;
    for (const Slot& s : low) low_depth = std::min(low_depth, s.depth);
    for (const Slot& s : high) high_depth = std::min(high_depth, s.depth);
    if (low.empty()) low_depth = 0.0;
    if (high.empty()) high_depth = 0.0;
    if (low_depth + high_depth > h - min_size) {  // slots from both edges overlap: keep the deeper side
      if (low_depth >= high_depth) high.clear(), high_depth = 0.0; else low.clear(), low_depth = 0.0;
    }
    std::vector<Band> bands;
    auto gaps = [](const std::vector<Slot>& slots) {
      std::vector<Opening> out;
      for (const Slot& s : slots) out.push_back({OpeningType::gap, Vec2(0.5 * (s.left + s.right), 0.0), 0.5 * (s.right - s.left)});
      return out;
    };
    if (!low.empty()) bands.push_back({-0.5 * h, -0.5 * h + low_depth, gaps(low), "slotted slab"});
    const double middle0 = -0.5 * h + low_depth;
    const double middle1 = 0.5 * h - high_depth;
    if (middle1 - middle0 > 1e-9) bands.push_back({middle0, middle1, {}, "slab"});
    if (!high.empty()) bands.push_back({0.5 * h - high_depth, 0.5 * h, gaps(high), "slotted slab"});
    // Holes go to the band that holds them whole (else the slab covers them: conservative).
    std::vector<std::string> roles_of_band(bands.size());
    for (std::size_t k = 0; k < holes_ab.size(); ++k) {
      Opening hole = holes_ab[k];
      hole.at = to_uv(hole.at);
      for (std::size_t bi = 0; bi < bands.size(); ++bi) {
        Band& band = bands[bi];
        if (hole_fits(hole, w, band.v0, band.v1, band.openings)) {
          band.openings.push_back(hole);
          roles_of_band[bi] = hole_roles[k];
          break;
        }
      }
    }
    Candidate candidate;
    for (std::size_t bi = 0; bi < bands.size(); ++bi) {
      Band& band = bands[bi];
      const double vc = 0.5 * (band.v0 + band.v1);
      for (Opening& o : band.openings) {
        if (o.type == OpeningType::hole) o.at.y() -= vc;
      }
      std::string role = band.role;
      if (role == "slab" && !roles_of_band[bi].empty()) role = "slab with " + roles_of_band[bi] + "s";
      Wall wall = make_wall(box.center + vc * up, normal, up, t, Vec2(w, band.v1 - band.v0), band.openings);
      candidate.volume += primitive_volume(wall);
      candidate.primitives.push_back({std::move(wall), role});
    }
    if (!best || candidate.volume < best->volume) best = std::move(candidate);
  }
  if (!best) return std::nullopt;
  bool any_opening = false;
  for (const auto& p : best->primitives) any_opening = any_opening || !std::get<Wall>(p.shape).openings.empty();
  if (!any_opening) return std::nullopt;  // the plain slab, a candidate of its own
  if (covers_vertices(mesh, best->primitives, options.coverage_tolerance)) return best;
  return std::nullopt;
}

}  // namespace rrsim::mesh_model
