// ArmHoming (firmware/control/arm_homing.hpp) on its own: the straight joint-space line
// home, paced by the slowest joint relative to its homing step, ending exactly at home.

#include "firmware/control/arm_homing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using block_testing::c;
using block_testing::d;

constexpr std::size_t kN = 7;
using Joints = std::array<double, kN>;
constexpr double kDt = 0.002;

/// TIAGo's right arm: home from the spec, homing step = 0.5 * max velocity * 2 ms.
struct TiagoHoming {
  Joints home{};
  Joints step{};
  TiagoHoming() {
    const auto& arm = robots::kTiagoSpec.arms[robots::kRight];
    for (std::size_t j = 0; j < kN; ++j) {
      home[j] = robots::kTiagoSpec.home_q_rad[robots::kRight][j];
      step[j] = profiles::kTiagoParams.home_velocity_scale * arm.joints[j].max_velocity_radps * kDt;
    }
  }
};

template <class S>
std::array<S, kN> joints(const Joints& q) {
  std::array<S, kN> out{};
  for (std::size_t j = 0; j < kN; ++j) {
    out[j] = c<S>(q[j]);
  }
  return out;
}

TEST(ArmHoming, AtHomeArrivesOnTheFirstCall_WithoutMoving) {
  const TiagoHoming t;
  const ArmHoming<double, kN> h(t.home, t.step);
  Joints q = t.home;
  EXPECT_TRUE(h.step(q));
  EXPECT_EQ(q, t.home);
}

TEST(ArmHoming, SlowestJointMovesItsFullStepEachTick_AndTheLastTickLandsExactlyOnHome) {
  // GIVEN joint 0 three steps (0.375 / 0.125) from home, joint 1 one and a half (0.1875 / 0.125)
  const Joints home{};
  Joints st{};
  st.fill(0.125);
  const ArmHoming<double, kN> h(home, st);
  Joints q{0.375, -0.1875, 0, 0, 0, 0, 0};
  // THEN joint 0 sets the pace: ratio 3, 2, then 1 (arrive), joint 1 keeps to the line
  EXPECT_FALSE(h.step(q));
  EXPECT_EQ(q[0], 0.25);
  EXPECT_EQ(q[1], -0.125);
  EXPECT_FALSE(h.step(q));
  EXPECT_EQ(q[0], 0.125);
  EXPECT_EQ(q[1], -0.0625);
  EXPECT_TRUE(h.step(q));
  EXPECT_EQ(q, home);
}

TEST(ArmHoming, ADistanceOfExactlyOneStepArrivesInOneTick_JustOverOneStepTakesTwo) {
  const Joints home{};
  Joints st{};
  st.fill(0.125);
  const ArmHoming<double, kN> h(home, st);
  Joints one{0, 0, 0.125, 0, 0, 0, 0};
  EXPECT_TRUE(h.step(one));
  EXPECT_EQ(one, home);
  Joints over{0, 0, 0.125 + 1.0 / (1 << 20), 0, 0, 0, 0};
  EXPECT_FALSE(h.step(over));
  EXPECT_EQ(over[2], 1.0 / (1 << 20));
  EXPECT_TRUE(h.step(over));
  EXPECT_EQ(over, home);
}

TEST(ArmHoming, PaceIsRelativeToEachJointsOwnStep) {
  // joint 0: 0.5 at 0.25 per tick (ratio 2); joint 1: 0.5 at 0.125 per tick (ratio 4)
  const Joints home{};
  const Joints st{0.25, 0.125, 1, 1, 1, 1, 1};
  const ArmHoming<double, kN> h(home, st);
  Joints q{0.5, 0.5, 0, 0, 0, 0, 0};
  int ticks = 1;
  while (!h.step(q)) {
    ++ticks;
    EXPECT_EQ(q[0], q[1]);  // same distance, same line: they stay together
  }
  EXPECT_EQ(ticks, 4);
}

