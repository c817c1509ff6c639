// OperatorLink on loopback (127.0.0.1 only), with a real OperatorSender on the other
// socket: the handshake, newest-wins, a garbage flood in the same poll, where status goes
// and how often, a robot restart, and the bounds. Time is passed in (no clock in the
// assertions); loopback delivery is synchronous, so no sleeps are needed.

#include "hal/linux/operator_link.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <random>
#include <span>

#include "firmware/protocol/operator_sender.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::hal {
namespace {

constexpr const char* kLoopback = "127.0.0.1";
constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kRobotNonce = 0x0BADC0FFEE0DDF00ULL;

using Link = OperatorLink<double, SodiumHmac128>;
using Sender = protocol::OperatorSender<double, SodiumHmac128>;

std::array<std::uint8_t, 32> key_bytes(std::uint8_t first) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(first + i);
  }
  return k;
}

const SodiumHmac128& auth() {
  static const auto key = key_bytes(0);
  static const SodiumHmac128 a{std::span<const std::uint8_t, 32>(key)};
  return a;
}

/// A plain UDP socket on loopback: the VR PC, or an attacker.
class Socket {
 public:
  Socket() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a = address(0);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  }
  ~Socket() { ::close(fd_); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  static sockaddr_in address(std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, kLoopback, &a.sin_addr);
    return a;
  }

  void send(std::span<const std::uint8_t> bytes, std::uint16_t to_port) const {
    const sockaddr_in to = address(to_port);
    ASSERT_EQ(::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                       sizeof(to)),
              static_cast<ssize_t>(bytes.size()));
  }

  /// One pending datagram, without waiting (loopback sends are delivered synchronously);
  /// its size, or -1 when there is none.
  ssize_t receive(std::span<std::uint8_t> into) const {
    return ::recv(fd_, into.data(), into.size(), MSG_DONTWAIT);
  }

 private:
  int fd_ = -1;
};

/// The VR PC: a socket and a sender session.
class Operator {
 public:
  explicit Operator(std::uint64_t session) : sender_(auth(), session) {}

  std::array<std::uint8_t, protocol::kOperatorInputBytes> packet(std::uint64_t now_ns,
                                                                 double grip = 0.5) {
    io::OperatorInput<double> in;
    in.hands[0].grip = grip;
    std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
    EXPECT_EQ(sender_.encode(in, now_ns, b).status, protocol::ProtocolStatus::kOk);
    return b;
  }
  void send(std::uint64_t now_ns, std::uint16_t port, double grip = 0.5) {
    socket_.send(packet(now_ns, grip), port);
  }
  /// Reads every pending status into the sender; returns the last verdict (or kTooShort
  /// when nothing was pending) and how many arrived.
  protocol::StatusVerdict receive_status(std::uint64_t now_ns, int* count = nullptr) {
    protocol::StatusVerdict v = protocol::StatusVerdict::kTooShort;
    std::array<std::uint8_t, 2048> rx{};
    int n_rx = 0;
    for (ssize_t n = socket_.receive(rx); n >= 0; n = socket_.receive(rx)) {
      ++n_rx;
      v = sender_.accept_status(
          std::span<const std::uint8_t>(rx.data(), static_cast<std::size_t>(n)), now_ns, status_);
    }
    if (count != nullptr) {
      *count = n_rx;
    }
    return v;
  }
  Sender& sender() { return sender_; }
  const Socket& socket() const { return socket_; }
  const io::Status<double>& status() const { return status_; }

 private:
  Socket socket_;
  Sender sender_;
  io::Status<double> status_;
};

LinkConfig loopback_config() {
  LinkConfig c;
  c.bind_address = kLoopback;
  c.bind_port = 0;
  return c;
}

io::Status<double> some_status(std::uint32_t tick) {
  io::Status<double> s;
  s.tick = tick;
  s.torso_fraction = 0.5;
  s.estop = io::EstopState::kLatched;
  s.guard_active = true;
  return s;
}

