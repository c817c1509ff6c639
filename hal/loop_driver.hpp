#pragma once
// Runs a Core against any HAL for N ticks: read input and state, step, write the command,
// publish the status, log the record. The driver does no timing: a target's scheduler
// (timer interrupt, timerfd, the simulator's clock) calls it once per tick, or a test
// calls it for many ticks back to back.

#include <cstdint>

#include "hal/hal.hpp"

namespace teleop::hal {

/// Runs `ticks` ticks of `core` (any type with Output step(input, state) and a nested
/// Scalar) against `hal`. Returns the number of ticks run.
template <class Core, class H>
requires Hal<H, typename Core::Scalar> std::uint32_t run_ticks(Core& core, H& hal,
                                                               std::uint32_t ticks)
noexcept {
  using S = typename Core::Scalar;
  io::OperatorInput<S> in{};
  io::RobotState<S> state{};
  for (std::uint32_t t = 0; t < ticks; ++t) {
    hal.read_input(in);
    hal.read_state(state);
    const auto out = core.step(in, state);
    hal.write_command(out.command);
    hal.publish_status(out.status);
    hal.log_record(out.record);
  }
  return ticks;
}

}  // namespace teleop::hal
