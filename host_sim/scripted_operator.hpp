#pragma once
// A scripted VR operator: a plan of phases, each a list of actions (drive the base, raise
// the torso, look at something, engage an arm, move a hand to a point, turn it, close or
// open the gripper, wait). The `sequential` strategy runs a phase's actions one at a time,
// one component at a time, the way a novice works; `coordinated` runs them together, so
// the same plan yields different measures. Every action is closed-loop on what a person
// watching would see (the robot, the objects, the GUI frame) and produces only what a VR
// rig produces: headset and controller poses in the OpenXR stage frame, buttons, pads.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "host_sim/operator.hpp"

namespace teleop::host_sim {

enum class Strategy { kSequential, kCoordinated };

/// A point in the world the operator aims at, re-evaluated every tick (objects move).
using TargetFn = std::function<Vec3(const Observation&)>;

/// The rig and what the operator is doing with it; shared by the actions of a plan.
struct OperatorContext;

/// One thing the operator does until it is done.
class Action {
 public:
  virtual ~Action() = default;
  /// Advances one tick; returns true when done.
  virtual bool step(OperatorContext& ctx) = 0;
  virtual std::string describe() const = 0;
};

using ActionPtr = std::unique_ptr<Action>;
using Phase = std::vector<ActionPtr>;
using Plan = std::vector<Phase>;

/// How the operator moves (a person's speeds).
struct OperatorStyle {
  double rig_rate_hz = 90.0;          ///< headset/controller sample rate (HTC Vive Pro 2)
  double hand_speed_mps = 0.25;       ///< controller speed when moving freely [m/s]
  double fine_speed_mps = 0.08;       ///< near an object [m/s]
  double reach_tolerance_m = 0.015;   ///< a hand is "there" within this [m]
  double drive_tolerance_m = 0.03;    ///< base position tolerance [m]
  double drive_tolerance_rad = 0.02;  ///< base yaw tolerance [rad]
  double action_timeout_s = 60.0;     ///< give up on an action after this [s]

  // What a person varies in (operator_population.hpp draws them); the defaults are the
  // two fixed scripted operators: no tremor, no overshoot, no delay, no distraction.
  double tremor_m = 0.0;    ///< physiological tremor amplitude of each hand [m]
  double tremor_hz = 9.0;   ///< its frequency [Hz]
  double overshoot = 0.0;   ///< a free reach first aims this share past the target
  double reaction_s = 0.0;  ///< delay before each action starts [s]
  /// Share of phases run with their actions together (0 sequential ... 1 coordinated);
  /// negative: the Strategy decides every phase.
  double overlap = -1.0;
  double distraction_per_min = 0.0;  ///< how often the person stops to attend elsewhere
  double distraction_s = 2.0;        ///< mean length of such a pause [s]
};

// Action builders. `side` is robots::kLeft or kRight.
ActionPtr engage(std::size_t side);
ActionPtr pause_arm(std::size_t side);
ActionPtr reach(std::size_t side, TargetFn target, bool fine = false);
/// Turns the hand about a base-frame axis by `angle_rad` at `rate_radps`, holding the hand
/// at `hold` meanwhile (e.g. the bottle's mouth over the mug); `until` may end it early.
ActionPtr rotate_hand(std::size_t side, const Vec3& axis_base, double angle_rad, double rate_radps,
                      TargetFn hold, std::function<bool(const Observation&)> until = {});
ActionPtr grip(std::size_t side, bool closed);
ActionPtr drive(double x_m, double y_m, double yaw_rad);
ActionPtr torso(double lift_m);
ActionPtr look_at(TargetFn target);
ActionPtr wait(double seconds);
/// A pause of a seeded random length in [min_s, max_s]: the laundry task's conversation.
ActionPtr converse(double min_s, double max_s);
ActionPtr home_arm(std::size_t side);

/// Targets.
TargetFn point(const Vec3& world);
/// The object's grasp point (handle `handle`, or its centre) plus a world offset [m].
TargetFn object_point(std::string name, const Vec3& offset = Vec3::Zero(), std::size_t handle = 0);

/// A uniform draw in (0, 1) from the raw generator (the same on every standard library).
double uniform(std::mt19937& rng);

class ScriptedOperator final : public Operator {
 public:
  ScriptedOperator(Plan plan, Strategy strategy, std::uint32_t seed, OperatorStyle style = {});
  ~ScriptedOperator() override;
  void sample(const Observation& obs, io::OperatorInput<double>& in) override;
  bool finished() const override;
  /// Actions that timed out (the script could not do what it meant to).
  int timeouts() const;
  /// What the operator is doing now (for the progress line and the GUI picture).
  std::string current() const;

 private:
  Vec3 tremor(std::size_t side, double t_s) const;

  std::unique_ptr<OperatorContext> ctx_;
  Plan plan_;
  Strategy strategy_;
  std::size_t phase_ = 0;
  std::vector<bool> done_;
  std::vector<double> started_s_;
  std::uint32_t last_frame_ = 0;
  bool phase_coordinated_ = false;  // this phase's actions run together
  bool phase_drawn_ = false;
  double distracted_until_s_ = -1.0;
  std::array<std::array<double, 3>, 2> tremor_phase_{};
};

}  // namespace teleop::host_sim
