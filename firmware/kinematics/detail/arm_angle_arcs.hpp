#pragma once
// The arm-angle circle as the S-R-S solver walks it: limit-crossing roots as unit vectors
// (cos, sin) with a pseudo-angle key for sorting, arcs between consecutive roots, their
// midpoints by half-angle formulas, per-triple feasibility flags on every arc, and the
// feasible arc end nearest the previous arm angle. Square roots only, no trigonometry.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/kinematics/detail/spherical_triple.hpp"

namespace teleop::kinematics::detail {

/// 2 limits x 3 joints, 2 roots each.
inline constexpr std::size_t kMaxRootsPerTriple = 12;

// An angle as a unit vector with a pseudo-angle key, monotonic in the angle on [0, 2 pi):
// 1 - c on the upper half, 3 + c on the lower; sorting by it needs no atan2.
template <class S>
struct UnitAngle {
  S c = S(1);
  S s = S(0);
  S key = S(0);
};

template <class S>
UnitAngle<S> unit_angle(S c, S s) noexcept {
  return UnitAngle<S>{c, s, s >= S(0) ? S(1) - c : S(3) + c};
}

template <class S>
TripleForms<S> forms_at(const std::array<Harmonic<S>, 5>& f, S sn, S cs) noexcept {
  return {f[0].at(sn, cs), f[1].at(sn, cs), f[2].at(sn, cs), f[3].at(sn, cs), f[4].at(sn, cs)};
}

// One triple's limit crossings, sorted, and on each arc (from root k to root k + 1) which
// signs are feasible: bit 0 sigma = +1, bit 1 sigma = -1.
template <class S>
struct TripleArcs {
  std::array<UnitAngle<S>, kMaxRootsPerTriple> roots{};
  std::array<std::uint8_t, kMaxRootsPerTriple> flags{};
  std::size_t n = 0;
};

template <class S>
TripleArcs<S> triple_arcs(const SphericalTriple<S>& t, const std::array<Harmonic<S>, 5>& forms,
                          const UnitAngle<S>& anywhere) noexcept {
  TripleArcs<S> out;
  collect_roots(t.limit_equations(forms), out.roots, out.n);
  sort_by_key(out.roots, out.n);
  const std::size_t arcs = out.n == 0 ? 1 : out.n;
  for (std::size_t k = 0; k < arcs; ++k) {
    const UnitAngle<S> mid =
        out.n == 0 ? anywhere
                   : midpoint(out.roots[k], out.roots[k + 1 < out.n ? k + 1 : 0], out.n == 1);
    const TripleForms<S> p = forms_at(forms, mid.s, mid.c);
    out.flags[k] = t.feasible_flags(p);
  }
  return out;
}

// Shoulder bits (+, -) and wrist bits (+, -) to the four combination bits of a branch.
inline std::uint8_t combine_flags(std::uint8_t sh, std::uint8_t wr) noexcept {
  const bool sp = (sh & 1U) != 0;
  const bool sn = (sh & 2U) != 0;
  const bool wp = (wr & 1U) != 0;
  const bool wn = (wr & 2U) != 0;
  return static_cast<std::uint8_t>((sp && wp ? 1U : 0U) | (sn && wp ? 2U : 0U) |
                                   (sp && wn ? 4U : 0U) | (sn && wn ? 8U : 0U));
}

// Roots of k_s sin + k_c cos + k_0 = 0, i.e. A cos + B sin = C with (A, B) = rho (cos phi,
// sin phi): psi = phi +- delta, cos(delta) = C / rho; built from sums of angles.
template <class S, std::size_t M>
void collect_roots(const LimitEquations<S>& eq, std::array<UnitAngle<S>, M>& roots,
                   std::size_t& n) noexcept {
  const S tiny = math::from_double<S>(1e2 * math::ScalarTraits<S>::kEpsilon);
  for (const Harmonic<S>& h : eq) {
    const S rho2 = h.k_c * h.k_c + h.k_s * h.k_s;
    if (!(rho2 > tiny * tiny)) {
      continue;
    }
    const S rho = math::sqrt(rho2);
    const S cd = -h.k_0 / rho;
    if (!(cd < S(1) && cd > S(-1)) || n + 2 > roots.size()) {
      continue;  // no crossing (or a tangency, which changes no feasibility)
    }
    const S sd = math::sqrt(S(1) - cd * cd);
    const S cp = h.k_c / rho;
    const S sp = h.k_s / rho;
    roots[n++] = unit_angle(cp * cd - sp * sd, sp * cd + cp * sd);
    roots[n++] = unit_angle(cp * cd + sp * sd, sp * cd - cp * sd);
  }
}

template <class S, std::size_t M>
void sort_by_key(std::array<UnitAngle<S>, M>& r, std::size_t n) noexcept {
  for (std::size_t i = 1; i < n; ++i) {
    const UnitAngle<S> x = r[i];
    std::size_t j = i;
    while (j > 0 && x.key < r[j - 1].key) {
      r[j] = r[j - 1];
      --j;
    }
    r[j] = x;
  }
}

// Is key k on the counter-clockwise arc from key a to key b (the whole circle if full)?
template <class S>
bool in_arc(S k, S a, S b, bool full) noexcept {
  if (full) {
    return true;
  }
  return a <= b ? (a <= k && k < b) : (a <= k || k < b);
}

// The midpoint of the counter-clockwise arc a -> b, by the half-angle formulas.
template <class S>
UnitAngle<S> midpoint(const UnitAngle<S>& a, const UnitAngle<S>& b, bool full) noexcept {
  if (full) {
    return unit_angle(-a.c, -a.s);
  }
  const S cos_w = math::clamp(a.c * b.c + a.s * b.s, S(-1), S(1));
  const S sin_w = a.c * b.s - a.s * b.c;
  const S ch = (sin_w >= S(0) ? S(1) : S(-1)) * math::safe_sqrt((S(1) + cos_w) / S(2));
  const S sh = math::safe_sqrt((S(1) - cos_w) / S(2));
  return unit_angle(a.c * ch - a.s * sh, a.s * ch + a.c * sh);
}

// u rotated by the angle whose cosine and sine are (c, s).
template <class S>
UnitAngle<S> rotated(const UnitAngle<S>& u, S c, S s) noexcept {
  return unit_angle(u.c * c - u.s * s, u.s * c + u.c * s);
}

// The end of a feasible arc nearest psi_prev, moved 1e-4 rad inside (or to the midpoint
// of a narrower arc): psi is self-motion, so that costs no pose accuracy, and it keeps
// the answer off the limit itself.
template <class S, std::size_t M>
bool nearest_feasible_end(const UnitAngle<S>& prev, const std::array<UnitAngle<S>, M>& roots,
                          std::size_t n, const std::array<std::uint8_t, M>& flags, std::uint8_t bit,
                          UnitAngle<S>& out) noexcept {
  const S nudge_c = math::from_double<S>(0.99999999500000004);  // cos(1e-4)
  const S nudge_s = math::from_double<S>(9.9999999833333e-05);  // sin(1e-4)
  std::size_t best = n;
  bool at_start = true;
  S best_dot = S(0);
  for (std::size_t i = 0; i < n; ++i) {
    if ((flags[i] & bit) == 0) {
      continue;
    }
    const UnitAngle<S>& a = roots[i];
    const UnitAngle<S>& b = roots[i + 1 < n ? i + 1 : 0];
    const S dot_a = prev.c * a.c + prev.s * a.s;  // nearer = larger cosine
    const S dot_b = prev.c * b.c + prev.s * b.s;
    const S dot = math::max(dot_a, dot_b);
    if (best == n || dot > best_dot) {
      best = i;
      at_start = dot_a >= dot_b;
      best_dot = dot;
    }
  }
  if (best == n) {
    return false;
  }
  const UnitAngle<S>& a = roots[best];
  const UnitAngle<S>& b = roots[best + 1 < n ? best + 1 : 0];
  const UnitAngle<S> mid = midpoint(a, b, n == 1);
  if (n > 1 && a.c * mid.c + a.s * mid.s > nudge_c) {
    out = mid;  // narrower than two nudges
  } else {
    out = at_start ? rotated(a, nudge_c, nudge_s) : rotated(b, nudge_c, -nudge_s);
  }
  return true;
}

}  // namespace teleop::kinematics::detail
