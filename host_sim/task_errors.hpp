#pragma once
// The errors the paper counts for each task (its Measures section, "task-related").

namespace teleop::host_sim {

struct TaskErrors {
  int collisions = 0;       ///< base contacts begun with walls or furniture
  int knocked_over = 0;     ///< objects pushed over by the base or an empty gripper
  int spills = 0;           ///< blocks poured anywhere but into the mug
  int failed_grasps = 0;    ///< gripper closed near an object but not on it
  int failed_releases = 0;  ///< object released where nothing catches it (the floor)

  int total() const noexcept {
    return collisions + knocked_over + spills + failed_grasps + failed_releases;
  }
};

}  // namespace teleop::host_sim
