#include "hal/linux/onboard/sim_robot.hpp"

#include <cmath>

#include "host_sim/controller.hpp"
#include "host_sim/operator.hpp"
#include "host_sim/output_file.hpp"
#if TELEOP_ONBOARD_PICTURES
#include "host_sim/render.hpp"
#endif
#include "host_sim/run_report.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/tick_log.hpp"

namespace teleop::onboard {

namespace {

/// The network as a host_sim operator: the sample is whatever the loop handed in this tick.
class LinkOperator final : public host_sim::Operator {
 public:
  void set(const io::OperatorInput<double>& in) noexcept { in_ = in; }
  void sample(const host_sim::Observation& /*obs*/, io::OperatorInput<double>& in) override {
    in = in_;
  }
  bool finished() const override { return false; }  // a person decides, not a script

 private:
  io::OperatorInput<double> in_{};
};

class SimRobot final : public SimRobotView {
 public:
  SimRobot(const host_sim::Scene& scene, const SimRobotOptions& o, std::unique_ptr<LinkOperator> op,
           LinkOperator* op_view)
      : info_{scene.name, o.op_label, o.profile, o.seed},
        dir_(o.out_dir + "/"),
        log_(dir_ + "log.csv"),
        op_(op_view),
        sim_(scene, host_sim::make_core_controller(o.profile, o.params, scene.time_limit_s),
             std::move(op), run_options(o)) {
    sim_.set_log(&log_);
  }

  bool log_ok() const noexcept { return log_.ok(); }

  bool tick(const io::OperatorInput<double>& in) override {
    op_->set(in);
    // A log that cannot be written ends the run (finish() reports it): the rest would be
    // lost too.
    return sim_.step() && log_.ok();
  }
  const io::Status<double>& status() const override { return sim_.status(); }
  bool base_stopped() const override {
    const io::BaseState<double> b = sim_.plant().state().base;
    constexpr double kStill = 1e-3;  // [m/s], [rad/s]
    return std::fabs(b.vx_mps) < kStill && std::fabs(b.vy_mps) < kStill &&
           std::fabs(b.wz_radps) < kStill;
  }
  double period_s() const override { return sim_.controller().period_s(); }
  const host_sim::Simulation& simulation() const override { return sim_; }
  void set_stage_clock(const host_sim::StageClock* clock) override { sim_.set_stage_clock(clock); }

  std::string finish(const std::string& extra_json) override {
    if (!log_.close()) {
      return log_.error();
    }
    const std::string report =
        host_sim::with_json_members(host_sim::measures_json(sim_, info_), extra_json);
    std::string failed = host_sim::write_output_file(dir_ + "measures.json", report);
#if TELEOP_ONBOARD_PICTURES
    const auto picture = [](const std::string& path, const std::string& png) {
      return png.empty() ? host_sim::output_error(path, "cairo could not draw the picture")
                         : host_sim::write_output_file(path, png);
    };
    if (failed.empty()) {
      failed = picture(dir_ + "topdown.png", host_sim::topdown_png(sim_));
    }
    if (failed.empty()) {
      failed = picture(dir_ + "gui.png", host_sim::gui_png(sim_));
    }
    host_sim::release_render_caches();  // fontconfig's caches: nothing left at exit
#endif
    return failed;
  }

 private:
  static host_sim::RunOptions run_options(const SimRobotOptions& o) {
    host_sim::RunOptions ro;
    ro.seconds = o.seconds;
    ro.seed = o.seed;
    ro.end_on_success = false;  // the operator ends the run, or the time cap
    return ro;
  }

  host_sim::RunInfo info_;
  std::string dir_;
  host_sim::TickLog log_;
  LinkOperator* op_;
  host_sim::Simulation sim_;
};

}  // namespace

std::unique_ptr<SimRobotView> make_sim_robot(const SimRobotOptions& o, std::string& error) {
  const host_sim::Scene* scene =
      host_sim::find_scene(o.scene.empty() ? host_sim::default_scene_name() : o.scene, o.profile);
  if (scene == nullptr) {
    error = "unknown scene '" + o.scene + "' (host_sim --list shows them)";
    return nullptr;
  }
  if (!host_sim::default_params(o.profile)) {
    error = "unknown profile '" + o.profile + "'";
    return nullptr;
  }
  error = host_sim::create_output_dir(o.out_dir);
  if (!error.empty()) {
    return nullptr;
  }
  auto op = std::make_unique<LinkOperator>();
  LinkOperator* view = op.get();
  auto robot = std::make_unique<SimRobot>(*scene, o, std::move(op), view);
  if (!robot->log_ok()) {
    error = "cannot write " + o.out_dir + "/log.csv";
    return nullptr;
  }
  return robot;
}

}  // namespace teleop::onboard
