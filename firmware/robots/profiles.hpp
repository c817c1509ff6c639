#pragma once
// Robot profiles: a spec (geometry and limits), the loop's parameters and the arm IK type,
// bound together at compile time. Core<S, Profile> reads exactly these three members.
// kinematics::DlsArmIk (same API, numerical) stays available for a new robot until its
// analytic solver exists.

#include "firmware/control/control_params.hpp"
#include "firmware/kinematics/dls_arm_ik.hpp"
#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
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

/// TIAGo OMNI++ / TIAGo++: two 7-DoF arms, lift torso, omni base; analytic IK.
struct TiagoProfile {
  static constexpr const RobotSpec& kSpec = kTiagoSpec;
  static constexpr control::ControlParams kParams = kTiagoParams;
  template <class S>
  using ArmIk = kinematics::TiagoArmIk<S>;
};

/// TIAGo's loop on a microcontroller (Q16.16 on a 72 MHz Cortex-M3, docs/targets.md): the
/// same robot and parameters, but each tick holds one arm's IK (the arms take turns, each
/// command interpolated every tick toward its arm's latest answer) and a solve spends at
/// most kTiagoMcuIkWork work units per IK tick, a longer one continuing on the arm's next
/// IK tick. The worst tick is then bounded by the budget instead of by the search.
inline constexpr int kTiagoMcuIkWork = 4;
inline constexpr control::ControlParams kTiagoMcuParams = [] {
  control::ControlParams p = kTiagoParams;
  p.arm_ik_period_ticks = 2;
  p.arm_ik_work_per_tick = kTiagoMcuIkWork;
  return p;
}();

struct TiagoMcuProfile {
  static constexpr const RobotSpec& kSpec = kTiagoSpec;
  static constexpr control::ControlParams kParams = kTiagoMcuParams;
  template <class S>
  using ArmIk = kinematics::TiagoMcuArmIk<S>;
};

/// Unitree G1 upper body: no lift (the torso term of the damping rule never fires; the arm
/// term does), walking base as a planar velocity; S-R-S seed + DLS refinement.
struct G1Profile {
  static constexpr const RobotSpec& kSpec = kG1Spec;
  static constexpr control::ControlParams kParams{};
  template <class S>
  using ArmIk = kinematics::G1ArmIk<S>;
};

/// The exact S-R-S reference arms on a lift torso. Its lift travels 0..0.35 m like TIAGo's,
/// so it takes the same lift-joint threshold (0.12 m) for the torso damping term.
struct SrsProfile {
  static constexpr const RobotSpec& kSpec = kSrsSpec;
  static constexpr control::ControlParams kParams = kTiagoParams;
  template <class S>
  using ArmIk = kinematics::SrsArmIk<S>;
};

}  // namespace teleop::robots