/// Opens `link` and runs the handshake with `vr` (unbound packet, status answer, rebind).
void handshake(Link& link, Operator& vr, std::uint64_t now_ns) {
  vr.send(now_ns, link.local_port());
  ASSERT_EQ(link.poll_input(now_ns), 0U);
  ASSERT_EQ(link.guard_counters().unbound, 1U);
  EXPECT_EQ(link.send_status(some_status(1), now_ns), LinkStatus::kNoDestination);
  ASSERT_EQ(vr.receive_status(now_ns), protocol::StatusVerdict::kRebound);
  ASSERT_EQ(vr.sender().robot_nonce(), link.robot_nonce());
}

TEST(OperatorLink, Open_OnEphemeralLoopbackPort_AndErrors) {
  Link link;
  EXPECT_FALSE(link.is_open());
  EXPECT_EQ(link.send_status(some_status(1), 0), LinkStatus::kNotOpen);
  EXPECT_EQ(link.open(loopback_config(), auth(), 0), LinkStatus::kBadNonce);
  LinkConfig bad = loopback_config();
  bad.bind_address = "not-an-address";
  EXPECT_EQ(link.open(bad, auth(), kRobotNonce), LinkStatus::kBadAddress);
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  EXPECT_TRUE(link.is_open());
  EXPECT_NE(link.local_port(), 0);
  EXPECT_EQ(link.robot_nonce(), kRobotNonce);
  EXPECT_EQ(link.poll_input(0), 0U) << "nothing pending: returns at once";
  EXPECT_FALSE(link.has_input());
  Link other;
  LinkConfig taken = loopback_config();
  taken.bind_port = link.local_port();
  EXPECT_EQ(other.open(taken, auth(), kRobotNonce), LinkStatus::kBindError);
  EXPECT_FALSE(other.is_open());
}

TEST(OperatorLink, Handshake_ThenInputAccepted) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0x1111222233334444ULL);
  handshake(link, vr, 0);
  // The answer binds (it carries the nonce) but tells nothing of the robot: a recorded
  // handshake packet would pass the tag again and again, for anyone who replays it.
  EXPECT_EQ(vr.status().estop, io::EstopState::kClear) << "the answer is a blank status";
  EXPECT_EQ(vr.status().tick, 0U);
  vr.send(2 * kMs, link.local_port(), 0.75);
  EXPECT_EQ(link.poll_input(3 * kMs), 1U);
  ASSERT_TRUE(link.has_input());
  EXPECT_EQ(link.latest().hands[0].grip, 0.75);
  EXPECT_EQ(link.latest().sequence, 2U) << "the operator's second packet";
  EXPECT_EQ(link.latest_rx_ns(), 3 * kMs);
  EXPECT_EQ(link.operator_session(), 0x1111222233334444ULL);
  io::OperatorInput<double> in;
  link.read_input(in);  // nothing new: the same sample again
  EXPECT_EQ(in.sequence, 2U);
}

TEST(OperatorLink, GarbageFloodAheadOfTheRealPacket_SamePoll_DoesNotHideIt) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0xAAAA0000BBBB0000ULL);
  handshake(link, vr, 0);
  const std::uint16_t port = link.local_port();
  Socket attacker;
  std::mt19937 g(99);
  const auto real = vr.packet(10 * kMs, 0.25);
  for (int i = 0; i < 100; ++i) {
    std::array<std::uint8_t, protocol::kOperatorInputBytes> junk{};
    for (auto& b : junk) b = static_cast<std::uint8_t>(g());
    std::size_t size = junk.size();
    if (i % 3 == 0) {
      junk = real;  // well formed, random tag: costs a tag check, fails it
      for (std::size_t k = junk.size() - 16; k < junk.size(); ++k) {
        junk[k] = static_cast<std::uint8_t>(g());
      }
    } else if (i % 3 == 1) {
      junk = real;
      size = g() % junk.size();  // truncated copies
    }
    attacker.send(std::span<const std::uint8_t>(junk).first(size), port);
  }
  vr.socket().send(real, port);
  EXPECT_EQ(link.poll_input(11 * kMs), 1U) << "one poll: all 101 datagrams";
  EXPECT_EQ(link.counters().datagrams, 102U);  // + the handshake's packet
  ASSERT_TRUE(link.has_input());
  EXPECT_EQ(link.latest().hands[0].grip, 0.25);
  EXPECT_EQ(link.guard_counters().accepted, 1U);
  EXPECT_EQ(link.guard_counters().bad_tag, 34U);
  EXPECT_EQ(link.guard_counters().rate_limited, 0U);
}

