#pragma once
// What a robot profile provides to Core<S, Profile>: the robot's spec, the loop's default
// parameters for it, and its arm IK solver as a template on the scalar. Profiles live in
// firmware/profiles; a wrong one fails here, by name.

#include <concepts>

#include "firmware/control/arm_ik_concept.hpp"
#include "firmware/control/control_param_table.hpp"
#include "firmware/control/control_params.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::control {

template <class P, class S>
concept RobotProfile = requires {
  { P::kName } -> std::convertible_to<const char*>;
  { P::kSpec } -> std::convertible_to<const robots::RobotSpec&>;
  { P::kDefaultParams } -> std::convertible_to<ControlParams>;
  typename P::template ArmIk<S>;
}
&&ArmIk<typename P::template ArmIk<S>, S>&& validate_params(P::kDefaultParams).ok();

}  // namespace teleop::control
