#include "host_sim/serve_run.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>

#include "host_sim/controller.hpp"
#include "host_sim/output_file.hpp"
#include "host_sim/render.hpp"
#include "host_sim/run_report.hpp"
#include "host_sim/scene.hpp"
#include "host_sim/serve_factory.hpp"
#include "host_sim/simulation.hpp"
#include "host_sim/tick_log.hpp"

namespace teleop::host_sim {

namespace {

volatile std::sig_atomic_t g_serve_signal = 0;
void on_serve_signal(int sig) {
  g_serve_signal = sig;
}

/// The robot's operator is on the other side of the middleware: nothing to sample here.
class NoOperator final : public Operator {
 public:
  void sample(const Observation& /*obs*/, io::OperatorInput<double>& /*in*/) override {}
  bool finished() const override { return false; }
};

/// The core as the served robot sees it: whatever arrives on the middleware. Each step
/// publishes the state the core should use, then takes the commands that answer it.
class ServedController final : public Controller {
 public:
  ServedController(ServeBus& bus, std::unique_ptr<Controller> reference, bool lockstep,
                   double idle_timeout_s)
      : bus_(bus),
        reference_(std::move(reference)),
        period_ns_(static_cast<std::uint64_t>(std::llround(reference_->period_s() * 1e9))),
        lockstep_(lockstep),
        idle_ms_(std::llround(idle_timeout_s * 1e3)) {}

  ControlOutput step(const io::OperatorInput<double>& /*in*/,
                     const io::RobotState<double>& state) override {
    const std::uint64_t res = bus_.stamp_resolution_ns();
    const std::uint64_t stamp = ticks_ * period_ns_ / res * res;
    if (ticks_ == 0) {
      command_ = hold_command(
          state, reference_->spec());  // until a command arrives the robot stays where it is
    }
    ++ticks_;
    bus_.publish_state(state, stamp);
    ServedTick t;
    bool have = false;
    if (lockstep_) {
      have = await(state, stamp, t);
    } else {
      while (bus_.take_tick(t)) {
        have = true;  // the newest
      }
    }
    (void)bus_.take_command(command_);
    if (have) {
      record_ = t.record;
      ++answered_;
    } else {
      // No answer this tick: the world kept the last command; the record says so.
      record_.command = command_;
      ++unanswered_;
    }
    return ControlOutput{command_, io::Status<double>{}, record_};
  }
  double period_s() const override { return reference_->period_s(); }
  const robots::RobotSpec& spec() const override { return reference_->spec(); }
  const control::ControlParams& params() const override { return reference_->params(); }
  void resync() override {}

  bool idle() const noexcept { return idle_; }
  std::uint64_t answered() const noexcept { return answered_; }
  std::uint64_t unanswered() const noexcept { return unanswered_; }

 private:
  /// Lockstep: the tick record that answers the state stamped `stamp`. The state is
  /// announced again every 100 ms while nothing answers (a robot side starting late, or a
  /// best-effort sample lost).
  bool await(const io::RobotState<double>& state, std::uint64_t stamp, ServedTick& t) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(idle_ms_);
    for (;;) {
      while (bus_.take_tick(t)) {
        if (t.state_stamp_ns == stamp) {
          return true;
        }
      }
      if (g_serve_signal != 0 || std::chrono::steady_clock::now() >= deadline) {
        idle_ = g_serve_signal == 0;
        return false;
      }
      if (!bus_.wait_tick(std::chrono::milliseconds(100))) {
        bus_.publish_state(state, stamp);
      }
    }
  }

  ServeBus& bus_;
  std::unique_ptr<Controller> reference_;  ///< the profile's spec, period and parameters
  std::uint64_t period_ns_;
  bool lockstep_;
  long long idle_ms_;
  std::uint64_t ticks_ = 0;
  io::Command<double> command_{};
  io::TickRecord<double> record_{};
  bool idle_ = false;
  std::uint64_t answered_ = 0;
  std::uint64_t unanswered_ = 0;
};

/// Absolute deadlines on CLOCK_MONOTONIC, as the robot's own controllers keep time.
class WallPacer {
 public:
  explicit WallPacer(double period_s)
      : period_ns_(static_cast<std::int64_t>(std::llround(period_s * 1e9))) {
    ::clock_gettime(CLOCK_MONOTONIC, &next_);
  }
  void wait() {
    next_.tv_nsec += period_ns_;
    while (next_.tv_nsec >= 1000000000L) {
      next_.tv_nsec -= 1000000000L;
      ++next_.tv_sec;
    }
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
    }
  }

 private:
  std::int64_t period_ns_;
  timespec next_{};
};

std::unique_ptr<ServeBus> make_bus(const std::string& robot, const dds::BusConfig& bc,
                                   std::string& error) {
  if (robot == "ros2") {
    return make_ros2_serve_bus(bc, error);
  }
  if (robot == "unitree") {
    return make_unitree_serve_bus(bc, error);
  }
  error = "unknown --serve '" + robot + "' (ros2 or unitree)";
  return nullptr;
}

}  // namespace

