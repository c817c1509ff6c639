// The guard's checks one by one: each verdict, its counter and nothing else; the order of
// the checks; the tag budget; sessions, the retired table and the nonce rotation.

#include "firmware/protocol/operator_link_guard.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "firmware/protocol/status_packet.hpp"
#include "tests/protocol/guard_rig.hpp"

namespace teleop::protocol {
namespace {

using testing::GuardRig;
using testing::kMs;
using testing::kRobotNonce;
using testing::kSessionA;
using testing::kSessionB;
using testing::Packet;

/// Sums every verdict counter: each check must add exactly one.
std::uint32_t total(const GuardCounters& c) {
  return c.accepted + c.too_short + c.bad_magic + c.bad_length + c.bad_version + c.rate_limited +
         c.bad_tag + c.unbound + c.old_session + c.session_table_full + c.replayed + c.late +
         c.stale + c.bad_value;
}

TEST(OperatorLinkGuard, FirstBoundSession_Accepted_OutHoldsTheInput) {
  GuardRig rig;
  io::OperatorInput<double> in = testing::sample_input<double>();
  in.estop = true;
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 5, 0, kRobotNonce, in), 1 * kMs), Verdict::kAccepted);
  EXPECT_EQ(rig.out().sequence, 5U) << "the counter's low 32 bits";
  EXPECT_TRUE(rig.out().estop);
  EXPECT_EQ(rig.out().hands[1].grip, 0.5);
  EXPECT_EQ(rig.guard().session(), kSessionA);
  EXPECT_EQ(rig.guard().newest_counter(), 5U);
  EXPECT_EQ(rig.guard().counters().accepted, 1U);
  EXPECT_EQ(rig.guard().counters().sessions_started, 1U);
  EXPECT_EQ(total(rig.guard().counters()), 1U);
}

TEST(OperatorLinkGuard, EachCheck_ItsOwnCounter_OutUntouched) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 10, 0), 0), Verdict::kAccepted);
  ASSERT_EQ(rig.feed(rig.packet(kSessionB, 1, 0), 0), Verdict::kAccepted);  // A retired
  const Packet good = rig.packet(kSessionB, 20, 0);

  auto expect = [&](std::span<const std::uint8_t> d, Verdict v, std::uint32_t GuardCounters::*c,
                    const char* what, std::uint64_t rx_ns = 1 * kMs) {
    const std::uint32_t was = rig.guard().counters().*c;
    const std::uint32_t all = total(rig.guard().counters());
    const std::uint32_t seq = rig.out().sequence;
    EXPECT_EQ(rig.feed(d, rx_ns), v) << what;
    EXPECT_EQ(rig.guard().counters().*c, was + 1) << what;
    EXPECT_EQ(total(rig.guard().counters()), all + 1) << what;
    if (v != Verdict::kAccepted) {
      EXPECT_EQ(rig.out().sequence, seq) << "out untouched: " << what;
    }
  };
  const std::span<const std::uint8_t> g(good);
  expect(g.first(55), Verdict::kTooShort, &GuardCounters::too_short, "too short");
  Packet p = good;
  p[0] = 'X';
  expect(p, Verdict::kBadMagic, &GuardCounters::bad_magic, "magic");
  expect(g.first(183), Verdict::kBadLength, &GuardCounters::bad_length, "truncated");
  p = good;
  p[4] = 1;
  expect(p, Verdict::kBadVersion, &GuardCounters::bad_version, "version 1");
  expect(GuardRig::forged(good), Verdict::kBadTag, &GuardCounters::bad_tag, "tag");
  expect(rig.packet(kSessionB, 21, 0, 0), Verdict::kUnbound, &GuardCounters::unbound,
         "peer 0: nonce not learned yet");
  expect(rig.packet(kSessionB, 21, 0, kRobotNonce + 1), Verdict::kUnbound, &GuardCounters::unbound,
         "another robot nonce");
  expect(rig.packet(kSessionA, 11, 0), Verdict::kOldSession, &GuardCounters::old_session,
         "retired session");
  expect(rig.packet(kSessionB, 1, 0), Verdict::kReplayed, &GuardCounters::replayed, "replay");
  expect(rig.packet(kSessionB, 0, 0), Verdict::kReplayed, &GuardCounters::replayed, "counter 0");
  io::OperatorInput<double> bad = testing::sample_input<double>();
  bad.hands[0].grip = 1.0;
  Packet v = rig.packet(kSessionB, 22, 0, kRobotNonce, bad);
  put_f32(v, 72 + 28, 2.0F);  // grip 2 with a valid tag: only a key holder can send this
  testing::retag(std::span<std::uint8_t>(v), rig.auth());
  expect(v, Verdict::kBadValue, &GuardCounters::bad_value, "value");
  expect(rig.packet(kSessionB, 23, 0), Verdict::kAccepted, &GuardCounters::accepted, "good");
  expect(rig.packet(kSessionB, 22, 0), Verdict::kLate, &GuardCounters::late, "reordered");
  expect(rig.packet(kSessionB, 24, 0), Verdict::kStale, &GuardCounters::stale,
         "sent at 0, received 200 ms later", 200 * kMs);
}

