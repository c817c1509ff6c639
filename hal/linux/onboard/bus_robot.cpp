#include "hal/linux/onboard/bus_robot.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "firmware/io/status.hpp"
#include "firmware/measures/measures.hpp"
#include "hal/linux/onboard/log_thread.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/output_file.hpp"
#include "host_sim/run_report.hpp"
#include "host_sim/tick_log.hpp"

namespace teleop::onboard {

namespace {

class BusRobot final : public BusRobotView {
 public:
  BusRobot(std::unique_ptr<RobotBus> bus, const BusRobotOptions& o, const TickTimer& clock,
           std::unique_ptr<host_sim::Controller> core, const BusState& first)
      : bus_(std::move(bus)),
        o_(o),
        clock_(clock),
        core_(std::move(core)),
        dir_(o.out_dir + "/"),
        log_(dir_ + "log.csv"),
        log_thread_(log_),
        measures_(core_->period_s()),
        state_(first),
        timeout_ns_(static_cast<std::uint64_t>(std::llround(o.state_timeout_s * 1e9))),
        last_state_ns_(clock.now_ns()) {
    // A hold before the core's first tick holds the robot where it is, never at zero.
    last_.command = host_sim::hold_command(first.state, core_->spec());
    last_.record.command = last_.command;
  }

  bool log_ok() const { return log_.ok(); }

  bool tick(const io::OperatorInput<double>& in) override {
    const std::uint64_t now = clock_.now_ns();
    BusState s;
    bool fresh = take_new(s);
    if (!fresh && o_.lockstep) {
      // The sim clock: the robot answers each command with the state after it.
      const auto deadline = std::chrono::steady_clock::now() +
                            std::chrono::milliseconds(std::llround(o_.lockstep_wait_s * 1e3));
      while (!fresh && std::chrono::steady_clock::now() < deadline) {
        fresh = bus_->wait_state(std::chrono::duration_cast<std::chrono::milliseconds>(
                    deadline - std::chrono::steady_clock::now())) &&
                take_new(s);
      }
    }
    if (fresh) {
      state_ = s;
      last_state_ns_ = now;
    }
    ++counters_.ticks;
    const bool stale = now > last_state_ns_ && now - last_state_ns_ > timeout_ns_;
    if (stale) {
      hold();
    } else {
      run_core(in, now);
    }
    const double t = static_cast<double>(counters_.ticks) * core_->period_s();
    return (o_.seconds <= 0.0 || t < o_.seconds - 1e-9) && log_thread_.ok();
  }

  const io::Status<double>& status() const override { return status_; }
  bool base_stopped() const override {
    const io::BaseState<double>& b = state_.state.base;
    constexpr double kStill = 1e-3;  // [m/s], [rad/s]
    return lost_ || (std::fabs(b.vx_mps) < kStill && std::fabs(b.vy_mps) < kStill &&
                     std::fabs(b.wz_radps) < kStill);
  }
  double period_s() const override { return core_->period_s(); }
  const BusRobotCounters& counters() const override { return counters_; }
  bool lost() const override { return lost_; }
  const BusCommand& last_command() const override { return last_; }

  void set_frame_sink(hal::FrameMailbox* sink) override { bus_->set_frame_sink(sink); }

  std::string finish(const std::string& extra_json) override {
    bus_->flush();
    bus_->release();
    log_thread_.stop();
    if (!log_.close()) {
      return log_.error();
    }
    std::string j = "{\n";
    j += "  \"robot\": \"" + bus_->describe() + "\",\n";
    j += "  \"profile\": \"" + o_.profile + "\",\n";
    j += "  \"ticks\": " + std::to_string(counters_.ticks) + ",\n";
    j += "  \"robot_side\": {\n";
    j += "    \"held_ticks\": " + std::to_string(counters_.held_ticks) + ",\n";
    j += "    \"losses\": " + std::to_string(counters_.losses) + ",\n";
    j += "    \"resyncs\": " + std::to_string(counters_.resyncs) + ",\n";
    j += "    \"log_rows_dropped\": " + std::to_string(log_thread_.dropped()) + ",\n";
    j += "    \"states_received\": " + std::to_string(bus_->states_received()) + ",\n";
    j += "    \"states_refused\": " + std::to_string(bus_->states_refused()) + "\n";
    j += "  },\n";
    j += "  " + bus_->counters_json() + ",\n";
    j += host_sim::measures_members_json(measures_.result());
    j += "}\n";
    return host_sim::write_output_file(dir_ + "measures.json",
                                       host_sim::with_json_members(j, extra_json));
  }

