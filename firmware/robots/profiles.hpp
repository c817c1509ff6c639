#pragma once
// Robot profiles: a spec (geometry and limits), the loop's parameters and the arm IK type,
// bound together at compile time. Core<S, Profile> reads exactly these three members.

#include "firmware/control/control_params.hpp"
#include "firmware/kinematics/dls_arm_ik.hpp"
#include "firmware/robots/tiago.hpp"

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
  template <class S>
  using ArmIk = kinematics::DlsArmIk<S>;
};

}  // namespace teleop::robots
