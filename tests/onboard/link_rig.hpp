#pragma once
// The whole link end to end inside one test process: an operator (host_sim's scripted
// operator, watching the simulated robot as a person would) encodes its samples with the
// operator-side sender, a fault model decides what the network does with each datagram, the
// datagrams cross real UDP sockets on 127.0.0.1, and the onboard loop (the same code as
// teleop_onboard) runs the core and the simulated robot on the simulated clock. Loopback
// delivery is complete when sendto() returns, so a datagram sent before a tick is in the
// socket when the tick drains it: the run is deterministic.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "firmware/io/status.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/onboard/onboard_loop.hpp"
#include "hal/linux/onboard/sim_robot.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/send/udp_peer.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/scripted_operator.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::onboard::testing {

using Auth = hal::SodiumHmac128;
using Link = hal::OperatorLink<double, Auth>;
using Sender = protocol::OperatorSender<double, Auth>;
using Bytes = std::vector<std::uint8_t>;

inline std::array<std::uint8_t, 32> test_key(std::uint8_t first) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(first + i);
  }
  return k;
}

/// What the network does. deliver() gets every encoded operator packet (in send order) and
/// sends whatever it decides through `send`; before_tick() runs once per tick before the
/// onboard tick (for held-back packets and injected traffic).
class FaultModel {
 public:
  using Send = std::function<void(std::span<const std::uint8_t>)>;
  virtual ~FaultModel() = default;
  virtual void deliver(const Bytes& packet, std::uint64_t tick, const Send& send) = 0;
  virtual void before_tick(std::uint64_t /*tick*/, const Send& /*send*/) {}
};

/// A lossless network.
class Perfect final : public FaultModel {
 public:
  void deliver(const Bytes& p, std::uint64_t /*tick*/, const Send& send) override { send(p); }
};

struct RigResult {
  std::uint64_t ticks = 0;
  std::uint64_t packets = 0;  ///< operator packets encoded (new samples)
  bool success = false;
  std::uint64_t out_of_limits = 0;     ///< ticks with a measured value outside the robot's limits
  std::uint64_t late_stops = 0;        ///< link losses not flagged by the watchdog time + 1 tick
  std::uint64_t base_not_stopped = 0;  ///< losses after which the base did not come to rest
  std::uint64_t losses = 0;            ///< gaps longer than the watchdog time
  protocol::GuardCounters guard{};
  hal::LinkCounters link{};
};

// base_arm drives the base for most of its 36 s, so every silence catches the base moving.
inline constexpr const char* kScene = "base_arm";
inline constexpr double kSeconds = 60.0;

/// What every run must show, whatever the network did.
inline void expect_safe(const RigResult& r) {
  EXPECT_EQ(r.out_of_limits, 0U);
  EXPECT_EQ(r.late_stops, 0U) << "a silence the watchdog did not flag in time + 1 tick";
  EXPECT_EQ(r.base_not_stopped, 0U) << "the base still moving after a silence";
}

class LinkRig {
 public:
  explicit LinkRig(const std::string& scene_name, double seconds, std::uint32_t seed = 1)
      : auth_(test_key(1)), scene_(*host_sim::find_scene(scene_name)) {
    SimRobotOptions so;
    so.scene = scene_name;
    so.params = *host_sim::default_params("tiago");
    so.out_dir = (std::filesystem::temp_directory_path() /
                  ("onboard_rig_" + std::to_string(::getpid()) + "_" + scene_name))
                     .string();
    so.seconds = seconds;
    so.seed = seed;
    std::string error;
    robot_ = make_sim_robot(so, error);
    EXPECT_NE(robot_, nullptr) << error;
    timer_ = std::make_unique<TickTimer>(
        ClockMode::kSim, static_cast<std::uint64_t>(std::llround(robot_->period_s() * 1e9)));
    hal::LinkConfig lc;
    lc.bind_address = "127.0.0.1";
    lc.bind_port = 0;
    link_ = std::make_unique<Link>();
    EXPECT_EQ(link_->open(lc, auth_, kRobotNonce), hal::LinkStatus::kOk);
    EXPECT_TRUE(peer_.open("127.0.0.1", link_->local_port()));
    loop_ = std::make_unique<OnboardLoop<Link>>(*link_, *robot_, *timer_);
    sender_ = std::make_unique<Sender>(auth_, kSession);
    op_ = std::make_unique<host_sim::ScriptedOperator>(scene_.plan(),
                                                       host_sim::Strategy::kSequential, seed);
    timeout_ticks_ =
        static_cast<std::uint64_t>(std::lround(so.params.input_timeout_s / robot_->period_s()));
  }

  static constexpr std::uint64_t kRobotNonce = 0x0123456789ABCDEFULL;
  static constexpr std::uint64_t kSession = 0xA11CE5E55101ULL;

  const Auth& auth() const noexcept { return auth_; }
  Link& link() noexcept { return *link_; }
  Sender& sender() noexcept { return *sender_; }
  send::UdpPeer& peer() noexcept { return peer_; }
  std::uint64_t timeout_ticks() const noexcept { return timeout_ticks_; }
  std::uint64_t period_ns() const noexcept { return timer_->period_ns(); }
  std::uint64_t now_ns() const noexcept { return timer_->now_ns(); }
  const host_sim::Simulation& sim() const { return robot_->simulation(); }

  /// The operator's first packet, unbound; the robot's answer names its session.
  void handshake() {
    io::OperatorInput<double> hello{};
    std::array<std::uint8_t, 256> tx{};
    const protocol::EncodeResult e = sender_->encode(hello, 0, tx);
    ASSERT_EQ(e.status, protocol::ProtocolStatus::kOk);
    ASSERT_TRUE(peer_.send({tx.data(), e.size}));
    (void)loop_->poll();
    drain_status();
    ASSERT_EQ(sender_->robot_nonce(), kRobotNonce) << "no status answered the hello";
  }

