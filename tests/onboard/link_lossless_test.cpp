// The link end to end on a clean network and under a flood: real sockets on 127.0.0.1, the
// onboard loop on the simulated clock, host_sim's scripted operator. Short enough to run on
// every target (the aarch64 build runs it under qemu); the other faults are in
// link_faults_test.cpp.

#include <gtest/gtest.h>

#include <random>

#include "tests/onboard/link_rig.hpp"

namespace teleop::onboard::testing {
namespace {

TEST(LinkEndToEnd, Lossless_AcceptsEveryPacketAndSucceeds) {
  LinkRig rig(kScene, kSeconds);
  Perfect net;
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.guard.accepted, r.packets);
  EXPECT_EQ(r.losses, 0U);
}

TEST(LinkEndToEnd, EstopPacket_LatchesTheCoreAndStopsTheBase) {
  LinkRig rig(kScene, 20.0);
  Perfect net;
  // At 12 s base_arm is driving the base through the door.
  const RigResult r = rig.run(net, LinkRig::kNever, 6000);
  expect_safe(r);
  EXPECT_EQ(rig.sim().status().estop, io::EstopState::kLatched);
  const io::BaseState<double> b = rig.sim().plant().state().base;
  EXPECT_NEAR(b.vx_mps, 0.0, 1e-9);
  EXPECT_NEAR(b.vy_mps, 0.0, 1e-9);
  EXPECT_NEAR(b.wz_radps, 0.0, 1e-9);
  EXPECT_FALSE(r.success) << "nothing moved after the e-stop";
  EXPECT_EQ(r.ticks, 10000U);
}

/// 150 datagrams per tick ahead of the real traffic: 50 of garbage and 100 forged packets
/// with a well-formed header bound to the robot's nonce and a random tag, each costing a tag
/// check (a headset sends under 2 per tick).
class Flood final : public FaultModel {
 public:
  explicit Flood(std::uint64_t real_packet) : template_(real_packet) {}
  void deliver(const Bytes& b, std::uint64_t /*k*/, const Send& send) override {
    if (shape_.empty()) {
      shape_ = b;
    }
    pending_.push_back(b);
    (void)send;
  }
  void before_tick(std::uint64_t /*k*/, const Send& send) override {
    for (int i = 0; i < 150; ++i) {
      if (i % 3 == 0 || shape_.empty()) {
        Bytes g(1 + bytes_(rng_) % 200);
        for (auto& x : g) {
          x = static_cast<std::uint8_t>(bytes_(rng_));
        }
        g[0] = 0;  // never the magic's first byte: counted as bad magic (or too short)
        (g.size() < 8 ? too_short : bad_magic) += 1;
        send(g);
      } else {
        Bytes f = shape_;
        for (std::size_t j = f.size() - 16; j < f.size(); ++j) {
          f[j] = static_cast<std::uint8_t>(bytes_(rng_));
        }
        ++forged;
        send(f);
      }
    }
    for (const Bytes& b : pending_) {
      send(b);  // the real packet after the flood of this tick
    }
    pending_.clear();
  }
  std::uint64_t too_short = 0, bad_magic = 0, forged = 0;

 private:
  std::uint64_t template_;
  Bytes shape_;
  std::vector<Bytes> pending_;
  std::mt19937 rng_{13};
  std::uniform_int_distribution<unsigned> bytes_{0, 255};
};

TEST(LinkEndToEnd, FloodOfAHundredForgeriesPerTick_DoesNotStarveTheOperator) {
  LinkRig rig(kScene, 4.0);  // 2000 ticks, 200 000 flood datagrams
  Flood net(0);
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_EQ(r.losses, 0U) << "the real operator was starved";
  EXPECT_EQ(r.guard.accepted, r.packets);
  EXPECT_EQ(r.guard.bad_tag, net.forged);
  EXPECT_EQ(r.guard.bad_magic + r.guard.too_short, net.bad_magic + net.too_short);
}

}  // namespace
}  // namespace teleop::onboard::testing
