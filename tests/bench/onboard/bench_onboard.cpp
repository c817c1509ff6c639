// The onboard loop at real time on this machine: tick jitter and packet-to-command latency
// (p50, p99, max) while an operator thread streams authenticated packets at a headset's
// 90 Hz over 127.0.0.1; and the robot side's cost per datagram for each kind a flood can
// send (what bounds the work of a tick).

#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/onboard/onboard_loop.hpp"
#include "hal/linux/onboard/realtime.hpp"
#include "hal/linux/onboard/sim_robot.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/send/udp_peer.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "host_sim/controller.hpp"

namespace {

using namespace teleop;
using Auth = hal::SodiumHmac128;
using Link = hal::OperatorLink<double, Auth>;
using Sender = protocol::OperatorSender<double, Auth>;

std::array<std::uint8_t, 32> key() {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(i + 1);
  }
  return k;
}

io::OperatorInput<double> sample() {
  io::OperatorInput<double> in{};
  in.head.tracked = true;
  in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  in.head.pose.position_m = {0.0, 1.6, 0.0};
  for (auto& h : in.hands) {
    h.pose.tracked = true;
    h.pose.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
    h.pose.pose.position_m = {0.2, 1.1, -0.3};
  }
  return in;
}

// 5 s at the core's 500 Hz per iteration: the loop as teleop_onboard runs it; /1 with
// --realtime's SCHED_FIFO and mlockall (skipped where they are refused).
void BM_OnboardLoop(benchmark::State& state) {
  if (state.range(0) == 1) {
    const onboard::RealtimeResult rt = onboard::enable_realtime(80);
    if (!rt.fifo) {
      state.SkipWithError("SCHED_FIFO refused (needs CAP_SYS_NICE)");
      return;
    }
  }
  const Auth auth(key());
  onboard::SimRobotOptions so;
  so.scene = "base_arm";
  so.params = *host_sim::default_params("tiago");
  so.out_dir = (std::filesystem::temp_directory_path() / "bench_onboard").string();
  so.seconds = 1e4;
  std::string error;
  const auto robot = onboard::make_sim_robot(so, error);
  hal::LinkConfig lc;
  lc.bind_address = "127.0.0.1";
  const auto link = std::make_unique<Link>();
  if (robot == nullptr || link->open(lc, auth, 0x1234567890ULL) != hal::LinkStatus::kOk) {
    state.SkipWithError("set-up failed");
    return;
  }
  const auto period_ns = static_cast<std::uint64_t>(std::llround(robot->period_s() * 1e9));
  onboard::TickTimer timer(onboard::ClockMode::kWall, period_ns);
  onboard::OnboardLoop<Link> loop(*link, *robot, timer);

  send::UdpPeer peer;
  (void)peer.open("127.0.0.1", link->local_port());
  Sender sender(auth, 0xBE7C4ULL);
  std::array<std::uint8_t, 256> tx{};
  std::array<std::uint8_t, 1500> rx{};
  io::Status<double> st;
  const io::OperatorInput<double> in = sample();
  // Handshake: the unbound hello, the robot's answer naming its nonce.
  const auto hello = sender.encode(in, hal::monotonic_ns(), tx);
  (void)peer.send({tx.data(), hello.size});
  (void)loop.poll();
  for (long n = peer.receive(rx); n >= 0; n = peer.receive(rx)) {
    (void)sender.accept_status({rx.data(), static_cast<std::size_t>(n)}, hal::monotonic_ns(), st);
  }

  std::atomic<bool> stop{false};
  std::thread rig([&] {
    const std::uint64_t frame_ns = 1000000000ULL / 90;
    onboard::TickTimer rig_timer(onboard::ClockMode::kWall, frame_ns);
    rig_timer.start();
    while (!stop.load(std::memory_order_relaxed)) {
      (void)rig_timer.wait();
      const auto e = sender.encode(in, hal::monotonic_ns(), tx);
      (void)peer.send({tx.data(), e.size});
      for (long n = peer.receive(rx); n >= 0; n = peer.receive(rx)) {
      }
    }
  });
  for (auto _ : state) {
    timer.start();
    for (int i = 0; i < 2500; ++i) {
      (void)loop.tick(timer.wait());
    }
  }
  stop = true;
  rig.join();
  const onboard::LoopReport& r = loop.report();
  state.counters["jitter_p50_us"] = static_cast<double>(r.jitter.quantile_ns(0.5)) / 1e3;
  state.counters["jitter_p99_us"] = static_cast<double>(r.jitter.quantile_ns(0.99)) / 1e3;
  state.counters["jitter_max_us"] = static_cast<double>(r.jitter.max_ns()) / 1e3;
  state.counters["latency_p50_us"] = static_cast<double>(r.latency.quantile_ns(0.5)) / 1e3;
  state.counters["latency_p99_us"] = static_cast<double>(r.latency.quantile_ns(0.99)) / 1e3;
  state.counters["latency_max_us"] = static_cast<double>(r.latency.max_ns()) / 1e3;
  state.counters["overruns"] = static_cast<double>(r.overruns);
  state.counters["inputs"] = static_cast<double>(r.latency.count());
}
BENCHMARK(BM_OnboardLoop)
    ->ArgName("realtime")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
