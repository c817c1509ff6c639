#pragma once
// The geometric subproblems (Paden-Kahan, in the IK-Geo form of Elias & Wen 2022) that
// every analytic solver here is built from. Each needs only sqrt, atan2 and acos, does a
// fixed amount of work, returns at most two solutions, and says when the data admit no
// exact solution (least_squares), in which case it returns the nearest one.
// Axes `k` are unit vectors; all vectors are in one common frame.

#include <array>
#include <cstdint>

#include "firmware/math/linalg.hpp"

namespace teleop::kinematics {

template <class S>
struct AngleSolutions {
  std::array<S, 2> theta{};    ///< [rad]
  std::uint8_t count = 0;      ///< 0, 1 or 2
  bool least_squares = false;  ///< no exact solution: theta minimises the residual
};

template <class S>
struct AnglePairSolutions {
  std::array<S, 2> theta1{};  ///< [rad]
  std::array<S, 2> theta2{};  ///< [rad]
  std::uint8_t count = 0;
  bool least_squares = false;
};

/// Subproblem 1 (circle-point): theta with rot(k, theta) p = q. One solution; least_squares
/// when |p_perp| != |q_perp| or k.p != k.q, in which case theta aligns the projections.
template <class S>
AngleSolutions<S> sp1_circle_point(const math::Vec3<S>& p, const math::Vec3<S>& q,
                                   const math::Vec3<S>& k, S tolerance) noexcept {
  const math::Vec3<S> pp = p - k * k.dot(p);
  const math::Vec3<S> qp = q - k * k.dot(q);
  AngleSolutions<S> out;
  out.theta[0] = math::atan2(k.dot(pp.cross(qp)), pp.dot(qp));
  out.count = 1;
  out.least_squares = math::abs(math::norm(pp) - math::norm(qp)) > tolerance ||
                      math::abs(k.dot(p) - k.dot(q)) > tolerance;
  return out;
}

/// Solves A cos(theta) + B sin(theta) = C: up to two solutions; when |C| > sqrt(A^2 + B^2)
/// the one that minimises the residual, flagged least_squares.
template <class S>
AngleSolutions<S> solve_harmonic(S a, S b, S c, S tolerance) noexcept {
  AngleSolutions<S> out;
  const S rho = math::sqrt(a * a + b * b);
  const S phi = math::atan2(b, a);
  if (!(rho > tolerance)) {
    // Degenerate: every theta (or none) works; report a single representative.
    out.theta[0] = S(0);
    out.count = 1;
    out.least_squares = math::abs(c) > tolerance;
    return out;
  }
  const S ratio = c / rho;
  if (ratio >= S(1) || ratio <= S(-1)) {
    out.theta[0] = ratio > S(0) ? phi : math::wrap_angle(phi + math::pi<S>());
    out.count = 1;
    out.least_squares = math::abs(math::abs(c) - rho) > tolerance;
    return out;
  }
  const S delta = math::acos(ratio);
  out.theta[0] = math::wrap_angle(phi + delta);
  out.theta[1] = math::wrap_angle(phi - delta);
  out.count = 2;
  return out;
}

/// Subproblem 3 (circle-sphere): theta with |rot(k, theta) p - q| = d.
template <class S>
AngleSolutions<S> sp3_circle_sphere(const math::Vec3<S>& p, const math::Vec3<S>& q,
                                    const math::Vec3<S>& k, S d, S tolerance) noexcept {
  const math::Vec3<S> pp = p - k * k.dot(p);
  const S a = q.dot(pp);
  const S b = q.dot(k.cross(pp));
  const S c = (p.squaredNorm() + q.squaredNorm() - d * d) / S(2) - k.dot(q) * k.dot(p);
  return solve_harmonic(a, b, c, tolerance);
}

/// Subproblem 4 (circle-plane): theta with h . rot(k, theta) p = d.
template <class S>
AngleSolutions<S> sp4_circle_plane(const math::Vec3<S>& h, const math::Vec3<S>& p,
                                   const math::Vec3<S>& k, S d, S tolerance) noexcept {
  const math::Vec3<S> pp = p - k * k.dot(p);
  const S a = h.dot(pp);
  const S b = h.dot(k.cross(pp));
  const S c = d - h.dot(k) * k.dot(p);
  return solve_harmonic(a, b, c, tolerance);
}

/// Subproblem 2 (two circles): theta1, theta2 with rot(k1, theta1) p1 = rot(k2, theta2) p2.
/// Both circles lie on the sphere |x| = |p1| (= |p2| when a solution exists); the meeting
/// points x satisfy k1.x = k1.p1 and k2.x = k2.p2. k1 and k2 must not be parallel.
template <class S>
AnglePairSolutions<S> sp2_two_circles(const math::Vec3<S>& p1, const math::Vec3<S>& p2,
                                      const math::Vec3<S>& k1, const math::Vec3<S>& k2,
                                      S tolerance) noexcept {
  AnglePairSolutions<S> out;
  const S a1 = k1.dot(p1);
  const S a2 = k2.dot(p2);
  const S c = k1.dot(k2);
  const S one_minus_c2 = S(1) - c * c;
  const math::Vec3<S> n = k1.cross(k2);
  const S alpha = (a1 - c * a2) / one_minus_c2;
  const S beta = (a2 - c * a1) / one_minus_c2;
  const S r2 = (p1.squaredNorm() + p2.squaredNorm()) / S(2);
  const S in_plane = alpha * alpha + beta * beta + S(2) * alpha * beta * c;
  const S gamma2 = (r2 - in_plane) / one_minus_c2;
  const math::Vec3<S> base = k1 * alpha + k2 * beta;
  bool ls = math::abs(math::norm(p1) - math::norm(p2)) > tolerance;
  S gamma = S(0);
  std::uint8_t count = 2;
  if (gamma2 > S(0)) {
    gamma = math::sqrt(gamma2);
  } else {
    ls = ls || (-gamma2 * one_minus_c2) > tolerance;
    count = 1;
  }
  for (std::uint8_t i = 0; i < count; ++i) {
    const math::Vec3<S> x = base + n * (i == 0 ? gamma : -gamma);
    const auto s1 = sp1_circle_point(p1, x, k1, tolerance);
    const auto s2 = sp1_circle_point(p2, x, k2, tolerance);
    out.theta1[i] = s1.theta[0];
    out.theta2[i] = s2.theta[0];
  }
  out.count = count;
  out.least_squares = ls;
  return out;
}

}  // namespace teleop::kinematics
