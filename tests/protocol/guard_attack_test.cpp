// Attacks on the operator link, each one a test that version 1 (CRC and a 32-bit sequence,
// no key) would fail: replays, blind forgery, a forged jump ahead, packets of an earlier
// robot or operator session, and held-back packets.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "firmware/protocol/operator_link_guard.hpp"
#include "tests/protocol/guard_rig.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::protocol {
namespace {

using testing::GuardRig;
using testing::kMs;
using testing::kRobotNonce;
using testing::kSessionA;
using testing::kSessionB;
using testing::Packet;

TEST(GuardAttack, TwoCapturedPacketsReplayedAlternately_NeverKeepTheInputFresh) {
  GuardRig rig;
  const Packet p1 = rig.packet(kSessionA, 1, 0);
  const Packet p2 = rig.packet(kSessionA, 2, 2 * kMs);
  ASSERT_EQ(rig.feed(p1, 1 * kMs), Verdict::kAccepted);
  ASSERT_EQ(rig.feed(p2, 3 * kMs), Verdict::kAccepted);
  // Version 1 took an older sequence far enough back as a "restart", so alternating two
  // recordings kept the link alive. Here every copy after the first acceptance is a replay.
  for (int i = 0; i < 200; ++i) {
    rig.guard().begin_tick();  // one replay a tick, so the tag budget is not what stops it
    const auto rx = static_cast<std::uint64_t>(4 + 2 * i) * kMs;
    ASSERT_EQ(rig.feed(i % 2 == 0 ? p1 : p2, rx), Verdict::kReplayed) << i;
  }
  EXPECT_EQ(rig.guard().counters().accepted, 2U);
  EXPECT_EQ(rig.out().sequence, 2U);
}

TEST(GuardAttack, BlindForger_RandomSessionsCountersAndTags_NeverAccepted) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted);
  std::mt19937_64 g(0xF0F0F0F0ULL);
  const std::uint32_t n = test_support::scaled(std::uint32_t{20000});
  for (std::uint32_t i = 0; i < n; ++i) {
    if (i % 64 == 0) {
      rig.guard().begin_tick();
    }
    // A well-formed header (it gets past the frame checks to the tag), random fields.
    const std::uint64_t session = (i % 3 == 0) ? kSessionA : g();
    Packet b = rig.packet(session, g(), g(), (i % 2 == 0) ? kRobotNonce : g());
    for (std::size_t k = kOperatorInputBytes - kTagBytes; k < kOperatorInputBytes; ++k) {
      b[k] = static_cast<std::uint8_t>(g());
    }
    ASSERT_EQ(rig.feed(b, 1 * kMs), Verdict::kBadTag) << i;
  }
  EXPECT_EQ(rig.guard().counters().accepted, 1U);
  EXPECT_EQ(rig.guard().session(), kSessionA);
  EXPECT_EQ(rig.guard().newest_counter(), 1U) << "no forged packet moved the window";
}

TEST(GuardAttack, ForgedPacketFarAhead_NoLockout) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 10, 0), 0), Verdict::kAccepted);
  // Version 1 would take sequence + 1000 and then drop the real operator's packets as stale.
  EXPECT_EQ(rig.feed(GuardRig::forged(rig.packet(kSessionA, 1010, 1 * kMs)), 1 * kMs),
            Verdict::kBadTag);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 11, 2 * kMs), 2 * kMs), Verdict::kAccepted);
  EXPECT_EQ(rig.out().sequence, 11U);
}

TEST(GuardAttack, OldRobotSession_AfterRestart_Refused) {
  GuardRig before;
  std::array<Packet, 5> recorded{};
  for (std::uint64_t c = 1; c <= recorded.size(); ++c) {
    recorded[c - 1] = before.packet(kSessionA, c, c * kMs);
    ASSERT_EQ(before.feed(recorded[c - 1], c * kMs), Verdict::kAccepted);
  }
  // The robot restarts with a new nonce: every recorded packet is bound to the old one.
  const std::array<std::uint8_t, 32> key = testing::test_key();
  const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(key)};
  testing::Guard after(auth, kRobotNonce ^ 0xFFFF0000FFFF0000ULL, GuardConfig{});
  io::OperatorInput<double> out;
  for (const Packet& p : recorded) {
    EXPECT_EQ(after.check(p, 10 * kMs, out), Verdict::kUnbound);
  }
  EXPECT_EQ(after.counters().accepted, 0U);
  EXPECT_FALSE(after.has_session());
}

TEST(GuardAttack, OldOperatorSession_RefusedOnceANewerOneIsAccepted) {
  GuardRig rig;
  std::array<Packet, 3> old{};
  for (std::uint64_t c = 1; c <= old.size(); ++c) {
    old[c - 1] = rig.packet(kSessionA, c, c * kMs);
    ASSERT_EQ(rig.feed(old[c - 1], c * kMs), Verdict::kAccepted);
  }
  const Packet next_old = rig.packet(kSessionA, 4, 5 * kMs);  // captured, never delivered
  ASSERT_EQ(rig.feed(rig.packet(kSessionB, 1, 5 * kMs), 5 * kMs), Verdict::kAccepted);
  // Replaying session A (even a packet the robot never saw) cannot switch back to it.
  EXPECT_EQ(rig.feed(next_old, 6 * kMs), Verdict::kOldSession);
  for (const Packet& p : old) {
    EXPECT_EQ(rig.feed(p, 6 * kMs), Verdict::kOldSession);
  }
  EXPECT_EQ(rig.guard().session(), kSessionB);
}

TEST(GuardAttack, HeldBackPacket_BeyondMaxAge_Refused) {
  GuardRig rig;
  for (std::uint64_t c = 1; c <= 10; ++c) {
    ASSERT_EQ(rig.feed(rig.packet(kSessionA, c, 2 * c * kMs), 2 * c * kMs + 300'000),
              Verdict::kAccepted);
  }
  // Packet 11 is held back 150 ms (and nothing newer gets through): too old to act on.
  const Packet held = rig.packet(kSessionA, 11, 22 * kMs);
  EXPECT_EQ(rig.feed(held, 172 * kMs), Verdict::kStale);
  EXPECT_EQ(rig.out().sequence, 10U);
  // Held 50 ms instead, it would still have been fresh.
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 12, 24 * kMs), 74 * kMs), Verdict::kAccepted);
}

TEST(GuardAttack, SlowlyGrowingDelay_CannotOutrunTheDriftAllowance) {
  GuardRig rig;
  // An attacker adds 2 ms of delay per second to every packet, twice the 1 ms/s the
  // baseline may creep: the extra delay (1 ms/s net) reaches max_age after 100 s, and from
  // then on nothing gets through, however long it keeps going.
  std::uint64_t last_accepted_sent = 0;
  for (std::uint64_t c = 1; c <= 7'500; ++c) {
    const std::uint64_t sent = 20 * c * kMs;  // 150 s in all
    rig.guard().begin_tick();
    if (rig.feed(rig.packet(kSessionA, c, sent), sent + sent / 500) == Verdict::kAccepted) {
      last_accepted_sent = sent;
    }
  }
  EXPECT_GT(last_accepted_sent, 99'000 * kMs);
  EXPECT_LT(last_accepted_sent, 101'000 * kMs);
  EXPECT_GT(rig.guard().counters().stale, 2000U);
}

}  // namespace
}  // namespace teleop::protocol
