#pragma once
// Fixed-size Eigen types used inside computations (never in messages).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "firmware/math/fixed_eigen.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::math {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Quat = Eigen::Quaternion<S>;
template <class S, int N>
using Vec = Eigen::Matrix<S, N, 1>;
template <class S, int R, int C>
using Mat = Eigen::Matrix<S, R, C>;

/// Euclidean norm through math::sqrt (so fixed point takes its own sqrt).
template <class S, int N>
S norm(const Eigen::Matrix<S, N, 1>& v) noexcept {
  return safe_sqrt(v.squaredNorm());
}

/// Solves (A) x = b for a symmetric positive-definite A by Cholesky, no pivoting and no heap.
/// Returns false (x untouched) when A is not positive definite to working precision.
template <class S, int N>
bool cholesky_solve(const Mat<S, N, N>& a, const Vec<S, N>& b, Vec<S, N>& x) noexcept {
  Mat<S, N, N> l = Mat<S, N, N>::Zero();
  for (int j = 0; j < N; ++j) {
    S d = a(j, j);
    for (int k = 0; k < j; ++k) {
      d -= l(j, k) * l(j, k);
    }
    if (!(S(0) < d)) {
      return false;
    }
    const S ljj = sqrt(d);
    l(j, j) = ljj;
    for (int i = j + 1; i < N; ++i) {
      S s = a(i, j);
      for (int k = 0; k < j; ++k) {
        s -= l(i, k) * l(j, k);
      }
      l(i, j) = s / ljj;
    }
  }
  Vec<S, N> y;
  for (int i = 0; i < N; ++i) {
    S s = b(i);
    for (int k = 0; k < i; ++k) {
      s -= l(i, k) * y(k);
    }
    y(i) = s / l(i, i);
  }
  for (int i = N - 1; i >= 0; --i) {
    S s = y(i);
    for (int k = i + 1; k < N; ++k) {
      s -= l(k, i) * x(k);
    }
    x(i) = s / l(i, i);
  }
  return true;
}

}  // namespace teleop::math
