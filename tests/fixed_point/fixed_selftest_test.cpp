// The bit-exactness golden: the hash of a fixed sequence of Q16.16 operations, at compile
// time and at run time. Target images check the same constant (kFixedSelftestGolden).

#include "firmware/math/fixed_selftest.hpp"

#include <gtest/gtest.h>

namespace teleop::math {
namespace {

static_assert(fixed_selftest_hash() == kFixedSelftestGolden,
              "the compile-time Q16.16 golden changed: arithmetic is no longer bit-identical");

TEST(FixedSelftest, RunTimeHashMatchesTheGolden) {
  volatile std::uint32_t seed = kFixedSelftestSeed;  // forces evaluation at run time
  EXPECT_EQ(fixed_selftest_hash(seed), kFixedSelftestGolden);
}

TEST(FixedSelftest, HashDependsOnEveryRound) {
  EXPECT_NE(fixed_selftest_hash(kFixedSelftestSeed, kFixedSelftestRounds - 1),
            kFixedSelftestGolden);
  EXPECT_NE(fixed_selftest_hash(kFixedSelftestSeed + 1), kFixedSelftestGolden);
}

}  // namespace
}  // namespace teleop::math
