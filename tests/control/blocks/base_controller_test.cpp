// BaseController (firmware/control/base_control.hpp) on its own: left pad -> (vx, vy) through
// PadShaper, right pad left/right -> yaw, damping alpha, then the safety envelope: per-axis
// clamp to the spec's speeds, acceleration limit only when speeding up, immediate slowing,
// stop and hold. Most tests run TIAGo's base at a tick of 2^-9 s so that the per-tick speed
// step (0.5 m/s^2 * 2^-9 s = 2^-10 m/s) and every ramp are exact in every scalar.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/control/base_control.hpp"
#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;

const robots::BaseSpec& kTiagoBase = robots::kTiagoSpec.base;  // 0.3 m/s, 0.5 rad/s, 0.5 m/s^2
constexpr double kBinaryDt = 1.0 / 512.0;
constexpr double kDv = 1.0 / 1024.0;  // 0.5 m/s^2 * 2^-9 s
constexpr double kDw = 1.0 / 512.0;   // 1.0 rad/s^2 * 2^-9 s

/// The default pad shaping (docs/control-loop.md): a full pad (|u| = 1 >= 0.95) gives 1.
template <class S>
PadShaper<S> default_shaper() {
  const ControlParams& p = profiles::kTiagoParams;
  return PadShaper<S>{c<S>(p.pad_dead_zone), c<S>(p.pad_saturation), c<S>(p.pad_expo)};
}

/// TIAGo's base, operator maxima 0.25 m/s and 0.5 rad/s, alpha 0.5, at `dt`.
template <class S = double>
BaseController<S> tiago_base(double dt = kBinaryDt, double max_v = 0.25, double max_w = 0.5,
                             const robots::BaseSpec& spec = kTiagoBase) {
  return BaseController<S>(spec, max_v, max_w, 0.5, default_shaper<S>(), dt);
}

/// The left pad at (x, y), allowed to drive.
template <class S = double>
BaseIn<S> left(double x, double y) {
  BaseIn<S> in;
  in.left_pad = {c<S>(x), c<S>(y)};
  in.left_drives = true;
  return in;
}

/// The right pad pressed sideways at x (negative: left).
template <class S = double>
BaseIn<S> yaw(double x) {
  BaseIn<S> in;
  in.right_pad = x < 0.0 ? PadDirection::kLeft : PadDirection::kRight;
  in.right_x = c<S>(x);
  return in;
}

/// Runs `n` ticks of `in`; returns the last output.
template <class S>
BaseOut<S> run(BaseController<S>& b, const BaseIn<S>& in, int n) {
  BaseOut<S> out;
  for (int k = 0; k < n; ++k) {
    out = b.step(in);
  }
  return out;
}

TEST(BaseController, FullPadUpRampsByOneSpeedStepPerTick_ReachingTheMaximumOnTick256) {
  // 0.25 m/s / 2^-10 m/s per tick = 256 ticks
  BaseController<double> b = tiago_base();
  for (int k = 1; k <= 255; ++k) {
    const BaseOut<double> out = b.step(left(0.0, 1.0));
    ASSERT_EQ(out.twist.vx_mps, k * kDv) << "tick " << k;
    ASSERT_EQ(out.limits, io::kLimitBaseSpeed) << "tick " << k;  // the ramp is a limit
  }
  const BaseOut<double> top = b.step(left(0.0, 1.0));
  EXPECT_EQ(top.twist.vx_mps, 0.25);
  EXPECT_EQ(top.twist.vy_mps, 0.0);
  EXPECT_EQ(top.twist.wz_radps, 0.0);
  EXPECT_EQ(top.limits, 0U);
  EXPECT_EQ(b.step(left(0.0, 1.0)).twist.vx_mps, 0.25);
}

TEST(BaseController, AtTheRealTickRateTheRampTakesAQuarterSecond_AndNeverOvershoots) {
  // 2 ms: 0.001 m/s per tick, 0.25 m/s after 250 ticks (251 with rounding of the sum)
  BaseController<double> b = tiago_base(0.002);
  double prev = 0.0;
  for (int k = 1; k <= 260; ++k) {
    const double vx = b.step(left(0.0, 1.0)).twist.vx_mps;
    ASSERT_LE(vx - prev, 0.001 + 1e-15) << "tick " << k;
    ASSERT_LE(vx, 0.25) << "tick " << k;
    prev = vx;
  }
  EXPECT_EQ(prev, 0.25);
}

