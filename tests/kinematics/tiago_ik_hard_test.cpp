// The TIAGo IK on the hard target families of hard_targets.hpp (boundary, singular, limits,
// interior), every target the FK pose of an in-limit configuration, so reachable by
// construction: per family and per arm the solve rate of the bar (double >= 99.9 %, float
// >= 99.5 %), no reachable target claimed unreachable, and at the wrist singularity the
// q5 / q7 split inside the limits nearest the seed. A quarter of each family by default
// (every 4th target); TELEOP_TEST_SCALE >= 4 runs them whole.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <random>
#include <vector>

#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/hard_targets.hpp"
#include "tests/support/test_scale.hpp"

namespace teleop::kinematics {
namespace {

namespace ht = hard_targets;
using robots::kLeft;
using robots::kRight;
using robots::kTiagoSpec;

/// Every how many targets of a family are solved: 4 (a quarter: the rate bars need a few
/// hundred targets a family to mean anything), 1 at TELEOP_TEST_SCALE >= 4.
std::size_t stride() {
  return test_support::test_scale() >= 4.0 ? 1U : 4U;
}

struct Tally {
  int targets = 0;
  int solved = 0;       ///< both errors <= 1e-5 on the exact chain, joints in the limits
  int unreachable = 0;  ///< kOutOfReach or kOrientationUnreachable: false claims here
  int outside = 0;      ///< joints outside the soft limits (never allowed)
};

/// Solves every stride-th target of `family` cold (mid-range seed), as BM_IkHard does.
template <class S>
Tally solve_family(std::size_t arm, const ht::TargetFamily& family) {
  const TiagoArmIk<S> ik(kTiagoSpec.arms[arm]);
  const ChainKinematics<double, 7> exact(kTiagoSpec.arms[arm]);
  Tally t;
  for (std::size_t k = 0; k < family.pose.size(); k += stride()) {
    const math::Pose<double>& p = family.pose[k];
    const math::Pose<S> target{p.rotation.template cast<S>(), p.translation.template cast<S>()};
    const IkResult<S, 7> r = ik.solve(target, ik.mid_range());
    std::array<double, 7> q{};
    for (std::size_t i = 0; i < 7; ++i) {
      q[i] = static_cast<double>(r.q[i]);
    }
    const math::Pose<double> x = exact.fk(q);
    const double pe = (x.translation - p.translation).norm();
    const double oe = math::rotation_angle_between(x.rotation, p.rotation);
    const bool in_limits = ik.chain().within_limits(r.q);
    ++t.targets;
    t.solved += pe <= 1e-5 && oe <= 1e-5 && in_limits ? 1 : 0;
    t.unreachable +=
        r.status == IkStatus::kOutOfReach || r.status == IkStatus::kOrientationUnreachable ? 1 : 0;
    t.outside += in_limits ? 0 : 1;
  }
  return t;
}

template <class S>
void expect_bar(double bar, const char* scalar) {
  for (const std::size_t arm : {kLeft, kRight}) {
    const ChainKinematics<double, 7> chain(kTiagoSpec.arms[arm]);
    for (const ht::Family f : ht::kFamilies) {
      const Tally t = solve_family<S>(arm, ht::make_family(chain, f));
      const double rate = static_cast<double>(t.solved) / static_cast<double>(t.targets);
      std::printf("[ tiago %s %s %-8s ] %d / %d solved (%.4f), %d claimed unreachable\n",
                  arm == kLeft ? "left " : "right", scalar, ht::family_name(f), t.solved, t.targets,
                  rate, t.unreachable);
      SCOPED_TRACE(testing::Message() << (arm == kLeft ? "left" : "right") << " arm, "
                                      << ht::family_name(f) << ", " << scalar);
      EXPECT_GE(rate, bar);
      EXPECT_EQ(t.unreachable, 0) << "reachable targets reported out of reach";
      EXPECT_EQ(t.outside, 0);
    }
  }
}

TEST(TiagoIkHard, EveryFamilyAndArm_DoubleSolvesAtLeast999Permille_NoneCalledUnreachable) {
  expect_bar<double>(0.999, "double");
}

TEST(TiagoIkHard, EveryFamilyAndArm_FloatSolvesAtLeast995Permille_NoneCalledUnreachable) {
  expect_bar<float>(0.995, "float ");
}

TEST(TiagoIkHard, FarTarget_IsStillProvenOutOfReach) {
  // The closed-form proof (the tool point beyond the elbow's in-limit band for every q1).
  for (const std::size_t arm : {kLeft, kRight}) {
    const TiagoArmIk<double> ik(kTiagoSpec.arms[arm]);
    math::Pose<double> target = ik.chain().fk(kTiagoSpec.home_q_rad[arm]);
    target.translation.x() += 1.5;
    const IkResult<double, 7> r = ik.solve(target, kTiagoSpec.home_q_rad[arm]);
    EXPECT_EQ(r.status, IkStatus::kOutOfReach);
    EXPECT_TRUE(ik.chain().within_limits(r.q));
  }
}

/// The split of sigma = q5 + sign q7 inside both limits nearest (r5, r7), by a dense search
/// over q5 (and every whole-turn copy of sigma): the distance^2, or -1 when none fits.
double dense_best_split(const tiago_ik_detail::Geometry<double>& g, double sigma, double r5,
                        double r7) {
  const double sg = g.wrist_sign;
  double best = -1.0;
  constexpr int kSteps = 200000;
  for (int m = -2; m <= 2; ++m) {
    const double sm = sigma + 2.0 * ht::kPi * m;
    for (int i = 0; i <= kSteps; ++i) {
      const double q5 = g.lo[4] + (g.hi[4] - g.lo[4]) * i / kSteps;
      const double q7 = sg * (sm - q5);
      if (q7 < g.lo[6] || q7 > g.hi[6]) {
        continue;
      }
      const double d = (q5 - r5) * (q5 - r5) + (q7 - r7) * (q7 - r7);
      if (best < 0.0 || d < best) {
        best = d;
      }
    }
  }
  return best;
}

TEST(TiagoIkHard, WristSplit_IsInsideTheLimitsAndNearestTheSeed) {
  // split_wrist against a dense search: random sums, seeds inside and outside the limits.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto g = tiago_ik_detail::make_geometry(ik.chain());
  ASSERT_NE(g.wrist_sign, 0.0);  // TIAGo: h5 and h7 parallel at q6 = 0
  std::mt19937_64 rng(0x5B17);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  const int n = test_support::scaled(60);
  for (int k = 0; k < n; ++k) {
    std::array<double, 7> ref{};
    ref[4] = angle(rng);
    ref[6] = angle(rng);
    double q5 = angle(rng);
    double q7 = angle(rng);
    const double sigma = q5 + g.wrist_sign * q7;
    tiago_ik_detail::split_wrist(g, ref, q5, q7);
    const double best = dense_best_split(g, sigma, ref[4], ref[6]);
    ASSERT_GE(best, 0.0);  // the ranges span more than a turn together: a split always fits
    EXPECT_GE(q5, g.lo[4]);
    EXPECT_LE(q5, g.hi[4]);
    EXPECT_GE(q7, g.lo[6]);
    EXPECT_LE(q7, g.hi[6]);
    EXPECT_NEAR(std::remainder(q5 + g.wrist_sign * q7 - sigma, 2.0 * ht::kPi), 0.0, 1e-12);
    const double d = (q5 - ref[4]) * (q5 - ref[4]) + (q7 - ref[6]) * (q7 - ref[6]);
    EXPECT_LE(d, best + 1e-9) << "sample " << k;
  }
}

TEST(TiagoIkHard, WarmAtTheWristSingularity_KeepsTheArmAndTakesTheSplitNearestTheSeed) {
  // Targets with q6 = 0 exactly, seeded with the target's own arm joints and q5 / q7 off the
  // split line: the answer keeps q1-q4, and its q5 / q7 are the seed's projection onto the
  // line q5 + sign q7 = sigma (nearest in the limits: the targets keep a margin), not the
  // seed's q5 with q7 taking the rest.
  for (const std::size_t arm : {kLeft, kRight}) {
    const TiagoArmIk<double> ik(kTiagoSpec.arms[arm]);
    const auto g = tiago_ik_detail::make_geometry(ik.chain());
    const double sg = g.wrist_sign;
    std::mt19937_64 rng(0x5106 + arm);
    int checked = 0;
    for (int k = 0; checked < test_support::scaled(100) && k < 100000; ++k) {
      std::array<double, 7> q = ht::random_joints(ik.chain(), rng);
      q[5] = 0.0;
      // Margins well inside the band for every joint, so the warm answer is taken as is.
      bool inside = true;
      for (std::size_t i = 0; i < 7; ++i) {
        inside = inside && (i == 5 || std::min(q[i] - g.lo[i], g.hi[i] - q[i]) > 0.3);
      }
      // ... and the elbow and shoulder well inside their reach.
      const auto c = tiago_ik_detail::solve_nearest(
          g, tiago_ik_detail::wrist_target(g, ik.chain().fk(q)), q[0], q);
      if (!inside || !(c.reach > 0.05)) {
        continue;
      }
      const double alpha = std::uniform_real_distribution<double>(-0.12, 0.12)(rng);
      const double beta = std::uniform_real_distribution<double>(-0.12, 0.12)(rng);
      std::array<double, 7> seed = q;
      seed[4] = q[4] + alpha + beta;  // along the line (1, -sg) and across it (1, sg)
      seed[6] = q[6] + sg * (beta - alpha);
      const IkResult<double, 7> r = ik.solve(ik.chain().fk(q), seed);
      ASSERT_EQ(r.status, IkStatus::kSolved) << "sample " << k;
      for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(r.q[i], q[i], 1e-9) << "joint " << i + 1 << " sample " << k;
      }
      // The projection of the seed onto the line through q: q + alpha (1, -sg).
      EXPECT_NEAR(r.q[4], q[4] + alpha, 1e-9) << "sample " << k;
      EXPECT_NEAR(r.q[6], q[6] - sg * alpha, 1e-9) << "sample " << k;
      ++checked;
    }
    EXPECT_EQ(checked, test_support::scaled(100));
  }
}

TEST(TiagoIkHard, ResumedSolves_OfTheNewStages_EqualTheOneCallSolve) {
  // The singular stage, its polish and stage 4's polish cut into slices give the bits of
  // the one-call solve (tiago_ik_slices_test.cpp checks the other stages).
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const ChainKinematics<double, 7> chain(kTiagoSpec.arms[kRight]);
  std::vector<math::Pose<double>> targets;
  const ht::TargetFamily singular = ht::singular(chain);
  const ht::TargetFamily limits = ht::limits(chain);
  for (std::size_t k = 0; k < singular.pose.size(); k += 97) {
    targets.push_back(singular.pose[k]);
  }
  for (std::size_t k = 0; k < limits.pose.size(); k += 61) {
    targets.push_back(limits.pose[k]);
  }
  for (const int budget : {1, 3, 7}) {
    for (const auto& t : targets) {
      const IkResult<double, 7> one = ik.solve(t, ik.mid_range());
      TiagoArmIk<double>::Job job;
      ik.start(t, ik.mid_range(), job);
      int calls = 1;
      while (!ik.resume(job, budget) && calls < 100000) {
        ++calls;
      }
      const IkResult<double, 7>& r = job.result();
      EXPECT_EQ(r.status, one.status);
      for (std::size_t i = 0; i < 7; ++i) {
        EXPECT_EQ(r.q[i], one.q[i]) << "budget " << budget;
      }
    }
  }
}

}  // namespace
}  // namespace teleop::kinematics
