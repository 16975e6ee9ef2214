#pragma once
/// @file
/// Cholesky factorisation and solves for the small symmetric positive definite systems of the
/// damped least-squares solvers (pose_solver.cpp, newton_solver.cpp), written out as plain loops:
/// on fixed 6x6 and dynamic 13x13 matrices Eigen's LLT (blocked, dynamic kernels) took 4 to 8
/// times as many instructions (callgrind). Private to the kinematics layer.

#include <cmath>

namespace rrsim::detail {

/// Overwrites the lower triangle of the symmetric A (only that triangle is read) by its Cholesky
/// factor L (A = L L^T); false when A is not positive definite.
template <class Matrix>
bool cholesky_factor(Matrix& A) {
  const auto n = A.rows();
  for (decltype(A.rows()) j = 0; j < n; ++j) {
    double d = A(j, j);
    for (decltype(A.rows()) k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    A(j, j) = d;
    const double inverse = 1.0 / d;
    for (auto i = j + 1; i < n; ++i) {
      double v = A(i, j);
      for (decltype(A.rows()) k = 0; k < j; ++k) v -= A(i, k) * A(j, k);
      A(i, j) = v * inverse;
    }
  }
  return true;
}

/// Solves L L^T X = B in place (B becomes X), column by column, with L from cholesky_factor().
template <class Matrix, class Rhs>
void cholesky_solve(const Matrix& L, Rhs& B) {
  const auto n = L.rows();
  for (decltype(B.cols()) c = 0; c < B.cols(); ++c) {
    for (decltype(L.rows()) i = 0; i < n; ++i) {
      double v = B(i, c);
      for (decltype(L.rows()) k = 0; k < i; ++k) v -= L(i, k) * B(k, c);
      B(i, c) = v / L(i, i);
    }
    for (auto i = n - 1; i >= 0; --i) {
      double v = B(i, c);
      for (auto k = i + 1; k < n; ++k) v -= L(k, i) * B(k, c);
      B(i, c) = v / L(i, i);
    }
  }
}

}  // namespace rrsim::detail
