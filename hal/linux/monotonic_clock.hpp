#pragma once
// The link's time base on Linux: CLOCK_MONOTONIC, which never jumps with wall-clock changes,
// so packet timestamps and ages stay meaningful across NTP steps.

#include <time.h>

#include <cstdint>

namespace teleop::hal {

/// Nanoseconds since an arbitrary fixed point (boot, on Linux) [ns].
inline std::uint64_t monotonic_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000U +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace teleop::hal
