// The one input policy of the arm solvers (detail/ik_input.hpp): its tolerance per scalar,
// and TIAGo, S-R-S, G1 and DLS accepting and rejecting exactly the same targets, in
// double, float and Q16.16.

#include "firmware/kinematics/detail/ik_input.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <limits>

#include "firmware/kinematics/dls_arm_ik.hpp"
#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

using math::Q16_16;

TEST(IkInput, RotationToleranceIsOnePerScalar) {
  EXPECT_EQ(detail::rotation_tolerance<double>(), 1e-3);
  EXPECT_EQ(detail::rotation_tolerance<float>(), 1e-3);
  EXPECT_EQ(math::from_double<Q16_16>(detail::rotation_tolerance<Q16_16>()).raw(), 1000);
}

/// Every solver's verdict on `target` (true: accepted), which must be valid_target's.
template <class S>
void expect_same_verdict(const math::Pose<S>& target, bool expected, const char* what) {
  const TiagoArmIk<S> tiago(robots::kTiagoSpec.arms[robots::kRight]);
  const TiagoMcuArmIk<S> mcu(robots::kTiagoSpec.arms[robots::kRight]);
  const SrsArmIk<S> srs(robots::kSrsSpec.arms[robots::kRight]);
  const G1ArmIk<S> g1(robots::kG1Spec.arms[robots::kRight]);
  const DlsArmIk<S> dls(robots::kTiagoSpec.arms[robots::kRight]);
  EXPECT_EQ(detail::valid_target(target), expected) << what;
  const auto accepted = [&](const auto& ik) {
    return ik.solve(target, testing::mid_range(ik.chain())).status != IkStatus::kInvalidInput;
  };
  EXPECT_EQ(accepted(tiago), expected) << what << " (TIAGo)";
  EXPECT_EQ(accepted(mcu), expected) << what << " (TIAGo MCU)";
  EXPECT_EQ(accepted(srs), expected) << what << " (S-R-S)";
  EXPECT_EQ(accepted(g1), expected) << what << " (G1)";
  EXPECT_EQ(accepted(dls), expected) << what << " (DLS)";
}

/// Targets on both sides of the tolerance, reflections and degenerate matrices.
template <class S>
void check_policy() {
  const ChainKinematics<S, 7> chain(robots::kTiagoSpec.arms[robots::kRight]);
  std::array<S, 7> q{};
  for (std::size_t i = 0; i < 7; ++i) {
    q[i] = math::from_double<S>(robots::kTiagoSpec.home_q_rad[robots::kRight][i]);
  }
  const math::Pose<S> pose = chain.fk(q);
  const double tol = detail::rotation_tolerance<S>();

  expect_same_verdict(pose, true, "FK pose");
  math::Pose<S> t = pose;
  t.rotation(0, 1) = t.rotation(0, 1) + math::from_double<S>(1e-5);  // a float pipeline's error
  expect_same_verdict(t, true, "1e-5 off");
  // R^T R = (1 + e)^2 I: entries 2e + e^2 off I.
  t = pose;
  t.rotation = t.rotation * math::from_double<S>(1.0 + 0.4 * tol);
  expect_same_verdict(t, true, "scaled inside the tolerance");
  t = pose;
  t.rotation = t.rotation * math::from_double<S>(1.0 + 0.6 * tol);
  expect_same_verdict(t, false, "scaled outside the tolerance");
  t = pose;
  t.rotation.col(2) = math::Vec3<S>(-t.rotation.col(2));
  expect_same_verdict(t, false, "a reflection");
  t = pose;
  t.rotation = math::Mat3<S>::Zero();
  expect_same_verdict(t, false, "zero rotation");
  if constexpr (!math::ScalarTraits<S>::kIsFixedPoint) {
    t = pose;
    t.translation(1) = std::numeric_limits<S>::quiet_NaN();
    expect_same_verdict(t, false, "NaN translation");
    t = pose;
    t.rotation(2, 0) = std::numeric_limits<S>::infinity();
    expect_same_verdict(t, false, "Inf rotation");
  }
}

TEST(IkInput, EverySolverAcceptsTheSameTargets_Double) {
  check_policy<double>();
}
TEST(IkInput, EverySolverAcceptsTheSameTargets_Float) {
  check_policy<float>();
}
TEST(IkInput, EverySolverAcceptsTheSameTargets_Q16) {
  check_policy<Q16_16>();
}

TEST(IkInput, InvalidTarget_GivesTheSafeSeed_FromEverySolver) {
  const TiagoArmIk<double> tiago(robots::kTiagoSpec.arms[robots::kLeft]);
  const SrsArmIk<double> srs(robots::kSrsSpec.arms[robots::kLeft]);
  const G1ArmIk<double> g1(robots::kG1Spec.arms[robots::kLeft]);
  const DlsArmIk<double> dls(robots::kTiagoSpec.arms[robots::kLeft]);
  std::array<double, 7> garbage{};
  garbage.fill(100.0);
  garbage[2] = std::numeric_limits<double>::quiet_NaN();
  math::Pose<double> bad;
  bad.translation(0) = std::numeric_limits<double>::infinity();
  const auto check = [&](const auto& ik, const char* what) {
    const IkResult<double, 7> r = ik.solve(bad, garbage);
    EXPECT_EQ(r.status, IkStatus::kInvalidInput) << what;
    EXPECT_EQ(r.q, detail::sanitize_seed(ik.chain(), garbage)) << what;
    EXPECT_TRUE(ik.chain().within_limits(r.q)) << what;
  };
  check(tiago, "TIAGo");
  check(srs, "S-R-S");
  check(g1, "G1");
  check(dls, "DLS");
}

TEST(DlsArmIk, NonFiniteSeed_StillSolvesInsideTheLimits) {
  const DlsArmIk<double> ik(robots::kTiagoSpec.arms[robots::kRight]);
  const auto home = robots::kTiagoSpec.home_q_rad[robots::kRight];
  std::array<double, 7> seed = home;
  seed[4] = std::numeric_limits<double>::quiet_NaN();
  const IkResult<double, 7> r = ik.solve(ik.chain().fk(home), seed);
  EXPECT_NE(r.status, IkStatus::kInvalidInput);
  EXPECT_TRUE(ik.chain().within_limits(r.q));
}

}  // namespace
}  // namespace teleop::kinematics
