#pragma once
// Touchpad geometry shared by torso and base: the right pad's direction by dominant axis
// with a margin, and M_pad, the shaping from pad deflection to a velocity fraction.

#include <array>
#include <cstdint>

#include "firmware/math/scalar.hpp"

namespace teleop::control {

/// The right pad's direction this tick. Up/down drive the torso, left/right the yaw.
enum class PadDirection : std::uint8_t { kNone = 0, kUp, kDown, kLeft, kRight };

/// Classifies a pressed pad by its dominant axis: the dominant |component| must exceed the
/// other by `margin`, so a diagonal press inside the margin is neither torso nor yaw.
template <class S>
PadDirection classify_pad(const std::array<S, 2>& pad, bool pressed, S margin) noexcept {
  if (!pressed) {
    return PadDirection::kNone;
  }
  const S ax = math::abs(pad[0]);
  const S ay = math::abs(pad[1]);
  if (ax + margin < ay) {
    return pad[1] > S(0) ? PadDirection::kUp : PadDirection::kDown;
  }
  if (ay + margin < ax) {
    return pad[0] > S(0) ? PadDirection::kRight : PadDirection::kLeft;
  }
  return PadDirection::kNone;
}

/// M_pad's radial law, from deflection magnitude r >= 0 to a speed fraction in [0, 1]:
/// 0 inside the dead zone, 1 beyond saturation, and in between the normalised deflection
/// n shaped as (1 - e) n + e n^3 (RC "expo": fine control near the centre, only * and +).
template <class S>
struct PadShaper {
  S dead_zone;
  S saturation;
  S expo;

  S fraction(S r) const noexcept {
    if (!(dead_zone < r)) {
      return S(0);
    }
    if (!(r < saturation)) {
      return S(1);
    }
    const S n = (r - dead_zone) / (saturation - dead_zone);
    return (S(1) - expo) * n + expo * n * n * n;
  }

  /// The 2-D map: direction of u, magnitude fraction(|u|), so the result lies in the unit
  /// disc (a diagonal never exceeds the maximum speed).
  std::array<S, 2> map(const std::array<S, 2>& u) const noexcept {
    const S r = math::safe_sqrt(u[0] * u[0] + u[1] * u[1]);
    const S f = fraction(r);
    if (f == S(0)) {
      return {S(0), S(0)};
    }
    return {u[0] * f / r, u[1] * f / r};
  }

  /// The 1-D map of one signed component.
  S map_axis(S x) const noexcept {
    const S f = fraction(math::abs(x));
    return x < S(0) ? -f : f;
  }
};

}  // namespace teleop::control