TEST(BaseController, ReleasingThePadStopsOnTheNextTick_WithNoDecelerationRamp) {
  BaseController<double> b = tiago_base();
  ASSERT_EQ(run(b, left(0.0, 1.0), 256).twist.vx_mps, 0.25);
  const BaseOut<double> out = b.step(left(0.0, 0.0));
  EXPECT_EQ(out.twist.vx_mps, 0.0);
  EXPECT_EQ(out.limits, 0U);
}

TEST(BaseController, ASmallerDeflectionSlowsAtOnceToItsShapedSpeed) {
  // |u| = 0.55: n = (0.55 - 0.15) / 0.8 = 0.5, f = 0.5 * 0.5 + 0.5 * 0.125 = 0.3125
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 256);
  EXPECT_NEAR(b.step(left(0.0, 0.55)).twist.vx_mps, 0.3125 * 0.25, 1e-15);
}

TEST(BaseController, ReversingStopsAtOnceThenRampsTheOtherWayFromZero) {
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 256);
  EXPECT_EQ(b.step(left(0.0, -1.0)).twist.vx_mps, -kDv);
  EXPECT_EQ(b.step(left(0.0, -1.0)).twist.vx_mps, -2.0 * kDv);
}

TEST(BaseController, DampingHalvesTheSpeedOnItsFirstTick_AndReleasingItRampsBackUp) {
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 256);
  BaseIn<double> damped = left(0.0, 1.0);
  damped.damping = true;
  EXPECT_EQ(b.step(damped).twist.vx_mps, 0.125);  // alpha = 0.5, no ramp down
  EXPECT_EQ(b.step(damped).twist.vx_mps, 0.125);
  EXPECT_EQ(b.step(left(0.0, 1.0)).twist.vx_mps, 0.125 + kDv);
}

TEST(BaseController, DampingScalesYawAsWell) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in = yaw(-1.0);
  in.damping = true;
  EXPECT_EQ(run(b, in, 300).twist.wz_radps, 0.25);  // 0.5 rad/s * alpha
}

TEST(BaseController, StopZeroesEveryAxisAtOnce_AndTheRampRestartsFromZero) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in = left(-1.0, 1.0);
  in.right_pad = PadDirection::kLeft;
  in.right_x = -1.0;
  run(b, in, 400);
  ASSERT_GT(b.command().vx_mps, 0.0);
  ASSERT_GT(b.command().vy_mps, 0.0);  // pad left = +y
  ASSERT_GT(b.command().wz_radps, 0.0);
  BaseIn<double> stop = in;
  stop.stop = true;
  const BaseOut<double> out = b.step(stop);
  EXPECT_EQ(out.twist.vx_mps, 0.0);
  EXPECT_EQ(out.twist.vy_mps, 0.0);
  EXPECT_EQ(out.twist.wz_radps, 0.0);
  EXPECT_EQ(out.limits, 0U);
  const BaseOut<double> again = b.step(left(0.0, 1.0));
  EXPECT_EQ(again.twist.vx_mps, kDv);
}

TEST(BaseController, StopWinsOverHold) {
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 100);
  BaseIn<double> in = left(0.0, 1.0);
  in.stop = true;
  in.hold = true;
  EXPECT_EQ(b.step(in).twist.vx_mps, 0.0);
}

TEST(BaseController, HoldKeepsTheLastCommandWhateverThePad_ThenTheRampGoesOnFromIt) {
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 100);
  ASSERT_EQ(b.command().vx_mps, 100 * kDv);
  BaseIn<double> hold = left(1.0, -1.0);
  hold.hold = true;
  for (int k = 0; k < 10; ++k) {
    const BaseOut<double> out = b.step(hold);
    EXPECT_EQ(out.twist.vx_mps, 100 * kDv);
    EXPECT_EQ(out.twist.vy_mps, 0.0);
    EXPECT_EQ(out.limits, 0U);
  }
  EXPECT_EQ(b.step(left(0.0, 1.0)).twist.vx_mps, 101 * kDv);
}

