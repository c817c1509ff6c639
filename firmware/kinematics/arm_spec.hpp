#pragma once
// The arm every solver serves: a 7-joint serial chain. Robots describe their arms with this
// type (ArmSpec is the same), so the solvers need nothing from the robot layer.

#include <cstddef>

#include "firmware/kinematics/chain.hpp"

namespace teleop::kinematics {

inline constexpr std::size_t kArmJoints = 7;

using ArmSpec = ChainSpec<kArmJoints>;

}  // namespace teleop::kinematics
