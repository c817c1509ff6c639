#pragma once
// The closed-form S-R-S solver in the arm angle psi (Shimizu et al. 2008, written on the
// subproblem kernel so that it serves any S-R-S axis layout and the G1's S-R-S model):
//   1. wrist centre from the target; the elbow joint from |S - W| (subproblem 3): <= 2;
//   2. every shoulder rotation that puts the wrist there is rot(u_sw, psi) R_ref, so the
//      shoulder and wrist rotations are harmonic in psi;
//   3. each joint limit is a harmonic equation in psi (spherical_triple.hpp); its roots
//      split the circle into arcs on which every branch is either feasible or not;
//   4. per branch (elbow x shoulder x wrist sign = 8), psi is the feasible value nearest
//      the previous arm angle; the branch whose joints are nearest q_prev wins.
// Bounded work: at most 2 x 12 harmonic equations, 2 x 25 arcs, 8 branches; no iteration.

#include <array>
#include <cstddef>

#include "firmware/kinematics/detail/arm_angle_arcs.hpp"
#include "firmware/kinematics/detail/spherical_triple.hpp"
#include "firmware/kinematics/detail/srs_geometry.hpp"
#include "firmware/kinematics/subproblems.hpp"

namespace teleop::kinematics::detail {

/// One candidate answer of the S-R-S closed form.
template <class S>
struct SrsCandidate {
  std::array<S, 7> q{};        ///< [rad], inside the limits when `feasible`
  S cost = S(0);               ///< squared joint distance to q_prev [rad^2]
  bool feasible = false;       ///< every joint inside its limits with the pose exact
  bool position_exact = true;  ///< the wrist centre is reachable (elbow inside its limits)
};

/// Per-target data of one elbow branch.
template <class S>
struct ElbowBranch {
  bool valid = false;
  bool exact = true;  ///< the elbow angle reaches |S - W| within its limits
  S q4 = S(0);
  HarmonicRotation<S> shoulder;  ///< rot(h1,q1) rot(h2,q2) rot(h3,q3) as a function of psi
  HarmonicRotation<S> wrist;     ///< rot(h5,q5) rot(h6,q6) rot(h7,q7) as a function of psi
  std::array<Harmonic<S>, 5> shoulder_forms{};
  std::array<Harmonic<S>, 5> wrist_forms{};
  S psi_prev = S(0);      ///< arm angle of q_prev's shoulder against this branch's reference
  S psi_prev_cos = S(1);  ///< cos(psi_prev), sin(psi_prev): read off directly, no trig
  S psi_prev_sin = S(0);
};

/// Everything solve() derives from one target before choosing.
template <class S>
struct SrsSetup {
  std::array<ElbowBranch<S>, 2> elbow{};
};

template <class S>
class SrsCore {
 public:
  using Joints = std::array<S, 7>;
  /// 2 limits x 6 joints, 2 roots each.
  static constexpr std::size_t kMaxRoots = 24;

  SrsCore(const SrsGeometry<S>& g, const Joints& lower, const Joints& upper) noexcept
      : g_(g),
        lower_(lower),
        upper_(upper),
        shoulder_(g.axis[0], g.axis[1], g.axis[2], {lower[0], lower[1], lower[2]},
                  {upper[0], upper[1], upper[2]}),
        wrist_(g.axis[4], g.axis[5], g.axis[6], {lower[4], lower[5], lower[6]},
               {upper[4], upper[5], upper[6]}) {}

