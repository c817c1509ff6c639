#pragma once
// One fixed-size record per tick: what the logs keep and what the study's measures are
// computed from, so that a run on the robot and a simulated one are measured the same way.

#include <array>
#include <cstdint>

#include "firmware/io/command.hpp"

namespace teleop::io {

/// Which components were active this tick (bitmask in TickRecord::active).
/// Definitions of "active" per component: docs/measures.md.
enum ActiveFlag : std::uint32_t {
  kActiveHead = 1U << 0,
  kActiveTorso = 1U << 1,
  kActiveLeftArm = 1U << 2,
  kActiveRightArm = 1U << 3,
  kActiveBase = 1U << 4,
};

/// When the platform ran the stages of the tick [ns, the platform's monotonic clock]. The
/// core never reads a clock: it leaves these 0 and the HAL that logs the record fills them
/// (the onboard program from CLOCK_MONOTONIC, host_sim from its simulated time), so that
/// jitter and latency can be read from the log.
struct StageTimes {
  std::uint64_t tick_start_ns = 0;  ///< the tick began (the input was read)
  std::uint64_t input_rx_ns = 0;    ///< the input used was received from the network
  std::uint64_t command_ns = 0;     ///< the command was handed to the robot
};

template <class S>
struct TickRecord {
  std::uint32_t tick = 0;
  Command<S> command;
  std::uint32_t active = 0;           ///< ActiveFlag bits
  std::array<bool, 2> engaged{};      ///< arm clutch state [0] left [1] right
  std::array<S, 2> extension_m{};     ///< arm extension [m]
  std::array<S, 2> hand_speed_mps{};  ///< operator controller speed [m/s], robot frame
  bool damping_active = false;
  S min_obstacle_m = S(0);        ///< nearest scan return from the footprint [m]
  std::uint32_t limits_hit = 0;   ///< LimitFlag bits
  std::uint32_t input_flags = 0;  ///< InputFlag bits
  StageTimes stages;              ///< filled by the platform, not the core
};

}  // namespace teleop::io
