#pragma once
// Which robot a scene is laid out for. TIAGo and G1 reach different places: TIAGo's
// shoulders sit 0.9..1.25 m up on a lift and its grasping point reaches 0.5..0.7 m ahead of
// the base centre; G1's sit fixed at 1.085 m and reach only 0.30..0.44 m ahead (0.48 m
// shoulder-to-grasp, the 0.3 m footprint in front). Every number a scene places by the
// robot's reach is written as the pair (TIAGo's, G1's) through `pick`, so both layouts read
// side by side; docs/host_sim.md gives G1's numbers and why. Any other profile gets TIAGo's.

#include <string>

#include "host_sim/robot_plant.hpp"

namespace teleop::host_sim {

class SceneFit {
 public:
  /// The layout for `profile` ("g1": G1's; anything else: TIAGo's).
  static SceneFit for_profile(const std::string& profile) { return SceneFit(profile == "g1"); }

  /// TIAGo's number, or G1's when laid out for G1.
  double pick(double tiago, double g1) const noexcept { return g1_ ? g1 : tiago; }
  Vec3 pick(const Vec3& tiago, const Vec3& g1) const noexcept { return g1_ ? g1 : tiago; }
  /// Whether the plans step the torso lift (G1 has none: its plans place things where its
  /// fixed shoulders reach instead).
  bool has_lift() const noexcept { return !g1_; }
  bool g1() const noexcept { return g1_; }

 private:
  explicit SceneFit(bool g1) : g1_(g1) {}
  bool g1_;
};

}  // namespace teleop::host_sim
