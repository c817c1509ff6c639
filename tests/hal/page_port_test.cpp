// The page's side of the operator link without a server: the fixed ring, and OperatorLink fed
// through a PagePort as the page server's thread feeds it. Page messages meet the same guard
// as UDP datagrams, statuses go back to the connection that sent the newest accepted packet,
// and what the server needs to know about its owner (accepted when, refused how often) is
// reported. No threads: the test pushes and pops both rings itself.

#include "hal/linux/page_port.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::hal {
namespace {

constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kRobotNonce = 0x0123456789abcdefULL;
constexpr std::uint32_t kConn = 7;

using Link = OperatorLink<double, SodiumHmac128>;
using Sender = protocol::OperatorSender<double, SodiumHmac128>;
using Bytes = std::vector<std::uint8_t>;

std::array<std::uint8_t, 32> key_bytes(std::uint8_t first) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(first + i);
  }
  return k;
}

TEST(DatagramRing, KeepsOrder_RefusesWhenFull_AndKeepsAnOversizeMessagesRealSize) {
  DatagramRing<4, 8> ring;
  EXPECT_TRUE(ring.empty());
  const std::array<std::uint8_t, 3> a{1, 2, 3};
  const std::array<std::uint8_t, 12> big{9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
  EXPECT_TRUE(ring.push(a, 1));
  EXPECT_TRUE(ring.push(big, 2));
  EXPECT_TRUE(ring.push(std::span(big).first(8), 3, 5000));
  EXPECT_FALSE(ring.push(a, 4));  // three in flight: one slot tells full from empty
  const auto* m = ring.front();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->connection, 1U);
  EXPECT_TRUE(m->complete());
  EXPECT_EQ(std::vector<std::uint8_t>(m->view().begin(), m->view().end()),
            (std::vector<std::uint8_t>{1, 2, 3}));
  ring.release();
  m = ring.front();
  EXPECT_EQ(m->size, 12U);
  EXPECT_FALSE(m->complete());
  EXPECT_EQ(m->view().size(), 8U);
  ring.release();
  EXPECT_EQ(ring.front()->size, 5000U);
  ring.release();
  EXPECT_TRUE(ring.empty());
  EXPECT_TRUE(ring.push(a, 5));  // wrapped around
  EXPECT_EQ(ring.front()->connection, 5U);
}

/// A link on loopback with a page port attached, and the page's operator.
class LinkWithPage : public ::testing::Test {
 protected:
  void SetUp() override {
    LinkConfig c;
    c.bind_address = "127.0.0.1";
    c.max_datagrams_per_poll = 4;
    ASSERT_EQ(link_.open(c, auth_, kRobotNonce), LinkStatus::kOk);
    link_.attach_page(&port_);
    port_.set_wake([](void* n) noexcept { ++*static_cast<int*>(n); }, &wakes_);
    status_.tick = 42;
  }

  Bytes packet(Sender& s, std::uint64_t now) {
    Bytes b(protocol::kOperatorInputBytes);
    io::OperatorInput<double> in;
    in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
    EXPECT_EQ(s.encode(in, now, b).status, protocol::ProtocolStatus::kOk);
    return b;
  }

  /// The server's part: every queued status for `conn`, in order.
  std::vector<Bytes> take_statuses(std::uint32_t conn) {
    std::vector<Bytes> out;
    while (const auto* m = port_.outbound.front()) {
      if (m->connection == conn) {
        out.emplace_back(m->view().begin(), m->view().end());
      }
      port_.outbound.release();
    }
    return out;
  }

  /// Handshake and one accepted packet of `s` on the page, at `now`.
  void bind(Sender& s, std::uint64_t& now) {
    ASSERT_TRUE(port_.inbound.push(packet(s, now), kConn));
    link_.poll_input(now);
    (void)link_.send_status(status_, now);
    const std::vector<Bytes> answers = take_statuses(kConn);
    ASSERT_EQ(answers.size(), 1U);
    io::Status<double> st;
    st.tick = 99;
    ASSERT_EQ(s.accept_status(answers[0], now, st), protocol::StatusVerdict::kRebound);
    EXPECT_EQ(st.tick, 0U);  // the answer to an unbound packet is blank
    now += 2 * kMs;
    ASSERT_TRUE(port_.inbound.push(packet(s, now), kConn));
    ASSERT_EQ(link_.poll_input(now), 1U);
  }

  const SodiumHmac128 auth_{key_bytes(0)};
  const SodiumHmac128 wrong_{key_bytes(50)};
  PagePort port_;
  Link link_;
  io::Status<double> status_{};
  int wakes_ = 0;
};

