// UdpOperatorLink on loopback (127.0.0.1 only): valid, malformed, stale and duplicate input
// packets, and status sent back. No sleeps: bounded poll() waits.

#include "hal/linux/udp_operator_link.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <span>

namespace teleop::hal {
namespace {

constexpr const char* kLoopback = "127.0.0.1";

/// The VR PC's side: a plain UDP socket on loopback.
class Peer {
 public:
  Peer() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a = address(0);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  }
  ~Peer() { ::close(fd_); }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  static sockaddr_in address(std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, kLoopback, &a.sin_addr);
    return a;
  }

  std::uint16_t port() const {
    sockaddr_in a{};
    socklen_t len = sizeof(a);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    return ntohs(a.sin_port);
  }

  void send(std::span<const std::uint8_t> bytes, std::uint16_t to_port) const {
    const sockaddr_in to = address(to_port);
    ASSERT_EQ(::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                       sizeof(to)),
              static_cast<ssize_t>(bytes.size()));
  }

  void send_input(std::uint32_t sequence, std::uint16_t to_port, float grip = 0.5F) const {
    io::OperatorInput<float> in;
    in.sequence = sequence;
    in.hands[0].grip = grip;
    std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
    ASSERT_EQ(protocol::encode(in, std::span<std::uint8_t>(b)).status,
              protocol::ProtocolStatus::kOk);
    send(b, to_port);
  }

  /// Receives one datagram within a bounded wait; returns its size, or -1.
  ssize_t receive(std::span<std::uint8_t> into) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 1000) <= 0) {
      return -1;
    }
    return ::recv(fd_, into.data(), into.size(), MSG_DONTWAIT);
  }

 private:
  int fd_ = -1;
};

UdpLinkConfig loopback_config() {
  UdpLinkConfig c;
  c.bind_address = kLoopback;
  c.bind_port = 0;
  return c;
}

/// Polls until the link has seen `datagrams` in total, with a bounded number of waits.
void pump(UdpOperatorLink<double>& link, std::uint32_t datagrams) {
  for (int i = 0; i < 100 && link.counters().datagrams < datagrams; ++i) {
    link.wait_readable(50);
    link.poll_input();
  }
  ASSERT_EQ(link.counters().datagrams, datagrams);
}

TEST(UdpOperatorLink, Open_OnEphemeralLoopbackPort) {
  UdpOperatorLink<double> link;
  EXPECT_FALSE(link.is_open());
  ASSERT_EQ(link.open(loopback_config()), LinkStatus::kOk);
  EXPECT_TRUE(link.is_open());
  EXPECT_NE(link.local_port(), 0);
  EXPECT_EQ(link.poll_input(), 0U) << "nothing pending: returns at once";
  EXPECT_FALSE(link.has_input());
}

TEST(UdpOperatorLink, Open_Errors) {
  UdpOperatorLink<double> link;
  UdpLinkConfig bad = loopback_config();
  bad.bind_address = "not-an-address";
  EXPECT_EQ(link.open(bad), LinkStatus::kBadAddress);
  UdpLinkConfig bad_dest = loopback_config();
  bad_dest.status_address = "300.1.1.1";
  EXPECT_EQ(link.open(bad_dest), LinkStatus::kBadAddress);
  UdpOperatorLink<double> first;
  ASSERT_EQ(first.open(loopback_config()), LinkStatus::kOk);
  UdpLinkConfig taken = loopback_config();
  taken.bind_port = first.local_port();
  EXPECT_EQ(link.open(taken), LinkStatus::kBindError);
  EXPECT_FALSE(link.is_open());
  EXPECT_EQ(link.send_status(io::Status<double>{}), LinkStatus::kNotOpen);
}

TEST(UdpOperatorLink, ValidPacket_BecomesLatestInput) {
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(loopback_config()), LinkStatus::kOk);
  Peer vr;
  vr.send_input(42, link.local_port(), 0.75F);
  pump(link, 1);
  ASSERT_TRUE(link.has_input());
  EXPECT_EQ(link.latest().sequence, 42U);
  EXPECT_EQ(link.latest().hands[0].grip, 0.75);
  io::OperatorInput<double> in;
  link.read_input(in);  // nothing new: the same sample again
  EXPECT_EQ(in.sequence, 42U);
  EXPECT_EQ(link.counters().accepted, 1U);
}

