// The operator side: numbering and binding of its packets, the handshake with the robot's
// guard, and every check on the robot's status packets (tag, peer, replay, restart, age).

#include "firmware/protocol/operator_sender.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "firmware/protocol/status_packet.hpp"
#include "tests/protocol/guard_rig.hpp"

namespace teleop::protocol {
namespace {

using testing::GuardRig;
using testing::kMs;
using testing::kRobotNonce;
using testing::kSessionA;
using StatusBuffer = std::array<std::uint8_t, kStatusBytes>;
using Sender = OperatorSender<double, hal::SodiumHmac128>;

constexpr std::uint64_t kOtherNonce = 0x7777000011112222ULL;

class SenderTest : public ::testing::Test {
 protected:
  /// A status of robot session `nonce` with robot counter `counter`, answering `peer`.
  StatusBuffer status(std::uint64_t nonce, std::uint64_t counter, std::uint64_t sent_ns,
                      std::uint64_t peer = kSessionA, std::uint32_t tick = 42) const {
    io::Status<double> s = testing::sample_status<double>();
    s.tick = tick;
    StatusBuffer b{};
    (void)encode_status(s, Header{0, nonce, counter, sent_ns, peer}, rig.auth(),
                        std::span<std::uint8_t>(b));
    return b;
  }
  StatusVerdict accept(const StatusBuffer& b, std::uint64_t rx_ns) {
    return sender.accept_status(b, rx_ns, got);
  }
  std::array<std::uint8_t, kOperatorInputBytes> send(std::uint64_t now_ns) {
    std::array<std::uint8_t, kOperatorInputBytes> b{};
    EXPECT_EQ(sender.encode(testing::sample_input<double>(), now_ns, b).status,
              ProtocolStatus::kOk);
    return b;
  }

