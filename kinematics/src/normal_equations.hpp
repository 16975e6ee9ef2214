#pragma once
/// @file
/// The Gauss-Newton terms of weighted least-squares rows, H += w J^T J and g += w J^T r, written
/// out as dot products of J's contiguous columns: on the pull-back's 3 x n point rows and its few
/// contact rows Eigen's blocked GEMM took several times as many instructions (callgrind). Only the
/// first `columns` columns of J may be nonzero (a point on link L moves with joints 1..L alone).
/// Private to the kinematics layer.

#include <Eigen/Core>

namespace rrsim::detail {

/// The upper triangle of H += w J^T J, and g += w J^T r, over J's first `columns` columns (the
/// rest of J must be zero); mirror_upper() then completes H.
template <class Jacobian, class Residual>
void add_normal_terms(Eigen::MatrixXd& H, Eigen::VectorXd& g, const Jacobian& J, const Residual& r, double w,
                      Eigen::Index columns) {
  constexpr int kFixedRows = Jacobian::RowsAtCompileTime;
  const Eigen::Index rows = J.rows();
  const double* j0 = J.data();
  for (Eigen::Index c = 0; c < columns; ++c) {
    const double* jc = j0 + c * rows;
    double* hc = &H(0, c);
    for (Eigen::Index k = 0; k <= c; ++k) {
      const double* jk = j0 + k * rows;
      double dot = 0.0;
      if constexpr (kFixedRows == 3) {
        dot = jk[0] * jc[0] + jk[1] * jc[1] + jk[2] * jc[2];
      } else {
        for (Eigen::Index i = 0; i < rows; ++i) dot += jk[i] * jc[i];
      }
      hc[k] += w * dot;
    }
    g[c] += w * J.col(c).dot(r);
  }
}

/// Copies H's upper triangle into its lower one.
inline void mirror_upper(Eigen::MatrixXd& H) {
  for (Eigen::Index c = 0; c < H.cols(); ++c) {
    for (Eigen::Index k = 0; k < c; ++k) H(c, k) = H(k, c);
  }
}

}  // namespace rrsim::detail
