#pragma once
// Robot profiles: a spec (geometry and limits), the loop's parameters and the arm IK type,
// bound together at compile time. Core<S, Profile> reads exactly these three members.

#include "firmware/control/control_params.hpp"
#include "firmware/kinematics/dls_arm_ik.hpp"
#include "firmware/robots/tiago.hpp"
#if __has_include("firmware/kinematics/tiago_ik.hpp")
#include "firmware/kinematics/tiago_ik.hpp"
#endif
#if __has_include("firmware/robots/g1.hpp")
#include "firmware/robots/g1.hpp"
#endif
#if __has_include("firmware/robots/srs_reference.hpp")
#include "firmware/robots/srs_reference.hpp"
#endif

namespace teleop::robots {

/// The paper's defaults (Table I), with one robot-specific change: TIAGo's lift joint only
/// travels 0..0.35 m, so delta_torso = 0.5 m on that joint could never fire. We keep the
/// rule in the lift-joint coordinate with the paper's released code's 0.12 m.
inline constexpr control::ControlParams kTiagoParams = [] {
  control::ControlParams p{};
  p.delta_torso_m = 0.12;
  return p;
}();

/// TIAGo OMNI++ / TIAGo++: two 7-DoF arms, lift torso, omni base.
struct TiagoProfile {
  static constexpr const RobotSpec& kSpec = kTiagoSpec;
  static constexpr control::ControlParams kParams = kTiagoParams;
#if __has_include("firmware/kinematics/tiago_ik.hpp")
  template <class S>
  using ArmIk = kinematics::TiagoArmIk<S>;
#else
  template <class S>
  using ArmIk = kinematics::DlsArmIk<S>;
#endif
};

#if __has_include("firmware/robots/g1.hpp")
/// Unitree G1 upper body: no lift (the torso rule never fires), walking base as a planar
/// velocity. delta_torso stays at the paper's value; it has no coordinate to act on.
struct G1Profile {
  static constexpr const RobotSpec& kSpec = kG1Spec;
  static constexpr control::ControlParams kParams{};
#if __has_include("firmware/kinematics/g1_ik.hpp")
  template <class S>
  using ArmIk = kinematics::G1ArmIk<S>;
#else
  template <class S>
  using ArmIk = kinematics::DlsArmIk<S>;
#endif
};
#endif

#if __has_include("firmware/robots/srs_reference.hpp")
/// The exact S-R-S reference arm pair on the TIAGo-like body: the paper's defaults.
struct SrsProfile {
  static constexpr const RobotSpec& kSpec = kSrsSpec;
  static constexpr control::ControlParams kParams{};
#if __has_include("firmware/kinematics/srs_ik.hpp")
  template <class S>
  using ArmIk = kinematics::SrsArmIk<S>;
#else
  template <class S>
  using ArmIk = kinematics::DlsArmIk<S>;
#endif
};
#endif

}  // namespace teleop::robots
