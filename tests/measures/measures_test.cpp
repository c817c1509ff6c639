// MeasuresAccumulator on hand-built tick-record sequences with known answers.

#include "firmware/measures/measures.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <limits>
#include <set>
#include <string_view>

#include "firmware/control/activity.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::measures {
namespace {

using Rec = io::TickRecord<double>;
constexpr double kPeriodS = 0.01;  // 100 Hz: round numbers of seconds
// Tick by tick (no minimum pause): the hand-worked sequences below count single ticks.
constexpr MeasuresParams kTickLevel{0.1, 0.0};

/// A record with the given active bits, far from obstacles, nothing else raised.
Rec rec(std::uint32_t active) {
  Rec r;
  r.active = active;
  r.min_obstacle_m = 5.0;
  return r;
}

Measures run(std::initializer_list<Rec> records) {
  MeasuresAccumulator<double> acc(kPeriodS, kTickLevel);
  for (const Rec& r : records) {
    acc.add(r);
  }
  return acc.result();
}

constexpr std::uint32_t kHead = io::kActiveHead;
constexpr std::uint32_t kTorso = io::kActiveTorso;
constexpr std::uint32_t kLeft = io::kActiveLeftArm;
constexpr std::uint32_t kRight = io::kActiveRightArm;
constexpr std::uint32_t kBase = io::kActiveBase;
constexpr std::uint32_t kAll = kHead | kTorso | kLeft | kRight | kBase;

TEST(Measures, AllZero_WhenEmpty) {
  const Measures m = MeasuresAccumulator<double>(kPeriodS).result();
  for (const MeasureField& f : kMeasureFields) {
    EXPECT_EQ(measure_value(m, f), 0.0) << f.name;
  }
}

TEST(Measures, OneIdleTick_IsOneDiscontinuationEpisode) {
  const Measures m = run({rec(0)});
  EXPECT_EQ(m.ticks, 1U);
  EXPECT_DOUBLE_EQ(m.run_s, 0.01);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.01);
  EXPECT_EQ(m.discontinuation_episodes, 1U);
  EXPECT_DOUBLE_EQ(m.discontinuation_longest_s, 0.01);
  EXPECT_EQ(m.any_active_s, 0.0);
}

TEST(Measures, AllActive_EveryActivationAndPairEqualsRunTime) {
  MeasuresAccumulator<double> acc(kPeriodS, kTickLevel);
  for (int i = 0; i < 250; ++i) {
    acc.add(rec(kAll));
  }
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.run_s, 2.5);
  for (double v :
       {m.head_active_s, m.torso_active_s, m.left_arm_active_s, m.right_arm_active_s,
        m.any_arm_active_s, m.base_active_s, m.any_active_s, m.head_arm_s, m.head_base_s,
        m.torso_arm_s, m.base_arm_s, m.bimanual_s, m.coordinated_s, m.coordinated_any_pair_s}) {
    EXPECT_DOUBLE_EQ(v, 2.5);
  }
  EXPECT_EQ(m.discontinuation_s, 0.0);
  EXPECT_EQ(m.discontinuation_episodes, 0U);
}

TEST(Measures, Alternating_HalfActiveAndOneEpisodePerIdleTick) {
  MeasuresAccumulator<double> acc(kPeriodS, kTickLevel);
  for (int i = 0; i < 10; ++i) {
    acc.add(rec(i % 2 == 0 ? kHead : 0U));  // head, idle, head, idle, ...
  }
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.head_active_s, 0.05);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.05);
  EXPECT_EQ(m.discontinuation_episodes, 5U);
  EXPECT_DOUBLE_EQ(m.discontinuation_longest_s, 0.01);
  EXPECT_EQ(m.coordinated_s, 0.0);
}