  /// Steps 1-2 for `target` (tool pose in the chain base frame).
  SrsSetup<S> setup(const math::Pose<S>& target, const Joints& q_prev) const noexcept {
    SrsSetup<S> out;
    const math::Mat3<S> q_rot = target.rotation * g_.tool.rotation.transpose();
    const math::Vec3<S> w_target =
        target.translation - q_rot * math::Vec3<S>(g_.tool.translation - g_.wrist);
    const math::Vec3<S> w = w_target - g_.shoulder;
    const S w_len = math::norm(w);
    const S tiny = math::from_double<S>(1e3 * math::ScalarTraits<S>::kEpsilon);
    const math::Vec3<S> w_hat = w_len > tiny ? math::Vec3<S>(w / w_len) : fallback_direction();
    const auto sp3 =
        sp3_circle_sphere(math::Vec3<S>(g_.wrist - g_.elbow), math::Vec3<S>(g_.shoulder - g_.elbow),
                          g_.axis[3], w_len, tiny);
    const math::Mat3<S> r_prev = math::axis_angle_to_matrix(g_.axis[0], q_prev[0]) *
                                 math::axis_angle_to_matrix(g_.axis[1], q_prev[1]) *
                                 math::axis_angle_to_matrix(g_.axis[2], q_prev[2]);
    for (std::size_t i = 0; i < sp3.count && i < 2; ++i) {
      ElbowBranch<S>& e = out.elbow[i];
      e.valid = true;
      e.exact = !sp3.least_squares;
      e.q4 = fit_joint(sp3.theta[i], 3, q_prev[3]);
      if (e.q4 < lower_[3] || upper_[3] < e.q4) {
        e.q4 = math::clamp(e.q4, lower_[3], upper_[3]);
        e.exact = false;
      }
      const math::Mat3<S> r4 = math::axis_angle_to_matrix(g_.axis[3], e.q4);
      const math::Vec3<S> v = (g_.elbow - g_.shoulder) + r4 * (g_.wrist - g_.elbow);
      const math::Mat3<S> r_ref = rotation_between(math::Vec3<S>(v / math::norm(v)), w_hat);
      const math::Mat3<S> ux = skew(w_hat);
      const math::Mat3<S> ux2 = ux * ux;
      e.shoulder.a = ux * r_ref;
      e.shoulder.b = -(ux2 * r_ref);
      e.shoulder.c = r_ref + ux2 * r_ref;
      const math::Mat3<S> r4t = r4.transpose();
      e.wrist.a = r4t * e.shoulder.a.transpose() * q_rot;
      e.wrist.b = r4t * e.shoulder.b.transpose() * q_rot;
      e.wrist.c = r4t * e.shoulder.c.transpose() * q_rot;
      e.shoulder_forms = shoulder_.forms(e.shoulder);
      e.wrist_forms = wrist_.forms(e.wrist);
      // psi maximising tr(rot(u, psi) R_ref R_prev^T): the self-motion nearest q_prev's
      // shoulder, defined even when the elbow is straight.
      const math::Mat3<S> p = r_ref * r_prev.transpose();
      const S s1 = w_hat.x() * (p(1, 2) - p(2, 1)) + w_hat.y() * (p(2, 0) - p(0, 2)) +
                   w_hat.z() * (p(0, 1) - p(1, 0));
      const S c1 = p.trace() - w_hat.dot(p * w_hat);
      e.psi_prev = math::atan2(s1, c1);
      const S r = math::sqrt(s1 * s1 + c1 * c1);
      if (r > tiny) {
        e.psi_prev_cos = c1 / r;
        e.psi_prev_sin = s1 / r;
      }
    }
    return out;
  }

  /// The branch (elbow index, shoulder sign, wrist sign) evaluated at arm angle psi.
  /// `violation`, when given, receives the total limit violation [rad] before clamping.
  /// `sin_psi`/`cos_psi`, when given, spare the two trigonometric calls.
  SrsCandidate<S> evaluate(const ElbowBranch<S>& e, S psi, S sigma_s, S sigma_w,
                           const Joints& q_prev, S* violation = nullptr, const S* sin_psi = nullptr,
                           const S* cos_psi = nullptr) const noexcept {
    const S sn = sin_psi != nullptr ? *sin_psi : math::sin(psi);
    const S cs = cos_psi != nullptr ? *cos_psi : math::cos(psi);
    const TripleForms<S> ps = forms_at(e.shoulder_forms, sn, cs);
    const TripleForms<S> pw = forms_at(e.wrist_forms, sn, cs);
    const S mid_s = shoulder_.middle_angle(ps, sigma_s, q_prev[1]);
    const S mid_w = wrist_.middle_angle(pw, sigma_w, q_prev[5]);
    SrsCandidate<S> c;
    const std::array<S, 3> a = shoulder_.angles(e.shoulder.at(sn, cs), ps, sigma_s,
                                                {q_prev[0], q_prev[1], q_prev[2]}, mid_s);
    const std::array<S, 3> b =
        wrist_.angles(e.wrist.at(sn, cs), pw, sigma_w, {q_prev[4], q_prev[5], q_prev[6]}, mid_w);
    c.q = {a[0], a[1], a[2], e.q4, b[0], b[1], b[2]};
    c.position_exact = e.exact;
    c.feasible = e.exact;
    const S slack = math::from_double<S>(1e2 * math::ScalarTraits<S>::kEpsilon);
    S viol = S(0);
    for (std::size_t i = 0; i < 7; ++i) {
      if (c.q[i] < lower_[i] - slack || upper_[i] + slack < c.q[i]) {
        c.feasible = false;
      }
      viol += math::max(S(0), lower_[i] - c.q[i]) + math::max(S(0), c.q[i] - upper_[i]);
      c.q[i] = math::clamp(c.q[i], lower_[i], upper_[i]);
      c.cost += math::square(c.q[i] - q_prev[i]);
    }
    if (violation != nullptr) {
      *violation = viol;
    }
    return c;
  }