TEST_F(LinkWithPage, PagePackets_AreJudgedByTheGuard_AndStatusGoesBackToThatConnection) {
  Sender s(auth_, 0x5e55);
  std::uint64_t now = 1000 * kMs;
  bind(s, now);
  EXPECT_EQ(link_.operator_session(), 0x5e55U);
  std::uint32_t ms = 0;
  EXPECT_TRUE(port_.last_accepted(kConn, ms));
  EXPECT_EQ(ms, static_cast<std::uint32_t>(now / kMs));
  EXPECT_FALSE(port_.last_accepted(kConn + 1, ms));  // another connection's time is not its
  now += 20 * kMs;
  ASSERT_EQ(link_.send_status(status_, now), LinkStatus::kOk);
  const std::vector<Bytes> statuses = take_statuses(kConn);
  ASSERT_EQ(statuses.size(), 1U);
  io::Status<double> st;
  EXPECT_EQ(s.accept_status(statuses[0], now, st), protocol::StatusVerdict::kAccepted);
  EXPECT_EQ(st.tick, 42U);
  EXPECT_GE(wakes_, 2);
  EXPECT_EQ(link_.counters().page_messages, 2U);
  EXPECT_EQ(link_.counters().status_sent, 1U);
}

TEST_F(LinkWithPage, RefusedPackets_AreCountedForTheServer_WithTheLastReason) {
  Sender forger(wrong_, 0xbad);
  protocol::Verdict last{};
  EXPECT_EQ(port_.rejected(kConn, last), 0U);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(port_.inbound.push(packet(forger, 1000 * kMs), kConn));
  }
  link_.poll_input(1000 * kMs);
  EXPECT_EQ(port_.rejected(kConn, last), 3U);
  EXPECT_EQ(last, protocol::Verdict::kBadTag);
  EXPECT_EQ(port_.rejected(kConn + 1, last), 0U);
  std::uint32_t ms = 0;
  EXPECT_FALSE(port_.last_accepted(kConn, ms));
  EXPECT_EQ(link_.guard_counters().bad_tag, 3U);
  EXPECT_EQ(link_.send_status(status_, 1000 * kMs), LinkStatus::kNoDestination);
  EXPECT_TRUE(port_.outbound.empty());  // nothing goes to a page without the key
}

TEST_F(LinkWithPage, OversizeMessages_AreCounted_AndThePageTakesTheBudgetFirst) {
  const std::array<std::uint8_t, 16> start{};
  ASSERT_TRUE(port_.inbound.push(start, kConn, 4000));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(port_.inbound.push(start, kConn));
  }
  link_.poll_input(1000 * kMs);  // a budget of 4: the page's first four
  EXPECT_EQ(link_.counters().datagrams, 4U);
  EXPECT_EQ(link_.counters().oversize, 1U);
  EXPECT_EQ(link_.guard_counters().too_short, 3U);
  EXPECT_FALSE(port_.inbound.empty());
  link_.poll_input(1001 * kMs);
  EXPECT_EQ(link_.counters().datagrams, 5U);
  EXPECT_TRUE(port_.inbound.empty());
}

TEST_F(LinkWithPage, FullOutboundRing_IsASendError_NotAWait) {
  Sender s(auth_, 0x5e56);
  std::uint64_t now = 1000 * kMs;
  bind(s, now);
  std::size_t sent = 0;
  for (std::size_t i = 0; i < PagePort::kOutboundSlots + 2; ++i) {
    now += 20 * kMs;
    sent += link_.send_status(status_, now) == LinkStatus::kOk ? 1U : 0U;
  }
  EXPECT_EQ(sent, PagePort::kOutboundSlots - 1);  // nobody took them: the ring is full
  EXPECT_EQ(link_.counters().send_errors, 3U);
}

TEST_F(LinkWithPage, NewestAcceptedPacket_DecidesWhereStatusGoes_UdpOrPage) {
  Sender s(auth_, 0x5e57);
  std::uint64_t now = 1000 * kMs;
  bind(s, now);
  // The same session's next packet arrives over UDP: the status follows it there.
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(link_.local_port());
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  now += 2 * kMs;
  const Bytes p = packet(s, now);
  ASSERT_EQ(::sendto(fd, p.data(), p.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to)),
            static_cast<ssize_t>(p.size()));
  ASSERT_EQ(link_.poll_input(now), 1U);
  now += 20 * kMs;
  (void)take_statuses(kConn);
  ASSERT_EQ(link_.send_status(status_, now), LinkStatus::kOk);
  EXPECT_TRUE(port_.outbound.empty());
  std::array<std::uint8_t, 1500> rx{};
  EXPECT_EQ(::recv(fd, rx.data(), rx.size(), MSG_DONTWAIT),
            static_cast<ssize_t>(protocol::kStatusBytes));
  ::close(fd);
}

}  // namespace
}  // namespace teleop::hal
