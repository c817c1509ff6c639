// CRC-32 against the published check value and known vectors.

#include "firmware/protocol/crc32.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace teleop::protocol {
namespace {

TEST(Crc32, CheckValue_OfDigits) {
  constexpr std::array<std::uint8_t, 9> kDigits{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  static_assert(crc32(kDigits) == 0xCBF43926U);
  EXPECT_EQ(crc32(kDigits), 0xCBF43926U);
}

TEST(Crc32, EmptyIsZero_AndSingleZeroByte) {
  EXPECT_EQ(crc32({}), 0x00000000U);
  constexpr std::array<std::uint8_t, 1> kZero{0};
  EXPECT_EQ(crc32(kZero), 0xD202EF8DU);
}

TEST(Crc32, SingleBitFlip_ChangesCrc) {
  std::array<std::uint8_t, 64> b{};
  const std::uint32_t base = crc32(b);
  for (std::size_t bit = 0; bit < b.size() * 8; ++bit) {
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1U << (bit % 8)));
    EXPECT_NE(crc32(b), base) << bit;
    b[bit / 8] = static_cast<std::uint8_t>(b[bit / 8] ^ (1U << (bit % 8)));
  }
}

}  // namespace
}  // namespace teleop::protocol
