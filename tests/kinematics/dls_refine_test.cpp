#include "firmware/kinematics/dls_refine.hpp"

#include <gtest/gtest.h>

#include <random>

#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using testing::random_joints;
using testing::scaled;

constexpr DlsConfig<double> kCfg{40, 1e-6, 0.2, 0.3};
constexpr IkTolerance<double> kTight{1e-12, 1e-12};
constexpr IkTolerance<double> kClassify{1e-7, 1e-7};

TEST(DlsRefine, ConvergesToWorkingPrecision_FromANearbySeedWithAdaptiveDamping) {
  const ChainKinematics<double, 7> chain(robots::kG1Spec.arms[robots::kRight]);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  int solved = 0;
  const int n = scaled(5000);
  for (int i = 0; i < n; ++i) {
    const std::array<double, 7> q = random_joints(chain, rng);
    std::array<double, 7> seed = q;
    for (double& s : seed) {
      s += noise(rng);
    }
    const IkResult<double, 7> r =
        dls_refine_adaptive(chain, chain.fk(q), seed, kCfg, 1.0, kTight, kClassify);
    EXPECT_TRUE(chain.within_limits(r.q));
    if (r.status == IkStatus::kSolved) {
      ++solved;
      EXPECT_LT(r.position_error_m, 1e-10);
      EXPECT_LT(r.orientation_error_rad, 1e-10);
    }
  }
  EXPECT_GE(solved, n * 99 / 100);
}

TEST(DlsRefine, KeepsJointsInsideLimits_ForArbitrarySeedsAndTargets) {
  const ChainKinematics<double, 7> chain(robots::kSrsSpec.arms[robots::kLeft]);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> wild(-10.0, 10.0);
  for (int i = 0; i < scaled(2000); ++i) {
    std::array<double, 7> seed{};
    for (double& s : seed) {
      s = wild(rng);
    }
    math::Pose<double> target = chain.fk(random_joints(chain, rng));
    target.translation += math::Vec3<double>(wild(rng), wild(rng), wild(rng)) * 0.1;
    const IkResult<double, 7> r =
        dls_refine_adaptive(chain, target, seed, kCfg, 1.0, kTight, kClassify);
    EXPECT_TRUE(chain.within_limits(r.q));
  }
}

TEST(DlsRefine, ReachesATargetWhoseSolutionSitsOnAJointLimit) {
  // Joint 4 exactly at its soft upper limit: the step keeps pushing it outward; locking it
  // there and solving with the other six must still converge.
  const ChainKinematics<double, 7> chain(robots::kG1Spec.arms[robots::kLeft]);
  std::array<double, 7> q = {0.3, 0.4, -0.2, 0.0, 0.5, 0.3, -0.2};
  q[3] = chain.upper(3);
  std::array<double, 7> seed = q;
  for (std::size_t i = 0; i < 7; ++i) {
    seed[i] += i == 3 ? -0.1 : 0.05;
  }
  const IkResult<double, 7> r =
      dls_refine_adaptive(chain, chain.fk(q), seed, kCfg, 1.0, kTight, kClassify);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_TRUE(chain.within_limits(r.q));
}

TEST(DlsRefine, ReportsOutOfReach_WhenTheTargetIsFarAway) {
  const ChainKinematics<double, 7> chain(robots::kSrsSpec.arms[robots::kRight]);
  const std::array<double, 7> home = robots::kSrsSpec.home_q_rad[robots::kRight];
  math::Pose<double> target = chain.fk(home);
  target.translation.x() += 5.0;
  const IkResult<double, 7> r = dls_refine(chain, target, home, kCfg, kClassify);
  EXPECT_EQ(r.status, IkStatus::kOutOfReach);
  EXPECT_TRUE(chain.within_limits(r.q));
  EXPECT_LT(r.position_error_m, 5.0);
}

TEST(DlsRefine, ClassifiesByBothTolerances) {
  const IkTolerance<double> tol{1e-3, 1e-2};
  EXPECT_EQ(classify(1e-4, 1e-3, tol), IkStatus::kSolved);
  EXPECT_EQ(classify(1e-4, 1e-1, tol), IkStatus::kOrientationUnreachable);
  EXPECT_EQ(classify(1e-2, 1e-3, tol), IkStatus::kOutOfReach);
}

TEST(DlsRefine, ConstantDampingStopsOnceWithinTolerance) {
  const ChainKinematics<double, 7> chain(robots::kSrsSpec.arms[robots::kLeft]);
  const std::array<double, 7> q = {0.2, 0.5, -0.3, 1.0, 0.4, 0.6, 0.1};
  std::array<double, 7> seed = q;
  seed[0] += 0.02;
  const IkTolerance<double> loose{1e-4, 1e-4};
  const IkResult<double, 7> r =
      dls_refine(chain, chain.fk(q), seed, DlsConfig<double>{50, 0.01, 0.2, 0.2}, loose);
  EXPECT_EQ(r.status, IkStatus::kSolved);
  EXPECT_LT(r.position_error_m, 1e-4);
}

}  // namespace
}  // namespace teleop::kinematics
