#pragma once
// The geometric subproblems (Paden-Kahan, in the IK-Geo form of Elias & Wen 2022) that
// every analytic solver here is built from. Each needs only sqrt, atan2 and acos, does a
// fixed amount of work, returns at most two solutions, and says when the data admit no
// exact solution (least_squares), in which case it returns the nearest one. Next to them,
// the branch-free forms a solver that evaluates the same geometry many times uses (the
// TIAGo search): both solutions always, a reach measure instead of a flag, the constants of
// the arm computed once.
// Axes `k` are unit vectors; all vectors are in one common frame.

#include <array>
#include <cstdint>

#include "firmware/math/linalg.hpp"
#include "firmware/math/rotation.hpp"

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

/// Two angles, and how far inside its reach the problem is: >= 0 when both are exact
/// solutions, < 0 when there is none (both are then the nearest one).
template <class S>
struct ReachAngles {
  std::array<S, 2> theta{};  ///< [rad]
  S reach = S(0);            ///< dimensionless; its definition is the subproblem's
};

/// Two points, and the same reach measure.
template <class S>
struct ReachPoints {
  std::array<math::Vec3<S>, 2> x;
  S reach = S(0);
};

/// v with its component along unit k removed.
template <class S>
math::Vec3<S> normal_part(const math::Vec3<S>& v, const math::Vec3<S>& k) noexcept {
  return v - k * k.dot(v);
}

/// The angle about k from pp to qp, both normal to k.
template <class S>
S angle_about(const math::Vec3<S>& pp, const math::Vec3<S>& qp, const math::Vec3<S>& k) noexcept {
  return math::atan2(k.dot(pp.cross(qp)), pp.dot(qp));
}

/// Subproblem 1 (circle-point): theta with rot(k, theta) p = q. One solution; least_squares
/// when |p_perp| != |q_perp| or k.p != k.q, in which case theta aligns the projections.
template <class S>
AngleSolutions<S> sp1_circle_point(const math::Vec3<S>& p, const math::Vec3<S>& q,
                                   const math::Vec3<S>& k, S tolerance) noexcept {
  const math::Vec3<S> pp = normal_part(p, k);
  const math::Vec3<S> qp = normal_part(q, k);
  AngleSolutions<S> out;
  out.theta[0] = angle_about(pp, qp, k);
  out.count = 1;
  out.least_squares = math::abs(math::norm(pp) - math::norm(qp)) > tolerance ||
                      math::abs(k.dot(p) - k.dot(q)) > tolerance;
  return out;
}

/// Subproblem 1 for p and q already known to lie on one circle about k (no residual to
/// check): theta with rot(k, theta) p parallel to q in the plane normal to k. When p lies
/// on the axis (|p_perp| <= degenerate |p|) every angle works: `fallback` is returned, which
/// keeps a caller's answer continuous through the singularity.
template <class S>
S sp1_circle_angle(const math::Vec3<S>& p, const math::Vec3<S>& q, const math::Vec3<S>& k,
                   S fallback, S degenerate) noexcept {
  int sign = 1;
  const int a = math::ScalarTraits<S>::kIsFixedPoint ? math::coordinate_axis(k, sign) : -1;
  if (a >= 0) {
    // k = +-e_a (fixed point; see math::rotate_columns): the projections drop component a
    // and k . (pp x qp) is one component of the cross product. The same bits as below.
    const int u = (a + 1) % 3;
    const int v = (a + 2) % 3;
    if (math::square(p(u)) + math::square(p(v)) <= degenerate * degenerate * p.squaredNorm()) {
      return fallback;
    }
    const S cross = p(u) * q(v) - p(v) * q(u);
    return math::atan2(sign > 0 ? cross : -cross, p(u) * q(u) + p(v) * q(v));
  }
  const math::Vec3<S> pp = normal_part(p, k);
  const math::Vec3<S> qp = normal_part(q, k);
  if (pp.squaredNorm() <= degenerate * degenerate * p.squaredNorm()) {
    return fallback;
  }
  return angle_about(pp, qp, k);
}

