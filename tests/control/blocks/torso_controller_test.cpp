// TorsoController (firmware/control/torso_control.hpp) on its own: right-pad up/down edges
// move the height target by Delta z (anchor + n Delta z), clamped to the lift's travel by
// re-anchoring at the limit, an optional repeat while held, and a command that follows the
// target at the lift's maximum speed.

#include <gtest/gtest.h>

#include <type_traits>

#include "firmware/control/torso_control.hpp"
#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;

constexpr double kDt = 0.002;
const robots::TorsoSpec& kTiagoTorso = robots::kTiagoSpec.torso;  // 0..0.35 m, 0.07 m/s
const double kStep = profiles::kTiagoParams.torso_step_m;         // 0.05 m (Table I)

constexpr PadDirection kUp = PadDirection::kUp;
constexpr PadDirection kDown = PadDirection::kDown;
constexpr PadDirection kNone = PadDirection::kNone;

template <class S = double>
TorsoController<S> tiago_torso(double repeat_s = 0.0) {
  return TorsoController<S>(kTiagoTorso, kStep, repeat_s, kDt);
}

template <class S>
TorsoOut<S> pad(TorsoController<S>& t, PadDirection dir, bool usable = true, bool stop = false) {
  return t.step(TorsoIn<S>{dir, usable, stop});
}

/// One press: the direction for a tick, then the pad released for a tick.
template <class S>
void press(TorsoController<S>& t, PadDirection dir) {
  pad(t, dir);
  pad(t, kNone);
}

TEST(TorsoController, ResetStartsAtTheMeasuredLift_ClampedIntoItsTravel) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.2);
  EXPECT_EQ(t.target(), 0.2);
  const TorsoOut<double> out = pad(t, kNone);
  EXPECT_EQ(out.lift_m, 0.2);  // starting never moves
  EXPECT_EQ(out.limits, 0U);
  t.reset(0.5);
  EXPECT_EQ(t.target(), 0.35);
  t.reset(-0.1);
  EXPECT_EQ(t.target(), 0.0);
}

TEST(TorsoController, EachUpEdgeAddsOneStep_AndHoldingWithoutRepeatDoesNot) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.0);
  for (int k = 0; k < 300; ++k) {
    pad(t, kUp);  // held for 0.6 s
  }
  EXPECT_EQ(t.target(), kStep);
  pad(t, kNone);
  pad(t, kUp);
  EXPECT_EQ(t.target(), 2.0 * kStep);
}

TEST(TorsoController, ThreeUpAndOneDownIsExactlyTheAnchorPlusTwoSteps) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.1);
  press(t, kUp);
  press(t, kUp);
  press(t, kUp);
  press(t, kDown);
  // anchor + 2 * Delta z in one rounding, not four accumulated ones
  EXPECT_EQ(t.target(), 0.1 + 2.0 * kStep);
}

TEST(TorsoController, SlidingFromUpToDownIsANewEdge) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.1);
  pad(t, kUp);
  pad(t, kDown);  // no release in between
  EXPECT_EQ(t.target(), 0.1);
}

TEST(TorsoController, LeftAndRightDoNotMoveTheTarget_ButEndAPress) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.0);
  pad(t, kUp);
  pad(t, PadDirection::kLeft);
  pad(t, PadDirection::kRight);
  EXPECT_EQ(t.target(), kStep);
  pad(t, kUp);  // an edge again
  EXPECT_EQ(t.target(), 2.0 * kStep);
}

TEST(TorsoController, APressLandingExactlyOnTheUpperLimitIsNotALimitHit) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.30);
  const TorsoOut<double> out = pad(t, kUp);
  EXPECT_EQ(t.target(), 0.35);
  EXPECT_EQ(out.limits, 0U);
}

