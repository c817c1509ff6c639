// The measures instantiated with the Q16.16 fixed-point scalar: the same answers as double.

#include "firmware/math/fixed_point.hpp"

#include <gtest/gtest.h>

#include "firmware/control/activity.hpp"
#include "firmware/math/fixed_math.hpp"
#include "firmware/measures/measures.hpp"

namespace teleop::measures {
namespace {

using Q = math::Q16_16;

TEST(MeasuresFixedPoint, ActivityFlags_MatchDoubleDefinitions) {
  const auto t = control::make_activity_thresholds(control::ActivityParams<Q>{}, Q(0.002));
  io::Command<Q> prev;
  io::Command<Q> cur;
  cur.head_pan_tilt_rad[1] = Q(0.001);  // 0.5 rad/s at 500 Hz
  cur.arm_q_rad[0][4] = Q(0.01);
  cur.base.vx_mps = Q(0.1);
  EXPECT_EQ(control::active_flags(prev, cur, {true, false}, Q(0), t),
            io::kActiveHead | io::kActiveLeftArm | io::kActiveBase);
  EXPECT_EQ(control::active_flags(cur, cur, {true, false}, Q(0), t), io::kActiveBase);
}

TEST(MeasuresFixedPoint, Accumulator_CountsLikeDouble) {
  MeasuresAccumulator<Q> acc(Q(0.01));
  io::TickRecord<Q> r;
  r.min_obstacle_m = Q(0.05);
  r.hand_speed_mps = {Q(0.25), Q(0.75)};
  r.active = io::kActiveHead | io::kActiveRightArm;
  for (int i = 0; i < 100; ++i) {
    acc.add(r);
  }
  const Measures m = acc.result();
  const double period = math::to_double(Q(0.01));  // 655/65536 s, not 0.01 exactly
  EXPECT_DOUBLE_EQ(m.head_arm_s, 100 * period);
  EXPECT_EQ(m.near_obstacle_ticks, 100U);
  EXPECT_EQ(m.near_obstacle_episodes, 1U);
  EXPECT_DOUBLE_EQ(m.input_speed_mean_mps, 0.5);
  EXPECT_DOUBLE_EQ(m.input_speed_max_mps, 0.75);
}

}  // namespace
}  // namespace teleop::measures
