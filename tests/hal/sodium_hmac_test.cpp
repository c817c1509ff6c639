// SodiumHmac128 against HMAC-SHA-256 computed independently (Python's hmac module, see
// docs/protocol.md), a wrong key or tag refused, and the random and clock helpers.

#include "hal/linux/sodium_hmac.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/random.hpp"

namespace teleop::hal {
namespace {

std::array<std::uint8_t, 32> key(std::uint8_t first) {
  std::array<std::uint8_t, 32> k{};
  for (std::size_t i = 0; i < k.size(); ++i) {
    k[i] = static_cast<std::uint8_t>(first + i);
  }
  return k;
}

std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(SodiumHmac128, MatchesHmacSha256_Truncated) {
  const auto k = key(0);
  const SodiumHmac128 mac{std::span<const std::uint8_t, 32>(k)};
  ASSERT_TRUE(mac.ok());
  // hmac.new(bytes(range(32)), b"abc", hashlib.sha256).hexdigest()[:32]
  const std::array<std::uint8_t, 16> abc{0xf0, 0x13, 0x37, 0x29, 0xc4, 0x16, 0x3d, 0xed,
                                         0xe8, 0x1e, 0x21, 0xcd, 0x47, 0x83, 0x92, 0x56};
  // ... of b""
  const std::array<std::uint8_t, 16> empty{0xd3, 0x8b, 0x42, 0x09, 0x6d, 0x80, 0xf4, 0x5f,
                                           0x82, 0x6b, 0x44, 0xa9, 0xd5, 0x60, 0x7d, 0xe7};
  std::array<std::uint8_t, 16> t{};
  mac.tag(bytes("abc"), t);
  EXPECT_EQ(t, abc);
  mac.tag(bytes(""), t);
  EXPECT_EQ(t, empty);
  EXPECT_TRUE(mac.verify(bytes("abc"), abc));
  mac.tag(bytes("abc"), t);
  EXPECT_EQ(t, abc) << "the keyed state is reused, not consumed";
}

TEST(SodiumHmac128, WrongTagOrKey_Refused) {
  const auto k = key(0);
  const auto other = key(1);
  const SodiumHmac128 mac{std::span<const std::uint8_t, 32>(k)};
  const SodiumHmac128 wrong{std::span<const std::uint8_t, 32>(other)};
  std::array<std::uint8_t, 16> t{};
  mac.tag(bytes("drive"), t);
  EXPECT_FALSE(wrong.verify(bytes("drive"), t));
  EXPECT_FALSE(mac.verify(bytes("drivf"), t));
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto bad = t;
    bad[i] = static_cast<std::uint8_t>(bad[i] ^ 0x80U);
    EXPECT_FALSE(mac.verify(bytes("drive"), bad)) << i;
  }
}

TEST(RandomU64, NeverZero_AndNotRepeating) {
  std::array<std::uint64_t, 64> v{};
  for (auto& x : v) {
    x = random_u64();
    EXPECT_NE(x, 0U);
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    EXPECT_NE(v[i], v[i - 1]);
  }
}

TEST(MonotonicNs, NeverGoesBack) {
  std::uint64_t last = monotonic_ns();
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t now = monotonic_ns();
    EXPECT_GE(now, last);
    last = now;
  }
}

}  // namespace
}  // namespace teleop::hal
