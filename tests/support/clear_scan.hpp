#pragma once
// A LiDAR scan of open space: a full turn of rays, none with a return. The LiDAR guard
// stops a base that has no scan, so every test robot that drives carries one.

#include <cstddef>
#include <cstdint>

#include "firmware/io/robot_state.hpp"
#include "firmware/math/scalar.hpp"

namespace teleop::test_support {

/// 360 rays over a full turn from -pi, every range at range_max_m (no return).
template <class S>
void fill_clear_scan(io::RangeScan<S>& scan, double range_max_m = 10.0) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  scan.count = static_cast<std::uint16_t>(io::kMaxScanRays);
  scan.angle_min_rad = math::from_double<S>(-kPi);
  scan.angle_increment_rad =
      math::from_double<S>(2.0 * kPi / static_cast<double>(io::kMaxScanRays));
  scan.range_max_m = math::from_double<S>(range_max_m);
  for (std::size_t i = 0; i < io::kMaxScanRays; ++i) {
    scan.ranges_m[i] = scan.range_max_m;
  }
  scan.sequence = 1;
}

}  // namespace teleop::test_support
