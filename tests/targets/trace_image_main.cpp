// The Cortex-M trace image: kTraceTicks ticks of Core<Q16_16, TiagoProfile> against the
// scripted operator, then one semihosting line with the trace hash (compared with the
// host's and aarch64's by tools/check-targets), instructions per tick and the stack peak.
// Exit code 0 through semihosting; 3 when the fixed-point self-test
// (firmware/math/fixed_selftest.hpp) differs from its golden hash; faults and failed
// asserts exit non-zero too (startup.cpp).
//
// Instruction counts are meaningful only under `qemu-system-arm -icount shift=0`, where
// virtual time advances 1 ns per instruction; the SysTick factor is calibrated here on a
// loop of known length, so the figures do not depend on the board's clock constant.

#include <cstdint>

#include "firmware/math/fixed_point.hpp"
#include "firmware/math/fixed_selftest.hpp"
#include "hal/bare_metal/line_buffer.hpp"
#include "hal/bare_metal/semihosting.hpp"
#include "hal/bare_metal/stack_watermark.hpp"
#include "hal/bare_metal/systick_counter.hpp"
#include "tests/targets/trace_run.hpp"

#ifndef TELEOP_BOARD_NAME
#define TELEOP_BOARD_NAME "cortex-m"
#endif

namespace {

using S = teleop::math::Q16_16;
namespace bm = teleop::hal::bare_metal;
namespace targets = teleop::targets;

/// The per-tick budget on the M3: 500 Hz at 72 MHz, with margin.
constexpr std::uint64_t kBudgetInstructions = 100'000;

/// Per-tick cost in SysTick counts, folded as the run goes (no per-tick storage): total,
/// worst, and how many ticks reached kBudgetInstructions (`budget_counts`, set once the
/// calibration is known).
struct CostStats {
  std::uint64_t total = 0;
  std::uint32_t max = 0;
  std::uint32_t over = 0;
  std::uint64_t budget_counts = 0;
  void add(std::uint32_t counts) noexcept {
    total += counts;
    max = counts < max ? max : counts;
    over += counts >= budget_counts ? 1U : 0U;
  }
};

/// Instructions for `counts` SysTick counts, given that `calibration_counts` counts
/// elapsed over kCalibrationInstructions.
constexpr std::uint32_t kCalibrationTurns = 1'000'000;
constexpr std::uint64_t kCalibrationInstructions = 2ull * kCalibrationTurns;
std::uint64_t instructions(std::uint64_t counts, std::uint32_t calibration_counts) noexcept {
  return calibration_counts == 0 ? 0 : counts * kCalibrationInstructions / calibration_counts;
}

/// SysTick counts of one tick: the core's step alone, and the whole tick with the HAL.
struct TickCost {
  std::uint32_t step;
  std::uint32_t tick;
};

/// One tick, the same calls in the same order as hal::run_ticks (the host's run), timed
/// apart. Out of line so that tools/stack-usage-elf can take it as the root of "a tick's stack"
/// (its frame holds the tick's Output).
/// Everything a tick touches; passed as one pointer so that no argument lives on the
/// caller's stack (the stack figures are then the tick's alone).
struct TickContext {
  targets::TraceCore<S>& core;
  targets::TraceHal<S>& hal;
  teleop::io::OperatorInput<S>& in;
  teleop::io::RobotState<S>& state;
  const bm::SysTickCounter& clock;
};

[[gnu::noinline]] TickCost run_one_tick(const TickContext& ctx) noexcept {
  auto& [core, hal, in, state, clock] = ctx;
  const std::uint32_t t0 = clock.now();
  hal.read_input(in);
  hal.read_state(state);
  const std::uint32_t t1 = clock.now();
  const auto out = core.step(in, state);
  const std::uint32_t t2 = clock.now();
  hal.write_command(out.command);
  hal.publish_status(out.status);
  hal.log_record(out.record);
  const std::uint32_t t3 = clock.now();
  return {bm::SysTickCounter::elapsed(t1, t2), bm::SysTickCounter::elapsed(t0, t3)};
}

}  // namespace

int main() {
  // Static storage: the core and the HAL (5 KiB together) live in .bss, so the stack
  // figure is the tick's own. Function-local statics need no guard: one thread, and
  // -fno-threadsafe-statics.
  static targets::TraceCore<S> core;
  static targets::TraceHal<S> hal = targets::make_trace_hal<S>();
  static teleop::io::OperatorInput<S> in{};
  static teleop::io::RobotState<S> state{};

  const bm::SysTickCounter clock;
  const std::uint32_t c0 = clock.now();
  bm::spin_instructions(kCalibrationTurns);
  const std::uint32_t calibration = bm::SysTickCounter::elapsed(c0, clock.now());

  // The fixed-point kernels' own bit-exactness check, at run time on this core: the seed
  // goes through a volatile so the compiler cannot fold the hash at compile time.
  volatile std::uint32_t seed = teleop::math::kFixedSelftestSeed;
  const std::uint32_t selftest = teleop::math::fixed_selftest_hash(seed);

  const TickContext ctx{core, hal, in, state, clock};
  bm::paint_stack();
  const std::uintptr_t sp_before_tick = bm::stack_pointer();
  CostStats step_cost;
  CostStats tick_cost;
  // Counts per kBudgetInstructions instructions, rounded up (a tick at the budget is over).
  step_cost.budget_counts =
      (kBudgetInstructions * calibration + kCalibrationInstructions - 1) / kCalibrationInstructions;
  for (std::uint32_t t = 0; t < targets::kTraceTicks; ++t) {
    const TickCost cost = run_one_tick(ctx);
    step_cost.add(cost.step);
    tick_cost.add(cost.tick);
  }
  const std::uintptr_t tick_stack = sp_before_tick - bm::deepest_stack_address();

  bm::LineBuffer<256> line;
  line.append("trace_hash=")
      .append_hex(hal.sink().hash.value())
      .append(" ticks=")
      .append_dec(targets::kTraceTicks)
      .append(" board=" TELEOP_BOARD_NAME)
      .append(" step_insn_mean=")
      .append_dec(instructions(step_cost.total, calibration) / targets::kTraceTicks)
      .append(" step_insn_max=")
      .append_dec(instructions(step_cost.max, calibration))
      .append(" step_ticks_over_100k=")
      .append_dec(step_cost.over)
      .append(" tick_insn_mean=")
      .append_dec(instructions(tick_cost.total, calibration) / targets::kTraceTicks)
      .append(" tick_stack_bytes=")
      .append_dec(tick_stack)
      .append(" systick_counts_per_2M_insn=")
      .append_dec(calibration)
      .append(" fixed_selftest=")
      .append_hex(selftest)
      .append("\n");
  bm::write0(line.c_str());
  if (selftest != teleop::math::kFixedSelftestGolden) {
    bm::write0("teleop: fixed-point self-test differs from the golden hash\n");
    return 3;
  }
  return 0;
}
