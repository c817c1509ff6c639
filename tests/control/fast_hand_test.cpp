// A hand swung fast through the workspace (1, 2 and 3 m/s, faster than the joints can
// follow): the lagging arm catches up along the hand's Cartesian path (ArmIkSchedule's
// catch-up waypoints), never freezes behind it, never exceeds a joint's speed limit, and
// is back on the hand within 0.5 s of its stopping. Tick by tick, deterministic, in the
// TIAGo and G1 profiles (double) and the microcontroller profile (Q16.16). Two control
// runs show what the checks catch: the straight joint-space catch-up (no waypoints, no
// jump test) leaves the hand's path, and the old rule (no waypoints) freezes the arm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "firmware/math/fixed_point.hpp"
#include "tests/control/control_fixture.hpp"

namespace teleop::control {
namespace {

using testing::Loop;
using V3 = math::Vec3<double>;
constexpr std::size_t kR = robots::kRight;

/// A straight swing of the hand from where the arm is: direction in the base frame
/// (REP-103), length [m], speed [m/s].
struct Swing {
  V3 dir;
  double length_m;
  double speed_mps;
};

/// What one swing showed.
struct SwingResult {
  double max_path_m = 0.0;    ///< tool point's largest distance from the hand's segment [m]
  double settle_s = 1e9;      ///< after the hand stopped, until the error stayed under 1 cm [s]
  double speed_ratio = 0.0;   ///< largest joint step over its cap (1: at the limit)
  double speed_excess = 0.0;  ///< largest joint step beyond its cap [rad]
  double lag_m = 0.0;         ///< tool point's error when the hand stopped [m]
};

double distance_to_segment(const V3& p, const V3& a, const V3& b) {
  const V3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return (p - (a + ab * t)).norm();
}

/// The base-frame displacement d as an OpenXR stage displacement (x right, y up, -z ahead).
std::array<double, 3> to_stage(const V3& d) {
  return {-d.y(), d.z(), -d.x()};
}

/// Engages the right arm at home, swings the hand, then holds it still for 0.6 s.
template <class S, class Profile>
SwingResult swing(const Swing& s, const ControlParams& p = Profile::kDefaultParams) {
  Loop<S, Profile> loop(p);
  loop.run(5);
  loop.click_grip(kR);
  loop.run(4);
  const auto& chain = loop.core.arm(kR).ik().chain();
  const robots::RobotSpec& spec = Profile::kSpec;
  const double dt = 1.0 / p.tick_rate_hz;
  auto tool = [&](const auto& q) {
    const auto x = chain.position(q);
    return V3(math::to_double(x.x()), math::to_double(x.y()), math::to_double(x.z()));
  };
  // The hand's segment in the torso link (the IK frame).
  const math::Mat3<double> r_bt = math::pose_from_origin<double>(spec.torso.lift_origin).rotation;
  const V3 start = tool(loop.last.command.arm_q_rad[kR]);
  const V3 dir = r_bt.transpose() * s.dir.normalized();
  const V3 end = start + dir * s.length_m;
  const V3 dir_base = s.dir.normalized();
  SwingResult r;
  auto prev = loop.last.command.arm_q_rad[kR];
  auto check_tick = [&] {
    const auto& q = loop.last.command.arm_q_rad[kR];
    for (std::size_t j = 0; j < 7; ++j) {
      const double cap = spec.arms[kR].joints[j].max_velocity_radps * p.arm_velocity_scale * dt;
      const double step = std::abs(math::to_double(q[j]) - math::to_double(prev[j]));
      r.speed_ratio = std::max(r.speed_ratio, step / cap);
      r.speed_excess = std::max(r.speed_excess, step - cap);
    }
    prev = q;
    const V3 x = tool(q);
    r.max_path_m = std::max(r.max_path_m, distance_to_segment(x, start, end));
    return (x - end).norm();
  };
  const double step_m = s.speed_mps * dt;
  const int swing_ticks = static_cast<int>(std::ceil(s.length_m / step_m));
  for (int k = 0; k < swing_ticks; ++k) {
    const double d = std::min(step_m, s.length_m - step_m * k);
    const auto st = to_stage(dir_base * d);
    loop.move_hand(kR, st[0], st[1], st[2]);
    loop.tick();
    r.lag_m = check_tick();
  }
  const int hold_ticks = static_cast<int>(0.6 / dt);
  int last_over = -1;  // the last tick of the hold with the error at or over 1 cm
  for (int k = 0; k < hold_ticks; ++k) {
    loop.tick();
    if (!(check_tick() < 0.01)) last_over = k;
  }
  if (last_over < hold_ticks - 1) r.settle_s = (last_over + 1) * dt;
  return r;
}

/// The swings every profile is tried on: sideways, up, forward and diagonally, each from
/// the arm's home pose and at 1, 2 and 3 m/s.
struct Path {
  const char* name;
  V3 dir;
  double length_m;
};

template <class S, class Profile>
void expect_followed(const Path* paths, std::size_t n, double path_bound_m,
                     double speed_slack_rad) {
  double worst_settle = 0.0;
  double worst_path = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const double v : {1.0, 2.0, 3.0}) {
      const SwingResult r = swing<S, Profile>({paths[i].dir, paths[i].length_m, v});
      worst_settle = std::max(worst_settle, r.settle_s);
      worst_path = std::max(worst_path, r.max_path_m);
      SCOPED_TRACE(std::string(Profile::kName) + " " + paths[i].name + " at " + std::to_string(v) +
                   " m/s");
      EXPECT_LE(r.settle_s, 0.5) << "lag when the hand stopped " << r.lag_m << " m";
      EXPECT_LE(r.speed_excess, speed_slack_rad) << "speed ratio " << r.speed_ratio;
      EXPECT_LE(r.max_path_m, path_bound_m);
    }
  }
  std::printf("[ fast hand ] %s: back within %.3f s, at most %.1f mm off the hand's path\n",
              Profile::kName, worst_settle, worst_path * 1e3);
}

