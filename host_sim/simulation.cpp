#include "host_sim/simulation.hpp"

#include <cmath>
#include <random>

#include "hal/hal.hpp"
#include "hal/loop_driver.hpp"

namespace teleop::host_sim {

/// The host HAL: the operator's rig, the simulated robot's sensors and actuators, the GUI
/// and the log, each one call of the loop driver.
struct SimHal {
  Simulation& sim;

  std::uint64_t now_ns() const {
    return sim.stage_clock_ != nullptr ? sim.stage_clock_->now_ns()
                                       : static_cast<std::uint64_t>(std::llround(sim.t_s_ * 1e9));
  }

  void read_input(io::OperatorInput<double>& in) {
    sim.stages_.tick_start_ns = now_ns();
    sim.stages_.input_rx_ns =
        sim.stage_clock_ != nullptr ? sim.stage_clock_->input_rx_ns() : sim.stages_.tick_start_ns;
    const Observation obs{sim.t_s_, sim.plant_.get(), sim.objects_.get(), &sim.status_};
    sim.op_->sample(obs, sim.input_);
    in = sim.input_;
  }
  void read_state(io::RobotState<double>& st) { st = sim.plant_->state(); }
  void write_command(const io::Command<double>& c) {
    sim.stages_.command_ns = now_ns();
    // The robot moves for one period; the objects follow the grippers and the base.
    const double t_next = static_cast<double>(sim.ticks_ + 1) * sim.dt_s_;
    sim.plant_->step(c, sim.dt_s_, t_next);
    sim.objects_->update(*sim.plant_, c, sim.dt_s_);
    sim.last_command_ = c;
  }
  void publish_status(const io::Status<double>& s) { sim.status_ = s; }
  void log_record(const io::TickRecord<double>& r) {
    sim.measures_.add(r);
    if (sim.log_ != nullptr) {
      io::TickRecord<double> stamped = r;
      stamped.stages = sim.stages_;
      sim.log_->write(static_cast<double>(sim.ticks_) * sim.dt_s_, stamped, sim.plant_->state(),
                      sim.errors().total());
    }
  }
};
static_assert(hal::Hal<SimHal, double>);

namespace {
/// The loop driver wants a core type with a Scalar and step(); Controller is one at run time.
struct ControllerRef {
  using Scalar = double;
  Controller& c;
  ControlOutput step(const io::OperatorInput<double>& in, const io::RobotState<double>& st) {
    return c.step(in, st);
  }
};
}  // namespace

SceneLayout jittered_layout(const SceneLayout& layout, std::uint32_t seed) {
  SceneLayout out = layout;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-0.004, 0.004);  // [m]
  for (ObjectSpec& o : out.objects) {
    o.x_m += d(rng);
    o.y_m += d(rng);
  }
  return out;
}

Simulation::Simulation(const Scene& scene, std::unique_ptr<Controller> controller,
                       std::unique_ptr<Operator> op, const RunOptions& options)
    : scene_(scene),
      layout_(jittered_layout(scene.layout, options.seed)),
      controller_(std::move(controller)),
      op_(std::move(op)),
      options_(options),
      dt_s_(controller_->period_s()),
      duration_s_(options.seconds > 0.0 ? options.seconds : scene.max_seconds),
      plant_(std::make_unique<RobotPlant>(controller_->spec(), layout_, LidarConfig{})),
      objects_(std::make_unique<ObjectWorld>(layout_)),
      measures_(controller_->period_s()) {
  path_.push_back({layout_.base_x_m, layout_.base_y_m});
}

Simulation::~Simulation() = default;

TaskErrors Simulation::errors() const {
  TaskErrors e = objects_->errors();
  e.collisions = plant_->world().collisions();
  return e;
}

bool Simulation::step() {
  if (t_s_ >= duration_s_ - 1e-9) {
    return false;
  }
  SimHal hal{*this};
  ControllerRef core{*controller_};
  hal::run_ticks(core, hal, 1);
  ++ticks_;
  t_s_ = static_cast<double>(ticks_) * dt_s_;
  if (ticks_ % 50 == 0) {
    const PlanarState b = plant_->world().base();
    path_.push_back({b.x_m, b.y_m});
  }
  if (!success_ && scene_.success && scene_.success(SceneView{*objects_, *plant_, t_s_})) {
    success_ = true;
    success_t_s_ = t_s_;
  }
  // Over when the operator has finished (and the scene is done, or never will be by it).
  if (options_.end_on_success && op_->finished()) {
    settled_s_ += dt_s_;
    if (settled_s_ >= options_.end_grace_s) {
      return false;
    }
  }
  return t_s_ < duration_s_ - 1e-9;
}

void Simulation::run(const std::function<void(double)>& on_tick) {
  while (step()) {
    if (on_tick) {
      on_tick(t_s_);
    }
  }
}

}  // namespace teleop::host_sim
