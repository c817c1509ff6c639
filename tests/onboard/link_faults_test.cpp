// Fault injection end to end: real sockets on 127.0.0.1, the onboard loop on the simulated
// clock, a scene of host_sim driven by its scripted operator. For each fault: no measured
// value outside the robot's limits, the watchdog flags every silence longer than its time by
// the next tick and the base comes to rest, nothing forged or replayed is accepted, each
// rejection counter equals what was injected, and the task succeeds where the link allows.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <random>

#include "tests/onboard/link_rig.hpp"

namespace teleop::onboard::testing {
namespace {

/// Drops each packet with probability p.
class RandomLoss final : public FaultModel {
 public:
  RandomLoss(double p, std::uint32_t seed) : p_(p), rng_(seed) {}
  void deliver(const Bytes& b, std::uint64_t /*k*/, const Send& send) override {
    if (u_(rng_) < p_) {
      ++dropped;
      return;
    }
    ++delivered;
    send(b);
  }
  std::uint64_t dropped = 0, delivered = 0;

 private:
  double p_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
};

/// Drops everything between two ticks.
class Burst final : public FaultModel {
 public:
  Burst(std::uint64_t from, std::uint64_t ticks) : from_(from), to_(from + ticks) {}
  void deliver(const Bytes& b, std::uint64_t k, const Send& send) override {
    if (k >= from_ && k < to_) {
      ++dropped;
      return;
    }
    send(b);
  }
  std::uint64_t dropped = 0;

 private:
  std::uint64_t from_, to_;
};

TEST(LinkFaults, TenPercentLoss_StillSucceeds) {
  LinkRig rig(kScene, kSeconds);
  RandomLoss net(0.10, 7);
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.guard.accepted, net.delivered);
  EXPECT_GT(net.dropped, 0U);
}

TEST(LinkFaults, FiftyPercentLoss_IsSafe) {
  LinkRig rig(kScene, kSeconds);
  RandomLoss net(0.50, 11);
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_EQ(r.guard.accepted, net.delivered);
}

TEST(LinkFaults, Bursts_OfTwoHundredMillisecondsAndTwoSeconds_StopTheBase) {
  for (const double burst_s : {0.2, 2.0}) {
    LinkRig rig(kScene, kSeconds);
    const auto ticks = static_cast<std::uint64_t>(burst_s / 0.002);
    Burst net(6000, ticks);  // at 12 s the base is driving through the door
    const RigResult r = rig.run(net);
    expect_safe(r);
    EXPECT_GE(r.losses, 1U) << burst_s << " s";
    EXPECT_EQ(r.guard.accepted, r.packets - net.dropped);
  }
}

/// Holds every packet back for a random number of ticks (0..max): late ones are overtaken.
/// Tracks which deliveries must count as late (older than one already delivered).
class Jitter final : public FaultModel {
 public:
  Jitter(std::uint64_t max_ticks, std::uint32_t seed) : max_(max_ticks), rng_(seed) {}
  void deliver(const Bytes& b, std::uint64_t k, const Send& /*send*/) override {
    std::uniform_int_distribution<std::uint64_t> d(0, max_);
    held_.push_back({k + d(rng_), seq_++, b});
  }
  void before_tick(std::uint64_t k, const Send& send) override {
    std::stable_sort(held_.begin(), held_.end(),
                     [](const Held& a, const Held& b) { return a.due < b.due; });
    while (!held_.empty() && held_.front().due <= k) {
      const Held h = held_.front();
      held_.pop_front();
      if (has_newest_ && h.seq < newest_) {
        ++late;
      } else {
        newest_ = h.seq;
        has_newest_ = true;
      }
      send(h.bytes);
    }
  }
  std::uint64_t late = 0;

 private:
  struct Held {
    std::uint64_t due, seq;
    Bytes bytes;
  };
  std::uint64_t max_;
  std::mt19937 rng_;
  std::deque<Held> held_;
  std::uint64_t seq_ = 0, newest_ = 0;
  bool has_newest_ = false;
};

TEST(LinkFaults, DelayJitterAndReordering_LateOnesAreRefusedNotUsed) {
  LinkRig rig(kScene, kSeconds);
  Jitter net(10, 5);  // up to 20 ms: overtaking, within the freshness bound
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_GT(net.late, 0U);
  EXPECT_EQ(r.guard.late, net.late);
  EXPECT_EQ(r.guard.accepted, r.packets - net.late);
}

/// Sends a share of the packets twice.
class Duplicates final : public FaultModel {
 public:
  void deliver(const Bytes& b, std::uint64_t /*k*/, const Send& send) override {
    send(b);
    if (u_(rng_) < 0.3) {
      send(b);
      ++dups;
    }
  }
  std::uint64_t dups = 0;

