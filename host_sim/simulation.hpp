#pragma once
// One run: a scene, the control core, the simulated robot and an operator, tick by tick.
// The simulator is the host implementation of the HAL (SimHal below satisfies hal::Hal),
// and each tick is hal::run_ticks(core, hal, 1), the same driver a robot runs.

#include <cstdint>
#include <memory>
#include <vector>

#include "firmware/measures/measures.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/objects.hpp"
#include "host_sim/operator.hpp"
#include "host_sim/robot_plant.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/tick_log.hpp"

namespace teleop::host_sim {

/// Where the stage times of each tick's record come from (io::StageTimes): the onboard
/// program's clock and link. Without one, all three are the tick's simulated time.
class StageClock {
 public:
  virtual ~StageClock() = default;
  virtual std::uint64_t now_ns() const = 0;
  /// When the input the tick uses was received.
  virtual std::uint64_t input_rx_ns() const = 0;
};

struct RunOptions {
  double seconds = 0.0;        ///< run length cap [s]; 0 = the scene's max_seconds
  std::uint32_t seed = 1;      ///< object placement jitter and operator randomness
  double end_grace_s = 1.0;    ///< keep running this long after success and the script end
  bool end_on_success = true;  ///< stop once the scene is done and the operator finished
};

class Simulation {
 public:
  Simulation(const Scene& scene, std::unique_ptr<Controller> controller,
             std::unique_ptr<Operator> op, const RunOptions& options);
  ~Simulation();

  /// Writes every tick to `log` from now on (not owned; nullptr stops logging).
  void set_log(TickLog* log) { log_ = log; }
  /// Takes each tick's stage times from `clock` from now on (not owned; nullptr: the
  /// simulated time).
  void set_stage_clock(const StageClock* clock) { stage_clock_ = clock; }
  /// One tick. Returns false when the run is over (time cap, or done and settled).
  bool step();
  /// Runs to the end; `on_tick` (may be empty) is called after every tick with t [s].
  void run(const std::function<void(double)>& on_tick = {});

  double t_s() const noexcept { return t_s_; }
  double duration_s() const noexcept { return duration_s_; }
  bool success() const noexcept { return success_; }
  /// Time at which the success criterion first held [s]; the run time when it never did.
  double task_time_s() const noexcept { return success_ ? success_t_s_ : t_s_; }
  TaskErrors errors() const;
  measures::Measures measures() const { return measures_.result(); }
  const RobotPlant& plant() const { return *plant_; }
  const ObjectWorld& objects() const { return *objects_; }
  const io::Status<double>& status() const noexcept { return status_; }
  const Scene& scene() const noexcept { return scene_; }
  const Operator& op() const noexcept { return *op_; }
  const Controller& controller() const noexcept { return *controller_; }
  /// Base positions every 0.1 s, for the top-down picture [m].
  const std::vector<Vec2d>& path() const noexcept { return path_; }

 private:
  friend struct SimHal;
  const Scene& scene_;
  SceneLayout layout_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Operator> op_;
  RunOptions options_;
  double dt_s_;
  double duration_s_;
  std::unique_ptr<RobotPlant> plant_;
  std::unique_ptr<ObjectWorld> objects_;
  measures::MeasuresAccumulator<double> measures_;
  io::OperatorInput<double> input_{};
  io::Status<double> status_{};
  io::Command<double> last_command_{};
  TickLog* log_ = nullptr;
  const StageClock* stage_clock_ = nullptr;
  io::StageTimes stages_{};
  std::uint64_t ticks_ = 0;
  double t_s_ = 0.0;
  bool success_ = false;
  double success_t_s_ = 0.0;
  double settled_s_ = 0.0;
  std::vector<Vec2d> path_;
};

/// Applies the seed's placement jitter (a few millimetres) to the scene's objects.
SceneLayout jittered_layout(const SceneLayout& layout, std::uint32_t seed);

}  // namespace teleop::host_sim