TEST(Measures, CoordinatedPairs_CountOnlyTicksWithBothActive) {
  // tick: 0 head+left, 1 head+base, 2 torso+right, 3 base+left+right, 4 head+torso,
  //       5 torso+base, 6 head, 7 idle
  const Measures m = run({rec(kHead | kLeft), rec(kHead | kBase), rec(kTorso | kRight),
                          rec(kBase | kLeft | kRight), rec(kHead | kTorso), rec(kTorso | kBase),
                          rec(kHead), rec(0)});
  EXPECT_DOUBLE_EQ(m.head_active_s, 0.04);   // 0 1 4 6
  EXPECT_DOUBLE_EQ(m.torso_active_s, 0.03);  // 2 4 5
  EXPECT_DOUBLE_EQ(m.left_arm_active_s, 0.02);
  EXPECT_DOUBLE_EQ(m.right_arm_active_s, 0.02);
  EXPECT_DOUBLE_EQ(m.any_arm_active_s, 0.03);  // 0 2 3
  EXPECT_DOUBLE_EQ(m.base_active_s, 0.03);     // 1 3 5
  EXPECT_DOUBLE_EQ(m.any_active_s, 0.07);
  EXPECT_DOUBLE_EQ(m.head_arm_s, 0.01);   // 0
  EXPECT_DOUBLE_EQ(m.head_base_s, 0.01);  // 1
  EXPECT_DOUBLE_EQ(m.torso_arm_s, 0.01);  // 2
  EXPECT_DOUBLE_EQ(m.base_arm_s, 0.01);   // 3
  EXPECT_DOUBLE_EQ(m.bimanual_s, 0.01);   // 3
  // The paper's figure averages head-arm, torso-arm and base-arm; any of the four pairs
  // (head-base too) is 4 ticks; head-torso (4) and torso-base (5) are in none.
  EXPECT_DOUBLE_EQ(m.coordinated_s, 0.01);
  EXPECT_DOUBLE_EQ(m.coordinated_any_pair_s, 0.04);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.01);
}

TEST(Measures, Discontinuation_EpisodesAndLongest) {
  // idle x2, base, idle x3, base, idle x1
  const Measures m = run({rec(0), rec(0), rec(kBase), rec(0), rec(0), rec(0), rec(kBase), rec(0)});
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.06);
  EXPECT_EQ(m.discontinuation_episodes, 3U);
  EXPECT_DOUBLE_EQ(m.discontinuation_longest_s, 0.03);
}

TEST(Measures, InputSpeed_MeanMaxAndEngagedMean) {
  Rec a = rec(0);
  a.hand_speed_mps = {0.2, 0.4};
  a.engaged = {true, false};
  Rec b = rec(0);
  b.hand_speed_mps = {0.6, 0.0};
  b.engaged = {true, true};
  Rec lost = rec(0);
  lost.hand_speed_mps = {9.0, 9.0};  // stale values from a dead link: left out
  lost.input_flags = io::kInputLost;
  const Measures m = run({a, b, lost});
  EXPECT_DOUBLE_EQ(m.input_speed_mean_mps, (0.2 + 0.4 + 0.6 + 0.0) / 4.0);
  EXPECT_DOUBLE_EQ(m.input_speed_max_mps, 0.6);
  EXPECT_DOUBLE_EQ(m.input_speed_engaged_mean_mps, (0.2 + 0.6 + 0.0) / 3.0);
  EXPECT_DOUBLE_EQ(m.input_lost_s, 0.01);
}

TEST(Measures, InputSpeed_IgnoresNonFiniteAndNegativeSamples) {
  Rec r = rec(0);
  r.hand_speed_mps = {std::numeric_limits<double>::quiet_NaN(), -1.0};
  Rec ok = rec(0);
  ok.hand_speed_mps = {0.3, 0.1};
  const Measures m = run({r, ok});
  EXPECT_DOUBLE_EQ(m.input_speed_mean_mps, 0.2);
  EXPECT_DOUBLE_EQ(m.input_speed_max_mps, 0.3);
  EXPECT_EQ(m.input_speed_engaged_mean_mps, 0.0);
}

TEST(Measures, NearObstacle_StrictlyBelowTenCentimetres_WithEpisodes) {
  auto at = [](double d) {
    Rec r = rec(0);
    r.min_obstacle_m = d;
    return r;
  };
  // near: 0.05, 0.0999 | 0.1 is not near | 0.0 (contact) near | NaN and -1 (no data) not
  const Measures m = run({at(0.5), at(0.05), at(0.0999), at(0.1), at(0.0), at(0.5),
                          at(std::numeric_limits<double>::quiet_NaN()), at(-1.0), at(0.02)});
  EXPECT_EQ(m.near_obstacle_ticks, 4U);
  EXPECT_DOUBLE_EQ(m.near_obstacle_s, 0.04);
  EXPECT_EQ(m.near_obstacle_episodes, 3U);
}

TEST(Measures, NearObstacle_DistanceIsAParameter) {
  MeasuresAccumulator<double> acc(kPeriodS, MeasuresParams{0.5, 0.0});
  Rec r = rec(0);
  r.min_obstacle_m = 0.3;
  acc.add(r);
  EXPECT_EQ(acc.result().near_obstacle_ticks, 1U);
}

