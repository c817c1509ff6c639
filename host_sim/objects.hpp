#pragma once
// The objects of a scene with 3D poses, and the rules that move them: a closed gripper
// within capture distance grasps; opening releases onto whatever is below (basket, pocket,
// shelf level, table, or the floor, which is an error); an empty gripper or the base that
// pushes an object faster than the knock speed knocks it over; the bottle pours its blocks
// when tilted past a threshold, into the mug when it is below, else they are spills.

#include <array>
#include <string>
#include <vector>

#include "firmware/io/command.hpp"
#include "host_sim/robot_plant.hpp"
#include "host_sim/scene_layout.hpp"
#include "host_sim/task_errors.hpp"

namespace teleop::host_sim {

/// Thresholds of the object rules; defaults chosen for a tabletop scale (docs/host_sim.md).
struct ObjectRules {
  double capture_distance_m = 0.05;    ///< grasp point within this of a handle grasps
  double near_miss_distance_m = 0.12;  ///< closing within this but outside capture: failed grasp
  double knock_speed_mps = 0.35;       ///< pushing faster than this knocks an object over
  double pour_tilt_rad = 1.4;          ///< bottle axis this far from vertical pours (~80 deg)
  double pour_interval_s = 0.25;       ///< one block leaves per interval while pouring
  double max_drop_m = 0.35;            ///< a support further below than this is not "below"
  double base_height_m = 0.35;         ///< objects whose bottom is lower can touch the base
};

/// Where an object is.
enum class Where {
  kResting,       ///< on a furniture level (support = furniture name and level)
  kHeld,          ///< in one or both grippers
  kInBasket,      ///< inside a basket object (support = its name)
  kInReceptacle,  ///< in a fixed receptacle (support = its name)
  kOnFloor,       ///< dropped
  kKnocked,       ///< knocked over: no longer usable
};

struct ObjectState {
  ObjectSpec spec;
  Vec3 position = Vec3::Zero();                                  ///< centre, world [m]
  math::Mat3<double> rotation = math::Mat3<double>::Identity();  ///< object frame, world
  Where where = Where::kResting;
  std::string support;                   ///< what it rests on or in
  int support_level = 0;                 ///< furniture level index
  std::array<bool, 2> held_by{};         ///< gripper [left, right] holds a handle
  std::array<Pose3, 2> grip_offset{};    ///< object in the gripper frame at grasp
  int container = -1;                    ///< basket/mug object index when inside
  Vec3 container_offset = Vec3::Zero();  ///< position relative to the container
  int blocks = 0;                        ///< bottle: left inside; mug: caught
  double max_tilt_rad = 0.0;             ///< largest tilt while held [rad]

  bool lifted() const noexcept { return where == Where::kHeld; }
  int holders() const noexcept { return int(held_by[0]) + int(held_by[1]); }
};

/// Tilt of an object's axis from vertical [rad].
double tilt_rad(const ObjectState& o);

class ObjectWorld {
 public:
  ObjectWorld(const SceneLayout& layout, const ObjectRules& rules = {});

  /// Applies the rules after the plant moved this tick. `cmd` gives the gripper commands
  /// (their edges grasp and release); dt [s] for the pour rate.
  void update(RobotPlant& plant, const io::Command<double>& cmd, double dt_s);

  const std::vector<ObjectState>& objects() const noexcept { return objects_; }
  const ObjectState* find(const std::string& name) const;
  int index_of(const std::string& name) const;
  const TaskErrors& errors() const noexcept { return errors_; }
  /// Index of the object gripper `side` holds, or -1.
  int held_object(std::size_t side) const;
  const ObjectRules& rules() const noexcept { return rules_; }
  const SceneLayout& layout() const noexcept { return layout_; }

 private:
  void try_grasp(RobotPlant& plant, std::size_t side);
  /// Puts a free object onto what is below it; `settle` keeps the height it was placed at
  /// (scene set-up: a rag lying on top of a jar stays on top).
  void release(std::size_t index, bool settle = false);
  void follow_holders(const RobotPlant& plant);
  void check_knocks(const RobotPlant& plant);
  void pour(double dt_s);

  SceneLayout layout_;
  ObjectRules rules_;
  std::vector<ObjectState> objects_;
  TaskErrors errors_;
  std::array<bool, 2> was_closed_{};
  double pour_clock_s_ = 0.0;
};

}  // namespace teleop::host_sim
