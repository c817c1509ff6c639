#pragma once
// Every robot profile: a spec (geometry and limits), the arm IK type and the loop's default
// parameters, bound together. control::Core<S, Profile> reads exactly these
// (control::RobotProfile states them). kinematics::DlsArmIk (the same API, numerical)
// stays available for a new robot until its analytic solver exists (docs/porting.md).

#include "firmware/profiles/g1_profile.hpp"
#include "firmware/profiles/srs_profile.hpp"
#include "firmware/profiles/tiago_profile.hpp"