/// A cos(theta) + B sin(theta) written rho cos(theta - phi): rho = |(A, B)|, phi = atan2(B, A).
template <class S>
struct HarmonicForm {
  S rho;
  S phi;
};

// Always inlined: a wrapper of sqrt and atan2, whose own call would be pure overhead.
template <class S>
[[gnu::always_inline]] inline HarmonicForm<S> harmonic_form(S a, S b) noexcept {
  return {math::sqrt(a * a + b * b), math::atan2(b, a)};
}

/// Both solutions phi +- acos(ratio) of cos(theta - phi) = ratio, wrapped. |ratio| > 1 is
/// clamped: both are then the least-squares answer.
template <class S>
std::array<S, 2> harmonic_pair(S phi, S ratio) noexcept {
  const S delta = math::safe_acos(ratio);
  return {math::wrap_angle(phi + delta), math::wrap_angle(phi - delta)};
}

/// Solves rho cos(theta - phi) = C: up to two solutions; when |C| > rho the one that
/// minimises the residual, flagged least_squares.
template <class S>
AngleSolutions<S> solve_harmonic(const HarmonicForm<S>& form, S c, S tolerance) noexcept {
  AngleSolutions<S> out;
  const S rho = form.rho;
  const S phi = form.phi;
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
  out.theta = harmonic_pair(phi, ratio);  // |ratio| < 1: no clamping
  out.count = 2;
  return out;
}

/// Solves A cos(theta) + B sin(theta) = C: up to two solutions; when |C| > sqrt(A^2 + B^2)
/// the one that minimises the residual, flagged least_squares.
template <class S>
AngleSolutions<S> solve_harmonic(S a, S b, S c, S tolerance) noexcept {
  return solve_harmonic(harmonic_form(a, b), c, tolerance);
}

/// Subproblem 3's circle-sphere equation |rot(k, theta) p - q|^2 = d^2 as
/// rho cos(theta - phi) = k0 - d^2 / 2: the form and k0 depend on p, q and k only.
template <class S>
struct CircleSphereForm {
  HarmonicForm<S> form;
  S k0;  ///< (|p|^2 + |q|^2) / 2 - (k.q)(k.p)
};

template <class S>
CircleSphereForm<S> sp3_form(const math::Vec3<S>& p, const math::Vec3<S>& q,
                             const math::Vec3<S>& k) noexcept {
  const math::Vec3<S> pp = normal_part(p, k);
  const S a = q.dot(pp);
  const S b = q.dot(k.cross(pp));
  return {harmonic_form(a, b), (p.squaredNorm() + q.squaredNorm()) / S(2) - k.dot(q) * k.dot(p)};
}

/// Subproblem 3 (circle-sphere): theta with |rot(k, theta) p - q| = d.
template <class S>
AngleSolutions<S> sp3_circle_sphere(const math::Vec3<S>& p, const math::Vec3<S>& q,
                                    const math::Vec3<S>& k, S d, S tolerance) noexcept {
  const CircleSphereForm<S> f = sp3_form(p, q, k);
  const S c = (p.squaredNorm() + q.squaredNorm() - d * d) / S(2) - k.dot(q) * k.dot(p);
  return solve_harmonic(f.form, c, tolerance);
}

/// Subproblem 3 on a prepared form, for a distance that changes while p, q and k stay (an
/// elbow): both angles for |rot(k, theta) p - q|^2 = d2, one division and one acos.
/// reach = 1 - |cos(theta - phi)| demanded.
template <class S>
ReachAngles<S> sp3_form_angles(const CircleSphereForm<S>& f, S d2) noexcept {
  const S ratio = (f.k0 - d2 / S(2)) / f.form.rho;
  return {harmonic_pair(f.form.phi, ratio), S(1) - math::abs(ratio)};
}

