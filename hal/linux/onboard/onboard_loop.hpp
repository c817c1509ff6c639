#pragma once
// One tick of the onboard program, the same in the program and in the tests: take the newest
// authenticated operator input from the link, run the core against the robot, send the status
// back, and keep the stage times (tick start, packet received, command written) from which
// jitter and latency are read. Nothing here allocates: the link, the robot side and the
// statistics are all sized before the first tick.

#include <csignal>
#include <cstdint>

#include "firmware/io/operator_input.hpp"
#include "hal/linux/onboard/latency_stats.hpp"
#include "hal/linux/onboard/robot_side.hpp"
#include "hal/linux/onboard/tick_timer.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::onboard {

/// When each stage of one tick happened, on the loop's clock [ns].
struct StageTimes {
  std::uint64_t tick_start_ns = 0;
  std::uint64_t packet_rx_ns = 0;  ///< receive time of the input used (0: none yet)
  std::uint64_t command_ns = 0;    ///< the command was handed to the robot
};

/// What a run measured, for the exit summary and the benchmark.
struct LoopReport {
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  LatencyStats jitter;   ///< tick start minus its deadline
  LatencyStats latency;  ///< command written minus the receive time of a new input
};

/// The stage times of the log: the loop's clock, and the receive time of the link's input.
template <class Link>
class LinkStageClock final : public host_sim::StageClock {
 public:
  LinkStageClock(const Link& link, const TickTimer& timer) noexcept : link_(link), timer_(timer) {}
  std::uint64_t now_ns() const override { return timer_.now_ns(); }
  std::uint64_t input_rx_ns() const override {
    return link_.has_input() ? link_.latest_rx_ns() : 0;
  }

 private:
  const Link& link_;
  const TickTimer& timer_;
};

template <class Link>
class OnboardLoop {
 public:
  OnboardLoop(Link& link, RobotSide& robot, TickTimer& timer) noexcept
      : link_(link), robot_(robot), timer_(timer) {}

  /// Asks for a stop: from now on the core sees an e-stop request (what SIGINT does).
  void request_stop() noexcept { stop_ = true; }
  bool stop_requested() const noexcept { return stop_; }

  /// Drains the link at the clock's time and answers what it must (an unbound operator
  /// learns the robot's nonce from that answer), without running the core: the handshake
  /// before the operator is bound on the sim clock.
  std::uint32_t poll() noexcept {
    const std::uint32_t n = link_.poll_input(timer_.now_ns());
    (void)link_.send_status(robot_.status(), timer_.now_ns());
    return n;
  }

  /// One tick after the timer's wait (`late_ns`: how late it woke). Returns false when the
  /// robot side ended the run.
  bool tick(std::uint64_t late_ns, bool poll_link = true) noexcept {
    StageTimes st;
    st.tick_start_ns = timer_.now_ns();
    const std::uint32_t fresh = poll_link ? link_.poll_input(st.tick_start_ns) : 0;
    io::OperatorInput<double> in = link_.latest();
    in.estop = in.estop || stop_;
    const bool running = robot_.tick(in);
    st.command_ns = timer_.now_ns();
    st.packet_rx_ns = link_.has_input() ? link_.latest_rx_ns() : 0;
    (void)link_.send_status(robot_.status(), st.command_ns);
    ++report_.ticks;
    report_.jitter.add(late_ns);
    if (fresh > 0 || (!poll_link && st.packet_rx_ns != last_rx_ns_)) {
      report_.latency.add(st.command_ns - st.packet_rx_ns);
    }
    last_rx_ns_ = st.packet_rx_ns;
    last_ = st;
    report_.overruns = timer_.overruns();
    return running;
  }

  const StageTimes& last_stages() const noexcept { return last_; }
  const LoopReport& report() const noexcept { return report_; }

 private:
  Link& link_;
  RobotSide& robot_;
  TickTimer& timer_;
  bool stop_ = false;
  std::uint64_t last_rx_ns_ = 0;
  StageTimes last_{};
  LoopReport report_{};
};

}  // namespace teleop::onboard
