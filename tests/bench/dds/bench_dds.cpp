// BM_DdsRoundTrip/<middleware>: the time from the onboard program handing a command to its
// robot bus until it reads the robot's state that answers it, over Cyclone DDS on loopback.
// Both ends are the real ones, in two processes (so the samples cross UDP on 127.0.0.1, as
// between teleop_onboard and host_sim --serve): the command goes out on the publisher thread
// (the arm, torso, head, gripper and base topics, then the study topic), the served robot,
// forked before either side touches DDS, answers each study record with a state stamped
// after it, and the onboard side reads that state from its mailbox.

#include <benchmark/benchmark.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "firmware/profiles/profiles.hpp"
#include "hal/linux/onboard/bus_factory.hpp"
#include "host_sim/serve_factory.hpp"
#include "tests/bench/round_trip_counters.hpp"

namespace {

using namespace teleop;

/// The served robot's process: answers every tick record k with a state stamped (k + 1) ms,
/// until the parent closes `stop_fd`.
void serve_echo(const dds::BusConfig& bc, bool ros2, const io::RobotState<double>& state,
                int stop_fd) {
  std::string error;
  const std::unique_ptr<host_sim::ServeBus> bus =
      ros2 ? host_sim::make_ros2_serve_bus(bc, error) : host_sim::make_unitree_serve_bus(bc, error);
  if (bus == nullptr) {
    return;
  }
  io::Command<double> cmd{};
  for (;;) {
    pollfd p{stop_fd, POLLIN, 0};
    if (::poll(&p, 1, 0) != 0) {
      return;  // the parent is done (its end closed)
    }
    if (!bus->wait_tick(std::chrono::milliseconds(20))) {
      continue;
    }
    host_sim::ServedTick t;
    while (bus->take_tick(t)) {
      (void)bus->take_command(cmd);
      bus->publish_state(state, (static_cast<std::uint64_t>(t.record.tick) + 1U) * 1000000U);
    }
  }
}

template <class Spec>
io::RobotState<double> home(const Spec& spec) {
  io::RobotState<double> s{};
  s.arm_q_rad = spec.home_q_rad;
  s.torso_lift_m = 0.15;
  return s;
}

void BM_DdsRoundTrip(benchmark::State& state) {
  const bool ros2 = state.range(0) == 0;
  state.SetLabel(ros2 ? "ros2" : "unitree");
  dds::BusConfig bc;
  bc.domain.domain_id = ros2 ? 120U : 121U;
  bc.domain.loopback = true;
  bc.profile = ros2 ? "tiago" : "g1";
  bc.period_s = 0.002;
  const io::RobotState<double> at_home =
      ros2 ? home(profiles::TiagoProfile::kSpec) : home(profiles::G1Profile::kSpec);
  int fds[2];
  if (::pipe(fds) != 0) {
    state.SkipWithError("pipe");
    return;
  }
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[1]);
    serve_echo(bc, ros2, at_home, fds[0]);
    ::_exit(0);
  }
  ::close(fds[0]);
  std::string error;
  std::unique_ptr<onboard::RobotBus> bus =
      ros2 ? onboard::make_ros2_bus(bc, error) : onboard::make_unitree_bus(bc, error);
  if (child < 0 || bus == nullptr) {
    ::close(fds[1]);
    state.SkipWithError(error.c_str());
    return;
  }
  onboard::BusCommand c{};
  c.command.arm_q_rad = at_home.arm_q_rad;
  c.command.torso_lift_m = at_home.torso_lift_m;
  // Discovery first: the round trip is measured between matched endpoints.
  std::uint32_t tick = 0;
  onboard::BusState got;
  for (int i = 0; i < 500; ++i) {
    c.record.tick = tick++;
    bus->post(c);
    if (bus->wait_state(std::chrono::milliseconds(10)) && bus->read_state(got)) {
      break;
    }
  }
  std::vector<double> us;
  us.reserve(1U << 16U);
  std::uint64_t lost = 0;
  for (auto _ : state) {
    c.record.tick = tick++;
    const std::uint64_t want = static_cast<std::uint64_t>(tick) * 1000000U;
    const auto t0 = std::chrono::steady_clock::now();
    bus->post(c);
    bool answered = false;
    while (!answered) {
      if (!bus->wait_state(std::chrono::milliseconds(100))) {
        break;
      }
      while (bus->read_state(got)) {
        answered = answered || got.stamp_ns == want;
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    if (!answered) {
      ++lost;
      continue;
    }
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  bus.reset();
  ::close(fds[1]);  // the served robot's process ends
  int status = 0;
  ::waitpid(child, &status, 0);
  bench::report_round_trips(state, std::move(us), lost);
}
BENCHMARK(BM_DdsRoundTrip)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
