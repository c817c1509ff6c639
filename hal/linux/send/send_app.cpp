#include "hal/linux/send/send_app.hpp"

#include <time.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>

#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/key_file.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/onboard/onboard_app.hpp"
#include "hal/linux/random.hpp"
#include "hal/linux/send/delay_queue.hpp"
#include "hal/linux/send/send_options.hpp"
#include "hal/linux/send/udp_peer.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "host_sim/csv_operator.hpp"

namespace teleop::send {

namespace {

using Sender = protocol::OperatorSender<double, hal::SodiumHmac128>;

/// After the recording's last row the rig holds it this long [s], as host_sim plays it.
constexpr double kHoldAfterLastRowS = 1.0;
/// Handshake: hello packets every 100 ms for at most 5 s until the robot answers.
constexpr int kHelloIntervalMs = 100;
constexpr int kHelloAttempts = 50;
/// Sim clock: how far ahead of the robot's last reported tick the sender may run [ticks]
/// (bounded so the robot's socket buffer never overflows), and how long it waits for the
/// robot to catch up before giving up [ms].
constexpr std::uint32_t kSimWindowTicks = 64;
constexpr int kSimWaitMs = 5000;

struct Counts {
  std::uint64_t packets = 0;   ///< encoded new samples
  std::uint64_t lost = 0;      ///< dropped by --loss
  std::uint64_t statuses = 0;  ///< authenticated statuses received
  std::uint64_t rejected_statuses = 0;
  std::uint64_t send_errors = 0;
};

class Player {
 public:
  Player(const SendOptions& o, UdpPeer& peer, const hal::SodiumHmac128& auth)
      : o_(o), peer_(peer), sender_(auth, hal::random_u64()), rng_(o.seed) {}

  /// Receives every status waiting, at `now_ns`.
  void drain_status(std::uint64_t now_ns) {
    for (;;) {
      const long n = peer_.receive(rx_);
      if (n < 0) {
        return;
      }
      const auto size =
          static_cast<std::size_t>(n) <= rx_.size() ? static_cast<std::size_t>(n) : rx_.size();
      const protocol::StatusVerdict v = sender_.accept_status({rx_.data(), size}, now_ns, status_);
      if (v == protocol::StatusVerdict::kAccepted || v == protocol::StatusVerdict::kRebound) {
        ++counts_.statuses;
        has_status_ = true;
      } else {
        ++counts_.rejected_statuses;
      }
    }
  }

  /// Hello packets until the robot's status names its session. False if it never answers.
  bool handshake(const io::OperatorInput<double>& hello, bool sim_clock) {
    for (int i = 0; i < kHelloAttempts && !(sender_.robot_nonce() != 0); ++i) {
      const std::uint64_t now = sim_clock ? 0 : hal::monotonic_ns();
      send_now(hello, now);
      if (peer_.wait_readable(kHelloIntervalMs)) {
        drain_status(sim_clock ? 0 : hal::monotonic_ns());
      }
    }
    return (sender_.robot_nonce() != 0);
  }

  /// Encodes `in` and sends it now (no loss or jitter).
  void send_now(const io::OperatorInput<double>& in, std::uint64_t now_ns) {
    const protocol::EncodeResult e = sender_.encode(in, now_ns, tx_);
    if (e.status != protocol::ProtocolStatus::kOk || !peer_.send({tx_.data(), e.size})) {
      ++counts_.send_errors;
    }
  }

  /// Encodes `in` and sends it through --loss and --jitter.
  void send_trial(const io::OperatorInput<double>& in, std::uint64_t now_ns) {
    const protocol::EncodeResult e = sender_.encode(in, now_ns, tx_);
    if (e.status != protocol::ProtocolStatus::kOk) {
      ++counts_.send_errors;
      return;
    }
    ++counts_.packets;
    if (o_.loss > 0.0 && uniform_(rng_) < o_.loss) {
      ++counts_.lost;
      return;
    }
    const auto delay = static_cast<std::uint64_t>(uniform_(rng_) * o_.jitter_ms * 1e6);
    if (delay == 0 || !queue_.push({tx_.data(), e.size}, now_ns + delay)) {
      if (!peer_.send({tx_.data(), e.size})) {
        ++counts_.send_errors;
      }
    }
  }

  /// Sends what --jitter held back and is now due.
  void flush_due(std::uint64_t now_ns) {
    for (auto d = queue_.pop_due(now_ns); !d.empty(); d = queue_.pop_due(now_ns)) {
      if (!peer_.send(d)) {
        ++counts_.send_errors;
      }
    }
  }

  bool queue_empty() const noexcept { return queue_.empty(); }
  bool has_status() const noexcept { return has_status_; }
  const io::Status<double>& status() const noexcept { return status_; }
  Counts& counts() noexcept { return counts_; }
  UdpPeer& peer() noexcept { return peer_; }

