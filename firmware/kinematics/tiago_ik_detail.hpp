#pragma once
// The closed form of the TIAGo arm for a fixed q1 (docs/ik_tiago.md). The arm is written in
// product-of-exponentials form at q = 0: unit axes h_i through points p_i in the chain base
// frame. Axes 2 and 3 meet at the shoulder point s, axes 5, 6, 7 at the wrist centre w, so
// for a fixed q1 the wrist centre fixes q4 (circle-sphere), then q2, q3 (two circles), and
// the wrist rotation fixes q5, q6 (two circles) and q7 (circle-point), each a subproblem of
// subproblems.hpp: at most 8 branches, each a fixed amount of work. Everything is computed
// from the chain data at construction, nothing is hard-wired, so the same code serves both
// arms (they are mirror images).

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/subproblems.hpp"

namespace teleop::kinematics::tiago_ik_detail {

template <class S>
using V3 = math::Vec3<S>;
template <class S>
using M3 = math::Mat3<S>;
template <class S>
using Joints = std::array<S, 7>;

inline constexpr std::uint8_t kBranches = 8;

/// The arm at q = 0, and the constants of its subproblems.
template <class S>
struct Geometry {
  std::array<V3<S>, 7> h{};  ///< unit joint axes, chain base frame
  std::array<V3<S>, 7> p{};  ///< a point on each axis [m]
  V3<S> shoulder;            ///< axes 2 and 3 meet here [m]
  V3<S> wrist;               ///< axes 5, 6 and 7 meet here [m]
  V3<S> tool_from_wrist;     ///< wrist centre to grasping point, in the tool frame [m]
  M3<S> tool_rotation0;      ///< tool rotation at q = 0
  V3<S> v7;                  ///< a unit vector normal to h7, to read q7
  /// The elbow's circle-sphere equation |rot(h4, q4) pe - qe| = d, with pe = w - p4 and
  /// qe = s - p4, as rho cos(q4 - phi) = k0 - d^2 / 2 [m^2].
  CircleSphereForm<S> elbow;
  /// The band of |w' - s|^2 the elbow spans with q4 inside its soft limits [m^2].
  S elbow_d2_lo, elbow_d2_hi;
  S elbow_d2_at_lo4, elbow_d2_at_hi4;  ///< |w' - s|^2 with q4 at each soft limit [m^2]
  // Two-circle constants of the shoulder (h2, h3) and the wrist (h5, h6).
  S c23, c56;  ///< h2.h3, h5.h6
  V3<S> n23, n56;
  std::array<S, 7> lo{}, hi{};  ///< soft limits [rad]
  S degenerate;                 ///< |k x p| / |p| below this: the angle is free
  /// A joint up to this far outside its limit [rad], or an elbow reach measure down to
  /// -slack, counts as on the limit / at full stretch (TiagoIkConfig::slack_fraction).
  S slack{};
  S shoulder_slack{};  ///< the same for the shoulder's reach (gamma^2 / r^2: slack squared)
  /// h5 . h7 at q = 0 as +-1 when the axes of joints 5 and 7 are parallel there (q6 = 0 is
  /// the wrist singularity: R5 R6 R7 = rot(h5, q5 + wrist_sign q7)); 0 when they are not.
  S wrist_sign{};
};

/// x, or 0 when it is negative by no more than `slack` (rounding of a value that is 0).
template <class S>
S relaxed(S x, S slack) noexcept {
  return x < S(0) && !(x < -slack) ? S(0) : x;
}

/// The reach of a candidate: the smaller of its elbow's and its shoulder's, each relaxed by
/// its slack.
template <class S>
S combined_reach(const Geometry<S>& g, S elbow, S shoulder) noexcept {
  return math::min(relaxed(elbow, g.slack), relaxed(shoulder, g.shoulder_slack));
}

/// Midpoint of the common normal of two lines p_a + s h_a and p_b + t h_b (unit h).
template <class S>
V3<S> closest_point(const V3<S>& pa, const V3<S>& ha, const V3<S>& pb, const V3<S>& hb) noexcept {
  const V3<S> w = pa - pb;
  const S b = ha.dot(hb);
  const S d = ha.dot(w);
  const S e = hb.dot(w);
  const S den = S(1) - b * b;
  const S s = (b * e - d) / den;
  const S t = (e - b * d) / den;
  return (pa + ha * s + pb + hb * t) * math::from_double<S>(0.5);
}

template <class S>
Geometry<S> make_geometry(const ChainKinematics<S, 7>& chain) noexcept {
  Geometry<S> g{};
  std::array<math::Pose<S>, 8> f{};
  chain.frames(Joints<S>{}, f);
  for (std::size_t i = 0; i < 7; ++i) {
    g.h[i] = f[i].rotation * chain.axis(i);
    g.p[i] = f[i].translation;
    g.lo[i] = chain.lower(i);
    g.hi[i] = chain.upper(i);
  }
  g.shoulder = closest_point(g.p[1], g.h[1], g.p[2], g.h[2]);
  g.wrist = closest_point(g.p[4], g.h[4], g.p[5], g.h[5]);
  g.tool_rotation0 = f[7].rotation;
  g.tool_from_wrist = f[7].rotation.transpose() * (f[7].translation - g.wrist);
  // Any unit normal of h7 reads q7; take the one from the largest cross product.
  V3<S> v = g.h[6].cross(V3<S>(S(1), S(0), S(0)));
  const V3<S> v2 = g.h[6].cross(V3<S>(S(0), S(1), S(0)));
  if (v2.squaredNorm() > v.squaredNorm()) {
    v = v2;
  }
  g.v7 = v / math::norm(v);

  g.elbow = sp3_form(V3<S>(g.wrist - g.p[3]), V3<S>(g.shoulder - g.p[3]), g.h[3]);
  {
    // d^2 = 2 k0 - 2 rho cos(q4 - phi): its extremes over q4's limits (the ends, and phi or
    // phi + pi inside them).
    const S two_pi = S(2) * math::pi<S>();
    const S phi = g.elbow.form.phi;
    const S lo4 = chain.lower(3);
    const S hi4 = chain.upper(3);
    g.elbow_d2_at_lo4 = S(2) * (g.elbow.k0 - g.elbow.form.rho * math::cos(lo4 - phi));
    g.elbow_d2_at_hi4 = S(2) * (g.elbow.k0 - g.elbow.form.rho * math::cos(hi4 - phi));
    S c_max = math::max(math::cos(lo4 - phi), math::cos(hi4 - phi));
    S c_min = math::min(math::cos(lo4 - phi), math::cos(hi4 - phi));
    if (!(phi + two_pi * math::floor((hi4 - phi) / two_pi) < lo4)) {
      c_max = S(1);
    }
    if (!(phi + math::pi<S>() + two_pi * math::floor((hi4 - phi - math::pi<S>()) / two_pi) < lo4)) {
      c_min = S(-1);
    }
    g.elbow_d2_lo = S(2) * (g.elbow.k0 - g.elbow.form.rho * c_max);
    g.elbow_d2_hi = S(2) * (g.elbow.k0 - g.elbow.form.rho * c_min);
  }

  g.c23 = g.h[1].dot(g.h[2]);
  g.n23 = g.h[1].cross(g.h[2]);
  g.c56 = g.h[4].dot(g.h[5]);
  g.n56 = g.h[4].cross(g.h[5]);
  g.degenerate = math::from_double<S>(100.0 * math::ScalarTraits<S>::kEpsilon);
  const S c57 = g.h[4].dot(g.h[6]);
  const S aligned = math::from_double<S>(0.999999);
  g.wrist_sign = c57 > aligned ? S(1) : (c57 < -aligned ? S(-1) : S(0));
  return g;
}

/// One candidate answer for a fixed q1: joints wrapped into (or as near as possible to) the
/// soft limits, its smallest limit margin and its reach (both >= 0 when it is an exact,
/// in-limit solution), and the branch it belongs to.
template <class S>
struct Candidate {
  Joints<S> q{};
  S margin = S(0);  ///< min distance to a soft limit [rad]; < 0 outside
  S reach = S(0);   ///< min of the elbow and shoulder reach measures; < 0 out of reach
  std::uint8_t branch = 0;
  bool complete = true;  ///< false: q holds only q1; margin and reach bound the true ones
  /// |h5 x R567 h7|^2: the squared sine of the wrist's distance from its singularity (q6 = 0), 1
  /// when not evaluated.
  S wrist_sin2 = S(1);
  /// The figure every search step maximises: feasible exactly when >= 0.
  S score() const noexcept { return math::min(margin, reach); }
  bool feasible() const noexcept { return complete && !(margin < S(0)) && !(reach < S(0)); }
};

/// Wraps theta [rad] by 2 pi into [lo, hi] when it can be; otherwise to the side nearest
/// the range. Returns the wrapped value; `margin` gets its distance to the nearer limit.
template <class S>
S fit_to_limits(S theta, S lo, S hi, S& margin) noexcept {
  const S two_pi = S(2) * math::pi<S>();
  if (!(theta < lo) && !(hi < theta) && hi - lo < two_pi) {
    // Inside a range narrower than a turn: no shift can do better (the common case).
    margin = math::min(theta - lo, hi - theta);
    return theta;
  }
  S best = theta;
  S best_margin = math::min(theta - lo, hi - theta);
  const std::array<S, 2> shifted{theta - two_pi, theta + two_pi};
  for (const S t : shifted) {
    const S m = math::min(t - lo, hi - t);
    if (m > best_margin) {
      best = t;
      best_margin = m;
    }
  }
  margin = best_margin;
  return best;
}

/// What the elbow stage leaves for the rest: q1's rotation, the wrist centre with joint 1
/// undone, and the two elbow angles.
template <class S>
struct ElbowStage {
  M3<S> r1;
  V3<S> wrist_q1;  ///< w' = R1^T (w_target - p1) + p1 [m]
  std::array<S, 2> q4;
  S reach;  ///< 1 - |cos(q4 - phi)| demanded; < 0: the wrist centre is out of the elbow's reach
};

/// The elbow for q1 (circle-sphere on the constants of make_geometry): one acos for both
/// elbow angles, which the 4 branches of each share.
template <class S>
ElbowStage<S> elbow_stage(const Geometry<S>& g, const V3<S>& wrist_target, S q1) noexcept {
  ElbowStage<S> e;
  e.r1 = math::rotate_columns(M3<S>(M3<S>::Identity()), g.h[0], q1);
  e.wrist_q1 = e.r1.transpose() * V3<S>(wrist_target - g.p[0]) + g.p[0];
  const ReachAngles<S> q4 = sp3_form_angles(g.elbow, (e.wrist_q1 - g.shoulder).squaredNorm());
  e.q4 = q4.theta;
  e.reach = q4.reach;
  return e;
}

/// The shoulder's two (q2, q3) solutions for one elbow angle.
template <class S>
struct ShoulderStage {
  std::array<S, 2> q2, q3;
  S reach;
};

/// The shoulder pair (q2, q3) for the elbow angle q4: two solutions (`only` < 2: just that
/// one is computed, the other stays zero; the one-branch evaluations need no more).
template <class S>
ShoulderStage<S> shoulder_stage(const Geometry<S>& g, const ElbowStage<S>& e, S q4,
                                const Joints<S>& ref, std::size_t only = 2) noexcept {
  const V3<S> x4 = g.p[3] + math::rotate_vector(g.h[3], q4, V3<S>(g.wrist - g.p[3]));
  const V3<S> p1 = e.wrist_q1 - g.shoulder;  // rot(h2, -q2) p1 = rot(h3, q3) p2
  const V3<S> p2 = x4 - g.shoulder;
  const ReachPoints<S> c = sp2_circle_points(p1, p2, g.h[1], g.h[2], g.c23, g.n23);
  ShoulderStage<S> s{};
  s.reach = c.reach;
  for (std::size_t i = only < 2 ? only : 0; i < (only < 2 ? only + 1 : 2); ++i) {
    s.q2[i] = -sp1_circle_angle(p1, c.x[i], g.h[1], -ref[1], g.degenerate);
    s.q3[i] = sp1_circle_angle(p2, c.x[i], g.h[2], ref[2], g.degenerate);
  }
  return s;
}

/// The wrist's two (q5, q6, q7) solutions.
template <class S>
struct WristStage {
  std::array<S, 2> q5, q6, q7;
  S sin2;  ///< |h5 x R567 h7|^2, Candidate::wrist_sin2
};

/// At the wrist singularity only sigma = q5 + wrist_sign q7 is fixed (mod 2 pi): replaces
/// (q5, q7) by the split of their sigma inside both joints' soft limits nearest `ref` in
/// (q5, q7), or, when no split fits the limits, by the split nearest `ref`.
template <class S>
void split_wrist(const Geometry<S>& g, const Joints<S>& ref, S& q5, S& q7) noexcept {
  const S sg = g.wrist_sign;
  const S r = ref[4] + sg * ref[6];
  const S sigma = r + math::wrap_angle(S(q5 + sg * q7 - r));
  const S two_pi = S(2) * math::pi<S>();
  bool found = false;
  S best_d = S(0);
  S best5 = ref[4] + (sigma - r) / S(2);
  for (int m = -1; m <= 1; ++m) {
    const S sm = sigma + two_pi * S(m);
    // q7 = sg (sm - q5) inside [lo7, hi7] bounds q5 to sm - sg [lo7, hi7].
    const S a = sm - sg * g.lo[6];
    const S b = sm - sg * g.hi[6];
    const S lo = math::max(g.lo[4], math::min(a, b));
    const S hi = math::min(g.hi[4], math::max(a, b));
    if (hi < lo) {
      continue;
    }
    // The distance to ref along the line q5 + sg q7 = sm is least half way.
    const S x = math::clamp(S(ref[4] + (sm - r) / S(2)), lo, hi);
    const S d = math::square(x - ref[4]) + math::square(sg * (sm - x) - ref[6]);
    if (!found || d < best_d) {
      found = true;
      best_d = d;
      best5 = x;
      q7 = sg * (sm - x);
    }
  }
  if (!found) {
    q7 = sg * (sigma - best5);
  }
  q5 = best5;
}

/// The wrist (q5, q6, q7) for the rotation R567 the first four joints leave: two solutions
/// (`only` < 2: just that one). At the singularity (R567 h7 on h5, within `split_below`
/// as a sine; by default the subproblems' degeneracy) q5 and q7 are split by split_wrist.
template <class S>
WristStage<S> wrist_stage(const Geometry<S>& g, const M3<S>& r567, const Joints<S>& ref,
                          std::size_t only = 2, S split_below = S(-1)) noexcept {
  const V3<S> p1 = r567 * g.h[6];  // rot(h5, -q5) p1 = rot(h6, q6) h7
  const ReachPoints<S> c = sp2_circle_points(p1, g.h[6], g.h[4], g.h[5], g.c56, g.n56);
  WristStage<S> w{};
  const S sin2 = p1.cross(g.h[4]).squaredNorm();
  w.sin2 = sin2;
  const S below = split_below < S(0) ? g.degenerate : split_below;
  const bool split = g.wrist_sign != S(0) && !(sin2 > below * below * p1.squaredNorm());
  // On the singularity itself the circles of subproblem 2 touch, and the root of their
  // rounded gamma^2 would put q6 a square root of the rounding (1e-8) off it: q6 is the
  // aligned angle exactly (0, or pi when R567 h7 is on -h5), so that q7 takes the exact rest.
  const bool aligned = split && split_below < S(0);
  const S q6_aligned = p1.dot(g.h[4]) * g.wrist_sign > S(0) ? S(0) : math::pi<S>();
  const V3<S> target7 = r567 * g.v7;
  for (std::size_t i = only < 2 ? only : 0; i < (only < 2 ? only + 1 : 2); ++i) {
    w.q5[i] = -sp1_circle_angle(p1, c.x[i], g.h[4], -ref[4], g.degenerate);
    w.q6[i] = aligned ? q6_aligned : sp1_circle_angle(g.h[6], c.x[i], g.h[5], ref[5], g.degenerate);
    const M3<S> r56 = math::rotate_columns(
        math::rotate_columns(M3<S>(M3<S>::Identity()), g.h[4], w.q5[i]), g.h[5], w.q6[i]);
    w.q7[i] =
        sp1_circle_angle(g.v7, V3<S>(r56.transpose() * target7), g.h[6], ref[6], g.degenerate);
    if (split) {
      split_wrist(g, ref, w.q5[i], w.q7[i]);
    }
  }
  return w;
}

/// Wraps every joint into its limits (one within the slack outside is put on its limit)
/// and fills margin and reach.
template <class S>
void finish(const Geometry<S>& g, Candidate<S>& c, S reach) noexcept {
  S margin = S(0);
  for (std::size_t i = 0; i < 7; ++i) {
    c.q[i] = fit_to_limits(c.q[i], g.lo[i], g.hi[i], margin);
    if (margin < S(0) && !(margin < -g.slack)) {
      c.q[i] = math::clamp(c.q[i], g.lo[i], g.hi[i]);
      margin = S(0);
    }
    c.margin = i == 0 ? margin : math::min(c.margin, margin);
  }
  c.reach = reach;
}

/// Largest joint step between a and b [rad], the measure of a jump.
template <class S>
S max_step(const Joints<S>& a, const Joints<S>& b) noexcept {
  S m = S(0);
  for (std::size_t i = 0; i < 7; ++i) {
    m = math::max(m, math::abs(a[i] - b[i]));
  }
  return m;
}

/// Squared joint-space distance [rad^2], the measure "nearest to q_prev" uses.
template <class S>
S distance2(const Joints<S>& a, const Joints<S>& b) noexcept {
  S d = S(0);
  for (std::size_t i = 0; i < 7; ++i) {
    d += math::square(a[i] - b[i]);
  }
  return d;
}

/// The target as the closed form needs it.
template <class S>
struct WristTarget {
  V3<S> wrist;     ///< the wrist centre the target fixes [m]
  M3<S> rotation;  ///< R1...R7 = R_t R_tool0^T
};

/// The target pose as wrist centre and joint rotation, once per solve.
template <class S>
WristTarget<S> wrist_target(const Geometry<S>& g, const math::Pose<S>& target) noexcept {
  return WristTarget<S>{target.translation - target.rotation * g.tool_from_wrist,
                        target.rotation * g.tool_rotation0.transpose()};
}

/// R1 R2 R3 R4: the rotation joints 1-4 leave (r1 = R1 from the elbow stage).
template <class S>
M3<S> upper_arm_rotation(const Geometry<S>& g, const M3<S>& r1, S q2, S q3, S q4) noexcept {
  return math::rotate_columns(
      math::rotate_columns(math::rotate_columns(r1, g.h[1], q2), g.h[2], q3), g.h[3], q4);
}

/// The complete candidate of elbow solution `ie` and shoulder solution `is`, with wrist
/// solution `iw`, or (`iw_nearest` given) the wrist solution nearest `ref`, whose index it
/// receives. Branch bits: bit 0 picks the elbow solution, bit 1 the shoulder one, bit 2 the
/// wrist one.
template <class S>
Candidate<S> assemble(const Geometry<S>& g, const WristTarget<S>& t, S q1, const ElbowStage<S>& e,
                      std::size_t ie, const ShoulderStage<S>& sh, std::size_t is,
                      const Joints<S>& ref, std::size_t* iw_nearest, std::size_t iw,
                      S split_below = S(-1)) noexcept {
  const M3<S> r4 = upper_arm_rotation(g, e.r1, sh.q2[is], sh.q3[is], e.q4[ie]);
  const WristStage<S> w = wrist_stage(g, M3<S>(r4.transpose() * t.rotation), ref,
                                      iw_nearest != nullptr ? 2 : iw, split_below);
  if (iw_nearest != nullptr) {
    // Greedy: the wrist solution nearest the reference (each wraps into its limits first).
    S best = S(0);
    for (std::size_t i = 0; i < 2; ++i) {
      S m = S(0);
      const S d = math::square(fit_to_limits(w.q5[i], g.lo[4], g.hi[4], m) - ref[4]) +
                  math::square(fit_to_limits(w.q6[i], g.lo[5], g.hi[5], m) - ref[5]) +
                  math::square(fit_to_limits(w.q7[i], g.lo[6], g.hi[6], m) - ref[6]);
      if (i == 0 || d < best) {
        best = d;
        iw = i;
      }
    }
    *iw_nearest = iw;
  }
  Candidate<S> c;
  c.q = {q1, sh.q2[is], sh.q3[is], e.q4[ie], w.q5[iw], w.q6[iw], w.q7[iw]};
  c.branch = static_cast<std::uint8_t>(ie | (is << 1U) | (iw << 2U));
  c.wrist_sin2 = w.sin2;
  finish(g, c, combined_reach(g, e.reach, sh.reach));
  return c;
}

/// True when elbow solution `ie` is out of the elbow's reach or q4's limits: its 4 branches
/// are then cut at once, so solve_half costs next to nothing and is not a search step.
template <class S>
bool elbow_cut(const Geometry<S>& g, const ElbowStage<S>& e, std::size_t ie) noexcept {
  S m4 = S(0);
  fit_to_limits(e.q4[ie], g.lo[3], g.hi[3], m4);
  return relaxed(e.reach, g.slack) < S(0) || relaxed(m4, g.slack) < S(0);
}

/// The 4 branches of elbow solution `ie` at q1 (out[b] for b = ie, ie + 2, ie + 4, ie + 6),
/// given q1's elbow stage: half of a sample, the step a sliced search takes. `ref` resolves
/// the free angles at singularities. A subtree whose first joints already fail (elbow or
/// shoulder out of reach, q4 or q2/q3 outside the limits) is not finished: its candidates
/// keep complete = false and a score that bounds the true one from above, which is all the
/// scan and the ranking need. Returns the number of complete candidates.
template <class S>
int solve_half(const Geometry<S>& g, const WristTarget<S>& t, S q1, const ElbowStage<S>& e,
               std::size_t ie, const Joints<S>& ref,
               std::array<Candidate<S>, kBranches>& out) noexcept {
  const auto partial = [&](std::size_t first, std::size_t stride, S margin, S reach) {
    for (std::size_t b = first; b < kBranches; b += stride) {
      out[b].q[0] = q1;
      out[b].margin = margin;
      out[b].reach = reach;
      out[b].branch = static_cast<std::uint8_t>(b);
      out[b].complete = false;
    }
  };
  S m4 = S(0);
  const S q4 = fit_to_limits(e.q4[ie], g.lo[3], g.hi[3], m4);
  m4 = relaxed(m4, g.slack);
  if (relaxed(e.reach, g.slack) < S(0) || m4 < S(0)) {
    partial(ie, 2, m4, e.reach);
    return 0;
  }
  int complete = 0;
  const ShoulderStage<S> sh = shoulder_stage(g, e, e.q4[ie], ref);
  const S reach = combined_reach(g, e.reach, sh.reach);
  for (std::size_t is = 0; is < 2; ++is) {
    S m2 = S(0);
    S m3 = S(0);
    const S q2 = fit_to_limits(sh.q2[is], g.lo[1], g.hi[1], m2);
    const S q3 = fit_to_limits(sh.q3[is], g.lo[2], g.hi[2], m3);
    const S m = math::min(m4, math::min(relaxed(m2, g.slack), relaxed(m3, g.slack)));
    if (reach < S(0) || m < S(0)) {
      partial(ie | (is << 1U), 4, m, reach);
      continue;
    }
    const M3<S> r4 = upper_arm_rotation(g, e.r1, q2, q3, q4);
    const WristStage<S> w = wrist_stage(g, M3<S>(r4.transpose() * t.rotation), ref);
    for (std::size_t iw = 0; iw < 2; ++iw) {
      Candidate<S>& c = out[ie | (is << 1U) | (iw << 2U)];
      c.q = {q1, q2, q3, q4, w.q5[iw], w.q6[iw], w.q7[iw]};
      c.branch = static_cast<std::uint8_t>(ie | (is << 1U) | (iw << 2U));
      c.complete = true;
      c.wrist_sin2 = w.sin2;
      finish(g, c, reach);
      ++complete;
    }
  }
  return complete;
}

/// One branch at q1: what the 1-D searches evaluate.
/// `split_below` >= 0: the wrist is split (split_wrist) when within that sine of its
/// singularity, not only at it (the singular stage's near-singular answer).
template <class S>
Candidate<S> solve_branch(const Geometry<S>& g, const WristTarget<S>& t, S q1, std::uint8_t branch,
                          const Joints<S>& ref, S split_below = S(-1)) noexcept {
  const std::size_t ie = branch & 1U;
  const std::size_t is = (branch >> 1U) & 1U;
  const std::size_t iw = (branch >> 2U) & 1U;
  const ElbowStage<S> e = elbow_stage(g, t.wrist, q1);
  const ShoulderStage<S> sh = shoulder_stage(g, e, e.q4[ie], ref, is);
  return assemble(g, t, q1, e, ie, sh, is, ref, nullptr, iw, split_below);
}

/// Both wrist solutions of one arm branch (elbow and shoulder bits of `branch`) at q1: the
/// one of better score (the refinement of a pair whose wrist was never evaluated).
template <class S>
Candidate<S> solve_best_wrist(const Geometry<S>& g, const WristTarget<S>& t, S q1,
                              std::uint8_t branch, const Joints<S>& ref) noexcept {
  const std::size_t ie = branch & 1U;
  const std::size_t is = (branch >> 1U) & 1U;
  const ElbowStage<S> e = elbow_stage(g, t.wrist, q1);
  const ShoulderStage<S> sh = shoulder_stage(g, e, e.q4[ie], ref, is);
  const M3<S> r4 = upper_arm_rotation(g, e.r1, sh.q2[is], sh.q3[is], e.q4[ie]);
  const WristStage<S> w = wrist_stage(g, M3<S>(r4.transpose() * t.rotation), ref);
  Candidate<S> best;
  for (std::size_t iw = 0; iw < 2; ++iw) {
    Candidate<S> c;
    c.q = {q1, sh.q2[is], sh.q3[is], e.q4[ie], w.q5[iw], w.q6[iw], w.q7[iw]};
    c.branch = static_cast<std::uint8_t>(ie | (is << 1U) | (iw << 2U));
    c.wrist_sin2 = w.sin2;
    finish(g, c, combined_reach(g, e.reach, sh.reach));
    if (iw == 0 || c.score() > best.score()) {
      best = c;
    }
  }
  return best;
}

/// The branch nearest `ref`, chosen stage by stage (elbow, then shoulder, then wrist): one
/// branch's work. Exact for small steps, where the nearest branch is the one `ref` is on.
/// Out of line so that its stages are not in the caller's frame, which every deeper stage
/// stacks on (docs/targets.md, the tick's stack bound).
template <class S>
[[gnu::noinline]] Candidate<S> solve_nearest(const Geometry<S>& g, const WristTarget<S>& t, S q1,
                                             const Joints<S>& ref) noexcept {
  const ElbowStage<S> e = elbow_stage(g, t.wrist, q1);
  S m = S(0);
  const std::size_t ie = math::abs(fit_to_limits(e.q4[1], g.lo[3], g.hi[3], m) - ref[3]) <
                                 math::abs(fit_to_limits(e.q4[0], g.lo[3], g.hi[3], m) - ref[3])
                             ? 1U
                             : 0U;
  const ShoulderStage<S> sh = shoulder_stage(g, e, e.q4[ie], ref);
  std::size_t is = 0;
  S best = S(0);
  for (std::size_t i = 0; i < 2; ++i) {
    const S d = math::square(fit_to_limits(sh.q2[i], g.lo[1], g.hi[1], m) - ref[1]) +
                math::square(fit_to_limits(sh.q3[i], g.lo[2], g.hi[2], m) - ref[2]);
    if (i == 0 || d < best) {
      best = d;
      is = i;
    }
  }
  std::size_t iw = 0;
  return assemble(g, t, q1, e, ie, sh, is, ref, &iw, iw);
}

/// Whether some q1 in its range brings the wrist centre into the elbow's reach.
template <class S>
struct ElbowReach {
  bool reachable;
  S best_q1;       ///< unreachable: the q1 that misses least
  S a, r, theta0;  ///< |w' - s|^2 = a - 2 r cos(q1 - theta0) [m^2]
};

template <class S>
ElbowReach<S> band_reach(const Geometry<S>& g, const V3<S>& point, S band_lo, S band_hi) noexcept;

/// Where the elbow can reach over q1's range: |w' - s|^2 = A - 2 R cos(q1 - theta0) in
/// closed form, against the elbow's band [2 (k4 - rho), 2 (k4 + rho)]. When the band is
/// missed for every q1 the target is out of reach whatever the other joints do. Out of line
/// for the same reason as solve_nearest.
template <class S>
[[gnu::noinline]] ElbowReach<S> elbow_reach(const Geometry<S>& g,
                                            const V3<S>& wrist_target) noexcept {
  return band_reach(g, wrist_target, S(2) * (g.elbow.k0 - g.elbow.form.rho),
                    S(2) * (g.elbow.k0 + g.elbow.form.rho));
}

/// Whether some q1 in its range puts `point` at a squared distance from the shoulder (with
/// joint 1 undone) inside [band_lo, band_hi] [m^2]: elbow_reach's closed form for any band.
template <class S>
ElbowReach<S> band_reach(const Geometry<S>& g, const V3<S>& point, S band_lo, S band_hi) noexcept {
  const V3<S>& h = g.h[0];
  const V3<S>& wrist_target = point;
  const V3<S> u = wrist_target - g.p[0];
  const V3<S> v = g.shoulder - g.p[0];
  const S hu = h.dot(u);
  const S hv = h.dot(v);
  const S a = u.squaredNorm() + v.squaredNorm() - S(2) * hu * hv;
  const S b = u.dot(V3<S>(v - h * hv));
  const S c = u.dot(h.cross(v));
  const HarmonicForm<S> f = harmonic_form(b, c);  // R cos(q1 - theta0)
  const S r = f.rho;
  const S theta0 = f.phi;
  // Extremes of cos(q1 - theta0) over [lo, hi]: the ends, and theta0 (+pi) when inside.
  const S lo = g.lo[0];
  const S hi = g.hi[0];
  S cos_max = math::cos(lo - theta0);
  S at_max = lo;
  S cos_min = cos_max;
  S at_min = lo;
  const S c_hi = math::cos(hi - theta0);
  if (c_hi > cos_max) {
    cos_max = c_hi;
    at_max = hi;
  }
  if (c_hi < cos_min) {
    cos_min = c_hi;
    at_min = hi;
  }
  const S two_pi = S(2) * math::pi<S>();
  const S peak = theta0 + two_pi * math::floor((hi - theta0) / two_pi);  // <= hi
  if (peak >= lo) {
    cos_max = S(1);
    at_max = peak;
  }
  const S trough =
      theta0 + math::pi<S>() + two_pi * math::floor((hi - theta0 - math::pi<S>()) / two_pi);
  if (trough >= lo) {
    cos_min = S(-1);
    at_min = trough;
  }
  const S d2_min = a - S(2) * r * cos_max;
  const S d2_max = a - S(2) * r * cos_min;
  if (d2_min > band_hi) {
    return {false, at_max, a, r, theta0};  // too far for every q1: the q1 that comes nearest
  }
  if (d2_max < band_lo) {
    return {false, at_min, a, r, theta0};  // too close for every q1
  }
  return {true, at_max, a, r, theta0};
}

/// What an answer that does not solve the target can prove (the status it may claim).
enum class Unreachable : std::uint8_t {
  kUnproven,  ///< some in-limit configuration might reach it: the search gave up
  kPose,      ///< the wrist centre it fixes is beyond the elbow (q4 in limits) for every q1
  kPosition,  ///< and the position too: no wrist centre within the tool length of it is reachable
};

/// The proof, in closed form: the wrist centre against the elbow's in-limit band, and the
/// tool point against that band widened by the wrist-to-tool length.
template <class S>
Unreachable prove_unreachable(const Geometry<S>& g, const WristTarget<S>& t,
                              const V3<S>& position) noexcept {
  if (band_reach(g, t.wrist, g.elbow_d2_lo, g.elbow_d2_hi).reachable) {
    return Unreachable::kUnproven;
  }
  const S tool = math::norm(g.tool_from_wrist);
  const S lo = math::max(S(0), S(math::sqrt(g.elbow_d2_lo) - tool));
  const S hi = math::sqrt(g.elbow_d2_hi) + tool;
  return band_reach(g, position, lo * lo, hi * hi).reachable ? Unreachable::kPose
                                                             : Unreachable::kPosition;
}

}  // namespace teleop::kinematics::tiago_ik_detail