TEST(OperatorLink, NewestWins_WithinOnePoll) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0x5555ULL);
  handshake(link, vr, 0);
  const auto p2 = vr.packet(1 * kMs, 0.25);
  const auto p3 = vr.packet(2 * kMs, 0.375);
  const auto p4 = vr.packet(3 * kMs, 0.625);
  vr.socket().send(p2, link.local_port());
  vr.socket().send(p4, link.local_port());
  vr.socket().send(p3, link.local_port());
  vr.socket().send(p4, link.local_port());
  EXPECT_EQ(link.poll_input(4 * kMs), 2U);
  EXPECT_EQ(link.latest().hands[0].grip, 0.625);
  EXPECT_EQ(link.guard_counters().late, 1U);
  EXPECT_EQ(link.guard_counters().replayed, 1U);
}

TEST(OperatorLink, Status_OnlyToTheAuthenticatedOperator_AtTheBoundedRate) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0x7777ULL);
  handshake(link, vr, 0);
  const std::uint16_t port = link.local_port();
  vr.send(1 * kMs, port);
  ASSERT_EQ(link.poll_input(1 * kMs), 1U);
  // An attacker replays that packet and sends forgeries from its own address.
  Socket attacker;
  const auto recorded = vr.packet(2 * kMs);
  vr.socket().send(recorded, port);
  ASSERT_EQ(link.poll_input(2 * kMs), 1U);
  attacker.send(recorded, port);
  auto forged = recorded;
  forged[100] ^= 1U;
  attacker.send(forged, port);
  EXPECT_EQ(link.poll_input(3 * kMs), 0U);

  EXPECT_EQ(link.send_status(some_status(10), 4 * kMs), LinkStatus::kOk);
  EXPECT_EQ(link.send_status(some_status(11), 14 * kMs), LinkStatus::kNotDue);
  EXPECT_EQ(link.send_status(some_status(12), 23 * kMs), LinkStatus::kNotDue);
  EXPECT_EQ(link.send_status(some_status(13), 24 * kMs), LinkStatus::kOk);
  int received = 0;
  EXPECT_EQ(vr.receive_status(25 * kMs, &received), protocol::StatusVerdict::kAccepted);
  EXPECT_EQ(received, 2);
  EXPECT_EQ(vr.status().tick, 13U);
  std::array<std::uint8_t, 2048> rx{};
  EXPECT_LT(attacker.receive(rx), 0) << "nothing goes to the replaying or forging address";
  EXPECT_EQ(link.counters().status_sent, 2U);
  EXPECT_EQ(link.counters().unbound_replies, 1U) << "the handshake's only";
}

TEST(OperatorLink, UnboundAnswers_AtMostOnePerPeriod) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0x9999ULL);  // never reads its statuses: stays unbound
  for (std::uint64_t t = 0; t < 250; t += 10) {
    vr.send(t * kMs, link.local_port());
    (void)link.poll_input(t * kMs);
    (void)link.send_status(some_status(1), t * kMs);
  }
  EXPECT_EQ(link.guard_counters().unbound, 25U);
  EXPECT_EQ(link.counters().unbound_replies, 3U) << "at 0, 100 and 200 ms";
  int received = 0;
  (void)vr.receive_status(250 * kMs, &received);
  EXPECT_EQ(received, 3);
}