TEST(Measures, Limits_ArmLengthHeadPanTilt) {
  auto lim = [](std::uint32_t bits) {
    Rec r = rec(0);
    r.limits_hit = bits;
    return r;
  };
  const Measures m =
      run({lim(io::kLimitLeftArmExtension),
           lim(io::kLimitLeftArmExtension | io::kLimitRightArmExtension),
           lim(io::kLimitRightArmExtension | io::kLimitHeadPan), lim(io::kLimitHeadPan),
           lim(io::kLimitHeadTilt), lim(io::kLimitLeftArmReach | io::kLimitTorso)});
  EXPECT_DOUBLE_EQ(m.left_arm_length_limit_s, 0.02);
  EXPECT_DOUBLE_EQ(m.right_arm_length_limit_s, 0.02);
  EXPECT_DOUBLE_EQ(m.arm_length_limit_s, 0.03);
  EXPECT_DOUBLE_EQ(m.head_pan_limit_s, 0.02);
  EXPECT_DOUBLE_EQ(m.head_tilt_limit_s, 0.01);
  EXPECT_EQ(m.left_arm_length_limit_episodes, 1U);
  EXPECT_EQ(m.right_arm_length_limit_episodes, 1U);
  EXPECT_EQ(m.arm_length_limit_episodes, 1U);
  EXPECT_EQ(m.head_pan_limit_episodes, 1U);
  EXPECT_DOUBLE_EQ(m.arm_length_limit_per_min, 60.0 / 0.06);
}

TEST(Measures, DampingAndInputLost) {
  Rec d = rec(kBase);
  d.damping_active = true;
  Rec l = rec(0);
  l.input_flags = io::kInputLost | io::kInputInvalidHead;
  Rec other = rec(0);
  other.input_flags = io::kInputInvalidPads;
  const Measures m = run({d, d, l, other});
  EXPECT_DOUBLE_EQ(m.damping_s, 0.02);
  EXPECT_DOUBLE_EQ(m.input_lost_s, 0.01);
}

TEST(Measures, Reset_ForgetsRecordsKeepsPeriodAndParams) {
  MeasuresAccumulator<double> acc(kPeriodS, MeasuresParams{0.5, 0.0});
  acc.add(rec(kAll));
  acc.reset();
  EXPECT_EQ(acc.result().ticks, 0U);
  Rec r = rec(0);
  r.min_obstacle_m = 0.3;
  acc.add(r);
  EXPECT_DOUBLE_EQ(acc.result().run_s, kPeriodS);
  EXPECT_EQ(acc.result().near_obstacle_ticks, 1U);
}

TEST(Measures, LongRun_FloatScalar_ExactTimes) {
  // A long float run: times come from integer tick counts, so they stay exact.
  const std::uint32_t n = test_support::scaled(std::uint32_t{150000});
  MeasuresAccumulator<float> acc(0.002F, kTickLevel);
  io::TickRecord<float> r;
  r.min_obstacle_m = 1.0F;
  r.hand_speed_mps = {0.1F, 0.3F};
  for (std::uint32_t i = 0; i < n; ++i) {
    r.active = (i % 3 == 0) ? kBase | kLeft : 0U;
    acc.add(r);
  }
  const Measures m = acc.result();
  const double period = static_cast<double>(0.002F);
  EXPECT_EQ(m.ticks, n);
  // NOLINTNEXTLINE(bugprone-integer-division): a tick count, rounded up on purpose
  EXPECT_DOUBLE_EQ(m.base_arm_s, static_cast<double>((n + 2) / 3) * period);
  EXPECT_NEAR(m.input_speed_mean_mps, 0.2, 1e-6);
  EXPECT_EQ(m.discontinuation_episodes, n / 3);
}

