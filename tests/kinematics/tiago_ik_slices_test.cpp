// The TIAGo IK cut into slices (TiagoArmIk::start / resume / has_answer / conclude, the
// microcontroller profile's per-tick work budget): a solve resumed over any number of calls
// gives exactly the bits of the same solve in one call, through every search stage; a
// concluded solve answers with what its search has, inside the limits; and the
// microcontroller configuration takes the warm answer of a lagging command.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <random>
#include <vector>

#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using robots::kRight;
using robots::kTiagoSpec;

/// One solve problem: a target and the joints it is solved from.
template <class S>
struct Problem {
  math::Pose<S> target;
  std::array<S, 7> seed;
};

/// Problems that reach every stage: warm (seed = the target's joints), local (seeds at a
/// limit), cold scans (mid-range seed), scan misses and refinement (targets that need the
/// wrist at its limit), nearest pose (out of reach), and invalid input.
template <class S>
std::vector<Problem<S>> problems(const TiagoArmIk<S>& ik, int n) {
  std::mt19937_64 rng(20261213);
  std::vector<Problem<S>> out;
  const auto& chain = ik.chain();
  for (int i = 0; i < n; ++i) {
    const auto q = testing::random_joints(chain, rng);
    const math::Pose<S> target = chain.fk(q);
    out.push_back({target, q});               // warm
    out.push_back({target, ik.mid_range()});  // cold
    auto at_limit = q;
    at_limit[static_cast<std::size_t>(i % 7)] = chain.upper(static_cast<std::size_t>(i % 7));
    out.push_back({target, at_limit});  // local / scan from a far seed
    math::Pose<S> far = target;
    far.translation(0) += math::from_double<S>(0.5 + 0.1 * (i % 5));  // out of reach
    out.push_back({far, q});
    math::Pose<S> turned = target;
    turned.rotation = math::Mat3<S>(math::rot_z(math::from_double<S>(3.0)) * target.rotation);
    turned.translation = math::Vec3<S>(math::from_double<S>(0.05), math::from_double<S>(-0.2),
                                       math::from_double<S>(-0.25));  // into the torso
    out.push_back({turned, q});
  }
  math::Pose<S> bad = chain.fk(ik.mid_range());
  bad.rotation(0, 0) = bad.rotation(0, 0) * S(2);  // not a rotation
  out.push_back({bad, ik.mid_range()});
  return out;
}

template <class S>
void expect_same_bits(const IkResult<S, 7>& a, const IkResult<S, 7>& b, std::size_t i) {
  EXPECT_EQ(a.q, b.q) << "problem " << i;
  EXPECT_EQ(a.status, b.status) << "problem " << i;
  EXPECT_EQ(a.position_error_m, b.position_error_m) << "problem " << i;
  EXPECT_EQ(a.orientation_error_rad, b.orientation_error_rad) << "problem " << i;
}

/// Every problem solved in slices of `budget` units equals the one-call solve; returns the
/// most calls a solve took.
template <class S>
int resumed_equals_one_call(const TiagoArmIk<S>& ik, const std::vector<Problem<S>>& ps,
                            int budget) {
  int most_calls = 0;
  typename TiagoArmIk<S>::Job job;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const IkResult<S, 7> whole = ik.solve(ps[i].target, ps[i].seed);
    ik.start(ps[i].target, ps[i].seed, job);
    int calls = 1;
    while (!ik.resume(job, budget)) {
      ++calls;
      if (calls > 100000) {
        ADD_FAILURE() << "no end, problem " << i;
        return calls;
      }
    }
    EXPECT_TRUE(job.idle());
    expect_same_bits(job.result(), whole, i);
    most_calls = std::max(most_calls, calls);
  }
  return most_calls;
}

TEST(TiagoIkSlices, ResumedSolve_GivesTheBitsOfOneCall_InDouble) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto ps = problems(ik, 40);
  for (const int budget : {1, 2, 3, 4, 7}) {
    const int calls = resumed_equals_one_call(ik, ps, budget);
    // The full double search is long (scans of 129 samples, refinement): it really is cut.
    EXPECT_GT(calls, 50) << "budget " << budget;
    std::printf("[ slices double ] budget %d: at most %d calls\n", budget, calls);
  }
}

TEST(TiagoIkSlices, ResumedSolve_GivesTheBitsOfOneCall_InQ16) {
  const TiagoArmIk<math::Q16_16> ik(kTiagoSpec.arms[kRight]);
  const auto ps = problems(ik, 40);
  for (const int budget : {1, 2, 4}) {
    const int calls = resumed_equals_one_call(ik, ps, budget);
    EXPECT_GT(calls, 10) << "budget " << budget;
  }
}

TEST(TiagoIkSlices, UnboundedResume_FinishesInOneCall) {
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  typename TiagoArmIk<double>::Job job;
  EXPECT_TRUE(job.idle());
  EXPECT_FALSE(ik.resume(job, 4));  // nothing started: nothing to answer
  for (const auto& p : problems(ik, 5)) {
    ik.start(p.target, p.seed, job);
    EXPECT_FALSE(job.idle());
    EXPECT_TRUE(ik.resume(job, 0));
    EXPECT_TRUE(job.idle());
  }
}

