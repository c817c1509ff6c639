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

#include "firmware/kinematics/detail/spherical_triple.hpp"
#include "firmware/kinematics/detail/srs_geometry.hpp"
#include "firmware/kinematics/subproblems.hpp"

namespace teleop::kinematics::detail {

/// One candidate answer of the S-R-S closed form.
template <class S>
struct SrsCandidate {
  std::array<S, 7> q{};        ///< [rad], inside the limits when `feasible`
  S psi = S(0);                ///< arm angle [rad] against this target's reference plane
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
  S psi_prev = S(0);  ///< arm angle of q_prev's shoulder against this branch's reference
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
    }
    return out;
  }

  /// The branch (elbow index, shoulder sign, wrist sign) evaluated at arm angle psi.
  /// `violation`, when given, receives the total limit violation [rad] before clamping.
  SrsCandidate<S> evaluate(const ElbowBranch<S>& e, S psi, S sigma_s, S sigma_w,
                           const Joints& q_prev, S* violation = nullptr) const noexcept {
    const S sn = math::sin(psi);
    const S cs = math::cos(psi);
    const math::Mat3<S> m = e.shoulder.at(sn, cs);
    const math::Mat3<S> mw = e.wrist.at(sn, cs);
    const TripleForms<S> ps = at(e.shoulder_forms, sn, cs);
    const TripleForms<S> pw = at(e.wrist_forms, sn, cs);
    const std::array<S, 3> a = shoulder_.angles(m, ps, sigma_s, {q_prev[0], q_prev[1], q_prev[2]});
    const std::array<S, 3> b = wrist_.angles(mw, pw, sigma_w, {q_prev[4], q_prev[5], q_prev[6]});
    SrsCandidate<S> c;
    c.q = {a[0], a[1], a[2], e.q4, b[0], b[1], b[2]};
    c.psi = psi;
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

  /// The best feasible candidate at psi = psi_prev of each elbow branch (the fast path of
  /// continuous tracking); `feasible` is false when no branch is feasible there.
  SrsCandidate<S> best_at_previous(const SrsSetup<S>& s, const Joints& q_prev) const noexcept {
    SrsCandidate<S> best;
    for (const ElbowBranch<S>& e : s.elbow) {
      if (!e.valid) {
        continue;
      }
      const S sn = math::sin(e.psi_prev);
      const S cs = math::cos(e.psi_prev);
      const TripleForms<S> ps = at(e.shoulder_forms, sn, cs);
      const TripleForms<S> pw = at(e.wrist_forms, sn, cs);
      for (int bs = 0; bs < 2; ++bs) {
        const S sigma_s = bs == 0 ? S(1) : S(-1);
        if (!e.exact || !shoulder_.feasible(ps, sigma_s)) {
          continue;
        }
        for (int bw = 0; bw < 2; ++bw) {
          const S sigma_w = bw == 0 ? S(1) : S(-1);
          if (!wrist_.feasible(pw, sigma_w)) {
            continue;
          }
          consider(best, evaluate(e, e.psi_prev, sigma_s, sigma_w, q_prev));
        }
      }
    }
    return best;
  }

  /// The full choice (steps 3-4): every branch at its feasible psi nearest psi_prev.
  SrsCandidate<S> best_in_intervals(const SrsSetup<S>& s, const Joints& q_prev) const noexcept {
    SrsCandidate<S> best;
    for (const ElbowBranch<S>& e : s.elbow) {
      if (!e.valid || !e.exact) {
        continue;
      }
      std::array<S, 25> roots{};
      std::size_t n = 0;
      collect_roots(shoulder_.limit_equations(e.shoulder_forms), roots, n);
      collect_roots(wrist_.limit_equations(e.wrist_forms), roots, n);
      sort(roots, n);
      for (int bs = 0; bs < 2; ++bs) {
        for (int bw = 0; bw < 2; ++bw) {
          const S sigma_s = bs == 0 ? S(1) : S(-1);
          const S sigma_w = bw == 0 ? S(1) : S(-1);
          S psi = S(0);
          if (nearest_feasible_psi(e, roots, n, sigma_s, sigma_w, psi)) {
            consider(best, evaluate(e, psi, sigma_s, sigma_w, q_prev));
          }
        }
      }
    }
    return best;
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

  /// Among all branches at arm angle psi_prev + offset (G1 seeds): the feasible one nearest
  /// q_prev, else the nearest clamped one.
  SrsCandidate<S> best_at_offset(const SrsSetup<S>& s, S offset,
                                 const Joints& q_prev) const noexcept {
    SrsCandidate<S> best;
    SrsCandidate<S> any;
    bool have_any = false;
    for (const ElbowBranch<S>& e : s.elbow) {
      if (!e.valid) {
        continue;
      }
      const S psi = math::wrap_angle(e.psi_prev + offset);
      for (int b = 0; b < 4; ++b) {
        const SrsCandidate<S> c =
            evaluate(e, psi, (b & 1) == 0 ? S(1) : S(-1), (b & 2) == 0 ? S(1) : S(-1), q_prev);
        consider(best, c);
        if (!have_any || c.cost < any.cost) {
          any = c;
          have_any = true;
        }
      }
    }
    return best.feasible ? best : any;
  }

  const SrsGeometry<S>& geometry() const noexcept { return g_; }

 private:
  static void consider(SrsCandidate<S>& best, const SrsCandidate<S>& c) noexcept {
    if (c.feasible && (!best.feasible || c.cost < best.cost)) {
      best = c;
    }
  }

  static TripleForms<S> at(const std::array<Harmonic<S>, 5>& f, S sn, S cs) noexcept {
    return {f[0].at(sn, cs), f[1].at(sn, cs), f[2].at(sn, cs), f[3].at(sn, cs), f[4].at(sn, cs)};
  }

  static void collect_roots(const LimitEquations<S>& eq, std::array<S, 25>& roots,
                            std::size_t& n) noexcept {
    const S tiny = math::from_double<S>(1e2 * math::ScalarTraits<S>::kEpsilon);
    for (const Harmonic<S>& h : eq) {
      if (!(math::abs(h.k_s) + math::abs(h.k_c) > tiny)) {
        continue;
      }
      // k_s sin + k_c cos + k_0 = 0  <=>  k_c cos + k_s sin = -k_0.
      const AngleSolutions<S> r = solve_harmonic(h.k_c, h.k_s, -h.k_0, tiny);
      if (r.count == 2 && !r.least_squares) {
        for (std::size_t i = 0; i < 2 && n < roots.size(); ++i) {
          roots[n++] = math::wrap_angle(r.theta[i]);
        }
      }
    }
  }

  static void sort(std::array<S, 25>& r, std::size_t n) noexcept {
    for (std::size_t i = 1; i < n; ++i) {
      const S x = r[i];
      std::size_t j = i;
      while (j > 0 && x < r[j - 1]) {
        r[j] = r[j - 1];
        --j;
      }
      r[j] = x;
    }
  }

  bool feasible_at(const ElbowBranch<S>& e, S psi, S sigma_s, S sigma_w) const noexcept {
    const S sn = math::sin(psi);
    const S cs = math::cos(psi);
    return shoulder_.feasible(at(e.shoulder_forms, sn, cs), sigma_s) &&
           wrist_.feasible(at(e.wrist_forms, sn, cs), sigma_w);
  }

  // The feasible psi nearest psi_prev for one branch; false when the branch is infeasible
  // for every psi. Arcs between consecutive roots are tested at their midpoints; the answer
  // is psi_prev when its arc is feasible, else the nearest end of a feasible arc moved a
  // little inside (psi is self-motion, so that costs no pose accuracy).
  bool nearest_feasible_psi(const ElbowBranch<S>& e, const std::array<S, 25>& roots, std::size_t n,
                            S sigma_s, S sigma_w, S& psi_out) const noexcept {
    const S psi_prev = e.psi_prev;
    if (n == 0) {
      psi_out = psi_prev;
      return feasible_at(e, psi_prev, sigma_s, sigma_w);
    }
    if (feasible_at(e, psi_prev, sigma_s, sigma_w)) {
      psi_out = psi_prev;
      return true;
    }
    const S two_pi = S(2) * math::pi<S>();
    const S nudge = math::from_double<S>(1e-4);
    bool found = false;
    S best_dist = S(0);
    for (std::size_t i = 0; i < n; ++i) {
      const S a = roots[i];
      const S b = i + 1 < n ? roots[i + 1] : roots[0] + two_pi;
      const S width = b - a;
      if (!(width > S(0))) {
        continue;
      }
      if (!feasible_at(e, (a + b) / S(2), sigma_s, sigma_w)) {
        continue;
      }
      const S inset = math::min(nudge, width / S(2));
      const S da = math::abs(math::wrap_angle(a - psi_prev));
      const S db = math::abs(math::wrap_angle(b - psi_prev));
      const S cand = da <= db ? a + inset : b - inset;
      const S dist = math::min(da, db);
      if (!found || dist < best_dist) {
        psi_out = math::wrap_angle(cand);
        best_dist = dist;
        found = true;
      }
    }
    return found;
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
