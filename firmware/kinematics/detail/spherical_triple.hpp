#pragma once
// Three revolute joints whose axes meet in one point (an S-R-S shoulder or wrist), with the
// middle axis perpendicular to the other two (iiwa z-y-z, G1 pitch-roll-yaw alike):
// rot(ha, ta) rot(hb, tb) rot(hc, tc) = M. Everything the arm-angle solver needs from such a
// triple: its angles for either branch sigma (the sign of the middle joint's offset), the
// five bilinear forms of M they are read from, the joint-limit equations in the arm angle,
// and a cheap feasibility test with no trigonometry.
//
// Derivation (docs/ik.md): with hb perpendicular to ha and hc,
//   ha . rot(hb, tb) hc = cos(tb - phi0),  phi0 = atan2(ha . (hb x hc), ha . hc),
// so tb = phi0 + sigma acos(ha^T M hc). With e = hb x ha and f = hb x hc (unit),
//   ta = atan2(sigma (ha x e)^T M hc, sigma e^T M hc),
//   tc = atan2(sigma ha^T M (hc x f), -sigma ha^T M f).
// Each is a ratio of forms linear in M, so when M = A sin(psi) + B cos(psi) + C every joint
// limit crossing is one harmonic equation in psi.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/math/rotation.hpp"

namespace teleop::kinematics::detail {

/// k_s sin(psi) + k_c cos(psi) + k_0: a form that is harmonic in the arm angle.
template <class S>
struct Harmonic {
  S k_s = S(0);
  S k_c = S(0);
  S k_0 = S(0);
  S at(S sin_psi, S cos_psi) const noexcept { return k_s * sin_psi + k_c * cos_psi + k_0; }
};

/// A rotation that is harmonic in psi: M(psi) = A sin(psi) + B cos(psi) + C.
template <class S>
struct HarmonicRotation {
  math::Mat3<S> a = math::Mat3<S>::Zero();
  math::Mat3<S> b = math::Mat3<S>::Zero();
  math::Mat3<S> c = math::Mat3<S>::Identity();
  math::Mat3<S> at(S sin_psi, S cos_psi) const noexcept { return a * sin_psi + b * cos_psi + c; }
};

/// The five forms the angles are read from: N_a, D_a, d_b, X_c, Y_c (see the header).
template <class S>
using TripleForms = std::array<S, 5>;

/// One joint-limit equation of the triple in psi (root set = where a joint meets a limit).
template <class S>
using LimitEquations = std::array<Harmonic<S>, 6>;

/// Interval test data for one joint: angle t is allowed when cos(t - mid) >= cos(half width).
template <class S>
struct ArcTest {
  S cos_mid = S(1);
  S sin_mid = S(0);
  S cos_half = S(-1);
  bool always = true;  ///< limits span a full turn
};

template <class S>
class SphericalTriple {
 public:
  SphericalTriple() noexcept = default;

  /// ha, hb, hc: unit axes at q = 0 (hb perpendicular to ha and hc); lower/upper: soft
  /// limits [rad] of the three joints.
  SphericalTriple(const math::Vec3<S>& ha, const math::Vec3<S>& hb, const math::Vec3<S>& hc,
                  const std::array<S, 3>& lower, const std::array<S, 3>& upper) noexcept
      : ha_(ha), hb_(hb), hc_(hc), lower_(lower), upper_(upper) {
    e_ = hb.cross(ha);
    ha_x_e_ = ha.cross(e_);
    f_ = hb.cross(hc);
    hc_x_f_ = hc.cross(f_);
    phi0_ = math::atan2(ha.dot(hb.cross(hc)), ha.dot(hc));
    const S two_pi = S(2) * math::pi<S>();
    for (std::size_t j = 0; j < 3; ++j) {
      cos_lo_[j] = math::cos(lower[j]);
      sin_lo_[j] = math::sin(lower[j]);
      cos_hi_[j] = math::cos(upper[j]);
      sin_hi_[j] = math::sin(upper[j]);
      ArcTest<S>& t = arc_[j];
      t.always = !(upper[j] - lower[j] < two_pi);
      const S mid = (lower[j] + upper[j]) / S(2);
      // The middle joint is tested on tb - phi0's complement: store the shifted centre.
      const S centre = j == 1 ? phi0_ - mid : mid;
      t.cos_mid = math::cos(centre);
      t.sin_mid = math::sin(centre);
      t.cos_half = math::cos((upper[j] - lower[j]) / S(2));
    }
    cos_lo_b_ = math::cos(lower[1] - phi0_);
    cos_hi_b_ = math::cos(upper[1] - phi0_);
  }