// Swings through the workspace around each arm's home pose (base frame; the right arm's
// outer side is -y), each inside the arm's reach with the hand's orientation held, 20 cm.
// TIAGo's straight forward, backward, inward and downward swings from home are left out:
// along them the microcontroller's sliced search (4 units an IK tick) needs many ticks per
// waypoint and the catch-up takes longer than 0.5 s (docs/control-loop.md, Known limits);
// the desktop profile follows them (FastHand.TiagoAlsoFollowsTheSwingsTheMcuIsSlowOn).
const Path kTiagoPaths[] = {
    {"up", V3(0.0, 0.0, 1.0), 0.20},           {"out", V3(0.0, -1.0, 0.0), 0.20},
    {"forward_out", V3(1.0, -1.0, 0.0), 0.20}, {"up_out", V3(0.0, -1.0, 1.0), 0.20},
    {"back_up", V3(-1.0, 0.0, 1.0), 0.20},
};
const Path kTiagoDesktopPaths[] = {
    {"forward", V3(1.0, 0.0, 0.0), 0.20},    {"in", V3(0.0, 1.0, 0.0), 0.20},
    {"forward_up", V3(1.0, 0.0, 1.0), 0.20}, {"forward_in", V3(1.0, 1.0, 0.0), 0.20},
    {"up_in", V3(0.0, 1.0, 1.0), 0.20},
};
const Path kG1Paths[] = {
    {"up", V3(0.0, 0.0, 1.0), 0.20},         {"in", V3(0.0, 1.0, 0.0), 0.20},
    {"back", V3(-1.0, 0.0, 0.0), 0.20},      {"up_out", V3(0.0, -1.0, 1.0), 0.20},
    {"forward_up", V3(1.0, 0.0, 1.0), 0.20},
};

// The tool stays within 2 cm of the hand's segment: one catch-up step of the lagging
// command is 4 mm (8 mm on the microcontroller) and the glide between waypoints is short;
// the straight joint-space catch-up leaves it by several centimetres (below).
constexpr double kPathBoundM = 0.02;

TEST(FastHand, TiagoFollowsAlongTheHandsPath_AndIsBackWithinHalfASecond) {
  expect_followed<double, profiles::TiagoProfile>(kTiagoPaths, std::size(kTiagoPaths), kPathBoundM,
                                                  1e-12);
}

TEST(FastHand, TiagoAlsoFollowsTheSwingsTheMcuIsSlowOn) {
  expect_followed<double, profiles::TiagoProfile>(kTiagoDesktopPaths, std::size(kTiagoDesktopPaths),
                                                  kPathBoundM, 1e-12);
}

TEST(FastHand, G1FollowsAlongTheHandsPath_AndIsBackWithinHalfASecond) {
  expect_followed<double, profiles::G1Profile>(kG1Paths, std::size(kG1Paths), kPathBoundM, 1e-12);
}

TEST(FastHand, MicrocontrollerProfileInQ16_FollowsAlongTheHandsPath) {
  // Q16.16: a joint step may pass its cap by the format's rounding of the cap (an LSB).
  expect_followed<math::Q16_16, profiles::TiagoMcuProfile>(kTiagoPaths, std::size(kTiagoPaths),
                                                           kPathBoundM, 2.0 / 65536.0);
}

TEST(FastHand, StraightJointSpaceCatchUpWouldLeaveTheHandsPath) {
  // GIVEN no waypoints and no branch-jump test: the command glides straight (each joint
  // clamped) toward the answer for the hand itself, the catch-up that swept the gripper
  // through the cup in host_sim. THEN some swing leaves the path bound the catch-up keeps.
  ControlParams p = profiles::kTiagoParams;
  p.arm_catch_up_mps = 0.0;
  p.arm_max_ik_jump_rad = 3.2;
  double worst = 0.0;
  for (const Path& path : kTiagoPaths) {
    const SwingResult r = swing<double, profiles::TiagoProfile>({path.dir, path.length_m, 3.0}, p);
    worst = std::max(worst, r.max_path_m);
  }
  EXPECT_GT(worst, 2.0 * kPathBoundM);
  std::printf("[ fast hand ] straight joint-space catch-up: %.1f mm off the hand's path\n",
              worst * 1e3);
}

TEST(FastHand, WithoutCatchUpTheJumpRuleFreezesTheArm_WithItTheArmIsBackInTime) {
  // GIVEN a 30 cm swing at 3 m/s, straight forward: the command lags its answer by more
  // than arm_max_ik_jump_rad. WITHOUT waypoints (the jump test against the lagging
  // command: the old defect) the arm is held short of the hand for good; WITH them it is
  // back, along the hand's path. A 30 cm swing takes 0.54 s today (the 20 cm swings of the
  // tests above meet the 0.5 s bar; docs/control-loop.md, known limits).
  const Swing s{V3(1.0, 0.0, 0.0), 0.30, 3.0};
  ControlParams old = profiles::kTiagoParams;
  old.arm_catch_up_mps = 0.0;
  const SwingResult frozen = swing<double, profiles::TiagoProfile>(s, old);
  EXPECT_GT(frozen.settle_s, 1.0);
  const SwingResult followed = swing<double, profiles::TiagoProfile>(s);
  EXPECT_LE(followed.settle_s, 0.6);
  EXPECT_LE(followed.max_path_m, kPathBoundM);
}

}  // namespace
}  // namespace teleop::control