int run_serve(const ServeOptions& o, std::ostream& out, std::ostream& err) {
  const Scene* scene = find_scene(o.scene.empty() ? default_scene_name() : o.scene, o.profile);
  if (scene == nullptr) {
    err << "host_sim: unknown scene '" << o.scene << "'\n";
    return 2;
  }
  std::unique_ptr<Controller> reference = make_core_controller(o.profile, o.params, 0.0);
  if (reference == nullptr) {
    err << "host_sim: unknown profile '" << o.profile << "'\n";
    return 2;
  }
  const std::string made = create_output_dir(o.out_dir);
  if (!made.empty()) {
    err << "host_sim: " << made << "\n";
    return 1;
  }
  const std::string dir = o.out_dir + "/";
  TickLog log(dir + "log.csv");
  if (!log.ok()) {
    err << "host_sim: " << log.error() << "\n";
    return 1;
  }
  dds::BusConfig bc = o.bus;
  bc.profile = o.profile;
  bc.period_s = reference->period_s();
  std::string error;
  std::unique_ptr<ServeBus> bus = make_bus(o.robot, bc, error);
  if (bus == nullptr) {
    err << "host_sim: " << error << "\n";
    return error.rfind("cannot", 0) == 0 ? 1 : 2;
  }
  if (o.lockstep && static_cast<double>(bus->stamp_resolution_ns()) * 1e-9 > bc.period_s) {
    // Two ticks would share a stamp, and the core's answers could not name their state.
    err << "host_sim: --clock sim needs a tick period of at least "
        << bus->stamp_resolution_ns() / 1000000U << " ms on --serve " << o.robot << "\n";
    return 2;
  }
  auto served =
      std::make_unique<ServedController>(*bus, std::move(reference), o.lockstep, o.idle_timeout_s);
  ServedController* view = served.get();
  RunOptions ro;
  ro.seconds = o.seconds;
  ro.seed = o.seed;
  ro.end_on_success = false;  // the operator, on the other side, decides
  Simulation sim(*scene, std::move(served), std::make_unique<NoOperator>(), ro);
  sim.set_log(&log);

  g_serve_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_serve_signal;
  struct sigaction old_int {
  }, old_term{};
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  out << "host_sim: serving " << bus->describe() << " (" << (o.lockstep ? "sim" : "wall")
      << " clock, scene " << scene->name << ")\n"
      << std::flush;
  if (o.camera_hz > 0.0 && !bus->has_camera()) {
    err << "host_sim: --camera: --serve " << o.robot << " has no camera topic here\n";
    return 2;
  }
  // The top-down view every this many ticks, on simulated time (so a sim-clock run is the
  // same whatever the machine's speed).
  const std::uint64_t camera_every =
      o.camera_hz > 0.0
          ? std::max<std::uint64_t>(
                1, static_cast<std::uint64_t>(std::llround(1.0 / (o.camera_hz * view->period_s()))))
          : 0;
  std::uint64_t steps = 0;
  WallPacer pacer(view->period_s());
  std::string ended = "time cap";
  for (;;) {
    if (g_serve_signal != 0) {
      ended = "signal";
      break;
    }
    if (!sim.step() || !log.ok()) {
      break;
    }
    if (view->idle()) {
      ended = "idle timeout (no core answered)";
      break;
    }
    ++steps;
    if (camera_every != 0 && steps % camera_every == 0) {
      const auto stamp = static_cast<std::uint64_t>(
          std::llround(static_cast<double>(steps) * view->period_s() * 1e9));
      (void)bus->publish_camera(topdown_png(sim), stamp);
    }
    if (!o.lockstep) {
      pacer.wait();
    }
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  if (!log.close()) {
    err << "host_sim: " << log.error() << "\n";
    return 1;
  }
  const RunInfo info{scene->name, "served:" + o.robot, o.profile, o.seed};
  const std::string report =
      with_json_members(measures_json(sim, info),
                        "  \"served\": {\"answered_ticks\": " + std::to_string(view->answered()) +
                            ", \"unanswered_ticks\": " + std::to_string(view->unanswered()) + "}");
  std::string failed = write_output_file(dir + "measures.json", report);
  if (failed.empty()) {
    const std::string png = topdown_png(sim);
    failed = png.empty() ? output_error(dir + "topdown.png", "cairo could not draw the picture")
                         : write_output_file(dir + "topdown.png", png);
  }
  release_render_caches();
  if (!failed.empty()) {
    err << "host_sim: " << failed << "\n";
    return 1;
  }
  out << "host_sim: ended by " << ended << "\n" << summary_text(sim, info);
  out << "  outputs        " << dir << "{log.csv,measures.json,topdown.png}\n";
  return 0;
}

}  // namespace teleop::host_sim