  void drain_status() {
    std::array<std::uint8_t, 1500> rx{};
    io::Status<double> st;
    for (long n = peer_.receive(rx); n >= 0; n = peer_.receive(rx)) {
      (void)sender_->accept_status({rx.data(), static_cast<std::size_t>(n)}, timer_->now_ns(), st);
    }
  }

  static constexpr std::uint64_t kNever = ~std::uint64_t{0};
  static constexpr std::uint64_t kSecondSession = 0xB0B5E55102ULL;

  /// Runs the scene with `net` between the operator and the robot, checking every tick. At
  /// `restart_tick` the operator's program restarts: a new sender with a new session id,
  /// which learns the robot's nonce again from the answer to its first (unbound) packet.
  /// From `estop_tick` on, every packet carries the e-stop request (the e-stop packet).
  RigResult run(FaultModel& net, std::uint64_t restart_tick = kNever,
                std::uint64_t estop_tick = kNever) {
    RigResult r;
    handshake();
    const FaultModel::Send send = [this](std::span<const std::uint8_t> b) {
      EXPECT_TRUE(peer_.send(b));
    };
    io::OperatorInput<double> in{};
    std::uint32_t last_seq = 0;
    std::uint64_t last_accepted_tick = 0;
    std::uint32_t accepted_before = 0;
    std::uint64_t loss_started = 0;
    bool in_loss = false;
    std::array<std::uint8_t, 256> tx{};
    const robots::RobotSpec& spec = sim().controller().spec();
    for (std::uint64_t k = 0;; ++k) {
      const host_sim::Simulation& s = sim();
      const host_sim::Observation obs{s.t_s(), &s.plant(), &s.objects(), &s.status()};
      op_->sample(obs, in);
      if (k == restart_tick) {
        sender_ = std::make_unique<Sender>(auth_, kSecondSession);
      }
      if (in.sequence != last_seq) {
        last_seq = in.sequence;
        io::OperatorInput<double> sent = in;
        sent.estop = k >= estop_tick;
        const protocol::EncodeResult e = sender_->encode(sent, timer_->now_ns(), tx);
        EXPECT_EQ(e.status, protocol::ProtocolStatus::kOk);
        ++r.packets;
        net.deliver(Bytes(tx.begin(), tx.begin() + static_cast<long>(e.size)), k, send);
      }
      net.before_tick(k, send);
      const bool running = loop_->tick(0);
      (void)timer_->wait();
      drain_status();
      ++r.ticks;

      // The watchdog's guarantee, measured from the last authenticated packet.
      const std::uint32_t accepted = link_->guard_counters().accepted;
      if (accepted != accepted_before) {
        accepted_before = accepted;
        last_accepted_tick = k;
        in_loss = false;
      }
      const std::uint64_t silent = k - last_accepted_tick;
      const bool lost = (s.status().input_flags & io::kInputLost) != 0;
      if (silent == timeout_ticks_ + 1) {
        ++r.losses;
        in_loss = true;
        loss_started = k;
        r.late_stops += lost ? 0U : 1U;
      }
      const io::BaseState<double> b = s.plant().state().base;
      const double stop_ticks = std::max(spec.base.max_vx_mps, spec.base.max_vy_mps) /
                                    spec.base.max_accel_mps2 / robot_->period_s() +
                                2.0;
      if (in_loss && k == loss_started + static_cast<std::uint64_t>(stop_ticks) &&
          (std::fabs(b.vx_mps) > 1e-6 || std::fabs(b.vy_mps) > 1e-6)) {
        ++r.base_not_stopped;
      }
      r.out_of_limits += within_limits(spec, s.plant().state()) ? 0U : 1U;
      if (!running) {
        break;
      }
    }
    r.success = sim().success();
    r.guard = link_->guard_counters();
    r.link = link_->counters();
    return r;
  }

 private:
  static bool within_limits(const robots::RobotSpec& spec, const io::RobotState<double>& st) {
    constexpr double kEps = 1e-6;
    const io::BaseState<double>& b = st.base;
    bool ok = std::fabs(b.vx_mps) <= spec.base.max_vx_mps + kEps &&
              std::fabs(b.vy_mps) <= spec.base.max_vy_mps + kEps &&
              std::fabs(b.wz_radps) <= spec.base.max_wz_radps + kEps;
    ok = ok && st.torso_lift_m >= spec.torso.lift_min_m - kEps &&
         st.torso_lift_m <= spec.torso.lift_max_m + kEps;
    for (std::size_t side = 0; side < 2; ++side) {
      for (std::size_t j = 0; j < kinematics::kArmJoints; ++j) {
        const kinematics::JointSpec& js = spec.arms[side].joints[j];
        ok = ok && st.arm_q_rad[side][j] >= js.lower_rad - kEps &&
             st.arm_q_rad[side][j] <= js.upper_rad + kEps;
      }
    }
    return ok;
  }

  Auth auth_;
  const host_sim::Scene& scene_;
  std::unique_ptr<SimRobotView> robot_;
  std::unique_ptr<TickTimer> timer_;
  std::unique_ptr<Link> link_;
  send::UdpPeer peer_;
  std::unique_ptr<OnboardLoop<Link>> loop_;
  std::unique_ptr<Sender> sender_;
  std::unique_ptr<host_sim::ScriptedOperator> op_;
  std::uint64_t timeout_ticks_ = 0;
};

}  // namespace teleop::onboard::testing
