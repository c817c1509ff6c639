// Countdown (firmware/control/countdown.hpp) on its own: the task's time left at a tick,
// never negative, 0 without a limit; in fixed point counted in ticks so that a long task
// does not overflow Q16.16.

#include "firmware/control/countdown.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::d;

constexpr double kDt = 0.002;

TEST(Countdown, WithoutALimitItIsInactiveAndShowsZero) {
  const Countdown<double> none(0.0, kDt);
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.remaining_s(0), 0.0);
  const Countdown<double> negative(-5.0, kDt);
  EXPECT_FALSE(negative.active());
  EXPECT_EQ(negative.remaining_s(100), 0.0);
}

TEST(Countdown, TimeLeftIsTheLimitMinusTheTicksElapsed) {
  // the medication task: 300 s at 2 ms = 150000 ticks
  const Countdown<double> t(300.0, kDt);
  EXPECT_TRUE(t.active());
  EXPECT_EQ(t.remaining_s(0), 300.0);
  EXPECT_NEAR(t.remaining_s(1), 299.998, 1e-12);
  EXPECT_NEAR(t.remaining_s(75000), 150.0, 1e-9);
  EXPECT_NEAR(t.remaining_s(149999), 0.002, 1e-9);
}

TEST(Countdown, AtAndAfterTheLimitItStaysAtZero_NeverNegative) {
  const Countdown<double> t(300.0, kDt);
  EXPECT_EQ(t.remaining_s(150000), 0.0);
  EXPECT_EQ(t.remaining_s(150001), 0.0);
  EXPECT_EQ(t.remaining_s(0xFFFFFFFFU), 0.0);
}

template <class S>
class CountdownTyped : public ::testing::Test {};
TYPED_TEST_SUITE(CountdownTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(CountdownTyped, BinaryTickCountsDownExactly_InEveryScalar) {
  using S = TypeParam;
  // 10 s at 2^-9 s: 5120 ticks, every value a binary fraction
  const Countdown<S> t(10.0, 1.0 / 512.0);
  EXPECT_EQ(d(t.remaining_s(0)), 10.0);
  EXPECT_EQ(d(t.remaining_s(512)), 9.0);
  EXPECT_EQ(d(t.remaining_s(5119)), 1.0 / 512.0);
  EXPECT_EQ(d(t.remaining_s(5120)), 0.0);
  EXPECT_EQ(d(t.remaining_s(9000)), 0.0);
}

TEST(Countdown, ANineHourTaskDoesNotOverflowQ16) {
  // 32400 s is 16.2 million ticks: ticks * period in one Q16.16 product would saturate
  using Q = block_testing::Q16;
  const Countdown<Q> t(32400.0, kDt);
  EXPECT_NEAR(d(t.remaining_s(0)), 32400.0, 0.05);
  EXPECT_NEAR(d(t.remaining_s(8100000)), 16200.0, 0.05);
  EXPECT_NEAR(d(t.remaining_s(16199999)), 0.002, 1e-4);
  EXPECT_EQ(d(t.remaining_s(16200000)), 0.0);
}

}  // namespace
}  // namespace teleop::control