TEST(OperatorLink, RobotRestart_OldBindingRefused_OperatorRebinds) {
  Operator vr(0x4242ULL);
  std::uint16_t port = 0;
  {
    Link before;
    ASSERT_EQ(before.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
    handshake(before, vr, 0);
    port = before.local_port();
  }
  Link after;
  LinkConfig c = loopback_config();
  c.bind_port = port;
  ASSERT_EQ(after.open(c, auth(), kRobotNonce + 1), LinkStatus::kOk);
  vr.send(5 * kMs, port);  // still bound to the old nonce
  EXPECT_EQ(after.poll_input(5 * kMs), 0U);
  EXPECT_EQ(after.guard_counters().unbound, 1U);
  (void)after.send_status(some_status(1), 5 * kMs);
  EXPECT_EQ(vr.receive_status(6 * kMs), protocol::StatusVerdict::kRebound);
  vr.send(7 * kMs, port);
  EXPECT_EQ(after.poll_input(7 * kMs), 1U);
}

TEST(OperatorLink, RetiredTableFull_LinkRotatesTheNonce_CurrentOperatorRebinds) {
  Link link;
  ASSERT_EQ(link.open(loopback_config(), auth(), kRobotNonce), LinkStatus::kOk);
  std::uint64_t t = 0;
  // kRetiredSessions + 1 operator restarts in a row, each one handshaking and sending.
  for (std::uint64_t s = 1; s <= protocol::kRetiredSessions + 1; ++s) {
    Operator vr(0xC0DE0000ULL + s);
    vr.send(t, link.local_port());
    (void)link.poll_input(t);
    (void)link.send_status(some_status(1), t);
    ASSERT_EQ(vr.receive_status(t), protocol::StatusVerdict::kRebound) << s;
    t += 200 * kMs;  // past the answer period
    vr.send(t, link.local_port());
    ASSERT_EQ(link.poll_input(t), 1U) << s;
    if (s == protocol::kRetiredSessions + 1) {
      // The table filled with this session's arrival: the link rotated at once.
      EXPECT_EQ(link.counters().nonce_rotations, 1U);
      EXPECT_NE(link.robot_nonce(), kRobotNonce);
      EXPECT_NE(link.robot_nonce(), 0U);
      // The current operator learns the new nonce from the next status and goes on.
      ASSERT_EQ(link.send_status(some_status(2), t), LinkStatus::kOk);
      EXPECT_EQ(vr.receive_status(t), protocol::StatusVerdict::kRebound);
      EXPECT_EQ(vr.sender().robot_nonce(), link.robot_nonce());
      vr.send(t + kMs, link.local_port());
      EXPECT_EQ(link.poll_input(t + kMs), 1U);
      EXPECT_EQ(link.operator_session(), 0xC0DE0000ULL + s);
    }
    t += 200 * kMs;
  }
}

TEST(OperatorLink, OversizeEncodeErrorAndBoundedPoll) {
  LinkConfig c = loopback_config();
  c.max_datagrams_per_poll = 2;
  Link link;
  ASSERT_EQ(link.open(c, auth(), kRobotNonce), LinkStatus::kOk);
  Operator vr(0x3333ULL);
  handshake(link, vr, 0);
  std::array<std::uint8_t, 2000> big{};
  vr.socket().send(big, link.local_port());
  for (int i = 0; i < 4; ++i) {
    vr.send(1 * kMs, link.local_port());
  }
  EXPECT_EQ(link.poll_input(1 * kMs), 1U);
  EXPECT_EQ(link.counters().datagrams, 3U) << "2 per poll, after the handshake's 1";
  EXPECT_EQ(link.counters().oversize, 1U);
  EXPECT_EQ(link.poll_input(1 * kMs), 2U);
  EXPECT_EQ(link.poll_input(1 * kMs), 1U);
  EXPECT_EQ(link.latest().sequence, 5U);
  io::Status<double> s = some_status(1);
  s.torso_fraction = 2.0;  // out of range: never sent
  EXPECT_EQ(link.send_status(s, 100 * kMs), LinkStatus::kEncodeError);
  EXPECT_EQ(link.counters().encode_errors, 1U);
  EXPECT_EQ(link.counters().status_sent, 0U);
}

}  // namespace
}  // namespace teleop::hal
