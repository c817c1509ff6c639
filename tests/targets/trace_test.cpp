// The target trace on a hosted build (x86, and aarch64 under qemu-aarch64): deterministic,
// sensitive to every command bit, and exercising the whole tick (so equal hashes across
// targets mean equal arms, head, torso and base, not an idle loop).

#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/math/fixed_point.hpp"
#include "hal/trace_hash.hpp"
#include "tests/targets/trace_run.hpp"

namespace {

using S = teleop::math::Q16_16;
using teleop::targets::kTraceTicks;
using teleop::targets::TraceCore;
using teleop::targets::TraceHal;

std::uint32_t run_once() {
  TraceCore<S> core;
  TraceHal<S> hal = teleop::targets::make_trace_hal<S>();
  return teleop::targets::run_trace<S>(core, hal, kTraceTicks);
}

TEST(TargetTrace, HashIsIdentical_WhenRunTwice) {
  EXPECT_EQ(run_once(), run_once());
}

TEST(TargetTrace, HashChanges_WhenOneCommandBitChanges) {
  teleop::io::Command<S> c{};
  teleop::hal::TraceHash a;
  a.add(c);
  c.arm_q_rad[1][6] = S::from_raw(1);
  teleop::hal::TraceHash b;
  b.add(c);
  EXPECT_NE(a.value(), b.value());
}

TEST(TargetTrace, ScriptMovesArmsHeadTorsoAndBase_WhenRun) {
  TraceCore<S> core;
  TraceHal<S> hal = teleop::targets::make_trace_hal<S>();
  const teleop::io::RobotState<S> start = hal.state();
  bool engaged = false;
  bool gripper_closed = false;
  for (std::uint32_t t = 0; t < kTraceTicks; ++t) {
    teleop::hal::run_ticks(core, hal, 1);
    engaged = engaged || (hal.last_record().engaged[0] && hal.last_record().engaged[1]);
    gripper_closed = gripper_closed || hal.last_command().gripper_closed[1];
  }
  const teleop::io::RobotState<S>& end = hal.state();
  EXPECT_TRUE(engaged);
  EXPECT_TRUE(gripper_closed);
  EXPECT_NE(end.arm_q_rad[0], start.arm_q_rad[0]);
  EXPECT_NE(end.arm_q_rad[1], start.arm_q_rad[1]);
  EXPECT_NE(end.head_pan_tilt_rad[0].raw(), start.head_pan_tilt_rad[0].raw());
  EXPECT_LT(start.torso_lift_m.raw(), end.torso_lift_m.raw());
  EXPECT_LT(start.base.x_m.raw(), end.base.x_m.raw());
}

}  // namespace