  /// The forms of a fixed M.
  TripleForms<S> forms(const math::Mat3<S>& m) const noexcept {
    const math::Vec3<S> mhc = m * hc_;
    const math::Vec3<S> mtha = m.transpose() * ha_;
    return {ha_x_e_.dot(mhc), e_.dot(mhc), ha_.dot(mhc), mtha.dot(hc_x_f_), mtha.dot(f_)};
  }

  /// The forms of a harmonic M, each harmonic in psi.
  std::array<Harmonic<S>, 5> forms(const HarmonicRotation<S>& m) const noexcept {
    const TripleForms<S> s = forms(m.a);
    const TripleForms<S> c = forms(m.b);
    const TripleForms<S> k = forms(m.c);
    std::array<Harmonic<S>, 5> out{};
    for (std::size_t i = 0; i < 5; ++i) {
      out[i] = Harmonic<S>{s[i], c[i], k[i]};
    }
    return out;
  }

  /// The equations whose roots in psi are every place a joint of this triple can cross one
  /// of its limits (a superset: a root may also be where the angle crosses limit + pi).
  /// Joints whose limits span a full turn give the zero equation (no roots).
  LimitEquations<S> limit_equations(const std::array<Harmonic<S>, 5>& p) const noexcept {
    LimitEquations<S> eq{};
    if (!arc_[0].always) {
      eq[0] = combine(p[0], cos_lo_[0], p[1], -sin_lo_[0], S(0));
      eq[1] = combine(p[0], cos_hi_[0], p[1], -sin_hi_[0], S(0));
    }
    if (!arc_[1].always) {
      eq[2] = Harmonic<S>{p[2].k_s, p[2].k_c, p[2].k_0 - cos_lo_b_};
      eq[3] = Harmonic<S>{p[2].k_s, p[2].k_c, p[2].k_0 - cos_hi_b_};
    }
    if (!arc_[2].always) {
      eq[4] = combine(p[3], cos_lo_[2], p[4], sin_lo_[2], S(0));
      eq[5] = combine(p[3], cos_hi_[2], p[4], sin_hi_[2], S(0));
    }
    return eq;
  }

  /// True when branch sigma (+1 or -1) of the triple is inside all three limits, from the
  /// forms alone: no trigonometry, one square root.
  bool feasible(const TripleForms<S>& p, S sigma) const noexcept {
    // Middle: cos(tb - m) = cos(phi0 - m) d - sigma sin(phi0 - m) sin(alpha).
    if (!arc_[1].always) {
      const S d = math::clamp(p[2], S(-1), S(1));
      const S s_alpha = math::safe_sqrt(S(1) - d * d);
      const S c = arc_[1].cos_mid * d - sigma * arc_[1].sin_mid * s_alpha;
      if (c < arc_[1].cos_half) {
        return false;
      }
    }
    // First: cos(ta - m) r = sigma (D cos m + N sin m), r = |(N, D)|.
    if (!in_arc(arc_[0], sigma * (p[1] * arc_[0].cos_mid + p[0] * arc_[0].sin_mid),
                p[0] * p[0] + p[1] * p[1])) {
      return false;
    }
    // Last: tc = atan2(sigma X, -sigma Y): cos(tc - m) r = sigma (-Y cos m + X sin m).
    return in_arc(arc_[2], sigma * (p[3] * arc_[2].sin_mid - p[4] * arc_[2].cos_mid),
                  p[3] * p[3] + p[4] * p[4]);
  }