TEST(Measures, Pipeline_CommandsToActiveFlagsToFigures) {
  // GIVEN 1 s at 100 Hz: head sweeps 0.5 rad/s for ticks 0-29, the base drives at 0.2 m/s
  // for ticks 20-49 (10 ticks of head-base), the right arm (engaged) moves 0.3 rad/s for
  // ticks 40-59 (10 ticks of base-arm), then nothing for ticks 60-99.
  const auto t = control::make_activity_thresholds(control::ActivityParams<double>{}, kPeriodS);
  MeasuresAccumulator<double> acc(kPeriodS, kTickLevel);
  io::Command<double> prev;
  for (int i = 0; i < 100; ++i) {
    io::Command<double> cur = prev;
    if (i < 30) cur.head_pan_tilt_rad[0] += 0.5 * kPeriodS;
    cur.base.vx_mps = (i >= 20 && i < 50) ? 0.2 : 0.0;
    if (i >= 40 && i < 60) cur.arm_q_rad[1][2] += 0.3 * kPeriodS;
    Rec r = rec(0);
    r.engaged = {false, true};
    r.active = control::active_flags(prev, cur, r.engaged, 0.0, t);
    acc.add(r);
    prev = cur;
  }
  // THEN
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.head_active_s, 0.30);
  EXPECT_DOUBLE_EQ(m.base_active_s, 0.30);
  EXPECT_DOUBLE_EQ(m.right_arm_active_s, 0.20);
  EXPECT_DOUBLE_EQ(m.head_base_s, 0.10);
  EXPECT_DOUBLE_EQ(m.base_arm_s, 0.10);
  EXPECT_DOUBLE_EQ(m.head_arm_s, 0.0);
  EXPECT_DOUBLE_EQ(m.coordinated_s, 0.10 / 3.0);
  EXPECT_DOUBLE_EQ(m.coordinated_any_pair_s, 0.20);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.40);
  EXPECT_EQ(m.discontinuation_episodes, 1U);
}

// --- A person's time scale (MeasuresParams::min_pause_s, default 0.25 s) ---------------

/// n records with the given bits.
void add_n(MeasuresAccumulator<double>& acc, std::uint32_t bits, int n) {
  for (int i = 0; i < n; ++i) {
    acc.add(rec(bits));
  }
}

TEST(MeasuresPersonScale, PauseShorterThanMinimum_IsNotAPause) {
  // GIVEN 100 Hz and the default 0.25 s: gaps of up to 24 ticks are filled.
  MeasuresAccumulator<double> acc(kPeriodS);
  EXPECT_EQ(acc.pause_gap_ticks(), 24U);
  add_n(acc, kRight, 50);
  add_n(acc, 0, 24);  // 0.24 s: flicker, the arm is still in use
  add_n(acc, kRight, 50);
  add_n(acc, 0, 25);  // 0.25 s: a pause
  add_n(acc, kRight, 10);
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.right_arm_active_s, 1.34);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.25);
  EXPECT_EQ(m.discontinuation_episodes, 1U);
  EXPECT_DOUBLE_EQ(m.discontinuation_longest_s, 0.25);
}

TEST(MeasuresPersonScale, FlickeringActivity_CountsAsOneStretchOfControl) {
  // GIVEN an arm active on every third tick for 3 s (a hand hovering at the threshold)
  MeasuresAccumulator<double> acc(kPeriodS);
  for (int i = 0; i < 300; ++i) {
    acc.add(rec(i % 3 == 0 ? kLeft : 0U));
  }
  add_n(acc, 0, 100);
  const Measures m = acc.result();
  // THEN active from its first to its last active tick (0 to 297), then one pause
  EXPECT_DOUBLE_EQ(m.left_arm_active_s, 2.98);
  EXPECT_EQ(m.discontinuation_episodes, 1U);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 1.02);
  // tick by tick the same run has 100 episodes
  MeasuresAccumulator<double> ticks(kPeriodS, kTickLevel);
  for (int i = 0; i < 300; ++i) {
    ticks.add(rec(i % 3 == 0 ? kLeft : 0U));
  }
  EXPECT_EQ(ticks.result().discontinuation_episodes, 100U);
}

TEST(MeasuresPersonScale, SwitchingComponentsWithinTheMinimum_IsNotAPause) {
  // GIVEN the arm, 0.1 s of nothing, then the base (each component used once)
  MeasuresAccumulator<double> acc(kPeriodS);
  add_n(acc, kRight, 30);
  add_n(acc, 0, 10);
  add_n(acc, kBase, 30);
  const Measures m = acc.result();
  // THEN no pause, the operator was in control throughout, and no component was filled
  EXPECT_EQ(m.discontinuation_episodes, 0U);
  EXPECT_EQ(m.discontinuation_s, 0.0);
  EXPECT_DOUBLE_EQ(m.any_active_s, 0.70);
  EXPECT_DOUBLE_EQ(m.right_arm_active_s, 0.30);
  EXPECT_DOUBLE_EQ(m.base_active_s, 0.30);
  EXPECT_EQ(m.base_arm_s, 0.0);
}

TEST(MeasuresPersonScale, LeadingAndTrailingIdle_AreNotFilled) {
  MeasuresAccumulator<double> acc(kPeriodS);
  add_n(acc, 0, 5);  // before the operator starts
  add_n(acc, kBase, 10);
  add_n(acc, 0, 3);  // cut by the end of the run
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.base_active_s, 0.10);
  EXPECT_DOUBLE_EQ(m.discontinuation_s, 0.08);
  EXPECT_EQ(m.discontinuation_episodes, 2U);
}

