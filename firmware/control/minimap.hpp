#pragma once
// The obstacle mini-map of the operator's GUI: the nearest return in each of
// io::kMiniMapPoints equal sectors around the base, in the base frame, and the proximity
// state (red below 0.1 m from the footprint, the paper's). Recomputed only when a new scan
// arrives (scans come at 10-40 Hz, the loop at 500 Hz); ray directions by a rotation
// recurrence, so a scan costs two sin/cos pairs, not one per ray.

#include <array>
#include <cstdint>

#include "firmware/io/robot_state.hpp"
#include "firmware/io/status.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::control {

template <class S>
class MiniMapBuilder {
 public:
  MiniMapBuilder(double footprint_radius_m, double red_m, double caution_m) noexcept
      : footprint_(math::from_double<S>(footprint_radius_m)),
        red_(math::from_double<S>(red_m)),
        caution_(math::from_double<S>(caution_m)) {}

  /// The map for `scan`; the previous one when the scan's sequence has not changed.
  const io::MiniMap<S>& step(const io::RangeScan<S>& scan) noexcept {
    if (built_ && scan.sequence == sequence_) {
      return map_;
    }
    built_ = true;
    sequence_ = scan.sequence;
    build(scan);
    return map_;
  }

  const io::MiniMap<S>& map() const noexcept { return map_; }

 private:
  static constexpr std::size_t kSectors = io::kMiniMapPoints;

  void build(const io::RangeScan<S>& scan) noexcept {
    std::array<S, kSectors> best{};
    std::array<std::array<S, 2>, kSectors> pts{};
    std::array<bool, kSectors> hit{};
    const S two_pi = S(2) * math::pi<S>();
    const S sector = two_pi / S(static_cast<int>(kSectors));
    S c = math::cos(scan.angle_min_rad);
    S s = math::sin(scan.angle_min_rad);
    const S ci = math::cos(scan.angle_increment_rad);
    const S si = math::sin(scan.angle_increment_rad);
    S nearest = S(0);
    bool any = false;
    // A scan whose geometry is not finite cannot be placed: show nothing rather than guess.
    const bool geometry_ok = math::isfinite(scan.angle_min_rad) &&
                             math::isfinite(scan.angle_increment_rad) &&
                             math::isfinite(scan.range_max_m);
    const std::size_t n =
        !geometry_ok ? 0U : (scan.count < io::kMaxScanRays ? scan.count : io::kMaxScanRays);
    for (std::size_t i = 0; i < n; ++i) {
      const S r = scan.ranges_m[i];
      if (math::isfinite(r) && S(0) < r && r < scan.range_max_m) {
        const S a = math::wrap_angle(scan.angle_min_rad +
                                     S(static_cast<int>(i)) * scan.angle_increment_rad);
        const S fk = math::floor((a + math::pi<S>()) / sector);
        int k = static_cast<int>(fk);  // integral already; no double in a fixed-point tick
        k = k < 0 ? 0 : (k >= static_cast<int>(kSectors) ? static_cast<int>(kSectors) - 1 : k);
        const auto uk = static_cast<std::size_t>(k);
        if (!hit[uk] || r < best[uk]) {
          hit[uk] = true;
          best[uk] = r;
          pts[uk] = {r * c, r * s};
        }
        if (!any || r < nearest) {
          nearest = r;
          any = true;
        }
      }
      const S c2 = c * ci - s * si;
      s = s * ci + c * si;
      c = c2;
    }
    map_ = io::MiniMap<S>{};
    for (std::size_t k = 0; k < kSectors; ++k) {
      if (hit[k]) {
        map_.points_m[map_.count] = pts[k];
        ++map_.count;
      }
    }
    // No usable scan (none delivered yet, no rays, or geometry that cannot be placed): the
    // distance is unknown. It is reported as -1 with kNoScan, neither "clear" (unsafe) nor
    // "0 m" (which the measures would count as touching an obstacle on every tick).
    if (n == 0U || !(S(0) < scan.range_max_m)) {
      map_.min_distance_m = S(-1);
      map_.proximity = io::Proximity::kNoScan;
      return;
    }
    // No return at all: report the scan's range as the distance (nothing in sight).
    const S d = any ? nearest - footprint_ : scan.range_max_m;
    map_.min_distance_m = math::max(d, S(0));
    map_.proximity = map_.min_distance_m < red_       ? io::Proximity::kRed
                     : map_.min_distance_m < caution_ ? io::Proximity::kCaution
                                                      : io::Proximity::kClear;
  }

  S footprint_, red_, caution_;
  bool built_ = false;
  std::uint32_t sequence_ = 0;
  io::MiniMap<S> map_{};
};

}  // namespace teleop::control