TEST(OperatorLinkGuard, Stale_BeyondMaxAge_Counted) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 1 * kMs), Verdict::kAccepted);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 2, 2 * kMs), 102 * kMs), Verdict::kAccepted)
      << "100 ms (minus the allowance) is the limit";
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 3, 4 * kMs), 106 * kMs), Verdict::kStale);
  EXPECT_EQ(rig.guard().counters().stale, 1U);
  EXPECT_EQ(rig.guard().newest_counter(), 2U) << "a stale packet moves nothing";
}

TEST(OperatorLinkGuard, Order_BadTagWinsOverOldSessionReplayAndUnbound) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted);
  ASSERT_EQ(rig.feed(rig.packet(kSessionB, 1, 0), 0), Verdict::kAccepted);
  EXPECT_EQ(rig.feed(GuardRig::forged(rig.packet(kSessionA, 2, 0)), 0), Verdict::kBadTag)
      << "wrong-tagged and old-session: only the tag";
  EXPECT_EQ(rig.feed(GuardRig::forged(rig.packet(kSessionB, 1, 0)), 0), Verdict::kBadTag);
  EXPECT_EQ(rig.feed(GuardRig::forged(rig.packet(kSessionB, 2, 0, 0)), 0), Verdict::kBadTag);
  EXPECT_EQ(rig.guard().counters().bad_tag, 3U);
  EXPECT_EQ(rig.guard().counters().old_session, 0U);
  EXPECT_EQ(rig.guard().counters().replayed, 0U);
  EXPECT_EQ(rig.guard().counters().unbound, 0U);
}

TEST(OperatorLinkGuard, Order_FrameBeforeBudget_UnboundBeforeSession_ReplayBeforeValue) {
  GuardConfig cfg;
  cfg.max_tag_checks_per_tick = 2;
  GuardRig rig(cfg);
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted);
  Packet v1 = rig.packet(kSessionA, 2, 0);
  v1[4] = 1;
  EXPECT_EQ(rig.feed(v1, 0), Verdict::kBadVersion) << "costs no tag check";
  EXPECT_EQ(rig.feed(rig.packet(kSessionB, 1, 0, 7), 0), Verdict::kUnbound)
      << "unbound before the session is looked at";
  EXPECT_EQ(rig.guard().session(), kSessionA);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 3, 0), 0), Verdict::kRateLimited)
      << "budget of 2 spent (1 accepted + 1 unbound), even for a good packet";
  EXPECT_EQ(rig.feed(GuardRig::forged(rig.packet(kSessionA, 3, 0)), 0), Verdict::kRateLimited)
      << "the budget comes before the tag";
  rig.guard().begin_tick();
  io::OperatorInput<double> in = testing::sample_input<double>();
  Packet replay_bad = rig.packet(kSessionA, 1, 0, kRobotNonce, in);
  put_f32(replay_bad, 44, std::numeric_limits<float>::quiet_NaN());
  testing::retag(std::span<std::uint8_t>(replay_bad), rig.auth());
  EXPECT_EQ(rig.feed(replay_bad, 0), Verdict::kReplayed) << "replayed before the values";
}

TEST(OperatorLinkGuard, TagBudget_PerTick_BoundsAFlood) {
  GuardRig rig;  // the default budget
  const Packet bad = GuardRig::forged(rig.packet(kSessionA, 1, 0));
  const std::uint32_t budget = GuardConfig{}.max_tag_checks_per_tick;
  for (std::uint32_t i = 0; i < budget; ++i) {
    ASSERT_EQ(rig.feed(bad, 0), Verdict::kBadTag) << i;
  }
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kRateLimited);
  EXPECT_EQ(rig.guard().counters().rate_limited, 1U);
  rig.guard().begin_tick();
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted)
      << "the next tick checks again";
}

TEST(OperatorLinkGuard, Late_MarkedSeen_NeverUsed) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted);
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 3, 0), 0), Verdict::kAccepted);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 2, 0), 0), Verdict::kLate);
  EXPECT_EQ(rig.out().sequence, 3U) << "newest wins: a late packet is not used";
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 2, 0), 0), Verdict::kReplayed);
}