 private:
  const SendOptions& o_;
  UdpPeer& peer_;
  Sender sender_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  DelayQueue<512, 256> queue_;
  std::array<std::uint8_t, 256> tx_{};
  std::array<std::uint8_t, 1500> rx_{};
  io::Status<double> status_{};
  bool has_status_ = false;
  Counts counts_;
};

void sleep_until(std::uint64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1000000000ULL);
  ts.tv_nsec = static_cast<long>(t_ns % 1000000000ULL);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

/// Wall clock: the recording's time is the time since the handshake, times --rate; the rig's
/// samples go out as they fall due (the CSV player's own frame rate), checked every 1 ms.
void play_wall(Player& p, host_sim::CsvOperator& csv, double end_s, const SendOptions& o) {
  const std::uint64_t t0 = hal::monotonic_ns();
  constexpr std::uint64_t kStepNs = 1000000;
  io::OperatorInput<double> in{};
  std::uint32_t last_seq = 0;
  for (std::uint64_t k = 0;; ++k) {
    const std::uint64_t now = hal::monotonic_ns();
    const double t_s = static_cast<double>(now - t0) * 1e-9 * o.rate;
    if (t_s > end_s && p.queue_empty()) {
      return;
    }
    csv.sample(host_sim::Observation{t_s, nullptr, nullptr, nullptr}, in);
    if (in.sequence != last_seq) {
      last_seq = in.sequence;
      io::OperatorInput<double> sample = in;
      sample.estop = sample.estop || o.estop;
      p.send_trial(sample, now);
    }
    p.flush_due(now);
    p.drain_status(now);
    sleep_until(t0 + (k + 1) * kStepNs);
  }
}

/// Sim clock: one datagram per robot tick, a packet when the rig has a new sample and an
/// empty datagram otherwise (it only advances the robot's clock); never more than
/// kSimWindowTicks ahead of the robot's last status. False when the robot stopped answering.
bool play_sim(Player& p, host_sim::CsvOperator& csv, double end_s, const SendOptions& o,
              double t_first_s) {
  const double period_s = 1.0 / o.tick_hz;
  io::OperatorInput<double> in{};
  std::uint32_t last_seq = 0;
  for (std::uint32_t k = 0;; ++k) {
    const double t_s = static_cast<double>(k) * period_s;
    if (t_s > end_s - t_first_s) {
      return true;
    }
    const auto now = static_cast<std::uint64_t>(std::llround(t_s * 1e9));
    csv.sample(host_sim::Observation{t_s + t_first_s, nullptr, nullptr, nullptr}, in);
    if (in.sequence != last_seq || k == 0) {
      last_seq = in.sequence;
      io::OperatorInput<double> sample = in;
      sample.estop = sample.estop || o.estop;
      p.send_now(sample, now);
      ++p.counts().packets;
    } else if (!p.peer().send({})) {
      ++p.counts().send_errors;
    }
    p.drain_status(now);
    while (!p.has_status() || p.status().tick + kSimWindowTicks < k) {
      if (!p.peer().wait_readable(kSimWaitMs)) {
        return false;
      }
      p.drain_status(now);
    }
  }
}

}  // namespace

int run_send(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const SendParse parsed = parse_send_cli(args);
  if (!parsed.ok()) {
    err << "tools/send: " << parsed.error << "\n";
    return 2;
  }
  const SendOptions& o = parsed.options;
  if (o.help) {
    out << send_usage();
    return 0;
  }
  const hal::KeyFileResult key = hal::load_key_file(o.key_file.c_str());
  if (!key.ok()) {
    err << "tools/send: " << o.key_file << ": " << onboard::key_problem(key) << "\n";
    return 2;
  }
  host_sim::CsvLoad load = host_sim::load_operator_csv(o.csv);
  if (!load.ok()) {
    err << "tools/send: " << load.error << "\n";
    return 2;
  }
  const double end_s = load.rows.back().t_s + kHoldAfterLastRowS;
  const double t_first_s = load.rows.front().t_s;
  io::OperatorInput<double> hello = load.rows.front().input;
  host_sim::CsvOperator csv(std::move(load.rows));

  UdpPeer peer;
  if (!peer.open(o.to_address.c_str(), o.to_port)) {
    err << "tools/send: cannot open a socket to " << o.to_address << ":" << o.to_port << "\n";
    return 1;
  }
  const hal::SodiumHmac128 auth(key.key);
  Player player(o, peer, auth);
  const bool sim = o.clock == SendClock::kSim;
  if (!player.handshake(hello, sim)) {
    err << "tools/send: no authenticated answer from " << o.to_address << ":" << o.to_port
        << " in 5 s (is teleop_onboard running there, with the same key?)\n";
    return 1;
  }
  bool ok = true;
  if (sim) {
    ok = play_sim(player, csv, end_s, o, t_first_s);
  } else {
    play_wall(player, csv, end_s, o);
  }
  const Counts& c = player.counts();
  out << "tools/send: " << c.packets << " packets (" << c.lost << " dropped by --loss), "
      << c.statuses << " statuses (" << c.rejected_statuses << " refused), " << c.send_errors
      << " send errors; robot tick " << player.status().tick << "\n";
  if (!ok) {
    err << "tools/send: the robot stopped answering (sim clock)\n";
    return 1;
  }
  return 0;
}

}  // namespace teleop::send
