// Deterministic fuzz through the real sender and guard: random valid inputs round-trip
// exactly; packets with 1..3 flipped bits, truncated, or replaced by garbage are never
// accepted, and neither are corrupted statuses. Fixed seed, 2e4 iterations times
// TELEOP_TEST_SCALE.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>

#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/protocol/test_packets.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::protocol {
namespace {

std::uint32_t iterations() {
  return test_support::scaled(std::uint32_t{20000});
}

/// Raw mt19937 words only: the distributions of <random> differ between libraries.
class Rng {
 public:
  explicit Rng(std::uint32_t seed) : g_(seed) {}
  std::uint32_t word() { return static_cast<std::uint32_t>(g_()); }
  std::uint32_t below(std::uint32_t n) { return word() % n; }
  /// Uniform in [lo, hi], on a 2^-16 grid so every value is a binary32 exactly.
  float uniform(float lo, float hi) {
    const float u = static_cast<float>(word() & 0xFFFFU) / 65535.0F;
    return lo + (hi - lo) * u;
  }
  bool coin() { return (word() & 1U) != 0; }

 private:
  std::mt19937 g_;
};

io::OperatorInput<float> random_input(Rng& r) {
  io::OperatorInput<float> in;
  in.estop = r.coin();
  in.device = r.coin() ? io::InputDevice::kQuest3 : io::InputDevice::kViveWand;
  auto pose = [&r](math::PoseMsg<float>& p) {
    for (float& x : p.position_m) x = r.uniform(-kMaxPositionM, kMaxPositionM);
    for (float& q : p.orientation_wxyz) q = r.uniform(-1.0F, 1.0F);
  };
  in.head.tracked = r.coin();
  pose(in.head.pose);
  for (auto& h : in.hands) {
    h.pose.tracked = r.coin();
    pose(h.pose.pose);
    h.grip = r.uniform(0.0F, 1.0F);
    h.trigger = r.uniform(0.0F, 1.0F);
    h.menu = r.coin();
    h.pad = {r.uniform(-1.0F, 1.0F), r.uniform(-1.0F, 1.0F)};
    h.pad_pressed = r.coin();
  }
  return in;
}

template <std::size_t N>
void flip_bits(std::array<std::uint8_t, N>& b, Rng& r) {
  const std::uint32_t flips = 1 + r.below(3);
  std::array<std::uint32_t, 3> used{N * 8, N * 8, N * 8};
  for (std::uint32_t k = 0; k < flips; ++k) {
    std::uint32_t bit = r.below(static_cast<std::uint32_t>(N * 8));
    while (bit == used[0] || bit == used[1] || bit == used[2]) {
      bit = r.below(static_cast<std::uint32_t>(N * 8));  // distinct bits: no self-cancel
    }
    used[k] = bit;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1U << (bit % 8)));
  }
}

constexpr std::uint64_t kNonce = 0x1234567890ABCDEFULL;
constexpr std::uint64_t kSession = 0x0FEDCBA987654321ULL;

TEST(ProtocolFuzz, OperatorInput_RoundTripsAndRejectsCorruption) {
  const auto key = testing::test_key();
  const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(key)};
  OperatorSender<float, hal::SodiumHmac128> sender(auth, kSession);
  OperatorLinkGuard<float, hal::SodiumHmac128> guard(auth, kNonce, GuardConfig{});
  // Bind the sender as the handshake would.
  std::array<std::uint8_t, kStatusBytes> st{};
  ASSERT_EQ(encode_status(io::Status<float>{}, Header{0, kNonce, 1, 0, kSession}, auth,
                          std::span<std::uint8_t>(st))
                .status,
            ProtocolStatus::kOk);
  io::Status<float> got_status;
  ASSERT_EQ(sender.accept_status(st, 0, got_status), StatusVerdict::kRebound);

  Rng rng(20240601U);
  const std::uint32_t n = iterations();
  std::uint32_t round_trips = 0;
  std::uint32_t rejected = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    guard.begin_tick();
    const std::uint64_t now = 1'000'000ULL * i;
    const io::OperatorInput<float> in = random_input(rng);
    std::array<std::uint8_t, kOperatorInputBytes> b{};
    ASSERT_EQ(sender.encode(in, now, b).status, ProtocolStatus::kOk) << i;
    // The corrupted copy goes first: it must not be accepted, nor block the real one.
    std::array<std::uint8_t, kOperatorInputBytes> bad = b;
    std::span<const std::uint8_t> bad_span(bad);
    switch (rng.below(3)) {
      case 0:
        flip_bits(bad, rng);
        break;
      case 1:
        bad_span = bad_span.first(rng.below(kOperatorInputBytes));
        break;
      default:
        for (auto& byte : bad) byte = static_cast<std::uint8_t>(rng.word());
        break;
    }
    io::OperatorInput<float> out;
    out.sequence = 0xFFFFFFFFU;
    ASSERT_NE(guard.check(bad_span, now, out), Verdict::kAccepted) << i;
    ASSERT_EQ(out.sequence, 0xFFFFFFFFU) << i;
    ++rejected;
    ASSERT_EQ(guard.check(b, now, out), Verdict::kAccepted) << i;
    ASSERT_EQ(out.sequence, i + 1);
    ASSERT_EQ(out.estop, in.estop);
    ASSERT_EQ(out.hands[1].pad, in.hands[1].pad);
    ASSERT_EQ(out.head.pose.orientation_wxyz, in.head.pose.orientation_wxyz);
    ++round_trips;
  }
  EXPECT_EQ(round_trips, n);
  EXPECT_EQ(rejected, n);
  EXPECT_EQ(guard.counters().accepted, n);
}

TEST(ProtocolFuzz, Status_RejectsBitFlips) {
  const auto key = testing::test_key();
  const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(key)};
  OperatorSender<float, hal::SodiumHmac128> sender(auth, kSession);
  Rng rng(77U);
  const std::uint32_t n = iterations() / 4;  // 4x longer packets
  io::Status<float> s;
  io::Status<float> got;
  for (std::uint32_t i = 0; i < n; ++i) {
    s.tick = rng.word();
    s.torso_fraction = rng.uniform(0.0F, 1.0F);
    s.minimap.count = static_cast<std::uint16_t>(rng.below(io::kMiniMapPoints + 1));
    for (std::size_t k = 0; k < s.minimap.count; ++k) {
      s.minimap.points_m[k] = {rng.uniform(-5.0F, 5.0F), rng.uniform(-5.0F, 5.0F)};
    }
    std::array<std::uint8_t, kStatusBytes> b{};
    const Header h{0, kNonce, i + 1ULL, 1000ULL * i, kSession};
    ASSERT_EQ(encode_status(s, h, auth, std::span<std::uint8_t>(b)).status, ProtocolStatus::kOk);
    std::array<std::uint8_t, kStatusBytes> bad = b;
    flip_bits(bad, rng);
    ASSERT_NE(sender.accept_status(bad, 1000ULL * i, got), StatusVerdict::kAccepted) << i;
    const StatusVerdict v = sender.accept_status(b, 1000ULL * i, got);
    ASSERT_EQ(v, i == 0 ? StatusVerdict::kRebound : StatusVerdict::kAccepted) << i;
    ASSERT_EQ(got.tick, s.tick);
    ASSERT_EQ(got.minimap.count, s.minimap.count);
  }
}

}  // namespace
}  // namespace teleop::protocol
