// BM_PageRoundTrip: the operator page's transport, from the page writing an operator packet
// on its TLS WebSocket until it reads the status that answers it, on 127.0.0.1. Both ends are
// the real ones: libwebsockets' client as the browser, and OperatorPageServer on its own
// thread, the link's guard and the status behind it. The control tick here polls the link
// continuously (every 20 us, on a thread of its own) and answers each accepted packet at
// once, so the figure is the transport's; in teleop_onboard the tick's period (2 ms at
// 500 Hz) and the status period (20 ms) come on top.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/frame_mailbox.hpp"
#include "hal/linux/onboard/operator_page_server.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/bench/round_trip_counters.hpp"
#include "tests/onboard/page_client_rig.hpp"

namespace {

using namespace teleop;
using Auth = hal::SodiumHmac128;
using Link = hal::OperatorLink<double, Auth>;
using Sender = protocol::OperatorSender<double, Auth>;

std::array<std::uint8_t, 32> bench_key() {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(i * 7U + 1U);
  }
  return k;
}

void BM_PageRoundTrip(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bench_page_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "page/www");
  std::filesystem::create_directories(dir / "page/node_modules/three/build");
  std::filesystem::create_directories(dir /
                                      "page/node_modules/@webxr-input-profiles/registry/dist");
  std::FILE* f = std::fopen((dir / "page/www/index.html").c_str(), "w");
  std::fputs("<!doctype html>\n", f);
  std::fclose(f);
  const std::string keygen = std::string(TELEOP_SOURCE_DIR) + "/tools/keygen --tls 127.0.0.1 " +
                             (dir / "c.pem").string() + " " + (dir / "k.pem").string() +
                             " >/dev/null";
  if (std::system(keygen.c_str()) != 0) {
    state.SkipWithError("tools/keygen --tls failed");
    return;
  }
  const Auth auth(bench_key());
  const auto frames = std::make_unique<hal::FrameMailbox>();
  onboard::PageServerConfig cfg;
  cfg.listen_address = "127.0.0.1";
  cfg.listen_port = 0;
  cfg.tls_cert_file = (dir / "c.pem").string();
  cfg.tls_key_file = (dir / "k.pem").string();
  cfg.page_dir = (dir / "page").string();
  std::string error;
  const auto server = onboard::start_operator_page_server(cfg, auth, *frames, error);
  if (server == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  Link link;
  hal::LinkConfig lc;
  lc.bind_address = "127.0.0.1";
  lc.status_period_ns = 0;  // every accepted packet is answered at once
  lc.unbound_reply_period_ns = 0;
  (void)link.open(lc, auth, 0x0be7c4ULL);
  link.attach_page(&server->port());
  std::atomic<bool> stop{false};
  std::thread tick([&] {
    io::Status<double> st;
    std::uint32_t answered = 0;
    while (!stop.load()) {
      const std::uint64_t now = hal::monotonic_ns();
      if (link.poll_input(now) > 0 || link.guard_counters().unbound != answered) {
        answered = link.guard_counters().unbound;
        st.tick = link.guard_counters().accepted;
        (void)link.send_status(st, now);
      }
      const timespec ts{0, 20'000};
      ::nanosleep(&ts, nullptr);
    }
  });

  onboard::testing::PageClients clients;
  onboard::testing::PageClient& c = clients.connect(server->listen_port());
  Sender sender(auth, 0x5e55105eULL);
  std::vector<std::uint8_t> packet(protocol::kOperatorInputBytes);
  io::OperatorInput<double> in;
  in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  std::size_t seen = 0;
  std::uint32_t newest_tick = 0;
  const auto take_statuses = [&] {
    for (; seen < c.binary.size(); ++seen) {
      io::Status<double> st;
      const auto v = sender.accept_status(c.binary[seen], hal::monotonic_ns(), st);
      if (v == protocol::StatusVerdict::kAccepted || v == protocol::StatusVerdict::kRebound) {
        newest_tick = std::max(newest_tick, st.tick);
      }
    }
  };
  // The handshake first: the round trip is measured on a bound session.
  (void)clients.pump([&] { return c.open; }, 5000);
  (void)clients.pump(
      [&] {
        take_statuses();
        return newest_tick > 0;
      },
      5000,
      [&] {
        if (c.to_send.empty()) {
          (void)sender.encode(in, hal::monotonic_ns(), packet);
          clients.send(c, packet);
        }
      });
  std::vector<double> us;
  us.reserve(1U << 16U);
  std::uint64_t lost = 0;
  for (auto _ : state) {
    const std::uint32_t want = link.guard_counters().accepted + 1;
    const auto t0 = std::chrono::steady_clock::now();
    (void)sender.encode(in, hal::monotonic_ns(), packet);
    clients.send(c, packet);
    const bool ok = clients.pump(
        [&] {
          take_statuses();
          return newest_tick >= want;
        },
        1000);
    const auto t1 = std::chrono::steady_clock::now();
    if (!ok) {
      ++lost;
      continue;
    }
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  stop.store(true);
  tick.join();
  std::filesystem::remove_all(dir);
  bench::report_round_trips(state, std::move(us), lost);
}
BENCHMARK(BM_PageRoundTrip)->Iterations(3000)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
