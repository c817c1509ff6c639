#pragma once
// The exact S-R-S reference arms on a lift torso: the profile the closed-form S-R-S solver
// is tested on.

#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/profiles/tiago_profile.hpp"
#include "firmware/robots/srs_reference.hpp"

namespace teleop::profiles {

/// Its lift travels 0..0.35 m like TIAGo's, so it takes the same lift-joint threshold
/// (0.12 m) for the torso damping term.
struct SrsProfile {
  static constexpr const char* kName = "srs";
  static constexpr const robots::RobotSpec& kSpec = robots::kSrsSpec;
  static constexpr control::ControlParams kDefaultParams = kTiagoParams;
  template <class S>
  using ArmIk = kinematics::SrsArmIk<S>;
};

}  // namespace teleop::profiles