  /// q_prev's own branch (elbow nearest q_prev's, shoulder and wrist signs of q_prev) at
  /// psi = psi_prev: the fast path of continuous tracking, one evaluation. `feasible` is
  /// false when that branch is not feasible there; with `clamp_infeasible` that branch is
  /// evaluated anyway (the elbow nearest q_prev's even when clamped) and its joints clamped
  /// into the limits (G1's corrected-target steps).
  SrsCandidate<S> previous_branch_at_previous_psi(const SrsSetup<S>& s, const Joints& q_prev,
                                                  bool clamp_infeasible = false) const noexcept {
    const ElbowBranch<S>* e = nullptr;
    for (const ElbowBranch<S>& b : s.elbow) {
      if (b.valid && (b.exact || clamp_infeasible) &&
          (e == nullptr || math::abs(b.q4 - q_prev[3]) < math::abs(e->q4 - q_prev[3]))) {
        e = &b;
      }
    }
    if (e == nullptr) {
      return SrsCandidate<S>{};
    }
    const S sigma_s = shoulder_.branch_of(q_prev[1]);
    const S sigma_w = wrist_.branch_of(q_prev[5]);
    const S sn = e->psi_prev_sin;
    const S cs = e->psi_prev_cos;
    if (clamp_infeasible) {
      return evaluate(*e, e->psi_prev, sigma_s, sigma_w, q_prev, nullptr, &sn, &cs);
    }
    if (!shoulder_.feasible(forms_at(e->shoulder_forms, sn, cs), sigma_s) ||
        !wrist_.feasible(forms_at(e->wrist_forms, sn, cs), sigma_w)) {
      return SrsCandidate<S>{};
    }
    return evaluate(*e, e->psi_prev, sigma_s, sigma_w, q_prev, nullptr, &sn, &cs);
  }

  /// The full choice (steps 3-4): every branch at its feasible psi nearest psi_prev.
  /// Shoulder and wrist arcs are found separately (each triple's feasibility changes only
  /// at its own <= 12 roots) and merged. Angles travel as unit vectors (cos, sin) so that
  /// the roots, the arc midpoints and the chosen psi cost square roots, not trigonometry.
  SrsCandidate<S> best_in_intervals(const SrsSetup<S>& s, const Joints& q_prev) const noexcept {
    SrsCandidate<S> best;
    for (const ElbowBranch<S>& e : s.elbow) {
      if (!e.valid || !e.exact) {
        continue;
      }
      const UnitAngle<S> prev = unit_angle(e.psi_prev_cos, e.psi_prev_sin);
      const TripleArcs<S> sh = triple_arcs(shoulder_, e.shoulder_forms, prev);
      const TripleArcs<S> wr = triple_arcs(wrist_, e.wrist_forms, prev);
      // Merge: after passing root k of a triple, that triple is on its arc k; before the
      // first root it is on its last (wrapping) arc.
      std::array<UnitAngle<S>, kMaxRoots> roots{};
      std::array<std::uint8_t, kMaxRoots> flags{};
      std::size_t n = 0;
      std::size_t i = 0;
      std::size_t j = 0;
      std::size_t arc_s = sh.n == 0 ? 0 : sh.n - 1;
      std::size_t arc_w = wr.n == 0 ? 0 : wr.n - 1;
      while (i < sh.n || j < wr.n) {
        if (j >= wr.n || (i < sh.n && sh.roots[i].key <= wr.roots[j].key)) {
          roots[n] = sh.roots[i];
          arc_s = i++;
        } else {
          roots[n] = wr.roots[j];
          arc_w = j++;
        }
        flags[n++] = combine_flags(sh.flags[arc_s], wr.flags[arc_w]);
      }
      std::size_t prev_arc = 0;
      if (n == 0) {
        flags[0] = combine_flags(sh.flags[0], wr.flags[0]);
      } else {
        for (std::size_t k = 0; k < n; ++k) {
          if (in_arc(prev.key, roots[k].key, roots[k + 1 < n ? k + 1 : 0].key, n == 1)) {
            prev_arc = k;
          }
        }
      }
      std::array<SideMemo, 4> memo{};  // shoulder +, shoulder -, wrist +, wrist -
      for (std::uint8_t combo = 0; combo < 4; ++combo) {
        const auto bit = static_cast<std::uint8_t>(1U << combo);
        UnitAngle<S> psi = prev;
        bool found = (flags[prev_arc] & bit) != 0;
        if (!found && n > 0) {
          found = nearest_feasible_end(prev, roots, n, flags, bit, psi);
        }
        if (found) {
          consider(best, evaluate_memo(e, psi, combo, q_prev, memo, best));
        }
      }
    }
    return best;
  }