TEST(TiagoIkSlices, Conclude_AlwaysAnswersInsideTheLimits_AndKeepsExactAnswers) {
  // Whatever step the budget stops at, conclude answers with joints inside the limits and a
  // status from the usual set; when has_answer said so, the answer solves the target.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const auto ps = problems(ik, 40);
  typename TiagoArmIk<double>::Job job;
  int concluded = 0;
  int exact = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (const int stop_after : {1, 2, 5, 20}) {
      ik.start(ps[i].target, ps[i].seed, job);
      bool done = false;
      for (int c = 0; c < stop_after && !done; ++c) {
        done = ik.resume(job, 1);
      }
      if (done) {
        continue;
      }
      const bool has = ik.has_answer(job);
      ik.conclude(job);
      ++concluded;
      EXPECT_TRUE(job.idle());
      const auto& r = job.result();
      ASSERT_TRUE(ik.chain().within_limits(r.q)) << i;
      EXPECT_NE(r.status, IkStatus::kInvalidInput) << i;
      EXPECT_NE(r.status, IkStatus::kPending) << i;
      if (has && r.status == IkStatus::kSolved) {
        ++exact;
      }
    }
  }
  EXPECT_GT(concluded, 100);
  EXPECT_GT(exact, 10);
}

TEST(TiagoIkSlices, ConcludeAfterTheWarmStep_TakesTheWarmAnswer_WhenItIsExact) {
  // A target moved a little from joints inside the limit band of q4: the search goes on to
  // the local stage, but the warm answer already solves the target. Concluding there gives
  // exactly the answer of a solver without the local stage.
  TiagoIkConfig no_local{};
  no_local.local_steps = 0;
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  const TiagoArmIk<double> plain(kTiagoSpec.arms[kRight], no_local);
  auto q = kTiagoSpec.home_q_rad[kRight];
  q[3] = ik.chain().upper(3) - 0.002;  // inside the 5 mrad band
  math::Pose<double> target = ik.chain().fk(q);
  target.translation.z() += 0.001;
  typename TiagoArmIk<double>::Job job;
  ik.start(target, q, job);
  ASSERT_FALSE(ik.resume(job, 1));  // the warm step only
  ASSERT_TRUE(ik.has_answer(job));
  ik.conclude(job);
  const auto expected = plain.solve(target, q);
  ASSERT_EQ(expected.status, IkStatus::kSolved);
  expect_same_bits(job.result(), expected, 0);
  // Left to run, the local stage moves q1 out of the band instead.
  const auto full = ik.solve(target, q);
  EXPECT_EQ(full.status, IkStatus::kSolved);
  EXPECT_NE(full.q[0], q[0]);
}

TEST(TiagoIkSlices, ColdScan_HasNoAnswer_UntilASampleIsFeasible) {
  // From a seed at the far end of every joint the warm answer is not feasible: the scan
  // runs, and has_answer stays false until it finds a feasible sample.
  const TiagoArmIk<double> ik(kTiagoSpec.arms[kRight]);
  std::array<double, 7> far{};
  for (std::size_t j = 0; j < 7; ++j) {
    far[j] = ik.chain().lower(j);
  }
  const auto target = ik.chain().fk(kTiagoSpec.home_q_rad[kRight]);
  typename TiagoArmIk<double>::Job job;
  ik.start(target, far, job);
  int without = 0;
  while (!ik.resume(job, 1)) {
    if (ik.has_answer(job)) {
      break;
    }
    ++without;
  }
  EXPECT_GT(without, 0);
  ik.conclude(job);
  EXPECT_EQ(job.result().status, IkStatus::kSolved);
  EXPECT_TRUE(ik.chain().within_limits(job.result().q));
}

TEST(TiagoIkSlices, McuConfig_TakesTheWarmAnswer_OfALaggingCommand) {
  // The command lags 0.6 rad behind the target's answer in one joint (the hand outran the
  // speed limits): the full configuration does not trust the warm answer (warm_jump 0.35)
  // and searches on after the warm step; the microcontroller's takes it, on q_prev's q1
  // and branch, in that one step.
  const TiagoMcuArmIk<double> mcu(kTiagoSpec.arms[kRight]);
  const TiagoArmIk<double> full(kTiagoSpec.arms[kRight]);
  EXPECT_DOUBLE_EQ(kTiagoMcuIkConfig.warm_jump_rad, 1.0);
  auto goal = kTiagoSpec.home_q_rad[kRight];
  goal[1] += 0.3;
  goal[3] -= 0.2;
  auto lagging = goal;
  lagging[1] -= 0.6;
  const auto target = full.chain().fk(goal);
  typename TiagoArmIk<double>::Job job;
  full.start(target, lagging, job);
  EXPECT_FALSE(full.resume(job, 1));
  mcu.start(target, lagging, job);
  EXPECT_TRUE(mcu.resume(job, 1));
  const auto r = job.result();
  ASSERT_EQ(r.status, IkStatus::kSolved);
  EXPECT_EQ(r.q[0], lagging[0]);  // q1 held: the warm answer
  for (std::size_t j = 0; j < 7; ++j) {
    EXPECT_NEAR(r.q[j], goal[j], 1e-6) << j;
  }
}

}  // namespace
}  // namespace teleop::kinematics
