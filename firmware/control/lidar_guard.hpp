#pragma once
// The LiDAR guard: no base translation toward a scan return closer than `guard_distance_m`
// to the footprint (the distance the mini-map shows). Per new scan it keeps the mini-map's
// nearest return per sector that could come that close (within the guard distance plus
// kGuardScanTravelM), with the odometry pose the scan was taken at; per tick it moves them by
// the base's travel since then (scans come at 10-40 Hz, the loop at 500 Hz: without it the
// base would cover up to a scan period's travel on an old picture) and returns the cone of
// allowed translations (guard_cone.hpp). Rotation is never restricted: the footprint is a
// disc around the scan's origin, so turning in place brings nothing closer. No usable scan,
// or a base that travelled more than kGuardScanTravelM since the last one: no translation
// (the base may turn, and may not drive toward what it cannot see). docs/safety.md.
//
// Cost: per scan, one pass over the mini-map (72 points); per tick, two passes over the
// points kept and one sin/cos pair (the turn since the scan); no trigonometry per point.

#include <array>
#include <cstdint>

#include "firmware/control/guard_cone.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/io/status.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::control {

/// Travel since the last scan beyond which the guard no longer trusts it [m].
inline constexpr double kGuardScanTravelM = 0.5;

template <class S>
class LidarGuard {
 public:
  /// `guard_distance_m` = 0 turns the guard off (every translation allowed, scan or not).
  LidarGuard(double footprint_radius_m, double guard_distance_m) noexcept
      : enabled_(0.0 < guard_distance_m),
        reach2_(math::from_double<S>((footprint_radius_m + guard_distance_m) *
                                     (footprint_radius_m + guard_distance_m))),
        keep2_(math::from_double<S>((footprint_radius_m + guard_distance_m + kGuardScanTravelM) *
                                    (footprint_radius_m + guard_distance_m + kGuardScanTravelM))),
        travel2_(math::from_double<S>(kGuardScanTravelM * kGuardScanTravelM)) {}

  /// This tick's allowed translations, in the current base frame. `map` is the mini-map of
  /// the scan numbered `scan_sequence` (the same object, unchanged, until that changes);
  /// `odom` the base's pose now.
  GuardCone<S> step(const io::MiniMap<S>& map, std::uint32_t scan_sequence,
                    const io::BaseState<S>& odom) noexcept {
    GuardCone<S> cone;
    if (!enabled_) {
      return cone;
    }
    if (!have_ || scan_sequence != sequence_) {
      take(map, scan_sequence, odom);
    }
    cone.kind = GuardCone<S>::Kind::kBlocked;
    if (no_scan_) {
      return cone;
    }
    // The base's travel since the scan, in the scan's base frame.
    const S dxw = odom.x_m - x0_;
    const S dyw = odom.y_m - y0_;
    const Vec2<S> d{c0_ * dxw + s0_ * dyw, c0_ * dyw - s0_ * dxw};
    if (travel2_ < dot2(d, d)) {
      return cone;
    }
    // Extreme directions of the close returns: a the most clockwise, b the most
    // counter-clockwise (exact while they fit in a half turn, which the second pass checks).
    bool any = false;
    Vec2<S> a{}, b{};
    for (std::size_t i = 0; i < count_; ++i) {
      const Vec2<S>& p = map.points_m[kept_[i]];
      const Vec2<S> q{p[0] - d[0], p[1] - d[1]};
      if (!(dot2(q, q) < reach2_)) {
        continue;
      }
      if (!any) {
        a = q;
        b = q;
        any = true;
        continue;
      }
      if (cross2(a, q) < S(0)) {
        a = q;
      }
      if (S(0) < cross2(b, q)) {
        b = q;
      }
    }
    if (!any) {
      cone.kind = GuardCone<S>::Kind::kFree;
      return cone;
    }
    const S ab = cross2(a, b);
    if (ab < S(0) || (ab == S(0) && !(S(0) < dot2(a, b)))) {
      return cone;  // spread over a half turn or more
    }
    for (std::size_t i = 0; i < count_; ++i) {
      const Vec2<S>& p = map.points_m[kept_[i]];
      const Vec2<S> q{p[0] - d[0], p[1] - d[1]};
      if (dot2(q, q) < reach2_ && (cross2(a, q) < S(0) || cross2(q, b) < S(0))) {
        return cone;
      }
    }
    // Into the current base frame: rotate by minus the turn since the scan.
    const S turn = odom.yaw_rad - yaw0_;
    const S c = math::cos(turn);
    const S s = math::sin(turn);
    cone.kind = GuardCone<S>::Kind::kCone;
    cone.a = {c * a[0] + s * a[1], c * a[1] - s * a[0]};
    cone.b = {c * b[0] + s * b[1], c * b[1] - s * b[0]};
    return cone;
  }

 private:
  void take(const io::MiniMap<S>& map, std::uint32_t scan_sequence,
            const io::BaseState<S>& odom) noexcept {
    have_ = true;
    sequence_ = scan_sequence;
    no_scan_ = map.proximity == io::Proximity::kNoScan;
    x0_ = odom.x_m;
    y0_ = odom.y_m;
    yaw0_ = odom.yaw_rad;
    c0_ = math::cos(yaw0_);
    s0_ = math::sin(yaw0_);
    count_ = 0;
    const std::size_t n = map.count < io::kMiniMapPoints ? map.count : io::kMiniMapPoints;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2<S>& p = map.points_m[i];
      if (dot2(p, p) < keep2_) {
        kept_[count_] = static_cast<std::uint8_t>(i);
        ++count_;
      }
    }
  }

  bool enabled_;
  S reach2_;   ///< (footprint + guard distance)^2 [m^2]
  S keep2_;    ///< (footprint + guard distance + kGuardScanTravelM)^2 [m^2]
  S travel2_;  ///< kGuardScanTravelM^2 [m^2]
  bool have_ = false;
  bool no_scan_ = true;
  std::uint32_t sequence_ = 0;
  S x0_ = S(0), y0_ = S(0), yaw0_ = S(0), c0_ = S(1), s0_ = S(0);  ///< odometry at the scan
  static_assert(io::kMiniMapPoints <= 256, "kept_ holds indices into the mini-map as bytes");
  std::array<std::uint8_t, io::kMiniMapPoints> kept_{};  ///< the map's points that may count
  std::size_t count_ = 0;
};

}  // namespace teleop::control