  /// Every branch (index = elbow x 4 + shoulder sign bit 0 + wrist sign bit 1, as in
  /// branch_at_offset) at its own feasible psi nearest psi_prev (best_in_intervals' choice
  /// per branch, without its pruning), or, when that branch has no feasible psi, at psi_prev
  /// clamped into the limits (`feasible` false). G1's ranked seeds.
  void branch_candidates(const SrsSetup<S>& s, const Joints& q_prev,
                         std::array<SrsCandidate<S>, 8>& out) const noexcept {
    for (std::size_t ei = 0; ei < 2; ++ei) {
      const ElbowBranch<S>& e = s.elbow[ei];
      if (!e.valid) {
        for (std::size_t combo = 0; combo < 4; ++combo) {
          out[ei * 4 + combo] = SrsCandidate<S>{};
          out[ei * 4 + combo].q = q_prev;
        }
        continue;
      }
      const UnitAngle<S> prev = unit_angle(e.psi_prev_cos, e.psi_prev_sin);
      std::array<UnitAngle<S>, kMaxRoots> roots{};
      std::array<std::uint8_t, kMaxRoots> flags{};
      std::size_t n = 0;
      std::size_t prev_arc = 0;
      if (e.exact) {
        const TripleArcs<S> sh = triple_arcs(shoulder_, e.shoulder_forms, prev);
        const TripleArcs<S> wr = triple_arcs(wrist_, e.wrist_forms, prev);
        std::size_t i = 0;
        std::size_t j = 0;
        std::size_t arc_s = sh.n == 0 ? 0 : sh.n - 1;
        std::size_t arc_w = wr.n == 0 ? 0 : wr.n - 1;
        while (i < sh.n || j < wr.n) {
          if (j >= wr.n || (i < sh.n && sh.roots[i].key <= wr.roots[j].key)) {
            roots[n] = sh.roots[i];
            arc_s = i++;
          } else {
            roots[n] = wr.roots[j];
            arc_w = j++;
          }
          flags[n++] = combine_flags(sh.flags[arc_s], wr.flags[arc_w]);
        }
        if (n == 0) {
          flags[0] = combine_flags(sh.flags[0], wr.flags[0]);
        } else {
          for (std::size_t k = 0; k < n; ++k) {
            if (in_arc(prev.key, roots[k].key, roots[k + 1 < n ? k + 1 : 0].key, n == 1)) {
              prev_arc = k;
            }
          }
        }
      }
      for (std::uint8_t combo = 0; combo < 4; ++combo) {
        const auto bit = static_cast<std::uint8_t>(1U << combo);
        UnitAngle<S> psi = prev;
        bool found = e.exact && (flags[prev_arc] & bit) != 0;
        if (e.exact && !found && n > 0) {
          found = nearest_feasible_end(prev, roots, n, flags, bit, psi);
        }
        if (!found) {
          psi = prev;
        }
        const S sigma_s = (combo & 1U) == 0 ? S(1) : S(-1);
        const S sigma_w = (combo & 2U) == 0 ? S(1) : S(-1);
        SrsCandidate<S> c = evaluate(e, S(0), sigma_s, sigma_w, q_prev, nullptr, &psi.s, &psi.c);
        c.feasible = c.feasible && found;
        out[ei * 4 + combo] = c;
      }
    }
  }