TEST(BaseController, SpeedsNeverExceedTheSpec_WhenTheOperatorMaximaAreHigher) {
  // operator maxima 1 m/s and 2 rad/s on a 0.3 m/s, 0.3 m/s, 0.5 rad/s base
  BaseController<double> b = tiago_base(kBinaryDt, 1.0, 2.0);
  BaseIn<double> in = left(-1.0, 0.0);
  in.right_pad = PadDirection::kLeft;
  in.right_x = -1.0;
  const BaseOut<double> side = run(b, in, 1000);
  EXPECT_EQ(side.twist.vy_mps, kTiagoBase.max_vy_mps);  // pad left = +y
  EXPECT_EQ(side.twist.wz_radps, kTiagoBase.max_wz_radps);
  EXPECT_EQ(side.limits, io::kLimitBaseSpeed);
  in.left_pad = {0.0, -1.0};
  const BaseOut<double> back = run(b, in, 1000);
  EXPECT_EQ(back.twist.vx_mps, -kTiagoBase.max_vx_mps);
  EXPECT_EQ(back.twist.vy_mps, 0.0);
}

TEST(BaseController, ADiagonalPadNeverExceedsTheOperatorMaximumInNorm) {
  BaseController<double> b = tiago_base();
  const BaseOut<double> out = run(b, left(1.0, 1.0), 400);
  EXPECT_NEAR(out.twist.vx_mps, 0.25 * 0.70710678118654752, 1e-15);
  EXPECT_NEAR(out.twist.vy_mps, -0.25 * 0.70710678118654752, 1e-15);  // pad right = -y
  EXPECT_LE(std::hypot(out.twist.vx_mps, out.twist.vy_mps), 0.25 + 1e-15);
}

TEST(BaseController, ANonHolonomicBaseNeverCommandsVy) {
  robots::BaseSpec diff = kTiagoBase;
  diff.holonomic = false;
  BaseController<double> b = tiago_base(kBinaryDt, 0.25, 0.5, diff);
  const BaseOut<double> out = run(b, left(1.0, 0.0), 400);
  EXPECT_EQ(out.twist.vy_mps, 0.0);
  EXPECT_EQ(out.limits, 0U);  // vy = 0 is not a clamp
}

TEST(BaseController, RightPadLeftTurnsCounterClockwise_RightClockwise_RampedByTheYawStep) {
  BaseController<double> b = tiago_base();
  EXPECT_EQ(b.step(yaw(-1.0)).twist.wz_radps, kDw);
  EXPECT_EQ(run(b, yaw(-1.0), 255).twist.wz_radps, 0.5);  // 0.5 / 2^-9 = 256 ticks
  BaseController<double> r = tiago_base();
  EXPECT_EQ(run(r, yaw(1.0), 256).twist.wz_radps, -0.5);
}

TEST(BaseController, RightPadUpOrDownGivesNoYaw_WhateverItsSidewaysComponent) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in;
  in.right_pad = PadDirection::kUp;
  in.right_x = -0.5;
  EXPECT_EQ(run(b, in, 10).twist.wz_radps, 0.0);
  in.right_pad = PadDirection::kNone;
  EXPECT_EQ(run(b, in, 10).twist.wz_radps, 0.0);
}

TEST(BaseController, ALeftPadThatMayNotDriveGivesNothing) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in = left(0.0, 1.0);
  in.left_drives = false;
  const BaseOut<double> out = run(b, in, 10);
  EXPECT_EQ(out.twist.vx_mps, 0.0);
  EXPECT_EQ(out.twist.vy_mps, 0.0);
}

TEST(BaseController, AssistYawIsAddedBeforeTheLimits) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in;
  in.extra_yaw_radps = 2.0;
  const BaseOut<double> out = run(b, in, 400);
  EXPECT_EQ(out.twist.wz_radps, kTiagoBase.max_wz_radps);
  EXPECT_EQ(out.limits, io::kLimitBaseSpeed);
}

