// The G1 and S-R-S solvers on the hard target families (tests/kinematics/hard_targets.hpp:
// boundary, singular, limits, interior; every target the FK pose of an in-limit
// configuration, so reachable), both arms, cold (seed = mid-range joints), on the whole
// families for S-R-S and every second target for G1 (ten times fewer at TELEOP_TEST_SCALE
// = 0.1):
// the solve rate per family and arm, no reachable target answered kOutOfReach, and the
// wrist split chosen at a singular wrist. A solve counts as in BM_IkHard: position and
// orientation error both <= 1e-5 on the exact chain (in double), joints inside the limits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string_view>
#include <vector>

#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "tests/kinematics/hard_targets.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

namespace ht = hard_targets;

/// The bar: >= 99.9 % in double, >= 99.5 % in float, per family and arm.
constexpr double kBarDouble = 0.999;
constexpr double kBarFloat = 0.995;
constexpr double kSolveTolerance = 1e-5;

struct Rates {
  int targets = 0;
  int solved = 0;
  int out_of_reach = 0;
  std::size_t stride = 1;
  double rate() const { return targets == 0 ? 0.0 : static_cast<double>(solved) / targets; }
  /// Misses allowed at a floor rate: (1 - floor) x targets, and 2 more on a subsample (one
  /// target in `stride`), whose rate scatters around the family's.
  int allowed_misses(double floor) const {
    const double m = std::floor((1.0 - floor) * static_cast<double>(targets) + 1e-9);
    return static_cast<int>(m) + (stride > 1 ? 2 : 0);
  }
};

/// Every `every`-th target of the family (times 1 / TELEOP_TEST_SCALE when scaled down),
/// solved cold.
template <class S, class Ik>
Rates run(const robots::RobotSpec& spec, std::size_t side, ht::Family family, int every) {
  const Ik ik(spec.arms[side]);
  const ChainKinematics<double, 7> exact(spec.arms[side]);
  const ht::TargetFamily f = ht::make_family(exact, family);
  const auto stride = static_cast<std::size_t>(
      std::max(1.0, std::round(static_cast<double>(every) / test_support::test_scale())));
  const std::array<S, 7> mid = testing::cast_joints<S>(testing::mid_range(exact));
  Rates r;
  r.stride = stride;
  for (std::size_t k = 0; k < f.pose.size(); k += stride) {
    const IkResult<S, 7> a = ik.solve(testing::cast_pose<S>(f.pose[k]), mid);
    const math::Pose<double> x = exact.fk(testing::cast_joints<double>(a.q));
    const double pe = (x.translation - f.pose[k].translation).norm();
    const double oe = math::rotation_angle_between(x.rotation, f.pose[k].rotation);
    ++r.targets;
    r.solved += pe <= kSolveTolerance && oe <= kSolveTolerance && ik.chain().within_limits(a.q);
    r.out_of_reach += a.status == IkStatus::kOutOfReach ? 1 : 0;
  }
  return r;
}

/// Per family, both arms: at least `floor` solved (the bar, or where a solver is not yet at
/// the bar, the level it reaches today so that it cannot slip back unnoticed), and no
/// kOutOfReach.
template <class S, class Ik>
void expect_rates(const robots::RobotSpec& spec, const char* name,
                  const std::array<double, 4>& floor, int every) {
  for (const std::size_t side : {robots::kLeft, robots::kRight}) {
    for (std::size_t i = 0; i < ht::kFamilies.size(); ++i) {
      const Rates r = run<S, Ik>(spec, side, ht::kFamilies[i], every);
      std::printf("[ hard ] %s %s %s: %d / %d solved (%.2f %%), %d kOutOfReach\n", name,
                  side == robots::kLeft ? "left" : "right", ht::family_name(ht::kFamilies[i]),
                  r.solved, r.targets, 100.0 * r.rate(), r.out_of_reach);
      EXPECT_LE(r.targets - r.solved, r.allowed_misses(floor[i]))
          << name << " " << ht::family_name(ht::kFamilies[i]);
      EXPECT_EQ(r.out_of_reach, 0) << name << " " << ht::family_name(ht::kFamilies[i]);
    }
  }
}

// Floors in family order: boundary, singular, limits, interior.

TEST(HardTargets, SrsMeetsTheBar_InDouble) {
  expect_rates<double, SrsArmIk<double>>(robots::kSrsSpec, "srs",
                                         {kBarDouble, kBarDouble, kBarDouble, kBarDouble}, 1);
}

TEST(HardTargets, SrsMeetsTheBarOutsideTheLimitsFamily_InFloat) {
  // limits in float: 98.6 % over the whole family (corners and several joints at once at
  // their limits, where float rounding leaves no feasible arm angle): not yet at the bar.
  expect_rates<float, SrsArmIk<float>>(robots::kSrsSpec, "srs",
                                       {kBarFloat, kBarFloat, 0.986, kBarFloat}, 1);
}

TEST(HardTargets, G1SolvesTheHardFamilies_InDouble) {
  // Not yet at the bar: boundary 99.45-99.65 % and limits 99.3 % (docs/benchmarks.md); the
  // floors hold today's level. Singular and interior are at the bar.
  expect_rates<double, G1ArmIk<double>>(robots::kG1Spec, "g1",
                                        {0.994, kBarDouble, 0.992, kBarDouble}, 2);
}

TEST(HardTargets, G1SolvesTheHardFamilies_InFloat) {
  // Not yet at the float bar on boundary (98.85-99.1 %) and limits (98.4-98.7 %): floors at
  // today's level.
  expect_rates<float, G1ArmIk<float>>(robots::kG1Spec, "g1", {0.988, kBarFloat, 0.984, kBarFloat},
                                      2);
}

