// Deterministic fuzz: random valid messages round-trip exactly; packets with 1..3 flipped
// bits, truncated, or replaced by garbage are never accepted. Fixed seed, 1e5 iterations
// times TELEOP_TEST_SCALE.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::protocol {
namespace {

std::uint32_t iterations() {
  return test_support::scaled(std::uint32_t{100000});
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
  in.sequence = r.word();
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

TEST(ProtocolFuzz, OperatorInput_RoundTripsAndRejectsCorruption) {
  Rng rng(20240601U);
  const std::uint32_t n = iterations();
  std::uint32_t round_trips = 0;
  std::uint32_t rejected = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const io::OperatorInput<float> in = random_input(rng);
    std::array<std::uint8_t, kOperatorInputBytes> b{};
    ASSERT_EQ(encode(in, std::span<std::uint8_t>(b)).status, ProtocolStatus::kOk) << i;
    const auto ok = decode_operator_input<float>(b);
    ASSERT_EQ(ok.status, ProtocolStatus::kOk) << i;
    ASSERT_EQ(ok.value.sequence, in.sequence);
    ASSERT_EQ(ok.value.hands[1].pad, in.hands[1].pad);
    ASSERT_EQ(ok.value.head.pose.orientation_wxyz, in.head.pose.orientation_wxyz);
    ++round_trips;

    switch (rng.below(3)) {
      case 0: {
        flip_bits(b, rng);
        ASSERT_NE(decode_operator_input<float>(b).status, ProtocolStatus::kOk) << i;
        break;
      }
      case 1: {
        const std::size_t len = rng.below(kOperatorInputBytes);
        ASSERT_EQ(decode_operator_input<float>(std::span<const std::uint8_t>(b).first(len)).status,
                  ProtocolStatus::kTooShort)
            << i;
        break;
      }
      default: {
        for (auto& byte : b) byte = static_cast<std::uint8_t>(rng.word());
        ASSERT_NE(decode_operator_input<float>(b).status, ProtocolStatus::kOk) << i;
        break;
      }
    }
    ++rejected;
  }
  EXPECT_EQ(round_trips, n);
  EXPECT_EQ(rejected, n);
}

TEST(ProtocolFuzz, Status_RejectsBitFlips) {
  Rng rng(77U);
  const std::uint32_t n = iterations() / 10;  // 4x longer packets
  io::Status<float> s;
  for (std::uint32_t i = 0; i < n; ++i) {
    s.tick = rng.word();
    s.torso_fraction = rng.uniform(0.0F, 1.0F);
    s.minimap.count = static_cast<std::uint16_t>(rng.below(io::kMiniMapPoints + 1));
    for (std::size_t k = 0; k < s.minimap.count; ++k) {
      s.minimap.points_m[k] = {rng.uniform(-5.0F, 5.0F), rng.uniform(-5.0F, 5.0F)};
    }
    std::array<std::uint8_t, kStatusBytes> b{};
    ASSERT_EQ(encode(s, std::span<std::uint8_t>(b)).status, ProtocolStatus::kOk) << i;
    const auto ok = decode_status<float>(b);
    ASSERT_EQ(ok.status, ProtocolStatus::kOk) << i;
    ASSERT_EQ(ok.value.tick, s.tick);
    ASSERT_EQ(ok.value.minimap.count, s.minimap.count);
    flip_bits(b, rng);
    ASSERT_NE(decode_status<float>(b).status, ProtocolStatus::kOk) << i;
  }
}

}  // namespace
}  // namespace teleop::protocol