TEST(BaseController, OverRandomInputsSpeedingUpIsRateLimitedAndSpeedsStayInsideTheSpec) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_int_distribution<int> pick(0, 9);
  BaseController<double> b = tiago_base(0.002, 1.0, 2.0);
  const double dv = kTiagoBase.max_accel_mps2 * 0.002;
  const double dw = kTiagoBase.max_accel_wz_radps2 * 0.002;
  io::BaseTwist<double> prev{};
  BaseIn<double> in;
  for (int k = 0; k < 20000; ++k) {
    if (pick(rng) == 0) {  // a new operator input every ~10 ticks
      in = left(u(rng), u(rng));
      in.right_pad = pick(rng) < 5 ? PadDirection::kLeft : PadDirection::kNone;
      in.right_x = u(rng);
      in.damping = pick(rng) < 3;
      in.stop = pick(rng) == 0;
    }
    const io::BaseTwist<double> t = b.step(in).twist;
    const std::array<double, 3> now{t.vx_mps, t.vy_mps, t.wz_radps};
    const std::array<double, 3> was{prev.vx_mps, prev.vy_mps, prev.wz_radps};
    const std::array<double, 3> vmax{0.3, 0.3, 0.5};
    const std::array<double, 3> step{dv, dv, dw};
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_LE(std::abs(now[i]), vmax[i]) << "tick " << k << " axis " << i;
      if (now[i] * was[i] < 0.0) {
        ASSERT_LE(std::abs(now[i]), step[i] + 1e-15) << "tick " << k;  // through zero
      } else if (std::abs(now[i]) > std::abs(was[i])) {
        ASSERT_LE(std::abs(now[i]) - std::abs(was[i]), step[i] + 1e-15) << "tick " << k;
      }
    }
    prev = t;
  }
}

TEST(BaseController, EstopBrakesEveryAxisAtTheDecelerationLimit_NotFaster_ToZero) {
  BaseController<double> b = tiago_base();
  BaseIn<double> in = left(0.0, 1.0);
  in.right_pad = PadDirection::kLeft;
  in.right_x = -1.0;
  run(b, in, 300);  // full speed ahead, full yaw left
  ASSERT_EQ(b.command().vx_mps, 0.25);
  ASSERT_EQ(b.command().wz_radps, 0.5);
  in.estop = true;  // the operator keeps the pads pressed: the stop wins
  for (int k = 1; k <= 256; ++k) {
    const io::BaseTwist<double> t = b.step(in).twist;
    ASSERT_EQ(t.vx_mps, std::max(0.0, 0.25 - k * kDv)) << "tick " << k;
    ASSERT_EQ(t.wz_radps, std::max(0.0, 0.5 - k * kDw)) << "tick " << k;
  }
  EXPECT_EQ(b.command().vx_mps, 0.0);
  EXPECT_EQ(run(b, in, 100).twist.vx_mps, 0.0);
}

TEST(BaseController, EstopDuringHoldBrakesToo) {
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 300);
  BaseIn<double> in;
  in.hold = true;
  in.estop = true;
  EXPECT_EQ(b.step(in).twist.vx_mps, 0.25 - kDv);
}

TEST(BaseController, GuardRemovesTheComponentTowardAReturn_AtOnce_AndFlagsIt) {
  BaseController<double> b = tiago_base();
  run(b, left(-1.0, 1.0), 400);  // forward-left at full speed
  const double vx = b.command().vx_mps;
  ASSERT_GT(b.command().vy_mps, 0.1);
  BaseIn<double> in = left(-1.0, 1.0);
  in.guard.kind = GuardCone<double>::Kind::kCone;
  in.guard.a = {0.0, 0.7};  // a return on the left
  in.guard.b = {0.0, 0.7};
  const BaseOut<double> out = b.step(in);
  EXPECT_EQ(out.twist.vx_mps, vx);
  EXPECT_NEAR(out.twist.vy_mps, 0.0, 1e-15);
  EXPECT_TRUE(out.guard_active);
  EXPECT_NE(out.limits & io::kLimitBaseGuard, 0U);
  EXPECT_FALSE(b.step(left(-1.0, 1.0)).guard_active);
}

TEST(BaseController, GuardNeverLetsTheRateLimitedAxisTurnTheTwistTowardAReturn) {
  // GIVEN full speed ahead and a return appearing ahead-left
  BaseController<double> b = tiago_base();
  run(b, left(0.0, 1.0), 300);
  BaseIn<double> in = left(0.0, 1.0);
  in.guard.kind = GuardCone<double>::Kind::kCone;
  in.guard.a = {0.5, 0.5};
  in.guard.b = {0.5, 0.5};
  // THEN the projection asks for a slide to the right that vy can only ramp into; vx is cut
  // so that the capped twist has no component toward the return on any tick
  for (int k = 1; k <= 300; ++k) {
    const io::BaseTwist<double> t = b.step(in).twist;
    ASSERT_LE(t.vx_mps * 0.5 + t.vy_mps * 0.5, 1e-4) << "tick " << k;
    ASSERT_GE(t.vy_mps, -std::min(0.25, k * kDv) - 1e-15) << "tick " << k;
  }
  EXPECT_GT(b.command().vx_mps, 0.1);  // sliding along the face in the end
}

