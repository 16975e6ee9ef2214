#pragma once
/// @file
/// Cholesky factorisation and solves for the small symmetric positive definite systems of the
/// damped least-squares solvers (pose_solver.cpp, newton_solver.cpp), written out as plain loops:
/// on fixed 6x6 and dynamic 12x12 matrices Eigen's LLT (blocked, dynamic kernels) took 4 to 8
/// times as many instructions (callgrind). The factor is the upper triangle U (A = U^T U) of a
/// column-major matrix, so that every inner product runs down contiguous columns. Private to the
/// kinematics layer.

#include <cmath>

namespace rrsim::detail {

/// Dot product of the first `count` entries of two contiguous columns.
inline double column_dot(const double* a, const double* b, long count) {
  double sum = 0.0;
  for (long k = 0; k < count; ++k) sum += a[k] * b[k];
  return sum;
}

/// Overwrites the upper triangle of the symmetric, column-major A (only that triangle is read) by
/// its Cholesky factor U (A = U^T U); false when A is not positive definite.
template <class Matrix>
bool cholesky_factor(Matrix& A) {
  const long n = static_cast<long>(A.rows());
  for (long j = 0; j < n; ++j) {
    double* column_j = &A.coeffRef(0, j);
    const double d = column_j[j] - column_dot(column_j, column_j, j);
    if (!(d > 0.0)) return false;
    const double root = std::sqrt(d);
    column_j[j] = root;
    const double inverse = 1.0 / root;
    for (long i = j + 1; i < n; ++i) {
      double* column_i = &A.coeffRef(0, i);
      column_i[j] = (column_i[j] - column_dot(column_j, column_i, j)) * inverse;
    }
  }
  return true;
}

/// Solves U^T U X = B in place (B becomes X), column by column, with U from cholesky_factor().
template <class Matrix, class Rhs>
void cholesky_solve(const Matrix& U, Rhs& B) {
  const long n = static_cast<long>(U.rows());
  for (long c = 0; c < static_cast<long>(B.cols()); ++c) {
    double* x = &B.coeffRef(0, c);
    for (long i = 0; i < n; ++i) {
      const double* column_i = &U.coeff(0, i);
      x[i] = (x[i] - column_dot(column_i, x, i)) / column_i[i];
    }
    for (long i = n - 1; i >= 0; --i) {
      const double* column_i = &U.coeff(0, i);
      x[i] /= column_i[i];
      for (long k = 0; k < i; ++k) x[k] -= column_i[k] * x[i];
    }
  }
}

}  // namespace rrsim::detail