TEST(UdpOperatorLink, MalformedPackets_CountedByReason_LatestKept) {
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(loopback_config()), LinkStatus::kOk);
  Peer vr;
  const std::uint16_t port = link.local_port();
  vr.send_input(1, port);
  std::array<std::uint8_t, protocol::kOperatorInputBytes> b{};
  io::OperatorInput<float> in;
  in.sequence = 2;
  ASSERT_EQ(protocol::encode(in, std::span<std::uint8_t>(b)).status, protocol::ProtocolStatus::kOk);
  auto corrupt = b;
  corrupt[60] = static_cast<std::uint8_t>(corrupt[60] ^ 4U);
  vr.send(corrupt, port);                                     // bad CRC
  vr.send(std::span<const std::uint8_t>(b).first(20), port);  // truncated
  std::array<std::uint8_t, 5> junk{1, 2, 3, 4, 5};
  vr.send(junk, port);  // too short
  std::array<std::uint8_t, 2000> big{};
  vr.send(big, port);  // larger than any packet
  pump(link, 5);
  const LinkCounters& c = link.counters();
  EXPECT_EQ(c.accepted, 1U);
  EXPECT_EQ(c.malformed, 4U);
  EXPECT_EQ(c.by_status[static_cast<std::size_t>(protocol::ProtocolStatus::kBadCrc)], 1U);
  EXPECT_EQ(c.by_status[static_cast<std::size_t>(protocol::ProtocolStatus::kTooShort)], 2U);
  EXPECT_EQ(c.by_status[static_cast<std::size_t>(protocol::ProtocolStatus::kBadMagic)], 1U)
      << "2000 zero bytes: the magic is checked before the size";
  EXPECT_EQ(link.latest().sequence, 1U);
}

TEST(UdpOperatorLink, StaleAndDuplicate_Dropped_NewestWins) {
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(loopback_config()), LinkStatus::kOk);
  Peer vr;
  const std::uint16_t port = link.local_port();
  for (const std::uint32_t seq : {5U, 7U, 6U, 7U, 8U}) {
    vr.send_input(seq, port);
  }
  pump(link, 5);
  const LinkCounters& c = link.counters();
  EXPECT_EQ(c.accepted, 3U);  // 5 7 8
  EXPECT_EQ(c.stale, 1U);     // 6
  EXPECT_EQ(c.duplicates, 1U);
  EXPECT_EQ(link.latest().sequence, 8U);
}

TEST(UdpOperatorLink, Status_RepliedToInputSender) {
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(loopback_config()), LinkStatus::kOk);
  io::Status<double> s;
  s.tick = 99;
  s.torso_fraction = 0.5;
  EXPECT_EQ(link.send_status(s), LinkStatus::kNoDestination);
  Peer vr;
  vr.send_input(1, link.local_port());
  pump(link, 1);
  ASSERT_EQ(link.send_status(s), LinkStatus::kOk);
  std::array<std::uint8_t, 2048> rx{};
  const ssize_t n = vr.receive(rx);
  ASSERT_EQ(n, static_cast<ssize_t>(protocol::kStatusBytes));
  const auto r = protocol::decode_status<double>(
      std::span<const std::uint8_t>(rx.data(), static_cast<std::size_t>(n)));
  ASSERT_EQ(r.status, protocol::ProtocolStatus::kOk);
  EXPECT_EQ(r.value.tick, 99U);
  EXPECT_EQ(r.value.torso_fraction, 0.5);
  EXPECT_EQ(link.counters().status_sent, 1U);
}

TEST(UdpOperatorLink, Status_ToConfiguredAddress_AndEncodeError) {
  Peer gui;
  UdpLinkConfig c = loopback_config();
  c.status_address = kLoopback;
  c.status_port = gui.port();
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(c), LinkStatus::kOk);
  io::Status<double> s;
  s.tick = 7;
  link.publish_status(s);
  std::array<std::uint8_t, 2048> rx{};
  ASSERT_EQ(gui.receive(rx), static_cast<ssize_t>(protocol::kStatusBytes));
  s.torso_fraction = 2.0;  // out of range: never sent
  EXPECT_EQ(link.send_status(s), LinkStatus::kEncodeError);
  EXPECT_EQ(link.counters().status_sent, 1U);
  EXPECT_EQ(link.counters().send_errors, 1U);
}

TEST(UdpOperatorLink, PollWork_IsBounded) {
  UdpLinkConfig c = loopback_config();
  c.max_datagrams_per_poll = 2;
  UdpOperatorLink<double> link;
  ASSERT_EQ(link.open(c), LinkStatus::kOk);
  Peer vr;
  for (std::uint32_t seq = 1; seq <= 5; ++seq) {
    vr.send_input(seq, link.local_port());
  }
  ASSERT_TRUE(link.wait_readable(1000));
  link.poll_input();
  EXPECT_LE(link.counters().datagrams, 2U);
  pump(link, 5);
  EXPECT_EQ(link.latest().sequence, 5U);
}

}  // namespace
}  // namespace teleop::hal