/// Subproblem 4 (circle-plane): theta with h . rot(k, theta) p = d.
template <class S>
AngleSolutions<S> sp4_circle_plane(const math::Vec3<S>& h, const math::Vec3<S>& p,
                                   const math::Vec3<S>& k, S d, S tolerance) noexcept {
  const math::Vec3<S> pp = normal_part(p, k);
  const S a = h.dot(pp);
  const S b = h.dot(k.cross(pp));
  const S c = d - h.dot(k) * k.dot(p);
  return solve_harmonic(a, b, c, tolerance);
}

/// Where the circles {rot(k1, .) p1} and {rot(k2, .) p2} meet (subproblem 2 through the
/// sphere |x|^2 = r2 they share when |p1| = |p2|): x = base + t (k1 x k2) with t^2 = gamma2,
/// from k1.x = k1.p1 and k2.x = k2.p2. gamma2 < 0: they miss, and base is the nearest point.
/// c = k1.k2; k1 and k2 must not be parallel.
template <class S>
struct TwoCircleMeeting {
  math::Vec3<S> base;
  S gamma2;
  S r2;
  S one_minus_c2;
};

// Always inlined: it is the inner loop of the TIAGo search (two per branch evaluation),
// where a call and a struct returned through memory are a visible share of the work.
template <class S>
[[gnu::always_inline]] inline TwoCircleMeeting<S> sp2_meeting(const math::Vec3<S>& p1,
                                                              const math::Vec3<S>& p2,
                                                              const math::Vec3<S>& k1,
                                                              const math::Vec3<S>& k2,
                                                              S c) noexcept {
  const S a1 = k1.dot(p1);
  const S a2 = k2.dot(p2);
  const S one_minus_c2 = S(1) - c * c;
  const S alpha = (a1 - c * a2) / one_minus_c2;
  const S beta = (a2 - c * a1) / one_minus_c2;
  const S r2 = (p1.squaredNorm() + p2.squaredNorm()) / S(2);
  const S in_plane = alpha * alpha + beta * beta + S(2) * alpha * beta * c;
  return {k1 * alpha + k2 * beta, (r2 - in_plane) / one_minus_c2, r2, one_minus_c2};
}

/// Subproblem 2 (two circles): theta1, theta2 with rot(k1, theta1) p1 = rot(k2, theta2) p2.
/// Both circles lie on the sphere |x| = |p1| (= |p2| when a solution exists); the meeting
/// points x satisfy k1.x = k1.p1 and k2.x = k2.p2. k1 and k2 must not be parallel.
template <class S>
AnglePairSolutions<S> sp2_two_circles(const math::Vec3<S>& p1, const math::Vec3<S>& p2,
                                      const math::Vec3<S>& k1, const math::Vec3<S>& k2,
                                      S tolerance) noexcept {
  AnglePairSolutions<S> out;
  const S c = k1.dot(k2);
  const math::Vec3<S> n = k1.cross(k2);
  const TwoCircleMeeting<S> m = sp2_meeting(p1, p2, k1, k2, c);
  const S gamma2 = m.gamma2;
  const S one_minus_c2 = m.one_minus_c2;
  const math::Vec3<S>& base = m.base;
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

/// Both meeting points of subproblem 2 for a solver that evaluates it for many p1, p2 on
/// the same axes (c = k1.k2 and n = k1 x k2 computed once). reach = gamma^2 / r2: >= 0
/// when the circles meet; below 0 they miss and both x are the nearest point.
template <class S>
ReachPoints<S> sp2_circle_points(const math::Vec3<S>& p1, const math::Vec3<S>& p2,
                                 const math::Vec3<S>& k1, const math::Vec3<S>& k2, S c,
                                 const math::Vec3<S>& n) noexcept {
  const TwoCircleMeeting<S> m = sp2_meeting(p1, p2, k1, k2, c);
  const S gamma = math::safe_sqrt(m.gamma2);
  ReachPoints<S> out{{m.base + n * gamma, m.base - n * gamma}, S(0)};
  out.reach = m.r2 > S(0) ? m.gamma2 / m.r2 : S(0);
  return out;
}

}  // namespace teleop::kinematics
