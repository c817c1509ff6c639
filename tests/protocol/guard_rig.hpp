#pragma once
// A robot-side guard with the test key, and authentic or forged operator packets for it:
// what the guard and attack tests build their scenarios from.

#include <array>
#include <cstdint>
#include <span>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/protocol/test_packets.hpp"

namespace teleop::protocol::testing {

using Packet = std::array<std::uint8_t, kOperatorInputBytes>;
using Guard = OperatorLinkGuard<double, hal::SodiumHmac128>;

inline constexpr std::uint64_t kRobotNonce = 0x5EED5EED12345678ULL;
inline constexpr std::uint64_t kSessionA = 0xA000000000000001ULL;
inline constexpr std::uint64_t kSessionB = 0xB000000000000002ULL;
inline constexpr std::uint64_t kMs = 1'000'000;
/// The operator's clock runs this far ahead of the robot's [ns]: the guard needs no sync.
inline constexpr std::uint64_t kClockOffset = 987'654'321'000ULL;

class GuardRig {
 public:
  explicit GuardRig(const GuardConfig& cfg = {})
      : key_(test_key()),
        auth_(std::span<const std::uint8_t, 32>(key_)),
        guard_(auth_, kRobotNonce, cfg) {}

  const hal::SodiumHmac128& auth() const { return auth_; }
  Guard& guard() { return guard_; }

  /// An authentic packet of `session` number `counter`, sent at robot time `sent_ns`.
  Packet packet(std::uint64_t session, std::uint64_t counter, std::uint64_t sent_ns,
                std::uint64_t peer = kRobotNonce,
                const io::OperatorInput<double>& in = sample_input<double>()) const {
    Packet b{};
    const Header h{0, session, counter, sent_ns + kClockOffset, peer};
    (void)encode_operator_input(in, h, auth_, std::span<std::uint8_t>(b));
    return b;
  }

  /// The same packet with its tag bytes flipped: what a forger without the key sends.
  static Packet forged(Packet b) {
    for (std::size_t i = kOperatorInputBytes - kTagBytes; i < kOperatorInputBytes; ++i) {
      b[i] = static_cast<std::uint8_t>(b[i] ^ 0x5AU);
    }
    return b;
  }

  /// Runs one datagram through the guard at robot time `rx_ns`.
  Verdict feed(const Packet& b, std::uint64_t rx_ns) {
    return guard_.check(std::span<const std::uint8_t>(b), rx_ns, out_);
  }
  Verdict feed(std::span<const std::uint8_t> b, std::uint64_t rx_ns) {
    return guard_.check(b, rx_ns, out_);
  }
  /// What the guard last wrote (sequence 0xDEAD until the first acceptance).
  const io::OperatorInput<double>& out() const { return out_; }

 private:
  std::array<std::uint8_t, 32> key_;
  hal::SodiumHmac128 auth_;
  Guard guard_;
  io::OperatorInput<double> out_ = [] {
    io::OperatorInput<double> o;
    o.sequence = 0xDEAD;
    return o;
  }();
};

}  // namespace teleop::protocol::testing