/// The configurations of the singular family's aligned part (joint 6 exactly at a wrist
/// alignment), every `stride`-th.
std::vector<std::array<double, 7>> aligned(const ChainKinematics<double, 7>& c,
                                           std::size_t stride) {
  const ht::TargetFamily f = ht::singular(c);
  std::vector<std::array<double, 7>> out;
  for (std::size_t k = 0; k < f.q.size(); k += stride) {
    if (std::string_view(f.part_names[f.part[k]]) == "wrist_aligned") {
      out.push_back(f.q[k]);
    }
  }
  return out;
}

TEST(HardTargets, SrsSplitsAnAlignedWristNearestTheSeed_WhenSeedSplitsItOtherwise) {
  // GIVEN S-R-S targets with q6 = 0 (axes 5 and 7 aligned: only q5 + q7 is defined) and a
  // seed that splits the wrist differently (q5 + 0.2, q7 + 0.1).
  for (const std::size_t side : {robots::kLeft, robots::kRight}) {
    const SrsArmIk<double> ik(robots::kSrsSpec.arms[side]);
    const ChainKinematics<double, 7>& c = ik.chain();
    int checked = 0;
    int misses = 0;
    for (const std::array<double, 7>& q : aligned(c, 7)) {
      std::array<double, 7> seed = q;
      seed[4] += 0.2;
      seed[6] += 0.1;
      // The nearest split (q5 + u, q7 - u), u = (0.2 - 0.1) / 2, where it is inside.
      const double u = 0.05;
      if (!c.within_limits(seed) || q[4] + u > c.upper(4) || q[6] - u < c.lower(6)) {
        continue;
      }
      // WHEN solved warm THEN the answer is exact and takes the nearest split, not the
      // seed's q5 with the rest in q7.
      const IkResult<double, 7> r = ik.solve(c.fk(q), seed);
      ASSERT_EQ(r.status, IkStatus::kSolved);
      const bool nearest =
          std::abs(r.q[4] - (q[4] + u)) < 1e-6 && std::abs(r.q[6] - (q[6] - u)) < 1e-6;
      misses += nearest ? 0 : 1;
      ++checked;
    }
    // Where q_prev's own arm angle is not feasible at the exact singularity, the arm angle
    // moves 1e-4 rad into a feasible arc, the wrist is no longer exactly singular there, and
    // its split follows the data instead (1 case of 139 on the right arm): at most 1 %.
    EXPECT_LE(misses * 100, checked);
    EXPECT_GT(checked, 50);
  }
}

/// Shares of G1 aligned-wrist answers farther from the seed than the target's configuration
/// (by 2 %, and by 2 x) allowed today [%].
constexpr int kSplitFartherPercent = 2;
constexpr int kSplitJumpPercent = 1;

TEST(HardTargets, G1AnswerIsAsNearTheSeedAsTheTarget_AtAnAlignedWrist) {
  // G1's wrist roll and yaw axes are parallel at pitch +-pi/2 but 46 mm apart, so its
  // "splits" (q5 + u, q7 - k u) are not the same pose: the rest of the arm makes up the
  // 46 mm x u, as part of its self-motion. GIVEN a seed split 0.15 rad otherwise than the
  // configuration the target came from (the pose 7 mm away), THEN the answer is solved,
  // inside the limits, and as near the seed as that configuration (within 2 %: nothing
  // jumps to another branch or far along the self-motion).
  for (const std::size_t side : {robots::kLeft, robots::kRight}) {
    const G1ArmIk<double> ik(robots::kG1Spec.arms[side]);
    const ChainKinematics<double, 7>& c = ik.chain();
    int checked = 0;
    int farther = 0;
    int jumps = 0;
    for (const std::array<double, 7>& q : aligned(c, 5)) {
      std::array<math::Pose<double>, 8> f;
      c.frames(q, f);
      const double k =
          (f[4].rotation * c.axis(4)).dot(f[6].rotation * c.axis(6)) > 0.0 ? 1.0 : -1.0;
      std::array<double, 7> seed = q;
      seed[4] += 0.15;
      seed[6] -= k * 0.15;
      if (!c.within_limits(seed)) {
        continue;
      }
      const IkResult<double, 7> r = ik.solve(c.fk(q), seed);
      ASSERT_EQ(r.status, IkStatus::kSolved);
      EXPECT_TRUE(c.within_limits(r.q));
      double to_answer = 0.0;
      double to_truth = 0.0;
      for (std::size_t i = 0; i < 7; ++i) {
        to_answer += (r.q[i] - seed[i]) * (r.q[i] - seed[i]);
        to_truth += (q[i] - seed[i]) * (q[i] - seed[i]);
      }
      farther += std::sqrt(to_answer) > 1.02 * std::sqrt(to_truth) ? 1 : 0;
      jumps += std::sqrt(to_answer) > 2.0 * std::sqrt(to_truth) ? 1 : 0;
      ++checked;
    }
    std::printf("[ split ] g1 %s: %d of %d farther than 1.02 x, %d farther than 2 x\n",
                side == robots::kLeft ? "left" : "right", farther, checked, jumps);
    EXPECT_GT(checked, 100);
    // Not yet at the bar (docs/ik.md): a few answers leave along the self-motion. Held at
    // today's level so that it cannot get worse unnoticed.
    EXPECT_LE(farther * 100, checked * kSplitFartherPercent);
    EXPECT_LE(jumps * 100, checked * kSplitJumpPercent);
  }
}

}  // namespace
}  // namespace teleop::kinematics