TEST(ArmHoming, FromRandomStartsTheArmNeverExceedsAJointStep_StaysOnTheLineAndArrivesExactly) {
  const TiagoHoming t;
  const ArmHoming<double, kN> h(t.home, t.step);
  const auto& arm = robots::kTiagoSpec.arms[robots::kRight];
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Joints q{};
    double ratio = 0.0;  // the slowest joint's distance in steps
    for (std::size_t j = 0; j < kN; ++j) {
      std::uniform_real_distribution<double> u(arm.joints[j].soft_lower_rad(),
                                               arm.joints[j].soft_upper_rad());
      q[j] = u(rng);
      ratio = std::max(ratio, std::abs(t.home[j] - q[j]) / t.step[j]);
    }
    Joints span{};  // start - home
    std::size_t widest = 0;
    for (std::size_t j = 0; j < kN; ++j) {
      span[j] = q[j] - t.home[j];
      widest = std::abs(span[j]) > std::abs(span[widest]) ? j : widest;
    }
    int ticks = 0;
    bool arrived = false;
    while (!arrived && ticks < 100000) {
      const Joints prev = q;
      arrived = h.step(q);
      ++ticks;
      // on the line: the fraction of the way still to go is the same for every joint
      const double left = (q[widest] - t.home[widest]) / span[widest];
      for (std::size_t j = 0; j < kN; ++j) {
        ASSERT_LE(std::abs(q[j] - prev[j]), t.step[j] * (1.0 + 1e-9)) << "trial " << trial;
        if (std::abs(span[j]) > 1e-3) {
          ASSERT_NEAR((q[j] - t.home[j]) / span[j], left, 1e-9) << "trial " << trial;
        }
      }
    }
    ASSERT_TRUE(arrived);
    EXPECT_EQ(q, t.home) << "trial " << trial;
    // ceil(ratio) ticks: one per step of the slowest joint, the last one partial
    EXPECT_EQ(ticks, static_cast<int>(std::ceil(ratio))) << "trial " << trial;
  }
}

TEST(ArmHoming, HomeIsKeptAsGiven) {
  const TiagoHoming t;
  const ArmHoming<double, kN> h(t.home, t.step);
  EXPECT_EQ(h.home(), t.home);
}

// ---- every scalar ------------------------------------------------------------------------

template <class S>
class ArmHomingTyped : public ::testing::Test {};
TYPED_TEST_SUITE(ArmHomingTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(ArmHomingTyped, BinaryLineIsExact_InEveryScalar) {
  using S = TypeParam;
  Joints st{};
  st.fill(0.125);
  const ArmHoming<S, kN> h(joints<S>(Joints{0.5, 0, 0, 0, 0, 0, 0}), joints<S>(st));
  std::array<S, kN> q = joints<S>(Joints{0.125, 0.375, -0.1875, 0, 0, 0, 0});
  // joint 1 paces (0.375 = 3 steps of 0.125): 0.125 -> 0.5 for joint 0 by 0.125 per tick
  EXPECT_FALSE(h.step(q));
  EXPECT_EQ(d(q[0]), 0.25);
  EXPECT_EQ(d(q[1]), 0.25);
  EXPECT_EQ(d(q[2]), -0.125);
  EXPECT_FALSE(h.step(q));
  EXPECT_EQ(d(q[0]), 0.375);
  EXPECT_TRUE(h.step(q));
  EXPECT_EQ(q, h.home());
}

TYPED_TEST(ArmHomingTyped, TiagoHomingKeepsItsStepsAndArrivesExactly_InEveryScalar) {
  using S = TypeParam;
  const TiagoHoming t;
  const ArmHoming<S, kN> h(joints<S>(t.home), joints<S>(t.step));
  // home 0.36, -0.84, 1.18, 2.03, 0, -1, -1.05: joints 0, 2 and 5 away from it
  std::array<S, kN> q = joints<S>(Joints{-0.14, -0.84, 2.5, 2.03, 0.0, -0.2, -1.05});
  const std::array<S, kN> steps = joints<S>(t.step);
  int ticks = 0;
  bool arrived = false;
  while (!arrived && ticks < 10000) {
    const std::array<S, kN> prev = q;
    arrived = h.step(q);
    ++ticks;
    for (std::size_t j = 0; j < kN; ++j) {
      // rounding of the division: a few units in the last place, none in double's case
      ASSERT_LE(d(math::abs(q[j] - prev[j])), d(steps[j]) * (1.0 + 1e-5) + 4.0 * 1.5e-5);
    }
  }
  EXPECT_TRUE(arrived);
  EXPECT_EQ(q, h.home());
  // joint 2 paces: 1.32 / (0.5 * 2.35 rad/s * 2 ms) = 561.7 steps -> 562 ticks (joint 0:
  // 0.5 / 0.00195 = 256.4, joint 5: 0.8 / 0.00176 = 454.5); S's rounding of the steps may
  // shift the count by one
  EXPECT_NEAR(ticks, 562, 1);
}

}  // namespace
}  // namespace teleop::control