TEST(OperatorLinkGuard, FailedPacket_ChangesNoState) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 1, 0), 0), Verdict::kAccepted);
  // A new session whose first packet has a bad value does not replace the current one.
  Packet b = rig.packet(kSessionB, 9, 0);
  b[40] = 9;  // device 9
  testing::retag(std::span<std::uint8_t>(b), rig.auth());
  ASSERT_EQ(rig.feed(b, 0), Verdict::kBadValue);
  EXPECT_EQ(rig.guard().session(), kSessionA);
  EXPECT_EQ(rig.guard().retired_count(), 0U);
  // A bad-value packet of the current session does not advance its window.
  Packet c = rig.packet(kSessionA, 2, 0);
  c[41] = 0x80;
  testing::retag(std::span<std::uint8_t>(c), rig.auth());
  ASSERT_EQ(rig.feed(c, 0), Verdict::kBadValue);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 2, 0), 0), Verdict::kAccepted);
}

TEST(OperatorLinkGuard, NewSession_ReplacesCurrent_OldOneRetiredForGood) {
  GuardRig rig;
  ASSERT_EQ(rig.feed(rig.packet(kSessionA, 500, 0), 0), Verdict::kAccepted);
  EXPECT_EQ(rig.feed(rig.packet(kSessionB, 1, 10 * kMs), 10 * kMs), Verdict::kAccepted)
      << "a restarted operator starts again at 1";
  EXPECT_EQ(rig.guard().session(), kSessionB);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 501, 12 * kMs), 12 * kMs), Verdict::kOldSession);
  EXPECT_EQ(rig.feed(rig.packet(kSessionA, 1'000'000, 12 * kMs), 12 * kMs), Verdict::kOldSession);
  EXPECT_EQ(rig.guard().counters().sessions_started, 2U);
  EXPECT_EQ(rig.guard().retired_count(), 1U);
}

TEST(OperatorLinkGuard, RetiredTableFull_NewSessionRefused_UntilTheNonceRotates) {
  GuardRig rig;
  std::uint64_t t = 0;
  for (std::uint64_t s = 1; s <= kRetiredSessions + 1; ++s) {
    ASSERT_EQ(rig.feed(rig.packet(s, 1, t), t), Verdict::kAccepted) << s;
    t += kMs;
  }
  const std::uint64_t current = kRetiredSessions + 1;
  ASSERT_EQ(rig.guard().retired_count(), kRetiredSessions);
  EXPECT_TRUE(rig.guard().nonce_rotation_due());
  EXPECT_EQ(rig.feed(rig.packet(100, 1, t), t), Verdict::kSessionTableFull);
  EXPECT_EQ(rig.guard().counters().session_table_full, 1U);
  EXPECT_EQ(rig.feed(rig.packet(current, 2, t), t), Verdict::kAccepted)
      << "the current session continues";
  EXPECT_EQ(rig.feed(rig.packet(1, 2, t), t), Verdict::kOldSession);

  EXPECT_FALSE(rig.guard().rotate_nonce(0));
  EXPECT_FALSE(rig.guard().rotate_nonce(kRobotNonce));
  const std::uint64_t fresh = 0x0DDBA11CAFEF00DULL;
  ASSERT_TRUE(rig.guard().rotate_nonce(fresh));
  EXPECT_EQ(rig.guard().nonce(), fresh);
  EXPECT_FALSE(rig.guard().nonce_rotation_due());
  EXPECT_EQ(rig.guard().counters().nonce_rotations, 1U);
  // Everything bound to the old nonce, the current session's packets included, is unbound.
  EXPECT_EQ(rig.feed(rig.packet(1, 3, t), t), Verdict::kUnbound);
  EXPECT_EQ(rig.feed(rig.packet(current, 3, t), t), Verdict::kUnbound);
  // The current operator rebinds and continues its counters; a retired session that learns
  // the new nonce is a key holder's new session (the table starts empty).
  EXPECT_EQ(rig.feed(rig.packet(current, 3, t, fresh), t), Verdict::kAccepted);
  EXPECT_EQ(rig.feed(rig.packet(current, 2, t, fresh), t), Verdict::kReplayed)
      << "the window survived the rotation";
  EXPECT_EQ(rig.feed(rig.packet(100, 1, t, fresh), t), Verdict::kAccepted);
  EXPECT_EQ(rig.guard().retired_count(), 1U);
}

TEST(Verdict, Names) {
  EXPECT_STREQ(to_string(Verdict::kAccepted), "accepted");
  EXPECT_STREQ(to_string(Verdict::kRateLimited), "rate_limited");
  EXPECT_STREQ(to_string(Verdict::kSessionTableFull), "session_table_full");
  EXPECT_STREQ(to_string(Verdict::kBadValue), "bad_value");
  EXPECT_STREQ(to_string(static_cast<Verdict>(200)), "unknown");
}

}  // namespace
}  // namespace teleop::protocol