 private:
  /// A state the bus has not delivered before: a repeat of the same stamp (a robot that
  /// publishes its state again unchanged) is not news. A smaller stamp is a restarted robot.
  bool take_new(BusState& s) {
    while (bus_->read_state(s)) {
      if (s.stamp_ns != state_.stamp_ns) {
        return true;
      }
    }
    return false;
  }

  void run_core(const io::OperatorInput<double>& in, std::uint64_t now) {
    if (lost_) {
      lost_ = false;
      core_->resync();
      ++counters_.resyncs;
    }
    const host_sim::ControlOutput out = core_->step(in, state_.state);
    status_ = out.status;
    last_.command = out.command;
    last_.record = out.record;
    last_.record.stages.tick_start_ns = now;
    last_.record.stages.command_ns = clock_.now_ns();
    last_.state_stamp_ns = state_.stamp_ns;
    last_.holding = false;
    bus_->post(last_);
    measures_.add(out.record);
    log_row();
  }

  /// The tick's row, to the log's thread (never waits; a full ring drops and counts it).
  void log_row() {
    (void)log_thread_.push(static_cast<double>(counters_.ticks - 1) * core_->period_s(),
                           last_.record, state_.state);
  }

  void hold() {
    if (!lost_) {
      lost_ = true;
      ++counters_.losses;
    }
    ++counters_.held_ticks;
    last_.command.base = io::BaseTwist<double>{};
    last_.record.command.base = io::BaseTwist<double>{};
    last_.record.input_flags |= io::kInputRobotLost;
    last_.holding = true;
    status_.input_flags |= io::kInputRobotLost;
    status_.damping_active = false;
    bus_->post(last_);
    // The log keeps every tick, held ones too (flagged, with the hold command).
    last_.record.tick = static_cast<std::uint32_t>(counters_.ticks - 1);
    log_row();
  }

  std::unique_ptr<RobotBus> bus_;
  BusRobotOptions o_;
  const TickTimer& clock_;
  std::unique_ptr<host_sim::Controller> core_;
  std::string dir_;
  host_sim::TickLog log_;
  TickLogThread log_thread_;
  measures::MeasuresAccumulator<double> measures_;
  BusState state_;
  std::uint64_t timeout_ns_;
  std::uint64_t last_state_ns_;
  bool lost_ = false;
  io::Status<double> status_{};
  BusCommand last_{};
  BusRobotCounters counters_{};
};

}  // namespace

std::unique_ptr<BusRobotView> make_bus_robot(std::unique_ptr<RobotBus> bus,
                                             const BusRobotOptions& o, const TickTimer& clock,
                                             std::string& error) {
  std::unique_ptr<host_sim::Controller> core =
      host_sim::make_core_controller(o.profile, o.params, 0.0);
  if (core == nullptr) {
    error = "unknown profile '" + o.profile + "'";
    return nullptr;
  }
  error = host_sim::create_output_dir(o.out_dir);
  if (!error.empty()) {
    return nullptr;
  }
  // The start-up check: the first state must be one the bus accepts (right robot, right
  // joints, finite values); a refused one is named.
  BusState first;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(std::llround(o.start_wait_s * 1e3));
  bool got = bus->read_state(first);
  while (!got && std::chrono::steady_clock::now() < deadline) {
    got = bus->wait_state(std::chrono::milliseconds(50)) && bus->read_state(first);
  }
  if (!got) {
    const std::string why = bus->refusal();
    char wait[32];
    std::snprintf(wait, sizeof wait, "%.1f", o.start_wait_s);
    error = why.empty() ? std::string("no state from the robot within ")
                              .append(wait)
                              .append(" s (")
                              .append(bus->describe())
                              .append(")")
                        : "refusing to command: " + why;
    return nullptr;
  }
  auto robot = std::make_unique<BusRobot>(std::move(bus), o, clock, std::move(core), first);
  if (!robot->log_ok()) {
    error = "cannot write " + o.out_dir + "/log.csv";
    return nullptr;
  }
  return robot;
}

}  // namespace teleop::onboard