  /// When no branch is feasible anywhere: the branch and psi (from a fixed set of 16 around
  /// psi_prev) whose joints violate the limits least, clamped, then nearest q_prev.
  SrsCandidate<S> least_violating(const SrsSetup<S>& s, const Joints& q_prev) const noexcept {
    SrsCandidate<S> best;
    S best_violation = S(0);
    bool have = false;
    for (const ElbowBranch<S>& e : s.elbow) {
      if (!e.valid) {
        continue;
      }
      for (int k = 0; k < 16; ++k) {
        const S psi = math::wrap_angle(e.psi_prev + S(k) * math::pi<S>() / S(8));
        for (int b = 0; b < 4; ++b) {
          const S sigma_s = (b & 1) == 0 ? S(1) : S(-1);
          const S sigma_w = (b & 2) == 0 ? S(1) : S(-1);
          S viol = S(0);
          const SrsCandidate<S> c = evaluate(e, psi, sigma_s, sigma_w, q_prev, &viol);
          if (!have || viol < best_violation || (!(best_violation < viol) && c.cost < best.cost)) {
            best = c;
            best_violation = viol;
            have = true;
          }
        }
      }
    }
    return best;
  }

  /// Branch `index` (0..7: elbow = index / 4, shoulder sign bit 0, wrist sign bit 1) at arm
  /// angle psi_prev + offset, clamped into the limits (G1 seeds); `feasible` says whether
  /// clamping was needed. An invalid elbow gives an infeasible candidate at q_prev.
  SrsCandidate<S> branch_at_offset(const SrsSetup<S>& s, int index, S offset,
                                   const Joints& q_prev) const noexcept {
    const ElbowBranch<S>& e = s.elbow[static_cast<std::size_t>(index / 4)];
    if (!e.valid) {
      SrsCandidate<S> c;
      c.q = q_prev;
      return c;
    }
    return evaluate(e, math::wrap_angle(e.psi_prev + offset), (index & 1) == 0 ? S(1) : S(-1),
                    (index & 2) == 0 ? S(1) : S(-1), q_prev);
  }

 private:
  static void consider(SrsCandidate<S>& best, const SrsCandidate<S>& c) noexcept {
    if (c.feasible && (!best.feasible || c.cost < best.cost)) {
      best = c;
    }
  }

  // One triple's angles at one psi, kept for the other sign combination that shares them
  // (combinations landing on the same psi, often psi_prev, share a shoulder or a wrist).
  struct SideMemo {
    bool valid = false;
    S c = S(0);
    S s = S(0);
    std::array<S, 3> t{};
  };

