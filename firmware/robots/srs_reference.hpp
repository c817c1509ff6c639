#pragma once
// The S-R-S reference robot: two KUKA LBR iiwa 14 R820-like arms (exactly spherical shoulder
// and wrist) mounted left and right on a lift torso, with a TIAGo-like head, lift and omni
// base so that the whole control core runs on it. It exists to exercise the exact closed
// form (srs_ik.hpp); numbers and sources in docs/robots.md.

#include "firmware/robots/robot_spec.hpp"

namespace teleop::robots {

namespace srs_detail {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kHalfPi = kPi / 2.0;
inline constexpr double deg(double d) {
  return d * kPi / 180.0;
}

/// iiwa14 link lengths [m]: base-shoulder, shoulder-elbow, elbow-wrist, wrist-flange.
inline constexpr double kDbs = 0.36;
inline constexpr double kDse = 0.42;
inline constexpr double kDew = 0.40;
inline constexpr double kDwf = 0.126;
/// Flange to grasping point of the reference gripper [m] (our choice).
inline constexpr double kTool = 0.10;
/// Soft limits 2 deg inside the datasheet's hard limits (our choice, as iiwa_stack does).
inline constexpr double kSoft = deg(2.0);

// Axes z, y, z, -y, z, y, z in frames that are translated only: joint i's frame at q = 0 is
// parallel to the mount, so the chain reads like the iiwa's DH table.
constexpr ArmSpec make_arm(math::OriginSpec mount) {
  return ArmSpec{
      {{
          {"a1", mount, {0, 0, 1}, deg(-170), deg(170), kSoft, deg(85)},
          {"a2", {{0, 0, kDbs}, {0, 0, 0}}, {0, 1, 0}, deg(-120), deg(120), kSoft, deg(85)},
          {"a3", {{0, 0, 0}, {0, 0, 0}}, {0, 0, 1}, deg(-170), deg(170), kSoft, deg(100)},
          {"a4", {{0, 0, kDse}, {0, 0, 0}}, {0, -1, 0}, deg(-120), deg(120), kSoft, deg(75)},
          {"a5", {{0, 0, 0}, {0, 0, 0}}, {0, 0, 1}, deg(-170), deg(170), kSoft, deg(130)},
          {"a6", {{0, 0, kDew}, {0, 0, 0}}, {0, 1, 0}, deg(-120), deg(120), kSoft, deg(135)},
          {"a7", {{0, 0, 0}, {0, 0, 0}}, {0, 0, 1}, deg(-175), deg(175), kSoft, deg(135)},
      }},
      {{0, 0, kDwf + kTool}, {0, 0, 0}},
  };
}
}  // namespace srs_detail

/// Mounts: joint 1's axis points outward (+y left, -y right) from the torso link's sides,
/// 0.15 m from its centre, with joint 2's axis horizontal (forward for the left arm) so that
/// the arm can hang down. See docs/robots.md.
inline constexpr RobotSpec kSrsSpec{
    "srs_reference",
    {srs_detail::make_arm({{0.0, 0.15, 0.0}, {0, -srs_detail::kHalfPi, -srs_detail::kHalfPi}}),
     srs_detail::make_arm({{0.0, -0.15, 0.0}, {0, -srs_detail::kHalfPi, srs_detail::kHalfPi}})},
    // Home: upper arm down, elbow bent 90 deg so the forearm points forward, wrist bent
    // 0.4 rad so that the home pose is away from the wrist singularity (q6 = 0).
    {{{0.0, -srs_detail::kHalfPi, srs_detail::kHalfPi, -srs_detail::kHalfPi, 0.0, 0.4, 0.0},
      {0.0, -srs_detail::kHalfPi, -srs_detail::kHalfPi, -srs_detail::kHalfPi, 0.0, 0.4, 0.0}}},
    {{{0.10, 0, 0.30}, {0, 0, 0}},
     {{0.0, 0, 0.10}, {srs_detail::kHalfPi, 0, 0}},
     srs_detail::deg(-75.0) + 0.07,
     srs_detail::deg(75.0) - 0.07,
     srs_detail::deg(-60.0) + 0.07,
     srs_detail::deg(45.0) - 0.07,
     3.0},
    {true, {{0.0, 0, 0.80}, {0, 0, 0}}, 0.0, 0.35, 0.07},
    {true, 0.3, 0.3, 0.5, 0.5, 1.0, 0.35},
    {0.09, 0.1},
};

}  // namespace teleop::robots
