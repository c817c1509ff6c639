// Prints the target trace's hash line on a hosted target (x86, or aarch64 under
// qemu-aarch64), in the format of the Cortex-M image (trace_image_main.cpp), so that
// tools/check-targets compares the three by text.

#include <cstdio>

#include "firmware/math/fixed_point.hpp"
#include "tests/targets/trace_run.hpp"

int main() {
  using S = teleop::math::Q16_16;
  // Static: the objects are large, and this mirrors the image's storage.
  static teleop::targets::TraceCore<S> core;
  static teleop::targets::TraceHal<S> hal = teleop::targets::make_trace_hal<S>();
  const unsigned hash = teleop::targets::run_trace<S>(core, hal, teleop::targets::kTraceTicks);
  std::printf("trace_hash=0x%08x ticks=%u\n", hash,
              static_cast<unsigned>(teleop::targets::kTraceTicks));
  return 0;
}
