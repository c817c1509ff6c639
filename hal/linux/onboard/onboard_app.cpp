#include "hal/linux/onboard/onboard_app.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <ostream>

#include "hal/dds/bus_config.hpp"
#include "hal/dds/pi_mutex.hpp"
#include "hal/linux/key_file.hpp"
#include "hal/linux/onboard/bus_factory.hpp"
#include "hal/linux/onboard/bus_robot.hpp"
#include "hal/linux/onboard/link_report.hpp"
#include "hal/linux/onboard/onboard_loop.hpp"
#include "hal/linux/onboard/onboard_options.hpp"
#if defined(TELEOP_ONBOARD_PAGE)
#include "hal/linux/onboard/operator_page_server.hpp"
#include "hal/linux/onboard/page_report.hpp"
#endif
#include "hal/linux/onboard/realtime.hpp"
#include "hal/linux/onboard/sim_robot.hpp"
#include "hal/linux/operator_link.hpp"
#include "hal/linux/random.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "host_sim/cli.hpp"
#include "host_sim/controller.hpp"

namespace teleop::onboard {

namespace {

// Set by the signal handler only; the loop reads it once per tick.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
}

/// Installs the SIGINT/SIGTERM handlers for the run and restores the previous ones after.
class SignalScope {
 public:
  SignalScope() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

using Link = hal::OperatorLink<double, hal::SodiumHmac128>;

/// How long after a stop request the loop waits for the base to come to rest [s]: the
/// base's hard deceleration brings it from full speed to zero well within this.
constexpr double kStopGraceS = 3.0;

std::string us(std::uint64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", static_cast<double>(ns) / 1000.0);
  return b;
}

std::string loop_json(const LoopReport& r) {
  std::string j = "  \"loop\": {\n";
  j.append("    \"ticks\": ").append(std::to_string(r.ticks)).append(",\n");
  j.append("    \"overruns\": ").append(std::to_string(r.overruns)).append(",\n");
  j.append("    \"jitter_p50_us\": ").append(us(r.jitter.quantile_ns(0.5))).append(",\n");
  j.append("    \"jitter_p99_us\": ").append(us(r.jitter.quantile_ns(0.99))).append(",\n");
  j.append("    \"jitter_max_us\": ").append(us(r.jitter.max_ns())).append(",\n");
  j.append("    \"latency_p50_us\": ").append(us(r.latency.quantile_ns(0.5))).append(",\n");
  j.append("    \"latency_p99_us\": ").append(us(r.latency.quantile_ns(0.99))).append(",\n");
  j.append("    \"latency_max_us\": ").append(us(r.latency.max_ns())).append("\n");
  j.append("  }");
  return j;
}

std::string loop_summary(const LoopReport& r) {
  std::string s;
  s.append("  ticks          ").append(std::to_string(r.ticks));
  s.append(" (").append(std::to_string(r.overruns)).append(" overruns)\n");
  s.append("  tick jitter    p50 ").append(us(r.jitter.quantile_ns(0.5)));
  s.append(" us  p99 ").append(us(r.jitter.quantile_ns(0.99)));
  s.append(" us  max ").append(us(r.jitter.max_ns())).append(" us\n");
  s.append("  rx->command    p50 ").append(us(r.latency.quantile_ns(0.5)));
  s.append(" us  p99 ").append(us(r.latency.quantile_ns(0.99)));
  s.append(" us  max ").append(us(r.latency.max_ns())).append(" us  (");
  s.append(std::to_string(r.latency.count())).append(" inputs)\n");
  return s;
}

}  // namespace

std::string key_problem(const hal::KeyFileResult& key) {
  std::string m = hal::to_message(key.status);
  if (key.status == hal::KeyFileStatus::kBadFormat) {
    m.append(" (").append(hal::to_message(key.format)).append(")");
  }
  return m;
}

/// --robot ros2|unitree: the robot side's own settings (robot.*) taken from the parameters,
/// the rest handed to the bus, which refuses what it does not know.
std::unique_ptr<BusRobotView> make_middleware_robot(const OnboardOptions& o,
                                                    const host_sim::ParamsLoad& params,
                                                    const TickTimer& timer, std::ostream& out,
                                                    std::string& error) {
  BusRobotOptions bo;
  bo.profile = o.profile;
  bo.params = params.params;
  bo.out_dir = o.out_dir;
  bo.seconds = o.seconds;
  bo.lockstep = o.clock == ClockMode::kSim;
  dds::BusConfig bc;
  bc.domain.domain_id = o.domain_id;
  if (!dds::apply_dds_mode(o.dds_mode, bc.domain)) {
    error = "--dds needs a value";
    return nullptr;
  }
  bc.profile = o.profile;
  bc.period_s = static_cast<double>(timer.period_ns()) * 1e-9;
  for (const dds::Setting& s : params.middleware) {
    double* target = s.name == "robot.state_timeout_s"   ? &bo.state_timeout_s
                     : s.name == "robot.start_wait_s"    ? &bo.start_wait_s
                     : s.name == "robot.lockstep_wait_s" ? &bo.lockstep_wait_s
                                                         : nullptr;
    if (target == nullptr) {
      // Only what this robot's bus reads goes on: a misspelt or foreign setting is an error.
      const bool ros2 = o.robot == "ros2";
      const bool ours = s.name.rfind(ros2 ? "ros2." : "unitree.", 0) == 0 ||
                        (ros2 && s.name == "robot.lookahead_s");
      if (!ours) {
        error = s.where + ": '" + s.name + "' is not a setting of --robot " + o.robot;
        return nullptr;
      }
      bc.settings.push_back(s);
      continue;
    }
    double v = 0.0;
    if (!parse_number(s.value, v) || v <= 0.0 || v > 60.0) {
      error = s.where + ": " + s.name + " wants seconds in (0, 60], got '" + s.value + "'";
      return nullptr;
    }
    *target = v;
  }
  std::unique_ptr<RobotBus> bus =
      o.robot == "ros2" ? make_ros2_bus(bc, error) : make_unitree_bus(bc, error);
  if (bus == nullptr) {
    return nullptr;
  }
  out << "teleop_onboard: waiting for the robot's state (" << bus->describe() << ")\n"
      << std::flush;
  return make_bus_robot(std::move(bus), bo, timer, error);
}

int run_onboard(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const OnboardParse parsed = parse_onboard_cli(args);
  if (!parsed.ok()) {
    err << "teleop_onboard: " << parsed.error << "\n";
    return 2;
  }
  const OnboardOptions& o = parsed.options;
  if (o.help) {
    out << onboard_usage();
    return 0;
  }
  const hal::KeyFileResult key = hal::load_key_file(o.key_file.c_str());
  if (!key.ok()) {
    err << "teleop_onboard: " << o.key_file << ": " << key_problem(key) << "\n";
    return 2;
  }
  host_sim::CliOptions po;
  po.profile = o.profile;
  po.params_file = o.params_file;
  po.param_sets = o.param_sets;
  const host_sim::ParamsLoad params = host_sim::load_params(po);
  if (!params.ok()) {
    err << "teleop_onboard: " << params.error << "\n";
    return 2;
  }
  // The robot side's hand-off mutexes inherit priority when the tick will run SCHED_FIFO.
  dds::priority_inheritance().store(o.realtime);
  const double period_s = host_sim::make_core_controller(o.profile, params.params, 0.0)->period_s();
  const auto period_ns = static_cast<std::uint64_t>(std::llround(period_s * 1e9));
  TickTimer timer(o.clock, period_ns);
  std::string error;
  // The camera's pictures on their way to the page: made before the robot side, whose
  // middleware threads write into it, so that it outlives them.
  const std::unique_ptr<hal::FrameMailbox> frames =
      o.operator_page ? std::make_unique<hal::FrameMailbox>() : nullptr;
  std::unique_ptr<RobotSide> robot;
  SimRobotView* sim_view = nullptr;
  const BusRobotView* bus_view = nullptr;
  if (o.robot == "sim") {
    if (!params.middleware.empty()) {
      err << "teleop_onboard: " << params.middleware.front().where << ": '"
          << params.middleware.front().name << "' is a middleware setting (--robot ros2|unitree)\n";
      return 2;
    }
    SimRobotOptions so;
    so.scene = o.scene;
    so.profile = o.profile;
    so.params = params.params;
    so.out_dir = o.out_dir;
    so.seconds = o.seconds;
    so.seed = o.seed;
    std::unique_ptr<SimRobotView> sim = make_sim_robot(so, error);
    sim_view = sim.get();
    robot = std::move(sim);
  } else {
    std::unique_ptr<BusRobotView> bus_robot = make_middleware_robot(o, params, timer, out, error);
    bus_view = bus_robot.get();
    robot = std::move(bus_robot);
  }
  if (robot == nullptr) {
    err << "teleop_onboard: " << error << "\n";
    return error.rfind("cannot", 0) == 0 ? 1 : 2;
  }

  const hal::SodiumHmac128 auth(key.key);
  hal::LinkConfig lc;
  lc.bind_address = o.listen_address.c_str();
  lc.bind_port = o.listen_port;
  if (o.clock == ClockMode::kSim) {
    lc.max_datagrams_per_poll = 1;  // one datagram per simulated tick: the sender's pacing
  }
  // The link object holds fixed buffers; it is made once, before the first tick.
  const auto link = std::make_unique<Link>();
  if (link->open(lc, auth, hal::random_u64()) != hal::LinkStatus::kOk) {
    err << "teleop_onboard: cannot listen on " << o.listen_address << ":" << o.listen_port << "\n";
    return 1;
  }
#if defined(TELEOP_ONBOARD_PAGE)
  // Started before the first tick and stopped after the last; the link only holds its port.
  std::unique_ptr<OperatorPageServer> page;
  if (o.operator_page) {
    PageServerConfig pc;
    pc.listen_address = o.page_address;
    pc.listen_port = o.page_port;
    pc.tls_cert_file = o.tls_cert_file;
    pc.tls_key_file = o.tls_key_file;
    pc.page_dir = o.page_dir.empty() ? TELEOP_OPERATOR_PAGE_DIR : o.page_dir;
    page = start_operator_page_server(pc, auth, *frames, error);
    if (page == nullptr) {
      err << "teleop_onboard: " << error << "\n";
      return error.rfind("cannot serve", 0) == 0 ? 1 : 2;
    }
    link->attach_page(&page->port());
    robot->set_frame_sink(frames.get());
    out << "teleop_onboard: operator page on https://" << o.page_address << ":"
        << page->listen_port() << "/\n"
        << std::flush;
  }
#else
  if (o.operator_page) {
    err << "teleop_onboard: this build has no operator page (libwebsockets was not found)\n";
    return 2;
  }
#endif
  if (o.realtime) {
    const RealtimeResult rt = enable_realtime(80);
    err << rt.warnings;
  }
  const auto loop = std::make_unique<OnboardLoop<Link>>(*link, *robot, timer);
  const LinkStageClock<Link> stage_clock(*link, timer);
  if (sim_view != nullptr) {
    sim_view->set_stage_clock(&stage_clock);
  }
  const SignalScope signals;  // before the first line: a test may signal right after it
  out << "teleop_onboard: listening on " << o.listen_address << ":" << link->local_port() << " ("
      << (o.clock == ClockMode::kSim ? "sim" : "wall") << " clock, "
      << std::lround(1.0 / robot->period_s()) << " Hz)\n"
      << std::flush;

  const auto grace_ticks = static_cast<std::uint64_t>(kStopGraceS / robot->period_s());
  std::uint64_t stop_tick = 0;
  std::string ended = "time cap";
  const int sim_timeout_ms = static_cast<int>(o.sim_timeout_s * 1000.0);
  bool bound = false;
  bool robot_lost = false;
  timer.start();
  for (;;) {
    if (g_signal != 0 && !loop->stop_requested()) {
      loop->request_stop();
      stop_tick = loop->report().ticks;
    }
    if (loop->stop_requested()) {
      const std::uint64_t since = loop->report().ticks - stop_tick;
      if ((since > 0 && robot->base_stopped()) || since >= grace_ticks) {
        ended = since >= grace_ticks ? "signal (base still moving at the grace time)" : "signal";
        break;
      }
    }
    bool running = true;
    if (o.clock == ClockMode::kWall) {
      running = loop->tick(timer.wait());
    } else {
      // One tick per datagram; the clock starts once the operator is bound.
      if (!link->wait_readable(sim_timeout_ms)) {
        ended = "sim clock: no datagram for --sim-timeout";
        break;
      }
      if (!bound) {
        loop->poll();
        bound = link->has_input();
        if (bound) {
          running = loop->tick(0, false);
          (void)timer.wait();
        }
      } else {
        running = loop->tick(0);
        (void)timer.wait();
      }
    }
    if (bus_view != nullptr && bus_view->lost() != robot_lost) {
      // Between ticks, on a rare transition: the operator's console says what the robot does.
      robot_lost = bus_view->lost();
      out << (robot_lost ? "teleop_onboard: robot side lost (no usable state): holding, base "
                           "stopped\n"
                         : "teleop_onboard: robot side back: the core restarted from the "
                           "measured state\n")
          << std::flush;
    }
    if (!running) {
      break;
    }
  }

  const LoopReport& rep = loop->report();
  std::string extra = loop_json(rep);
  extra.append(",\n").append(link_json(link->counters(), link->guard_counters()));
#if defined(TELEOP_ONBOARD_PAGE)
  if (page != nullptr) {
    extra.append(",\n").append(page_json(page->counters()));
  }
#endif
  const std::string written = robot->finish(extra);
  out << "teleop_onboard: ended by " << ended << "\n"
      << loop_summary(rep) << link_summary(link->counters(), link->guard_counters())
#if defined(TELEOP_ONBOARD_PAGE)
      << (page != nullptr ? page_summary(page->counters()) : std::string())
#endif
      << "  outputs        " << o.out_dir
      << (sim_view != nullptr ? "/{log.csv,measures.json,topdown.png,gui.png}\n"
                              : "/{log.csv,measures.json}\n");
  if (!written.empty()) {
    err << "teleop_onboard: " << written << "\n";
    return 1;
  }
  return 0;
}

}  // namespace teleop::onboard
