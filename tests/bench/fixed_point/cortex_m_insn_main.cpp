// Instructions per call of the Q16.16 operators and functions on a Cortex-M, under
// `qemu-system-arm -icount shift=0` (1 ns of virtual time per instruction; the SysTick factor
// is calibrated on a loop of known length, as in tests/targets/trace_image_main.cpp). One
// semihosting line, loop overhead removed. Not in the CMake graph (the bare-metal images are
// tests/targets'); docs/fixed-point.md gives the build and run commands.

#include <cstdint>

#include "firmware/math/fixed_math.hpp"
#include "hal/bare_metal/line_buffer.hpp"
#include "hal/bare_metal/semihosting.hpp"
#include "hal/bare_metal/systick_counter.hpp"

namespace {

namespace bm = teleop::hal::bare_metal;
using Q = teleop::math::Q16_16;

constexpr std::uint32_t kN = 2000;
volatile std::int32_t g_sink;
std::int32_t g_a[kN];
std::int32_t g_b[kN];

/// SysTick counts of kN calls of f over the operand arrays.
template <class F>
[[gnu::noinline]] std::uint32_t run(const bm::SysTickCounter& clock, F f) noexcept {
  const std::uint32_t t0 = clock.now();
  for (std::uint32_t i = 0; i < kN; ++i) {
    g_sink = f(g_a[i], g_b[i]);
  }
  return bm::SysTickCounter::elapsed(t0, clock.now());
}

}  // namespace

int main() {
  // Operands in +-4 (raw +-2^18) from an LCG; acos takes a quarter of them (inside [-1, 1]).
  std::uint32_t s = 12345U;
  for (std::uint32_t i = 0; i < kN; ++i) {
    s = s * 1664525U + 1013904223U;
    g_a[i] = static_cast<std::int32_t>(s >> 13) - (1 << 18);
    s = s * 1664525U + 1013904223U;
    g_b[i] = static_cast<std::int32_t>(s >> 13) - (1 << 18);
  }
  const bm::SysTickCounter clock;
  const std::uint32_t c0 = clock.now();
  bm::spin_instructions(1000000U);
  const std::uint32_t calibration = bm::SysTickCounter::elapsed(c0, clock.now());
  const auto per_call = [calibration](std::uint32_t counts) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(counts) * 2000000ULL /
                                      calibration / kN);
  };
  namespace m = teleop::math;
  const std::uint32_t base = run(clock, [](std::int32_t a, std::int32_t) { return a; });
  struct Item {
    const char* name;
    std::uint32_t counts;
  };
  const Item items[] = {
      {"add", run(clock, [](std::int32_t a,
                            std::int32_t b) { return (Q::from_raw(a) + Q::from_raw(b)).raw(); })},
      {"mul", run(clock, [](std::int32_t a,
                            std::int32_t b) { return (Q::from_raw(a) * Q::from_raw(b)).raw(); })},
      {"div", run(clock, [](std::int32_t a,
                            std::int32_t b) { return (Q::from_raw(a) / Q::from_raw(b)).raw(); })},
      {"sqrt", run(clock, [](std::int32_t a,
                             std::int32_t) { return m::sqrt(Q::from_raw(a < 0 ? -a : a)).raw(); })},
      {"sin",
       run(clock, [](std::int32_t a, std::int32_t) { return m::sin(Q::from_raw(a)).raw(); })},
      {"cos",
       run(clock, [](std::int32_t a, std::int32_t) { return m::cos(Q::from_raw(a)).raw(); })},
      {"atan2",
       run(clock, [](std::int32_t a,
                     std::int32_t b) { return m::atan2(Q::from_raw(a), Q::from_raw(b)).raw(); })},
      {"acos",
       run(clock, [](std::int32_t a, std::int32_t) { return m::acos(Q::from_raw(a / 4)).raw(); })},
  };
  bm::LineBuffer<256> line;
  line.append("fixed_insn_per_call");
  for (const Item& it : items) {
    line.append(" ").append(it.name).append("=").append_dec(per_call(it.counts - base));
  }
  line.append("\n");
  bm::write0(line.c_str());
  return 0;
}