TEST(MeasuresPersonScale, PairsUseTheFilledActivity_WhenBothFlicker) {
  // GIVEN head and arm each flickering out of phase: tick by tick never together
  MeasuresAccumulator<double> acc(kPeriodS);
  MeasuresAccumulator<double> ticks(kPeriodS, kTickLevel);
  for (int i = 0; i < 100; ++i) {
    const std::uint32_t b = i % 2 == 0 ? kHead : kRight;
    acc.add(rec(b));
    ticks.add(rec(b));
  }
  EXPECT_EQ(ticks.result().head_arm_s, 0.0);
  // THEN at a person's scale both are in use from tick 1 to tick 98: head-arm 0.98 s
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.head_arm_s, 0.98);
  EXPECT_DOUBLE_EQ(m.coordinated_s, 0.98 / 3.0);
}

TEST(MeasuresPersonScale, ResultMidRun_LeavesTheAccumulatorRunning) {
  MeasuresAccumulator<double> acc(kPeriodS);
  add_n(acc, kTorso, 10);
  add_n(acc, 0, 10);
  EXPECT_DOUBLE_EQ(acc.result().discontinuation_s, 0.10);  // as if the run ended here
  add_n(acc, kTorso, 10);                                  // the gap was flicker after all
  const Measures m = acc.result();
  EXPECT_DOUBLE_EQ(m.torso_active_s, 0.30);
  EXPECT_EQ(m.discontinuation_s, 0.0);
}

TEST(MeasuresPersonScale, LimitEpisodes_JoinRaisesWithinTheMinimumPause) {
  auto lim = [](std::uint32_t bits) {
    Rec r = rec(0);
    r.limits_hit = bits;
    return r;
  };
  MeasuresAccumulator<double> acc(kPeriodS);
  for (int k = 0; k < 3; ++k) {  // three stretches, each flickering at the threshold
    for (int i = 0; i < 40; ++i) {
      acc.add(lim(i % 2 == 0 ? io::kLimitRightArmExtension | io::kLimitHeadPan : 0U));
    }
    add_n(acc, 0, 30);
  }
  const Measures m = acc.result();
  EXPECT_EQ(m.right_arm_length_limit_episodes, 3U);
  EXPECT_EQ(m.arm_length_limit_episodes, 3U);
  EXPECT_EQ(m.left_arm_length_limit_episodes, 0U);
  EXPECT_EQ(m.head_pan_limit_episodes, 3U);
  EXPECT_DOUBLE_EQ(m.right_arm_length_limit_s, 0.60);  // durations stay tick-exact
  EXPECT_DOUBLE_EQ(m.arm_length_limit_per_min, 60.0 * 3.0 / 2.1);
}

TEST(MeasuresPersonScale, MinimumPauseIsClampedToTheBridgeCapacity) {
  EXPECT_EQ(pause_gap_ticks(0.25, 0.002), 124U);
  EXPECT_EQ(pause_gap_ticks(0.0, 0.002), 0U);
  EXPECT_EQ(pause_gap_ticks(0.25, 0.0), 0U);
  EXPECT_EQ(pause_gap_ticks(std::numeric_limits<double>::quiet_NaN(), 0.002), 0U);
  EXPECT_EQ(pause_gap_ticks(10.0, 0.002), kMaxPauseTicks);
}

TEST(MeasureTable, NamesUniqueAndEveryEntryHasOneField) {
  std::set<std::string_view> names;
  for (const MeasureField& f : kMeasureFields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.unit.empty()) << f.name;
    EXPECT_NE(f.kind == MeasureKind::kReal, f.real == nullptr) << f.name;
    EXPECT_NE(f.kind == MeasureKind::kCount, f.count == nullptr) << f.name;
  }
  EXPECT_EQ(kMeasureFields.size(), 37U);
}

TEST(MeasureTable, FindAndReadByName) {
  Measures m;
  m.head_arm_s = 1.25;
  m.near_obstacle_episodes = 7;
  const MeasureField* f = find_measure("head_arm_s");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->unit, "s");
  EXPECT_EQ(measure_value(m, *f), 1.25);
  const MeasureField* e = find_measure("near_obstacle_episodes");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(measure_value(m, *e), 7.0);
  EXPECT_EQ(find_measure("no_such_measure"), nullptr);
  EXPECT_NE(find_measure("coordinated_s"), nullptr);
}

}  // namespace
}  // namespace teleop::measures