  GuardRig rig;
  Sender sender{rig.auth(), kSessionA};
  io::Status<double> got;
};

TEST_F(SenderTest, Encode_CountsFromOne_BindsToTheLearnedNonce) {
  auto b = send(1000);
  EXPECT_EQ(get_u64(b, kOffSession), kSessionA);
  EXPECT_EQ(get_u64(b, kOffCounter), 1U);
  EXPECT_EQ(get_u64(b, kOffTimestamp), 1000U);
  EXPECT_EQ(get_u64(b, kOffPeer), 0U) << "nonce not learned yet";
  b = send(2000);
  EXPECT_EQ(get_u64(b, kOffCounter), 2U);
  io::OperatorInput<double> bad;
  bad.hands[0].grip = 3.0;
  std::array<std::uint8_t, kOperatorInputBytes> out{};
  EXPECT_EQ(sender.encode(bad, 3000, out).status, ProtocolStatus::kBadValue);
  EXPECT_EQ(sender.counter(), 2U) << "a failed encode uses no counter";
}

TEST_F(SenderTest, Handshake_UnboundThenStatusThenAccepted) {
  EXPECT_EQ(rig.feed(send(0), 0), Verdict::kUnbound);
  // The robot answers the unbound packet with a status carrying its nonce as session id.
  EXPECT_EQ(accept(status(kRobotNonce, 1, 1 * kMs), 1 * kMs), StatusVerdict::kRebound);
  EXPECT_EQ(sender.robot_nonce(), kRobotNonce);
  EXPECT_EQ(got.tick, 42U);
  EXPECT_EQ(got.estop, io::EstopState::kReleased);
  EXPECT_TRUE(got.guard_active);
  EXPECT_EQ(rig.feed(send(2 * kMs), 2 * kMs), Verdict::kAccepted);
  EXPECT_EQ(accept(status(kRobotNonce, 2, 3 * kMs), 3 * kMs), StatusVerdict::kAccepted);
}

TEST_F(SenderTest, RobotRestart_Rebinds_OldRobotSessionRefusedAfterwards) {
  ASSERT_EQ(accept(status(kRobotNonce, 1, 0), 0), StatusVerdict::kRebound);
  ASSERT_EQ(accept(status(kRobotNonce, 2, 20 * kMs), 20 * kMs), StatusVerdict::kAccepted);
  const StatusBuffer old_unseen = status(kRobotNonce, 3, 40 * kMs);
  EXPECT_EQ(accept(status(kOtherNonce, 1, 5 * kMs), 45 * kMs), StatusVerdict::kRebound)
      << "a restarted robot: new nonce, counter from 1, another clock";
  EXPECT_EQ(sender.robot_nonce(), kOtherNonce);
  EXPECT_EQ(accept(old_unseen, 50 * kMs), StatusVerdict::kOldSession)
      << "a replayed status of the old robot session cannot pull the operator back";
  EXPECT_EQ(sender.robot_nonce(), kOtherNonce);
  const auto p = send(60 * kMs);
  EXPECT_EQ(get_u64(p, kOffPeer), kOtherNonce);
}

TEST_F(SenderTest, StatusChecks_EachVerdict_OutUntouched) {
  ASSERT_EQ(accept(status(kRobotNonce, 5, 0, kSessionA, 7), 0), StatusVerdict::kRebound);
  ASSERT_EQ(got.tick, 7U);
  auto expect = [&](const StatusBuffer& b, StatusVerdict v, std::uint64_t rx, const char* what) {
    const std::uint32_t was = sender.count_of(v);
    EXPECT_EQ(accept(b, rx), v) << what;
    EXPECT_EQ(sender.count_of(v), was + 1) << what;
    EXPECT_EQ(got.tick, 7U) << "out untouched: " << what;
  };
  StatusBuffer b = status(kRobotNonce, 6, 1 * kMs);
  b[700 - 20] ^= 1U;
  expect(b, StatusVerdict::kBadTag, 1 * kMs, "tag");
  b = status(kRobotNonce, 6, 1 * kMs);
  b[0] = 'X';
  expect(b, StatusVerdict::kBadMagic, 1 * kMs, "magic");
  b = status(kRobotNonce, 6, 1 * kMs);
  b[4] = 1;
  expect(b, StatusVerdict::kBadVersion, 1 * kMs, "version");
  expect(status(kRobotNonce, 6, 1 * kMs, kSessionA + 1), StatusVerdict::kWrongPeer, 1 * kMs,
         "answers another operator session");
  expect(status(kRobotNonce, 5, 1 * kMs), StatusVerdict::kReplayed, 1 * kMs, "replay");
  expect(status(kRobotNonce, 4, 1 * kMs), StatusVerdict::kLate, 1 * kMs, "reordered");
  expect(status(kRobotNonce, 6, 1 * kMs), StatusVerdict::kStale, 300 * kMs, "held back");
  b = status(kRobotNonce, 7, 1 * kMs);
  b[84] = 9;  // e-stop state 9 under a valid tag
  testing::retag(std::span<std::uint8_t>(b), rig.auth());
  expect(b, StatusVerdict::kBadValue, 1 * kMs, "value");
  std::array<std::uint8_t, 10> tiny{};
  EXPECT_EQ(sender.accept_status(tiny, 0, got), StatusVerdict::kTooShort);
  EXPECT_EQ(accept(status(kRobotNonce, 8, 2 * kMs, kSessionA, 8), 2 * kMs),
            StatusVerdict::kAccepted);
  EXPECT_EQ(got.tick, 8U);
}

// Found by fuzz_status_packet: before the first status the learned nonce is 0, so a status
// of robot session 0 compared equal to it and was accepted without binding anything.
TEST_F(SenderTest, RobotSessionZero_Refused_BeforeAndAfterBinding) {
  EXPECT_EQ(accept(status(0, 1, 0), 0), StatusVerdict::kOldSession);
  EXPECT_EQ(sender.robot_nonce(), 0U);
  EXPECT_EQ(got.tick, 0U) << "out untouched";
  ASSERT_EQ(accept(status(kRobotNonce, 1, 0), 0), StatusVerdict::kRebound);
  EXPECT_EQ(accept(status(0, 2, 1 * kMs), 1 * kMs), StatusVerdict::kOldSession);
  EXPECT_EQ(sender.robot_nonce(), kRobotNonce);
}

TEST(StatusVerdict, Names) {
  EXPECT_STREQ(to_string(StatusVerdict::kRebound), "rebound");
  EXPECT_STREQ(to_string(StatusVerdict::kWrongPeer), "wrong_peer");
  EXPECT_STREQ(to_string(StatusVerdict::kBadValue), "bad_value");
  EXPECT_STREQ(to_string(static_cast<StatusVerdict>(99)), "unknown");
}

}  // namespace
}  // namespace teleop::protocol