 private:
  std::mt19937 rng_{3};
  std::uniform_real_distribution<double> u_{0.0, 1.0};
};

TEST(LinkFaults, Duplicates_CountAsReplays) {
  LinkRig rig(kScene, kSeconds);
  Duplicates net;
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_GT(net.dups, 0U);
  EXPECT_EQ(r.guard.replayed, net.dups);
  EXPECT_EQ(r.guard.accepted, r.packets);
}

/// Flips one byte in a share of the packets (and drops the original): the header's magic,
/// version and length fail their own checks, every other byte the tag.
class Corrupt final : public FaultModel {
 public:
  void deliver(const Bytes& b, std::uint64_t /*k*/, const Send& send) override {
    if (u_(rng_) >= 0.2) {
      send(b);
      return;
    }
    Bytes c = b;
    std::uniform_int_distribution<std::size_t> at(0, c.size() - 1);
    std::uniform_int_distribution<int> bit(0, 7);
    const std::size_t i = at(rng_);
    c[i] ^= static_cast<std::uint8_t>(1U << bit(rng_));
    if (i < 4) {
      ++bad_magic;
    } else if (i == 4) {
      ++bad_version;
    } else if (i == 6 || i == 7) {
      ++bad_length;
    } else {
      ++bad_tag;
    }
    send(c);
  }
  std::uint64_t bad_magic = 0, bad_version = 0, bad_length = 0, bad_tag = 0;

 private:
  std::mt19937 rng_{9};
  std::uniform_real_distribution<double> u_{0.0, 1.0};
};

TEST(LinkFaults, CorruptedBytes_AreEachCountedByTheirCheck) {
  LinkRig rig(kScene, kSeconds);
  Corrupt net;
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  const auto& g = r.guard;
  EXPECT_EQ(g.bad_magic, net.bad_magic);
  EXPECT_EQ(g.bad_version, net.bad_version);
  EXPECT_EQ(g.bad_length, net.bad_length);
  EXPECT_EQ(g.bad_tag, net.bad_tag);
  EXPECT_GT(net.bad_tag, 0U);
  EXPECT_EQ(g.accepted, r.packets - net.bad_magic - net.bad_version - net.bad_length - net.bad_tag);
}

/// Besides every real packet, the same input encoded with another key.
class WrongKey final : public FaultModel {
 public:
  WrongKey() : other_(test_key(77)), forger_(other_, LinkRig::kSession) {}
  void deliver(const Bytes& b, std::uint64_t /*k*/, const Send& send) override {
    send(b);
    std::array<std::uint8_t, 256> tx{};
    io::OperatorInput<double> in{};
    const protocol::EncodeResult e = forger_.encode(in, 0, tx);
    // Bound to the robot's real nonce (not secret: it travels in the clear).
    (void)e;
    Bytes f(tx.begin(), tx.begin() + static_cast<long>(e.size));
    // Put the robot's nonce where the peer field is, so only the tag tells them apart.
    for (std::size_t i = 0; i < 8; ++i) {
      f[32 + i] = static_cast<std::uint8_t>(LinkRig::kRobotNonce >> (8 * i));
    }
    send(f);
    ++forged;
  }
  std::uint64_t forged = 0;

 private:
  Auth other_;
  Sender forger_;
};

TEST(LinkFaults, WrongKey_IsNeverAccepted) {
  LinkRig rig(kScene, kSeconds);
  WrongKey net;
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.guard.bad_tag, net.forged);
  EXPECT_EQ(r.guard.accepted, r.packets);
}

/// Captures packets and sends each again 50 ticks later (a recording replayed).
class Replay final : public FaultModel {
 public:
  void deliver(const Bytes& b, std::uint64_t k, const Send& send) override {
    send(b);
    if (k % 7 == 0) {
      later_.push_back({k + 50, b});
    }
  }
  void before_tick(std::uint64_t k, const Send& send) override {
    while (!later_.empty() && later_.front().first <= k) {
      send(later_.front().second);
      later_.pop_front();
      ++replayed;
    }
  }
  std::uint64_t replayed = 0;

 private:
  std::deque<std::pair<std::uint64_t, Bytes>> later_;
};

TEST(LinkFaults, ReplayedPackets_SameSession_AreRefused) {
  LinkRig rig(kScene, kSeconds);
  Replay net;
  const RigResult r = rig.run(net);
  expect_safe(r);
  EXPECT_TRUE(r.success);
  EXPECT_GT(net.replayed, 0U);
  EXPECT_EQ(r.guard.replayed, net.replayed);
  EXPECT_EQ(r.guard.accepted, r.packets);
}

TEST(LinkFaults, ReplayedPackets_OfAnOldSession_AreRefusedAfterANewOne) {
  LinkRig rig(kScene, kSeconds);
  Replay net;
  // The operator's program restarts at 10 s; the replays of the first session's packets that
  // fall after the new session's first accepted packet are old-session packets.
  const RigResult r = rig.run(net, 5000);
  expect_safe(r);
  EXPECT_GT(r.guard.old_session, 0U);
  EXPECT_EQ(r.guard.replayed + r.guard.old_session, net.replayed);
  EXPECT_EQ(r.guard.sessions_started, 2U);
}

}  // namespace
}  // namespace teleop::onboard::testing