TEST(TorsoController, APressPastTheUpperLimitClampsFlagsAndReAnchors_SoDownIsOneStepBelowIt) {
  // GIVEN the lift at 0.32 m WHEN up is pressed (0.37 m is past 0.35 m)
  TorsoController<double> t = tiago_torso();
  t.reset(0.32);
  const TorsoOut<double> up = pad(t, kUp);
  // THEN the target is the limit and the press is flagged
  EXPECT_EQ(t.target(), 0.35);
  EXPECT_EQ(up.limits, io::kLimitTorso);
  EXPECT_EQ(pad(t, kNone).limits, 0U);  // the flag is the press's, not the state's
  // AND a press down moves exactly one step below the limit (0.30 m, not 0.27 m)
  press(t, kDown);
  EXPECT_DOUBLE_EQ(t.target(), 0.30);
}

TEST(TorsoController, APressPastTheLowerLimitClampsAndFlags_SoUpIsOneStepAboveIt) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.02);
  const TorsoOut<double> down = pad(t, kDown);
  EXPECT_EQ(t.target(), 0.0);
  EXPECT_EQ(down.limits, io::kLimitTorso);
  press(t, kUp);
  EXPECT_EQ(t.target(), kStep);
}

TEST(TorsoController, CommandFollowsAtTheLiftSpeed_ArrivingExactlyAfterCeilOfStepOverSpeed) {
  // 0.05 m at 0.07 m/s * 2 ms = 0.00014 m per tick: ceil(357.14) = 358 ticks
  TorsoController<double> t = tiago_torso();
  t.reset(0.0);
  const double max_step = kTiagoTorso.max_speed_mps * kDt;
  double prev = 0.0;
  double lift = pad(t, kUp).lift_m;
  EXPECT_NEAR(lift, max_step, 1e-15);  // it moves on the press's own tick
  for (int k = 2; k <= 357; ++k) {
    prev = lift;
    lift = pad(t, kNone).lift_m;
    ASSERT_NEAR(lift - prev, max_step, 1e-15) << "tick " << k;
  }
  ASSERT_LT(lift, kStep);
  EXPECT_EQ(pad(t, kNone).lift_m, kStep);  // tick 358: exactly the target
  EXPECT_EQ(pad(t, kNone).lift_m, kStep);
}

TEST(TorsoController, RepeatFiresEveryIntervalWhileHeld_CountedFromThePress) {
  // 0.2 s at 2 ms: 100 ticks. The press fires on tick 1, the repeats on ticks 101, 201.
  TorsoController<double> t = tiago_torso(0.2);
  t.reset(0.0);
  for (int k = 1; k <= 100; ++k) {
    pad(t, kUp);
  }
  EXPECT_EQ(t.target(), kStep);
  pad(t, kUp);  // tick 101
  EXPECT_EQ(t.target(), 2.0 * kStep);
  for (int k = 102; k <= 200; ++k) {
    pad(t, kUp);
  }
  EXPECT_EQ(t.target(), 2.0 * kStep);
  pad(t, kUp);  // tick 201
  EXPECT_EQ(t.target(), 3.0 * kStep);
}

TEST(TorsoController, RepeatRestartsItsIntervalOnANewPress) {
  TorsoController<double> t = tiago_torso(0.2);
  t.reset(0.0);
  for (int k = 0; k < 60; ++k) {
    pad(t, kUp);
  }
  pad(t, kNone);
  for (int k = 1; k <= 100; ++k) {
    pad(t, kUp);  // a new press at 1; its first repeat is due at 101, not 41
  }
  EXPECT_EQ(t.target(), 2.0 * kStep);
}

TEST(TorsoController, UnusableInputReadsNoEdge_SoAPressHeldAcrossItFiresOnce) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.1);
  pad(t, kUp);
  ASSERT_DOUBLE_EQ(t.target(), 0.15);
  pad(t, kNone, false);  // the pad value is unusable: not a release
  pad(t, kUp);
  EXPECT_DOUBLE_EQ(t.target(), 0.15);
}

