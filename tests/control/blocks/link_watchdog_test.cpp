// LinkWatchdog (firmware/control/link_watchdog.hpp) on its own: a sample is new when its
// sequence changes; the link is lost once more than timeout ticks pass without one.

#include "firmware/control/link_watchdog.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/math/rounding.hpp"
#include "firmware/profiles/tiago_profile.hpp"

namespace teleop::control {
namespace {

/// The default timeout in ticks: 0.1 s at 500 Hz = 50.
const std::uint32_t kTimeout = math::round_to_u32(profiles::kTiagoParams.input_timeout_s *
                                                  profiles::kTiagoParams.tick_rate_hz);

TEST(LinkWatchdog, DefaultTimeoutIsFiftyTicks) {
  EXPECT_EQ(kTimeout, 50U);
}

TEST(LinkWatchdog, FirstTickAfterResetIsNotANewSample_ButTheLinkIsAlive) {
  LinkWatchdog w(kTimeout);
  w.reset(7);
  const LinkState s = w.step(7);
  EXPECT_FALSE(s.new_sample);
  EXPECT_TRUE(s.alive);
}

TEST(LinkWatchdog, AliveForTimeoutStaleTicks_LostOnTheNextOne) {
  // GIVEN the last new sample at tick 0 WHEN the sequence stays the same
  LinkWatchdog w(kTimeout);
  w.reset(1);
  ASSERT_TRUE(w.step(2).new_sample);
  // THEN stale ticks 1..50 are alive and the 51st (102 ms after the sample) is lost
  for (std::uint32_t k = 1; k <= kTimeout; ++k) {
    const LinkState s = w.step(2);
    ASSERT_FALSE(s.new_sample) << "stale tick " << k;
    ASSERT_TRUE(s.alive) << "stale tick " << k;
  }
  EXPECT_FALSE(w.step(2).alive);
}

TEST(LinkWatchdog, ANewSampleRevivesTheLinkAtOnce_AndRestartsTheCount) {
  LinkWatchdog w(kTimeout);
  w.reset(1);
  for (int k = 0; k < 200; ++k) {
    w.step(1);
  }
  ASSERT_FALSE(w.step(1).alive);
  const LinkState back = w.step(2);
  EXPECT_TRUE(back.new_sample);
  EXPECT_TRUE(back.alive);
  for (std::uint32_t k = 1; k <= kTimeout; ++k) {
    ASSERT_TRUE(w.step(2).alive) << "stale tick " << k;
  }
  EXPECT_FALSE(w.step(2).alive);
}

TEST(LinkWatchdog, ALinkLostForLongStaysLost) {
  LinkWatchdog w(kTimeout);
  w.reset(3);
  for (int k = 0; k < 1000000; ++k) {
    const LinkState s = w.step(3);
    if (k >= 50) {
      ASSERT_FALSE(s.alive) << "stale tick " << k + 1;
    }
  }
}

TEST(LinkWatchdog, AnyChangeOfSequenceIsNew_IncludingTheWrapAndGoingBack) {
  LinkWatchdog w(kTimeout);
  w.reset(0xFFFFFFFFU);
  EXPECT_TRUE(w.step(0U).new_sample);  // 32-bit wrap
  EXPECT_FALSE(w.step(0U).new_sample);
  EXPECT_TRUE(w.step(5U).new_sample);
  EXPECT_TRUE(w.step(3U).new_sample);  // a lower sequence (a restarted sender) is new too
}

TEST(LinkWatchdog, ZeroTimeoutLosesTheLinkOnTheFirstStaleTick) {
  LinkWatchdog w(0);
  w.reset(1);
  EXPECT_TRUE(w.step(2).alive);
  EXPECT_FALSE(w.step(2).alive);
  EXPECT_TRUE(w.step(3).alive);
}

}  // namespace
}  // namespace teleop::control
