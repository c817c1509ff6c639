#pragma once
// The q1 grid of the TIAGo IK scan (tiago_ik_search.hpp): the q1 the elbow can reach. The
// distance from the shoulder to the wrist centre with joint 1 undone is, in closed form,
// |w' - s|^2 = A - 2 R cos(q1 - theta0) (elbow_reach), and the elbow (q4 inside its soft
// limits) spans the band [d2_lo, d2_hi] of it (elbow_span): so the q1 of a feasible answer
// lie in at most two arcs of cos(q1 - theta0), cut by q1's limits into at most four
// intervals. The scan's samples are spread over these intervals only (each gets at least
// one), so a target near the reach envelope, whose feasible q1 form a window far narrower
// than q1's range, is sampled as densely inside it as an interior target is over the range.
// When the intervals are q1's whole range the samples are the plain grid's, bit for bit.

#include <array>
#include <cstddef>

#include "firmware/kinematics/tiago_ik_detail.hpp"

namespace teleop::kinematics::tiago_ik_detail {

/// Up to four q1 intervals, laid end to end on a virtual line that the grid divides evenly.
template <class S>
struct Q1Grid {
  static constexpr std::size_t kMax = 4;
  std::array<S, kMax> lo{}, hi{};  ///< the intervals, in increasing q1 [rad]
  std::array<S, kMax> off{};       ///< where each starts on the virtual line
  std::array<S, kMax> scale{};     ///< q1 per unit of the virtual line (1, or < 1 when padded)
  std::size_t count = 0;
  S step{};  ///< grid spacing on the virtual line
  /// q1 the scan samples after the grid (which misses a window of a point): the intervals'
  /// inner ends, and the q1 at which the elbow reaches a limit of q4 (the one q1 of a target
  /// built with q4 at a limit and another joint at one).
  std::array<S, 10> extra{};
  int extra_count = 0;
};

/// q1's whole soft range: the plain grid.
template <class S>
void full_q1_grid(const Geometry<S>& g, int n, Q1Grid<S>& out) noexcept {
  out.count = 1;
  out.lo[0] = g.lo[0];
  out.hi[0] = g.hi[0];
  out.off[0] = S(0);
  out.scale[0] = S(1);
  out.step = (g.hi[0] - g.lo[0]) / S(n);
  out.extra_count = 0;
}

/// q1 at grid index k of 0..n (n: the end of the last interval).
template <class S>
S grid_q1(const Q1Grid<S>& q, int k, int n) noexcept {
  if (k >= n) {
    return q.hi[q.count - 1];
  }
  const S p = q.step * S(k);
  std::size_t i = 0;
  while (i + 1 < q.count && !(p < q.off[i + 1])) {
    ++i;
  }
  return math::min(q.hi[i], S(q.lo[i] + (p - q.off[i]) * q.scale[i]));
}

/// The bracket of one grid spacing either side of q1, inside q1's interval.
template <class S>
void grid_bracket(const Q1Grid<S>& q, S q1, S& a, S& b) noexcept {
  std::size_t i = 0;
  while (i + 1 < q.count && !(q1 < q.lo[i + 1])) {
    ++i;
  }
  const S d = q.step * q.scale[i];
  a = math::max(q.lo[i], q1 - d);
  b = math::min(q.hi[i], q1 + d);
}

/// The grid over the q1 the elbow reaches (see the file comment); `e` from elbow_reach.
template <class S>
void elbow_q1_grid(const Geometry<S>& g, const ElbowReach<S>& e, int n, Q1Grid<S>& out) noexcept {
  full_q1_grid(g, n, out);
  if (!(e.r > S(0))) {
    return;  // the distance does not depend on q1
  }
  const S two_r = S(2) * e.r;
  const S two_pi_ = S(2) * math::pi<S>();
  // The q1 where q4 is at a limit: |w' - s|^2 = its d^2 there.
  for (const S d2 : {g.elbow_d2_at_lo4, g.elbow_d2_at_hi4}) {
    const S c = (e.a - d2) / two_r;
    if (c > S(1) || c < S(-1)) {
      continue;
    }
    const S u = math::acos(c);
    for (const S q1 : {S(e.theta0 + u), S(e.theta0 - u)}) {
      // The copy of q1 inside the range, if any (the range is under a turn).
      const S w = q1 + two_pi_ * (math::floor((g.hi[0] - q1) / two_pi_));
      if (!(w < g.lo[0]) && out.extra_count < 10) {
        out.extra[static_cast<std::size_t>(out.extra_count++)] = w;
      }
    }
  }
  const S c_lo = (e.a - g.elbow_d2_hi) / two_r;  // cos(q1 - theta0) in [c_lo, c_hi]
  const S c_hi = (e.a - g.elbow_d2_lo) / two_r;
  if (!(c_hi < S(1)) && !(c_lo > S(-1))) {
    return;  // every q1
  }
  const S pi = math::pi<S>();
  const S two_pi = S(2) * pi;
  const S alpha = math::safe_acos(c_hi);  // 0 <= alpha <= beta <= pi
  const S beta = math::safe_acos(c_lo);
  std::array<S, 2> x{};
  std::array<S, 2> y{};
  std::size_t arcs = 0;
  if (!(c_hi < S(1))) {
    x[0] = e.theta0 - beta;  // the two arcs meet at theta0
    y[0] = e.theta0 + beta;
    arcs = 1;
  } else if (!(c_lo > S(-1))) {
    x[0] = e.theta0 + alpha;  // they meet at theta0 + pi
    y[0] = e.theta0 + two_pi - alpha;
    arcs = 1;
  } else {
    x = {e.theta0 + alpha, e.theta0 - beta};
    y = {e.theta0 + beta, e.theta0 - alpha};
    arcs = 2;
  }
  Q1Grid<S> q;
  const S lo = g.lo[0];
  const S hi = g.hi[0];
  // An arc that misses q1's range by less than `pad` still counts, as the limit it almost
  // touches: an arc that ends on a limit of q1 (a pose built there) must not be lost to
  // rounding.
  const S pad = g.slack * S(10);
  for (std::size_t a = 0; a < arcs; ++a) {
    // Shift the arc by whole turns to its first copy that ends above lo, then take every
    // copy that starts below hi (q1's range is under a turn: at most two).
    const S turns = math::floor((lo - y[a]) / two_pi) + S(1);
    S xa = x[a] + two_pi * turns;
    S ya = y[a] + two_pi * turns;
    for (int copy = 0; copy < 2 && !(xa > hi + pad); ++copy) {
      const S l = math::clamp(xa, lo, hi);
      const S h = math::clamp(ya, lo, hi);
      if (!(ya < lo - pad) && q.count < Q1Grid<S>::kMax) {
        // Insert sorted by lo, merging with an overlapping neighbour.
        std::size_t i = q.count;
        while (i > 0 && l < q.lo[i - 1]) {
          q.lo[i] = q.lo[i - 1];
          q.hi[i] = q.hi[i - 1];
          --i;
        }
        q.lo[i] = l;
        q.hi[i] = h;
        ++q.count;
      }
      xa += two_pi;
      ya += two_pi;
    }
  }
  if (q.count == 0) {
    return;  // rounding at a tangency: keep the whole range
  }
  std::size_t m = 0;
  for (std::size_t i = 1; i < q.count; ++i) {
    if (!(q.lo[i] > q.hi[m])) {
      q.hi[m] = math::max(q.hi[m], q.hi[i]);
    } else {
      ++m;
      q.lo[m] = q.lo[i];
      q.hi[m] = q.hi[i];
    }
  }
  q.count = m + 1;
  if (q.count == 1 && !(q.lo[0] > lo) && !(q.hi[0] < hi)) {
    return;  // the whole range: the plain grid, bit for bit
  }
  q.extra = out.extra;
  q.extra_count = out.extra_count;
  for (std::size_t i = 0; i + 1 < q.count; ++i) {
    if (q.extra_count + 2 <= 10) {
      q.extra[static_cast<std::size_t>(q.extra_count++)] = q.hi[i];
      q.extra[static_cast<std::size_t>(q.extra_count++)] = q.lo[i + 1];
    }
  }
  S total = S(0);
  for (std::size_t i = 0; i < q.count; ++i) {
    total += q.hi[i] - q.lo[i];
  }
  // Each interval at least one spacing long on the virtual line, so it gets a sample.
  const S min_len = math::max(S(total / S(n)), S(S(1) / S(1024)));
  S v = S(0);
  for (std::size_t i = 0; i < q.count; ++i) {
    const S len = q.hi[i] - q.lo[i];
    const S vl = math::max(len, min_len);
    q.off[i] = v;
    q.scale[i] = len < vl ? len / vl : S(1);
    v += vl;
  }
  q.step = v / S(n);
  out = q;
}

}  // namespace teleop::kinematics::tiago_ik_detail
