#pragma once
// The HAL contract as a C++20 concept: what the loop needs from a platform each tick.
// Chosen at compile time (no virtual interface, so no vtable and no operator delete in a
// bare-metal link). Each implementation owns its transport; the core sees only messages.

#include <concepts>

#include "firmware/io/command.hpp"
#include "firmware/io/operator_input.hpp"
#include "firmware/io/robot_state.hpp"
#include "firmware/io/status.hpp"
#include "firmware/io/tick_record.hpp"

namespace teleop::hal {

/// A HAL for scalar S. Per tick the loop driver calls, in this order:
///  - read_input(in): the latest operator sample (repeat the previous one, same `sequence`,
///    when nothing new arrived; the core detects staleness from the sequence);
///  - read_state(st): the latest measured robot state;
///  - write_command(c), publish_status(s), log_record(r): the tick's three outputs.
/// None may block for longer than the tick budget; none may allocate on a target.
template <class H, class S>
concept Hal = requires(H& h, io::OperatorInput<S>& in, io::RobotState<S>& st,
                       const io::Command<S>& c, const io::Status<S>& s,
                       const io::TickRecord<S>& r) {
  { h.read_input(in) } -> std::same_as<void>;
  { h.read_state(st) } -> std::same_as<void>;
  { h.write_command(c) } -> std::same_as<void>;
  { h.publish_status(s) } -> std::same_as<void>;
  { h.log_record(r) } -> std::same_as<void>;
};

}  // namespace teleop::hal