TEST(BaseController, RandomGuardsEstopsAndPads_NeverBreakTheCapsOrTheGuard) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_real_distribution<double> ang(-3.2, 3.2);
  std::uniform_int_distribution<int> pick(0, 9);
  BaseController<double> b = tiago_base(0.002, 1.0, 2.0);
  const double dv = kTiagoBase.max_accel_mps2 * 0.002;
  const double dw = kTiagoBase.max_accel_wz_radps2 * 0.002;
  io::BaseTwist<double> prev{};
  BaseIn<double> in;
  for (int k = 0; k < 50000; ++k) {
    if (pick(rng) == 0) {
      in = left(u(rng), u(rng));
      in.right_pad = pick(rng) < 5 ? PadDirection::kLeft : PadDirection::kNone;
      in.right_x = u(rng);
      in.damping = pick(rng) < 3;
      in.hold = pick(rng) == 0;
      in.estop = pick(rng) == 0;
      const int g = pick(rng);
      const double ta = ang(rng);
      const double tb = ta + 0.3 * (u(rng) + 1.2);
      in.guard.kind = g < 3   ? GuardCone<double>::Kind::kFree
                      : g < 9 ? GuardCone<double>::Kind::kCone
                              : GuardCone<double>::Kind::kBlocked;
      in.guard.a = {std::cos(ta), std::sin(ta)};
      in.guard.b = {std::cos(tb), std::sin(tb)};
    }
    const io::BaseTwist<double> t = b.step(in).twist;
    ASSERT_TRUE(in.guard.allows({t.vx_mps, t.vy_mps})) << "tick " << k;
    const std::array<double, 3> now{t.vx_mps, t.vy_mps, t.wz_radps};
    const std::array<double, 3> was{prev.vx_mps, prev.vy_mps, prev.wz_radps};
    const std::array<double, 3> vmax{0.3, 0.3, 0.5};
    const std::array<double, 3> step{dv, dv, dw};
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_LE(std::abs(now[i]), vmax[i]) << "tick " << k << " axis " << i;
      if (now[i] * was[i] < 0.0) {
        ASSERT_LE(std::abs(now[i]), step[i] + 1e-15) << "tick " << k;
      } else if (std::abs(now[i]) > std::abs(was[i])) {
        ASSERT_LE(std::abs(now[i]) - std::abs(was[i]), step[i] + 1e-15) << "tick " << k;
      }
      if (in.estop) {  // braking, at the limit unless the guard cuts deeper
        ASSERT_LE(std::abs(now[i]), std::abs(was[i])) << "tick " << k;
        if (in.guard.kind == GuardCone<double>::Kind::kFree) {
          ASSERT_GE(std::abs(now[i]), std::abs(was[i]) - step[i] - 1e-15) << "tick " << k;
        }
      }
    }
    prev = t;
  }
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class BaseControllerTyped : public ::testing::Test {};
TYPED_TEST_SUITE(BaseControllerTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(BaseControllerTyped, RampReleaseDampingAndStopAreExact_InEveryScalar) {
  using S = TypeParam;
  BaseController<S> b = tiago_base<S>();
  for (int k = 1; k <= 256; ++k) {
    ASSERT_EQ(d(b.step(left<S>(0.0, 1.0)).twist.vx_mps), k * kDv) << "tick " << k;
  }
  EXPECT_EQ(d(b.step(left<S>(0.0, 1.0)).twist.vx_mps), 0.25);
  BaseIn<S> damped = left<S>(0.0, 1.0);
  damped.damping = true;
  EXPECT_EQ(d(b.step(damped).twist.vx_mps), 0.125);
  EXPECT_EQ(d(b.step(left<S>(0.0, 0.0)).twist.vx_mps), 0.0);
  run(b, yaw<S>(-1.0), 256);
  EXPECT_EQ(d(b.command().wz_radps), 0.5);
  BaseIn<S> stop = yaw<S>(-1.0);
  stop.stop = true;
  EXPECT_EQ(d(b.step(stop).twist.wz_radps), 0.0);
}

}  // namespace
}  // namespace teleop::control
