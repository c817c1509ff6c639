// What a profile and a solver must provide: every shipped profile and solver satisfies the
// concepts, and a profile or solver that misses one member does not (so Core<S, Wrong>
// fails at the concept, by name, instead of deep inside a template).
#include <gtest/gtest.h>

#include "firmware/control/robot_profile.hpp"
#include "firmware/kinematics/dls_arm_ik.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/profiles/profiles.hpp"

namespace teleop::control {
namespace {

static_assert(RobotProfile<profiles::TiagoProfile, double>);
static_assert(RobotProfile<profiles::TiagoProfile, float>);
static_assert(RobotProfile<profiles::TiagoProfile, math::Q16_16>);
static_assert(RobotProfile<profiles::TiagoMcuProfile, math::Q16_16>);
static_assert(RobotProfile<profiles::G1Profile, double>);
static_assert(RobotProfile<profiles::SrsProfile, double>);

static_assert(ArmIk<kinematics::TiagoArmIk<double>, double>);
static_assert(ArmIk<kinematics::G1ArmIk<double>, double>);
static_assert(ArmIk<kinematics::SrsArmIk<float>, float>);
static_assert(ArmIk<kinematics::DlsArmIk<double>, double>);
static_assert(SlicedIk<kinematics::TiagoArmIk<double>, double>);
static_assert(!SlicedIk<kinematics::G1ArmIk<double>, double>);

/// A solver without chain(): the loop could not clamp to its limits.
struct NoChainIk {
  using Joints = std::array<double, 7>;
  explicit NoChainIk(const kinematics::ArmSpec&) {}
  kinematics::IkResult<double, 7> solve(const math::Pose<double>&, const Joints&) const {
    return {};
  }
};
static_assert(!ArmIk<NoChainIk, double>);

/// A solver whose solve() answers in another scalar than the loop's.
struct WrongScalarIk {
  using Joints = std::array<double, 7>;
  explicit WrongScalarIk(const kinematics::ArmSpec& s) : chain_(s) {}
  kinematics::IkResult<float, 7> solve(const math::Pose<double>&, const Joints&) const {
    return {};
  }
  const kinematics::ChainKinematics<double, 7>& chain() const { return chain_; }
  kinematics::ChainKinematics<double, 7> chain_;
};
static_assert(!ArmIk<WrongScalarIk, double>);

/// A profile that still has the compile-time kParams of old, and no defaults.
struct OldStyleProfile {
  static constexpr const char* kName = "old";
  static constexpr const robots::RobotSpec& kSpec = robots::kTiagoSpec;
  static constexpr ControlParams kParams{};
  template <class S>
  using ArmIk = kinematics::TiagoArmIk<S>;
};
static_assert(!RobotProfile<OldStyleProfile, double>);

/// A profile whose solver does not satisfy ArmIk.
struct BadSolverProfile {
  static constexpr const char* kName = "bad";
  static constexpr const robots::RobotSpec& kSpec = robots::kTiagoSpec;
  static constexpr ControlParams kDefaultParams{};
  template <class S>
  using ArmIk = NoChainIk;
};
static_assert(!RobotProfile<BadSolverProfile, double>);

TEST(Concepts, ProfilesNameThemselves) {
  EXPECT_STREQ(profiles::TiagoProfile::kName, "tiago");
  EXPECT_STREQ(profiles::TiagoMcuProfile::kName, "tiago_mcu");
  EXPECT_STREQ(profiles::G1Profile::kName, "g1");
  EXPECT_STREQ(profiles::SrsProfile::kName, "srs");
}

}  // namespace
}  // namespace teleop::control
