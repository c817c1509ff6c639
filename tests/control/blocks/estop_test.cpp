// Estop (firmware/control/estop.hpp) on its own: the gesture held for the hold time or the
// packet latch it; it stays stopped after the request goes until both triggers, pressed
// after the release, are held for the confirm time.

#include "firmware/control/estop.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/math/rounding.hpp"
#include "firmware/profiles/tiago_profile.hpp"

namespace teleop::control {
namespace {

const std::uint32_t kHold =
    math::round_to_u32(profiles::kTiagoParams.estop_hold_s * profiles::kTiagoParams.tick_rate_hz);
const std::uint32_t kConfirm = math::round_to_u32(profiles::kTiagoParams.estop_confirm_s *
                                                  profiles::kTiagoParams.tick_rate_hz);

EstopIn live() {
  EstopIn in;
  in.link_alive = true;
  return in;
}
EstopIn gesture() {
  EstopIn in = live();
  in.gesture = true;
  return in;
}
EstopIn triggers(bool both) {
  EstopIn in = live();
  in.both_triggers = both;
  in.any_trigger = both;
  return in;
}

/// Latches with the packet, then releases it: kReleased.
Estop released() {
  Estop e(kHold, kConfirm);
  EstopIn p = live();
  p.packet = true;
  e.step(p);
  e.step(live());
  return e;
}

TEST(Estop, DefaultsAreAHundredTicksToLatch_AndFiveHundredToConfirm) {
  EXPECT_EQ(kHold, 100U);
  EXPECT_EQ(kConfirm, 500U);
}

TEST(Estop, GestureLatchesOnTheHoldTick_NotBefore) {
  Estop e(kHold, kConfirm);
  for (std::uint32_t k = 1; k < kHold; ++k) {
    ASSERT_FALSE(e.step(gesture()).stopped) << "tick " << k;
  }
  const EstopOut out = e.step(gesture());
  EXPECT_TRUE(out.stopped);
  EXPECT_TRUE(out.latched_now);
  EXPECT_EQ(out.state, io::EstopState::kLatched);
  EXPECT_FALSE(e.step(gesture()).latched_now);
}

TEST(Estop, AShortGestureDoesNothing_AndAnInterruptionRestartsTheCount) {
  Estop e(kHold, kConfirm);
  for (std::uint32_t k = 1; k < kHold; ++k) e.step(gesture());
  ASSERT_FALSE(e.step(live()).stopped);  // one tick released
  for (std::uint32_t k = 1; k < kHold; ++k) {
    ASSERT_FALSE(e.step(gesture()).stopped) << "tick " << k;
  }
  EXPECT_TRUE(e.step(gesture()).stopped);
}

TEST(Estop, AStaleSamplesGestureIsNotCounted) {
  Estop e(kHold, kConfirm);
  EstopIn stale = gesture();
  stale.link_alive = false;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_FALSE(e.step(stale).stopped);
  }
}

TEST(Estop, ThePacketLatchesAtOnce_EvenOnAStaleSample) {
  Estop e(kHold, kConfirm);
  EstopIn p;
  p.packet = true;
  const EstopOut out = e.step(p);
  EXPECT_TRUE(out.stopped);
  EXPECT_EQ(out.state, io::EstopState::kLatched);
}

TEST(Estop, ReleasedStaysStopped_WithoutTheConfirmation) {
  Estop e = released();
  for (int k = 0; k < 5000; ++k) {
    const EstopOut out = e.step(live());
    ASSERT_TRUE(out.stopped);
    ASSERT_EQ(out.state, io::EstopState::kReleased);
  }
}

TEST(Estop, BothTriggersHeldForTheConfirmTime_ClearItOnTheLastTick) {
  Estop e = released();
  for (std::uint32_t k = 1; k < kConfirm; ++k) {
    ASSERT_TRUE(e.step(triggers(true)).stopped) << "tick " << k;
  }
  const EstopOut out = e.step(triggers(true));
  EXPECT_FALSE(out.stopped);
  EXPECT_EQ(out.state, io::EstopState::kClear);
}

TEST(Estop, TriggersHeldThroughTheStop_DoNotConfirm_UntilReleasedAndPressedAgain) {
  Estop e(kHold, kConfirm);
  EstopIn p = triggers(true);
  p.packet = true;
  e.step(p);  // latched while the operator holds both triggers (an object in each gripper)
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(e.step(triggers(true)).stopped) << "tick " << k;
  }
  e.step(triggers(false));
  for (std::uint32_t k = 1; k < kConfirm; ++k) e.step(triggers(true));
  EXPECT_FALSE(e.step(triggers(true)).stopped);
}

TEST(Estop, ReleasingATriggerOrLosingTheLink_RestartsTheConfirmation) {
  Estop e = released();
  for (std::uint32_t k = 1; k < kConfirm; ++k) e.step(triggers(true));
  e.step(triggers(false));
  for (std::uint32_t k = 1; k < kConfirm; ++k) e.step(triggers(true));
  EstopIn stale = triggers(true);
  stale.link_alive = false;
  ASSERT_TRUE(e.step(stale).stopped);
  for (std::uint32_t k = 1; k < kConfirm; ++k) {
    ASSERT_TRUE(e.step(triggers(true)).stopped) << "tick " << k;
  }
  EXPECT_FALSE(e.step(triggers(true)).stopped);
}

TEST(Estop, OneTriggerDoesNotConfirm) {
  Estop e = released();
  EstopIn one = live();
  one.any_trigger = true;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(e.step(one).stopped);
  }
}

TEST(Estop, TheRequestAgainWhileReleased_LatchesAgainAndDropsTheConfirmation) {
  Estop e = released();
  for (std::uint32_t k = 1; k < kConfirm; ++k) e.step(triggers(true));
  EstopIn p = triggers(true);
  p.packet = true;
  EXPECT_EQ(e.step(p).state, io::EstopState::kLatched);
  EXPECT_EQ(e.step(triggers(true)).state, io::EstopState::kReleased);
  EXPECT_TRUE(e.step(triggers(true)).stopped);  // the held triggers must be released first
}

TEST(EstopGesture, ViveNeedsBothMenus_QuestBothStickClicks) {
  io::OperatorInput<double> in{};
  in.device = io::InputDevice::kViveWand;
  in.hands[0].menu = true;
  EXPECT_FALSE(estop_gesture(in));
  in.hands[1].menu = true;
  EXPECT_TRUE(estop_gesture(in));
  in.device = io::InputDevice::kQuest3;
  EXPECT_FALSE(estop_gesture(in));  // the Quest's right controller has no menu to read
  in.hands[0].pad_pressed = true;
  EXPECT_FALSE(estop_gesture(in));
  in.hands[1].pad_pressed = true;
  EXPECT_TRUE(estop_gesture(in));
  in.device = io::InputDevice::kViveWand;
  in.hands[1].menu = false;
  EXPECT_FALSE(estop_gesture(in));  // Vive pad clicks drive the base and the torso
}

}  // namespace
}  // namespace teleop::control
