#pragma once
// The set of base translations the LiDAR guard allows this tick: every (vx, vy) with no
// component toward a return inside the guard distance. The returns' directions lie in an
// arc; when it is narrower than a half turn the set is the cone bounded by the arc's two
// extreme directions a and b (v.a <= 0 and v.b <= 0: the ones between follow), otherwise
// only standing still. Two operations: the projection (nearest allowed twist, used before
// the hard caps) and the shrink (nearest allowed twist that only moves each component
// toward zero, used after them: a cap is never broken by it).

#include <array>

#include "firmware/math/scalar.hpp"

namespace teleop::control {

template <class S>
using Vec2 = std::array<S, 2>;

template <class S>
S dot2(const Vec2<S>& a, const Vec2<S>& b) noexcept {
  return a[0] * b[0] + a[1] * b[1];
}

/// a x b (z of the 3D cross product): > 0 when b is counter-clockwise of a.
template <class S>
S cross2(const Vec2<S>& a, const Vec2<S>& b) noexcept {
  return a[0] * b[1] - a[1] * b[0];
}

template <class S>
struct GuardCone {
  enum class Kind : unsigned char {
    kFree,     ///< nothing inside the guard distance
    kCone,     ///< v.a <= 0 and v.b <= 0
    kBlocked,  ///< no translation (returns all around, or no usable scan)
  };
  Kind kind = Kind::kFree;
  Vec2<S> a{}, b{};  ///< extreme directions toward close returns (not normalised) [m]

  /// Slack on v.a for rounding only, so a projected twist is not taken as outside: a few
  /// units of S's resolution (double 2e-15, Q16.16 1.2e-4 [m^2/s]). Any more would let the
  /// base creep into a wall at slack / |a| per tick.
  static S tolerance() noexcept {
    return math::from_double<S>(8.0 * math::ScalarTraits<S>::kEpsilon);
  }

  bool allows(const Vec2<S>& v) const noexcept {
    switch (kind) {
      case Kind::kFree:
        return true;
      case Kind::kBlocked:
        return v[0] == S(0) && v[1] == S(0);
      case Kind::kCone:
        break;
    }
    return !(tolerance() < dot2(v, a)) && !(tolerance() < dot2(v, b));
  }

  /// The nearest allowed translation to `v` (exact on the cone: its face or its apex).
  Vec2<S> project(const Vec2<S>& v) const noexcept {
    if (allows(v)) {
      return v;
    }
    if (kind != Kind::kCone) {
      return Vec2<S>{};
    }
    Vec2<S> best{};
    S best_d2 = dot2(v, v);  // the apex
    for (const Vec2<S>* n : {&a, &b}) {
      const S nn = dot2(*n, *n);
      if (!(S(0) < nn)) {
        continue;
      }
      const S k = dot2(v, *n) / nn;
      const Vec2<S> p{v[0] - k * (*n)[0], v[1] - k * (*n)[1]};
      const Vec2<S> d{v[0] - p[0], v[1] - p[1]};
      const S d2 = dot2(d, d);
      if (allows(p) && d2 < best_d2) {
        best = p;
        best_d2 = d2;
      }
    }
    return best;
  }

  /// The allowed translation nearest to `v` among those whose components each lie between
  /// 0 and v's (so a speed or acceleration cap that `v` meets still holds).
  Vec2<S> shrink(const Vec2<S>& v) const noexcept {
    if (allows(v)) {
      return v;
    }
    Vec2<S> best{};
    S best_d2 = dot2(v, v);
    const auto consider = [&](const Vec2<S>& p) {
      const Vec2<S> d{v[0] - p[0], v[1] - p[1]};
      const S d2 = dot2(d, d);
      if (allows(p) && d2 < best_d2) {
        best = p;
        best_d2 = d2;
      }
    };
    consider(Vec2<S>{v[0], S(0)});
    consider(Vec2<S>{S(0), v[1]});
    if (kind == Kind::kCone) {
      for (const Vec2<S>* n : {&a, &b}) {
        const S nn = dot2(*n, *n);
        if (S(0) < nn) {
          const S k = dot2(v, *n) / nn;
          const Vec2<S> p{v[0] - k * (*n)[0], v[1] - k * (*n)[1]};
          if (in_box(p[0], v[0]) && in_box(p[1], v[1])) {
            consider(p);
          }
        }
        // On the face n.p = 0 with one component kept: the other must stay in [0, v_k].
        const S nx = (*n)[0];
        const S ny = (*n)[1];
        if (within(v[0] * nx, v[1] * ny)) {
          consider(Vec2<S>{v[0], -(v[0] * nx) / ny});
        }
        if (within(v[1] * ny, v[0] * nx)) {
          consider(Vec2<S>{-(v[1] * ny) / nx, v[1]});
        }
      }
    }
    return best;
  }

 private:
  /// p between 0 and v (inclusive).
  static bool in_box(S p, S v) noexcept {
    return v < S(0) ? !(p < v) && !(S(0) < p) : !(p < S(0)) && !(v < p);
  }

  /// -kept / other lies in [0, 1]: the face point's free component is between 0 and v's.
  static bool within(S kept, S other) noexcept {
    if (other == S(0)) {
      return false;
    }
    const bool opposite = (kept < S(0)) != (other < S(0)) || kept == S(0);
    return opposite && !(math::abs(other) < math::abs(kept));
  }
};

}  // namespace teleop::control
