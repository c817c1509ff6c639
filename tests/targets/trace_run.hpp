#pragma once
// One trace run: Core<S, TiagoMcuProfile> against the scripted operator and the trivial plant
// for kTraceTicks ticks, hashing every command. The host test, the aarch64 run and the
// Cortex-M images all call this, so the three hashes are of the same computation.

#include <cstdint>

#include "firmware/control/core.hpp"
#include "firmware/profiles/profiles.hpp"
#include "hal/loop_driver.hpp"
#include "hal/scripted_hal.hpp"
#include "hal/trace_hash.hpp"
#include "tests/targets/trace_script.hpp"

namespace teleop::targets {

template <class S>
using TraceCore = control::Core<S, profiles::TiagoMcuProfile>;

template <class S>
using TraceHal = hal::ScriptedHal<S, TraceScript<S>, hal::TraceHashSink>;

/// A fresh HAL at the trace's initial state.
template <class S>
TraceHal<S> make_trace_hal() noexcept {
  return TraceHal<S>(TraceScript<S>{}, trace_initial_state<S>(),
                     1.0 / profiles::TiagoMcuProfile::kDefaultParams.tick_rate_hz);
}

/// The trace hash of `ticks` ticks (kTraceTicks is the run every target compares).
/// Both objects are large (the HAL holds a full range scan), so callers with little
/// stack pass their own storage.
template <class S>
std::uint32_t run_trace(TraceCore<S>& core, TraceHal<S>& hal, std::uint32_t ticks) noexcept {
  hal::run_ticks(core, hal, ticks);
  return hal.sink().hash.value();
}

}  // namespace teleop::targets