  /// feasible() for both signs at once (bit 0: sigma = +1, bit 1: sigma = -1), sharing the
  /// square root and the products: a sign flips only the sigma terms.
  std::uint8_t feasible_flags(const TripleForms<S>& p) const noexcept {
    bool pos = true;
    bool neg = true;
    if (!arc_[1].always) {
      const S d = math::clamp(p[2], S(-1), S(1));
      const S s_alpha = math::safe_sqrt(S(1) - d * d);
      const S base = arc_[1].cos_mid * d;
      const S flip = arc_[1].sin_mid * s_alpha;
      pos = !(base - flip < arc_[1].cos_half);
      neg = !(base + flip < arc_[1].cos_half);
    }
    const S c0 = p[1] * arc_[0].cos_mid + p[0] * arc_[0].sin_mid;
    const S r0 = p[0] * p[0] + p[1] * p[1];
    const S c2 = p[3] * arc_[2].sin_mid - p[4] * arc_[2].cos_mid;
    const S r2 = p[3] * p[3] + p[4] * p[4];
    pos = pos && in_arc(arc_[0], c0, r0) && in_arc(arc_[2], c2, r2);
    neg = neg && in_arc(arc_[0], -c0, r0) && in_arc(arc_[2], -c2, r2);
    return static_cast<std::uint8_t>((pos ? 1U : 0U) | (neg ? 2U : 0U));
  }

  /// The three angles of branch sigma for the fixed rotation m (with its forms p), each
  /// brought into its limits by whole turns nearest `prev` where possible. Where the triple
  /// is singular (middle joint at phi0 or phi0 + pi: ha and hc aligned) only ta + tc or
  /// ta - tc is defined; of those splits the one within the limits and nearest prev is
  /// taken (split_nearest), so the rotation stays exact and nothing jumps. tc is always
  /// read from the residual when the forms are poorly conditioned, for the same reason.
  std::array<S, 3> angles(const math::Mat3<S>& m, const TripleForms<S>& p, S sigma,
                          const std::array<S, 3>& prev) const noexcept {
    return angles(m, p, sigma, prev, middle_angle(p, sigma, prev[1]));
  }

  /// The middle angle alone, brought into its limits nearest prev. |tb - phi0| is read as
  /// atan2(|M hc x ha|, ha . M hc) (p[0], p[1] are the components of M hc across ha), not
  /// acos(ha . M hc): near the singularity acos keeps only half the digits (1e-8 rad in
  /// double, so a pose error of 5e-9 where the arm is straight), atan2 keeps them all.
  S middle_angle(const TripleForms<S>& p, S sigma, S prev) const noexcept {
    const S across = math::sqrt(p[0] * p[0] + p[1] * p[1]);
    return fit(phi0_ + sigma * math::atan2(across, p[2]), 1, prev);
  }

  /// angles() with the middle angle already computed by middle_angle().
  std::array<S, 3> angles(const math::Mat3<S>& m, const TripleForms<S>& p, S sigma,
                          const std::array<S, 3>& prev, S middle) const noexcept {
    const S d = math::clamp(p[2], S(-1), S(1));
    const S s_alpha = math::safe_sqrt(S(1) - d * d);
    std::array<S, 3> t{};
    t[1] = middle;
    // s_alpha = sqrt(1 - d^2) cannot fall below about sqrt(2 eps) unless d rounds to exactly
    // +-1, which depends on the target's rounding (FMA or not): in floating point the
    // singular band is a few sqrt(eps) wide, so every target takes the same branch.
    const S singular = math::ScalarTraits<S>::kIsFixedPoint
                           ? math::from_double<S>(1e3 * math::ScalarTraits<S>::kEpsilon)
                           : math::from_double<S>(4.0) *
                                 math::sqrt(math::from_double<S>(math::ScalarTraits<S>::kEpsilon));
    const S well_conditioned = math::from_double<S>(1e4) *
                               math::sqrt(math::from_double<S>(math::ScalarTraits<S>::kEpsilon));
    if (s_alpha < singular) {
      t[0] = math::clamp(prev[0], lower_[0], upper_[0]);
    } else {
      t[0] = fit(math::atan2(sigma * p[0], sigma * p[1]), 0, prev[0]);
    }
    if (s_alpha < well_conditioned) {
      const math::Mat3<S> r3 =
          (math::axis_angle_to_matrix(ha_, t[0]) * math::axis_angle_to_matrix(hb_, t[1]))
              .transpose() *
          m;
      const math::Vec3<S> rf = r3 * f_;
      t[2] = fit(math::atan2(hc_x_f_.dot(rf), f_.dot(rf)), 2, prev[2]);
    } else {
      t[2] = fit(math::atan2(sigma * p[3], -sigma * p[4]), 2, prev[2]);
    }
    if (s_alpha < singular) {
      split_nearest(d, prev, t);
    }
    return t;
  }