  // evaluate() for best_in_intervals: memoised sides, and the elbow plus the two middle
  // joints as a lower bound on the cost that drops a branch before its atan2 calls.
  SrsCandidate<S> evaluate_memo(const ElbowBranch<S>& e, const UnitAngle<S>& psi,
                                std::uint8_t combo, const Joints& q_prev,
                                std::array<SideMemo, 4>& memo,
                                const SrsCandidate<S>& best) const noexcept {
    const std::size_t is = (combo & 1U) == 0 ? 0 : 1;
    const std::size_t iw = (combo & 2U) == 0 ? 2 : 3;
    const S sigma_s = is == 0 ? S(1) : S(-1);
    const S sigma_w = iw == 2 ? S(1) : S(-1);
    SideMemo& ms = memo[is];
    SideMemo& mw = memo[iw];
    const bool have_s = ms.valid && ms.c == psi.c && ms.s == psi.s;
    const bool have_w = mw.valid && mw.c == psi.c && mw.s == psi.s;
    TripleForms<S> ps{};
    TripleForms<S> pw{};
    S mid_s = have_s ? ms.t[1] : S(0);
    S mid_w = have_w ? mw.t[1] : S(0);
    if (!have_s) {
      ps = forms_at(e.shoulder_forms, psi.s, psi.c);
      mid_s = shoulder_.middle_angle(ps, sigma_s, q_prev[1]);
    }
    if (!have_w) {
      pw = forms_at(e.wrist_forms, psi.s, psi.c);
      mid_w = wrist_.middle_angle(pw, sigma_w, q_prev[5]);
    }
    SrsCandidate<S> c;
    if (best.feasible && !(math::square(math::clamp(mid_s, lower_[1], upper_[1]) - q_prev[1]) +
                               math::square(e.q4 - q_prev[3]) +
                               math::square(math::clamp(mid_w, lower_[5], upper_[5]) - q_prev[5]) <
                           best.cost)) {
      return c;
    }
    if (!have_s) {
      ms.t = shoulder_.angles(e.shoulder.at(psi.s, psi.c), ps, sigma_s,
                              {q_prev[0], q_prev[1], q_prev[2]}, mid_s);
      ms.c = psi.c;
      ms.s = psi.s;
      ms.valid = true;
    }
    if (!have_w) {
      mw.t = wrist_.angles(e.wrist.at(psi.s, psi.c), pw, sigma_w, {q_prev[4], q_prev[5], q_prev[6]},
                           mid_w);
      mw.c = psi.c;
      mw.s = psi.s;
      mw.valid = true;
    }
    c.q = {ms.t[0], ms.t[1], ms.t[2], e.q4, mw.t[0], mw.t[1], mw.t[2]};
    c.position_exact = e.exact;
    c.feasible = e.exact;
    const S slack = math::from_double<S>(1e2 * math::ScalarTraits<S>::kEpsilon);
    for (std::size_t i = 0; i < 7; ++i) {
      if (c.q[i] < lower_[i] - slack || upper_[i] + slack < c.q[i]) {
        c.feasible = false;
      }
      c.q[i] = math::clamp(c.q[i], lower_[i], upper_[i]);
      c.cost += math::square(c.q[i] - q_prev[i]);
    }
    return c;
  }

  S fit_joint(S t, std::size_t j, S prev) const noexcept {
    const S two_pi = S(2) * math::pi<S>();
    S best = t;
    S best_cost = S(0);
    for (int k = -1; k <= 1; ++k) {
      const S c = t + S(k) * two_pi;
      const S out = c < lower_[j] ? lower_[j] - c : (upper_[j] < c ? c - upper_[j] : S(0));
      const S cost = out * math::from_double<S>(1e3) + math::abs(c - prev);
      if (k == -1 || cost < best_cost) {
        best = c;
        best_cost = cost;
      }
    }
    return best;
  }

  static math::Mat3<S> skew(const math::Vec3<S>& u) noexcept {
    math::Mat3<S> m;
    m << S(0), -u.z(), u.y(), u.z(), S(0), -u.x(), -u.y(), u.x(), S(0);
    return m;
  }

  static math::Vec3<S> fallback_direction() noexcept { return math::Vec3<S>(S(1), S(0), S(0)); }

  // A rotation taking unit a to unit b. Minimal (Rodrigues) when they are within 90 deg; else
  // a half turn about an axis perpendicular to a first, so no division by a small 1 + a.b.
  static math::Mat3<S> rotation_between(const math::Vec3<S>& a, const math::Vec3<S>& b) noexcept {
    if (a.dot(b) >= S(0)) {
      return minimal_rotation(a, b);
    }
    // Axis perpendicular to a: cross with the basis vector least aligned with a.
    int i = 0;
    for (int j = 1; j < 3; ++j) {
      if (math::abs(a(j)) < math::abs(a(i))) {
        i = j;
      }
    }
    const math::Vec3<S> basis = math::Vec3<S>::Unit(i);
    math::Vec3<S> n = a.cross(basis);
    n = n / math::norm(n);
    const math::Mat3<S> half_turn = S(2) * n * n.transpose() - math::Mat3<S>::Identity();
    return minimal_rotation(math::Vec3<S>(-a), b) * half_turn;
  }

  static math::Mat3<S> minimal_rotation(const math::Vec3<S>& a, const math::Vec3<S>& b) noexcept {
    const math::Vec3<S> k = a.cross(b);
    const S c = a.dot(b);
    const math::Mat3<S> kx = skew(k);
    return math::Mat3<S>::Identity() + kx + kx * kx / (S(1) + c);
  }

  SrsGeometry<S> g_;
  Joints lower_{};
  Joints upper_{};
  SphericalTriple<S> shoulder_;
  SphericalTriple<S> wrist_;
};

}  // namespace teleop::kinematics::detail
