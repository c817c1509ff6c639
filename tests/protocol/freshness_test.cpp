// The freshness estimate: age from the least-delayed packet, any clock origin, and the
// drift allowance that lets a slow sender clock through but a held-back packet not.

#include "firmware/protocol/freshness.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace teleop::protocol {
namespace {

constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint32_t kPpm = 1000;

TEST(Freshness, FirstPacket_AgeZero_ThenDelayOverBaseline) {
  Freshness f;
  EXPECT_EQ(f.age_ns(5 * kMs, 900 * kMs, kPpm), 0);
  f.accept(5 * kMs, 900 * kMs, kPpm);  // offset 895 ms: clocks simply differ
  // 2 ms later on both clocks, delivered 30 ms late: age 30 ms (minus 2 us of allowance).
  EXPECT_EQ(f.age_ns(7 * kMs, 932 * kMs, kPpm), 30 * static_cast<std::int64_t>(kMs) - 32'000);
}

TEST(Freshness, LessDelayedPacket_BecomesTheBaseline) {
  Freshness f;
  f.accept(0, 10 * kMs, kPpm);  // this one was 5 ms late, it turns out
  EXPECT_LT(f.age_ns(1 * kMs, 6 * kMs, kPpm), 0);
  f.accept(1 * kMs, 6 * kMs, kPpm);
  EXPECT_EQ(f.age_ns(2 * kMs, 7 * kMs, kPpm), -1000);  // on time, 1 us of allowance
}

TEST(Freshness, WrapsAroundAnyClockOrigin) {
  Freshness f;
  const std::uint64_t ts = ~std::uint64_t{0} - 3 * kMs;  // sender clock about to wrap
  f.accept(ts, 50 * kMs, kPpm);
  EXPECT_NEAR(static_cast<double>(f.age_ns(ts + 10 * kMs, 70 * kMs, kPpm)),
              static_cast<double>(10 * kMs), 30'000.0);
}

TEST(Freshness, SlowSenderClock_WithinTheDriftAllowance_StaysFresh) {
  // The sender's clock runs 500 ppm slow: offsets grow by 0.5 ms per second.
  Freshness f;
  std::int64_t worst = 0;
  for (std::uint64_t t = 0; t <= 3600ULL * 1000 * kMs; t += 20 * kMs) {
    const std::uint64_t ts = t - t / 2000;  // 500 ppm slow
    const std::int64_t age = f.age_ns(ts, t, kPpm);
    worst = age > worst ? age : worst;
    f.accept(ts, t, kPpm);
  }
  EXPECT_LT(worst, static_cast<std::int64_t>(kMs)) << "an hour of drift never looks old";
}

TEST(Freshness, HeldBackPackets_GainAtMostTheDriftRate) {
  Freshness f;
  f.accept(0, 0, kPpm);
  // Every later packet held back 1 s: the allowance grows 1 ms per second of waiting.
  EXPECT_EQ(f.age_ns(10'000 * kMs, 10'000 * kMs + 1000 * kMs, kPpm),
            static_cast<std::int64_t>(1000 * kMs - 11 * kMs));
}

TEST(Freshness, ReceiveTimeBeforeTheBaseline_EarnsNoAllowance) {
  Freshness f;
  f.accept(100 * kMs, 100 * kMs, kPpm);
  EXPECT_EQ(f.age_ns(40 * kMs, 90 * kMs, kPpm), 50 * static_cast<std::int64_t>(kMs));
}

}  // namespace
}  // namespace teleop::protocol