TEST(TorsoController, AnUnusablePadSampleDoesNotStopTheRamp) {
  // GIVEN a ramp under way, WHEN one pad sample is invalid (the link is alive), THEN the
  // lift goes on toward the operator's target: a glitch is not a stop.
  TorsoController<double> t = tiago_torso();
  t.reset(0.0);
  pad(t, kUp);
  const double before = pad(t, kNone).lift_m;
  EXPECT_GT(pad(t, kNone, false).lift_m, before);
  EXPECT_DOUBLE_EQ(t.target(), 0.05);
}

TEST(TorsoController, UnusableInputIgnoresAPressMadeDuringIt_ButSeesItAsNewWhenUsableAgain) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.1);
  pad(t, kNone);
  pad(t, kUp, false);
  EXPECT_EQ(t.target(), 0.1);
  pad(t, kUp);
  EXPECT_DOUBLE_EQ(t.target(), 0.15);
}

TEST(TorsoController, StopHoldsTheCommand_WhenTheLinkIsLostMidRamp) {
  TorsoController<double> t = tiago_torso();
  t.reset(0.0);
  pad(t, kUp);
  const double lift = pad(t, kNone).lift_m;  // 2 ticks into a 358-tick ramp
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(pad(t, kNone, false, true).lift_m, lift) << "lost tick " << k;
  }
  // AND when the link comes back the old ramp does not resume: nothing moves unasked.
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(pad(t, kNone).lift_m, lift) << "back tick " << k;
  }
  EXPECT_EQ(t.target(), lift);
}

TEST(TorsoController, WithoutALiftNothingMoves) {
  // G1: no lift joint (waist locked)
  TorsoController<double> t(robots::kG1Spec.torso, kStep, 0.0, kDt);
  t.reset(0.3);
  EXPECT_FALSE(t.has_lift());
  for (int k = 0; k < 5; ++k) {
    const TorsoOut<double> out = pad(t, k % 2 == 0 ? kUp : kNone);
    EXPECT_EQ(out.lift_m, 0.0);
    EXPECT_EQ(t.target(), 0.0);
    EXPECT_EQ(out.limits, 0U);
  }
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class TorsoControllerTyped : public ::testing::Test {};
TYPED_TEST_SUITE(TorsoControllerTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(TorsoControllerTyped, StepsClampAndSpeedLimitHold_InEveryScalar) {
  using S = TypeParam;
  TorsoController<S> t = tiago_torso<S>();
  t.reset(S(0));
  press(t, kUp);
  press(t, kUp);
  press(t, kUp);
  press(t, kDown);
  EXPECT_EQ(d(t.target()), d(S(2) * c<S>(kStep)));  // exactly two steps of S
  const S max_step = c<S>(kTiagoTorso.max_speed_mps * kDt);
  // (prev + step) - prev rounds in floating point (float: 1 ulp at 0.35 m is 3e-8 m)
  const double slack = std::is_same_v<S, float> ? 6e-8 : 1e-15;
  S prev = pad(t, kNone).lift_m;  // the lift has been moving since the first press
  bool clamped = false;
  for (int k = 0; k < 3000; ++k) {
    const TorsoOut<S> out = pad(t, k % 20 == 0 ? kUp : kNone);  // a press every 40 ms
    ASSERT_LE(d(math::abs(out.lift_m - prev)), d(max_step) + slack) << "tick " << k;
    ASSERT_LE(d(t.target()), d(c<S>(0.35)));
    clamped = clamped || out.limits == io::kLimitTorso;
    prev = out.lift_m;
  }
  EXPECT_TRUE(clamped);
  EXPECT_EQ(d(t.target()), d(c<S>(0.35)));
  EXPECT_EQ(d(prev), d(c<S>(0.35)));  // 0.35 m at 0.07 m/s: there after 2500 ticks
}

}  // namespace
}  // namespace teleop::control
