#pragma once
// TIAGo OMNI++ / TIAGo++: its spec, its analytic arm IK and its default parameters, and the
// same robot's loop as a microcontroller runs it.

#include "firmware/control/control_params.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/tiago.hpp"

namespace teleop::profiles {

/// The paper's defaults (Table I), with one robot-specific change: TIAGo's lift joint only
/// travels 0..0.35 m, so delta_torso = 0.5 m on that joint could never fire. The rule stays
/// in the lift-joint coordinate with the paper's released code's 0.12 m.
inline constexpr control::ControlParams kTiagoParams = [] {
  control::ControlParams p{};
  p.delta_torso_m = 0.12;
  return p;
}();

/// Two 7-DoF arms, lift torso, omni base; analytic IK.
struct TiagoProfile {
  static constexpr const char* kName = "tiago";
  static constexpr const robots::RobotSpec& kSpec = robots::kTiagoSpec;
  static constexpr control::ControlParams kDefaultParams = kTiagoParams;
  template <class S>
  using ArmIk = kinematics::TiagoArmIk<S>;
};

/// Work units a microcontroller's IK tick may spend (docs/targets.md: 3 and 5 were measured).
inline constexpr int kTiagoMcuIkWork = 4;

/// TIAGo's loop on a microcontroller (Q16.16 on a 72 MHz Cortex-M3, docs/targets.md): the
/// same robot and parameters, but the arms take turns solving (each command interpolated
/// every tick toward its arm's latest answer) and a solve spends at most kTiagoMcuIkWork
/// work units per IK tick, a longer one continuing on the arm's next IK tick. The worst
/// tick is then bounded by the budget instead of by the search.
inline constexpr control::ControlParams kTiagoMcuParams = [] {
  control::ControlParams p = kTiagoParams;
  p.arm_ik_period_ticks = 2;
  p.arm_ik_work_per_tick = kTiagoMcuIkWork;
  return p;
}();

struct TiagoMcuProfile {
  static constexpr const char* kName = "tiago_mcu";
  static constexpr const robots::RobotSpec& kSpec = robots::kTiagoSpec;
  static constexpr control::ControlParams kDefaultParams = kTiagoMcuParams;
  template <class S>
  using ArmIk = kinematics::TiagoMcuArmIk<S>;
};

}  // namespace teleop::profiles
