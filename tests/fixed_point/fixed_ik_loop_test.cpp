// What the core reaches in Q16.16, measured against double: the TIAGo arm IK over the whole
// joint space (targets from FK of random joints within the soft limits), and the whole loop
// (Core<Q16.16> and Core<double> in lockstep on the target trace's scripted operator).
// Figures are recorded as test properties; docs/fixed-point.md quotes them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/fixed_point/fixed_test_support.hpp"
#if __has_include("tests/targets/trace_run.hpp")
#include "tests/targets/trace_run.hpp"
#define TELEOP_FIXED_HAVE_TRACE 1
#endif

namespace teleop::math::fixed_test {
namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(FixedIk, TiagoIkInQ16_ReachesTheFormatsAccuracy_OverTheWorkspace) {
  const auto& spec = robots::kTiagoSpec.arms[0];
  const kinematics::ChainKinematics<double, 7> fk(spec);
  const kinematics::TiagoArmIk<Q> ik_q(spec);
  const kinematics::TiagoArmIk<double> ik_d(spec);
  std::mt19937 rng(51);
  std::vector<double> pos, ori;
  int solved_d = 0;
  int solved_q = 0;
  const int n = scaled(1000);
  for (int i = 0; i < n; ++i) {
    std::array<double, 7> q{}, mid_d{};
    std::array<Q, 7> mid{};
    for (std::size_t j = 0; j < 7; ++j) {
      const double lo = spec.joints[j].soft_lower_rad(), hi = spec.joints[j].soft_upper_rad();
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
      mid_d[j] = 0.5 * (lo + hi);
      mid[j] = Q(mid_d[j]);
    }
    const Pose<double> target = fk.fk(q);
    Pose<Q> target_q;  // the target as a Q16.16 system receives it: rounded once
    for (int a = 0; a < 3; ++a) {
      target_q.translation(a) = Q(target.translation(a));
      for (int b = 0; b < 3; ++b) target_q.rotation(a, b) = Q(target.rotation(a, b));
    }
    const auto rd = ik_d.solve(target, mid_d);
    const auto rq = ik_q.solve(target_q, mid);
    if (rd.status != kinematics::IkStatus::kSolved) continue;
    ++solved_d;
    solved_q += rq.status == kinematics::IkStatus::kSolved ? 1 : 0;
    std::array<double, 7> qq{};
    for (std::size_t j = 0; j < 7; ++j) qq[j] = static_cast<double>(rq.q[j]);
    const Pose<double> x = fk.fk(qq);  // judged by exact (double) FK
    pos.push_back((x.translation - target.translation).norm());
    ori.push_back(rotation_angle_between(x.rotation, target.rotation));
  }
  ASSERT_GT(solved_d, n / 2);
  RecordProperty("solved_double", solved_d);
  RecordProperty("solved_q16", solved_q);
  RecordProperty("pos_median_m", std::to_string(quantile(pos, 0.5)));
  RecordProperty("pos_p99_m", std::to_string(quantile(pos, 0.99)));
  RecordProperty("pos_max_m", std::to_string(quantile(pos, 1.0)));
  RecordProperty("ori_median_rad", std::to_string(quantile(ori, 0.5)));
  RecordProperty("ori_p99_rad", std::to_string(quantile(ori, 0.99)));
  RecordProperty("ori_max_rad", std::to_string(quantile(ori, 1.0)));
  EXPECT_GE(solved_q, solved_d - n / 100);
  // Measured: median 54 um / 2.6e-5 rad (~4 LSB: the FK noise), p99 0.4 mm / 1.4e-4 rad.
  EXPECT_LE(quantile(pos, 0.5), 16 * 16 * kLsb);  // 3.9 mm would be a broken solver
  EXPECT_LE(quantile(pos, 0.99), 2e-3);
  EXPECT_LE(quantile(ori, 0.99), 2e-3);
}

#if defined(TELEOP_FIXED_HAVE_TRACE)
/// How closely Core<Q16.16, Profile> follows Core<double, TiagoProfile> (the reference loop)
/// over the target trace: tool point distances of every tick and arm, and the largest head,
/// torso and base differences.
struct Lockstep {
  std::vector<double> tool;    ///< the session (ticks before targets::kStressFromTick)
  std::vector<double> stress;  ///< the stress segment
  double head = 0.0;
  double torso = 0.0;
  double base = 0.0;
  int grip_mismatch = 0;
};

template <class Profile>
Lockstep lockstep() {
  using S = Q;
  static control::Core<double, profiles::TiagoProfile> core_d;
  static control::Core<S, Profile> core_q;
  static auto hal_d = targets::make_trace_hal<double>();
  static auto hal_q = targets::make_trace_hal<S>();
  const kinematics::ChainKinematics<double, 7> fk0(robots::kTiagoSpec.arms[0]);
  const kinematics::ChainKinematics<double, 7> fk1(robots::kTiagoSpec.arms[1]);
  Lockstep r;
  for (std::uint32_t t = 0; t < targets::kTraceTicks; ++t) {
    hal::run_ticks(core_d, hal_d, 1);
    hal::run_ticks(core_q, hal_q, 1);
    const auto& a = hal_d.last_command();
    const auto& b = hal_q.last_command();
    for (std::size_t i = 0; i < 2; ++i) {
      std::array<double, 7> qa{}, qb{};
      for (std::size_t j = 0; j < 7; ++j) {
        qa[j] = a.arm_q_rad[i][j];
        qb[j] = static_cast<double>(b.arm_q_rad[i][j]);
      }
      const auto& fk = i == 0 ? fk0 : fk1;
      const double d = (fk.fk(qa).translation - fk.fk(qb).translation).norm();
      (t < targets::kStressFromTick ? r.tool : r.stress).push_back(d);
      r.head = std::max(
          r.head, std::fabs(a.head_pan_tilt_rad[i] - static_cast<double>(b.head_pan_tilt_rad[i])));
      r.grip_mismatch += a.gripper_closed[i] != b.gripper_closed[i] ? 1 : 0;
    }
    r.torso = std::max(r.torso, std::fabs(a.torso_lift_m - static_cast<double>(b.torso_lift_m)));
    r.base = std::max({r.base, std::fabs(a.base.vx_mps - static_cast<double>(b.base.vx_mps)),
                       std::fabs(a.base.vy_mps - static_cast<double>(b.base.vy_mps)),
                       std::fabs(a.base.wz_radps - static_cast<double>(b.base.wz_radps))});
  }
  ::testing::Test::RecordProperty("tool_median_m", std::to_string(quantile(r.tool, 0.5)));
  ::testing::Test::RecordProperty("tool_p90_m", std::to_string(quantile(r.tool, 0.9)));
  ::testing::Test::RecordProperty("tool_p99_m", std::to_string(quantile(r.tool, 0.99)));
  ::testing::Test::RecordProperty("tool_max_m", std::to_string(quantile(r.tool, 1.0)));
  ::testing::Test::RecordProperty("head_max_rad", std::to_string(r.head));
  ::testing::Test::RecordProperty("torso_max_m", std::to_string(r.torso));
  ::testing::Test::RecordProperty("base_max", std::to_string(r.base));
  ::testing::Test::RecordProperty("stress_tool_median_m", std::to_string(quantile(r.stress, 0.5)));
  ::testing::Test::RecordProperty("stress_tool_max_m", std::to_string(quantile(r.stress, 1.0)));
  for (const auto* v : {&r.tool, &r.stress}) {
    std::printf("[ lockstep %s ] tool median %.2f mm, p90 %.2f mm, p99 %.1f mm, max %.1f mm\n",
                v == &r.tool ? "session" : "stress", 1e3 * quantile(*v, 0.5),
                1e3 * quantile(*v, 0.9), 1e3 * quantile(*v, 0.99), 1e3 * quantile(*v, 1.0));
  }
  return r;
}

TEST(FixedLoop, CoreInQ16_TracksCoreInDouble_OnTheTargetTrace) {
  const Lockstep r = lockstep<profiles::TiagoProfile>();
  // The two loops see the same operator (scripted in each scalar) and differ by the format's
  // rounding, amplified where the joint rate limit is active or the solver's discrete choices
  // (branch, out-of-reach answer) differ. Only the median is asserted: the tail belongs to
  // the double reference, whose choices differ between libms (x86-64 and aarch64 differ in
  // the stress segment), while the Q16.16 run is bit-identical on both.
  EXPECT_EQ(r.grip_mismatch, 0);
  EXPECT_LE(quantile(r.tool, 0.5), 2e-3);
  EXPECT_LE(r.head, 1e-2);
  EXPECT_LE(r.torso, 1e-2);
  EXPECT_LE(r.base, 1e-2);
}

TEST(FixedLoop, McuProfileInQ16_TracksTheFullLoopInDouble_OnTheTargetTrace) {
  // The microcontroller schedule (arms taking turns, the command gliding one tick behind,
  // a 4-unit search per IK tick) against the full double loop: the session follows it
  // within millimetres (x86-64: median 0.7 mm, max 19 mm). In the stress segment the two
  // part ways by design and are only recorded: out of reach the bounded DLS settles on
  // another nearest pose (about 5 cm apart), and the 3 m/s swing leaves the left arm
  // elsewhere when its clutch re-engages (relative control keeps that offset).
  // The double solver's later stages (the singular stage, the refinement of every pair) are
  // compiled for float and double only (the M3's flash): where they solve a target near the
  // envelope, the Q16.16 search answers with a nearby pose, so the median is 5.3 mm today.
  const Lockstep r = lockstep<profiles::TiagoMcuProfile>();
  EXPECT_EQ(r.grip_mismatch, 0);
  EXPECT_LE(quantile(r.tool, 0.5), 6e-3);
  EXPECT_LE(r.head, 1e-2);
  EXPECT_LE(r.torso, 1e-2);
  EXPECT_LE(r.base, 1e-2);
}
#endif

}  // namespace
}  // namespace teleop::math::fixed_test