  /// At the singularity M = rot(ha, ta + k tc) rot(hb, tb) with k = sign(ha . M hc): every
  /// (ta + u, tc - k u) is the same rotation. Picks the u that puts (ta, tc) nearest
  /// (prev[0], prev[2]), within both joints' limits where the limits allow it.
  void split_nearest(S d, const std::array<S, 3>& prev, std::array<S, 3>& t) const noexcept {
    const S k = d < S(0) ? S(-1) : S(1);
    S u = ((prev[0] - t[0]) - k * (prev[2] - t[2])) / S(2);
    // Limits on u from ta + u in [lower0, upper0] and tc - k u in [lower2, upper2].
    S lo = lower_[0] - t[0];
    S hi = upper_[0] - t[0];
    const S a = k > S(0) ? t[2] - upper_[2] : lower_[2] - t[2];
    const S b = k > S(0) ? t[2] - lower_[2] : upper_[2] - t[2];
    lo = math::max(lo, a);
    hi = math::min(hi, b);
    if (!(hi < lo)) {
      u = math::clamp(u, lo, hi);
      t[0] += u;
      t[2] -= k * u;
    }
  }

  /// The branch sign that describes angles t (for reading the branch of q_prev).
  S branch_of(S middle_angle) const noexcept {
    return math::sin(middle_angle - phi0_) < S(0) ? S(-1) : S(1);
  }

  S lower(std::size_t j) const noexcept { return lower_[j]; }
  S upper(std::size_t j) const noexcept { return upper_[j]; }

 private:
  static Harmonic<S> combine(const Harmonic<S>& x, S wx, const Harmonic<S>& y, S wy,
                             S offset) noexcept {
    return Harmonic<S>{x.k_s * wx + y.k_s * wy, x.k_c * wx + y.k_c * wy,
                       x.k_0 * wx + y.k_0 * wy + offset};
  }

  // c = cos(t - m) r with r^2 = r2: is c >= cos_half r, without the square root?
  static bool in_arc(const ArcTest<S>& a, S c, S r2) noexcept {
    if (a.always) {
      return true;
    }
    if (a.cos_half >= S(0)) {
      return c >= S(0) && c * c >= a.cos_half * a.cos_half * r2;
    }
    return c >= S(0) || c * c <= a.cos_half * a.cos_half * r2;
  }

  // The representative of angle t (+-2 pi) inside joint j's limits nearest prev, or the
  // one nearest the limits when none is inside.
  S fit(S t, std::size_t j, S prev) const noexcept {
    const S two_pi = S(2) * math::pi<S>();
    S best = t;
    S best_cost = S(0);
    bool have = false;
    for (int k = -1; k <= 1; ++k) {
      const S c = t + S(k) * two_pi;
      const S out = c < lower_[j] ? lower_[j] - c : (upper_[j] < c ? c - upper_[j] : S(0));
      // Outside counts far more than distance from prev: prefer any in-limit value.
      const S cost = out * from_big() + math::abs(c - prev);
      if (!have || cost < best_cost) {
        best = c;
        best_cost = cost;
        have = true;
      }
    }
    return best;
  }
  static constexpr S from_big() noexcept { return math::from_double<S>(1e3); }

  math::Vec3<S> ha_{}, hb_{}, hc_{};
  math::Vec3<S> e_{}, ha_x_e_{}, f_{}, hc_x_f_{};
  std::array<S, 3> lower_{}, upper_{};
  std::array<S, 3> cos_lo_{}, sin_lo_{}, cos_hi_{}, sin_hi_{};
  std::array<ArcTest<S>, 3> arc_{};
  S phi0_ = S(0);
  S cos_lo_b_ = S(1);
  S cos_hi_b_ = S(1);
};

}  // namespace teleop::kinematics::detail
