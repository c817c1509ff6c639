#pragma once
// Unitree G1 upper body: its spec, its arm IK (S-R-S seed + DLS refinement) and its
// default parameters.

#include "firmware/control/control_params.hpp"
#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/robots/g1.hpp"

namespace teleop::profiles {

/// No lift (the torso term of the damping rule never fires; the arm term does); the walking
/// base as a planar velocity. The paper's defaults (Table I) unchanged.
struct G1Profile {
  static constexpr const char* kName = "g1";
  static constexpr const robots::RobotSpec& kSpec = robots::kG1Spec;
  static constexpr control::ControlParams kDefaultParams{};
  template <class S>
  using ArmIk = kinematics::G1ArmIk<S>;
};

}  // namespace teleop::profiles
