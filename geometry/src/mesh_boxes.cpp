// Oriented boxes of point sets (CGAL optimal bounding box, principal axes, world axes) and the
// enclosed volume of a mesh.

#include "mesh_model_parts.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/optimal_bounding_box.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrsim::mesh_model {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Right-handed orthonormal axes from any orthonormal ones.
Eigen::Matrix3d right_handed(Eigen::Matrix3d axes) {
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  return axes;
}

/// Principal axes of the points (covariance eigenvectors).
Eigen::Matrix3d principal_axes(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) covariance += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return right_handed(solver.eigenvectors());
}

/// Axes of CGAL's optimal oriented bounding box (empty when it cannot be computed).
std::optional<Eigen::Matrix3d> optimal_axes(const std::vector<Vec3>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<Kernel::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec3& p : points) cgal_points.emplace_back(p.x(), p.y(), p.z());
  try {
    CGAL::Aff_transformation_3<Kernel> rotation;
    CGAL::oriented_bounding_box(cgal_points, rotation, CGAL::parameters::random_seed(0));
    Eigen::Matrix3d r;  // rows: the box axes in world coordinates
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r(i, j) = CGAL::to_double(rotation.m(i, j));
    }
    Eigen::Matrix3d axes = r.transpose();
    // Orthonormalise against rounding.
    axes.col(0).normalize();
    axes.col(1) = (axes.col(1) - axes.col(0).dot(axes.col(1)) * axes.col(0)).normalized();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    if (!axes.allFinite()) return std::nullopt;
    return axes;
  } catch (...) {
    return std::nullopt;
  }
}

/// Snaps axes within a small angle of world axes onto them (CAD meshes are usually aligned,
/// and the optimiser leaves a tilt of a few microradians); the others are turned with them so
/// that the axes stay orthonormal (a box with skew axes would not hold its points).
Eigen::Matrix3d snapped(const Eigen::Matrix3d& axes) {
  constexpr double kCos = 0.999999;
  Eigen::Matrix3d out = axes;
  std::vector<int> snapped_columns;
  for (int c = 0; c < 3; ++c) {
    for (int w = 0; w < 3; ++w) {
      if (std::abs(axes(w, c)) > kCos) {
        out.col(c) = Vec3::Unit(w) * (axes(w, c) > 0 ? 1.0 : -1.0);
        snapped_columns.push_back(c);
      }
    }
  }
  if (snapped_columns.empty()) return axes;
  int k = snapped_columns.front();
  if (snapped_columns.size() >= 2 && snapped_columns[1] == (k + 2) % 3) k = snapped_columns[1];  // then k + 1 is snapped too
  const int a = (k + 1) % 3;
  const int b = (k + 2) % 3;
  if (snapped_columns.size() == 1) {  // the other two turned into the plane normal to the snapped one
    out.col(a) = (axes.col(a) - axes.col(a).dot(out.col(k)) * out.col(k)).normalized();
  }
  out.col(b) = out.col(k).cross(out.col(a));  // right-handed, as (k, k+1, k+2) is cyclic
  if (!((out.transpose() * out - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12)) return axes;
  return out;
}

}  // namespace

Box box_along(const std::vector<Vec3>& points, const Eigen::Matrix3d& axes) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : points) {
    const Vec3 local = axes.transpose() * p;
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  Box box;
  box.axes = axes;
  box.center = axes * (0.5 * (lo + hi));
  box.half = 0.5 * (hi - lo);
  return box;
}

FaceGroups group_faces(const std::vector<Vec3>& area_normals) {
  constexpr std::size_t kMaxGroups = 48;
  constexpr double kSame = 0.9999;  // within about 0.8 degree
  FaceGroups groups;
  groups.group_of_face.assign(area_normals.size(), -1);
  for (std::size_t f = 0; f < area_normals.size(); ++f) {
    const double length = area_normals[f].norm();
    if (!(length > 0.0)) continue;
    const Vec3 d = area_normals[f] / length;
    int found = -1;
    for (std::size_t g = 0; g < groups.directions.size() && found < 0; ++g) {
      if (std::abs(d.dot(groups.directions[g])) > kSame) found = static_cast<int>(g);
    }
    if (found < 0 && groups.directions.size() < kMaxGroups) {
      found = static_cast<int>(groups.directions.size());
      groups.directions.push_back(d);
    }
    groups.group_of_face[f] = found;
  }
  return groups;
}

std::optional<Eigen::Matrix3d> face_axes(const FaceGroups& groups, const std::vector<double>& area_of_group) {
  int first = -1;
  for (std::size_t g = 0; g < groups.directions.size(); ++g) {
    if (area_of_group[g] > 0.0 && (first < 0 || area_of_group[g] > area_of_group[first])) first = static_cast<int>(g);
  }
  if (first < 0) return std::nullopt;
  int second = -1;
  for (std::size_t g = 0; g < groups.directions.size(); ++g) {
    if (area_of_group[g] <= 0.0 || std::abs(groups.directions[g].dot(groups.directions[first])) > 0.02) continue;
    if (second < 0 || area_of_group[g] > area_of_group[second]) second = static_cast<int>(g);
  }
  if (second < 0) return std::nullopt;
  Eigen::Matrix3d axes;
  axes.col(0) = groups.directions[first];
  axes.col(1) = (groups.directions[second] - groups.directions[second].dot(axes.col(0)) * axes.col(0)).normalized();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  return axes;
}

Box oriented_box(const std::vector<Vec3>& points, const std::vector<Eigen::Matrix3d>& extra, bool optimal) {
  Box best = box_along(points, Eigen::Matrix3d::Identity());
  auto consider = [&](const Eigen::Matrix3d& axes) {
    const Box box = box_along(points, axes);
    // Relative margin: prefer the world axes (then the earlier candidate) on near ties.
    if (box.volume() < best.volume() * (1.0 - 1e-6)) best = box;
  };
  if (optimal) {
    if (const auto axes = optimal_axes(points)) consider(snapped(*axes));
  }
  consider(snapped(principal_axes(points)));
  for (const Eigen::Matrix3d& axes : extra) consider(snapped(axes));
  return best;
}

double face_share(const FaceGroups& groups, const std::vector<double>& area_of_group, const Eigen::Matrix3d& axes) {
  double total = 0.0;
  double along = 0.0;
  for (std::size_t g = 0; g < groups.directions.size(); ++g) {
    total += area_of_group[g];
    const Vec3 c = (axes.transpose() * groups.directions[g]).cwiseAbs();
    if (c.maxCoeff() > 0.9999) along += area_of_group[g];
  }
  return total > 0.0 ? along / total : 0.0;
}

double enclosed_volume(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  const Vec3 origin = mesh.vertices.front();
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - origin;
    const Vec3 b = mesh.vertices[t[1]] - origin;
    const Vec3 c = mesh.vertices[t[2]] - origin;
    six_volume += a.dot(b.cross(c));
  }
  return std::abs(six_volume) / 6.0;
}

}  // namespace rrsim::mesh_model
