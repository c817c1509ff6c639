#include "hal/linux/onboard/ros2_bus.hpp"

#include <atomic>
#include <cstdint>
#include <mutex>

#include "hal/dds/core_tick.hpp"
#include "hal/dds/dds_domain.hpp"
#include "hal/dds/latest_sample.hpp"
#include "hal/dds/listened_reader.hpp"
#include "hal/dds/publisher_thread.hpp"
#include "hal/dds/qos.hpp"
#include "hal/dds/ros2_messages.hpp"
#include "hal/dds/ros2_names.hpp"
#include "hal/dds/topic_writer.hpp"
#include "hal/linux/camera_frame.hpp"

namespace teleop::onboard {

namespace {

/// The joint part of a state and its stamp, as one /joint_states sample gave them.
struct JointFrame {
  io::RobotState<double> state;
  std::uint64_t stamp_ns = 0;
};

/// What the readers' listeners share: the names to convert with, the scan numbering and the
/// newest refusal (written on DDS's thread, read by refusal()).
struct ReaderContext {
  const dds::Ros2Names* names = nullptr;
  mutable std::mutex mutex;
  mutable std::string refusal;
  mutable std::uint32_t scan_sequence = 0;  ///< the listener thread's only

  void refuse(const std::string& why) const {
    const std::lock_guard<std::mutex> lock(mutex);
    refusal = why;
  }
};

bool convert_joints(const void* sample, JointFrame& out, const void* ctx) {
  const auto* c = static_cast<const ReaderContext*>(ctx);
  std::string why;
  if (!dds::from_joint_state(*static_cast<const sensor_msgs_msg_dds__JointState_*>(sample),
                             *c->names, out.state, out.stamp_ns, why)) {
    c->refuse(why);
    return false;
  }
  return true;
}

/// The base's odometry and its stamp [ns].
struct OdomFrame {
  io::BaseState<double> base;
  std::uint64_t stamp_ns = 0;
};

bool convert_odom(const void* sample, OdomFrame& out, const void* ctx) {
  const auto* c = static_cast<const ReaderContext*>(ctx);
  const auto& m = *static_cast<const nav_msgs_msg_dds__Odometry_*>(sample);
  std::string why;
  if (m.header.stamp.sec < 0) {
    why = "odometry has a negative stamp";
  } else if (dds::from_odometry(m, out.base, why)) {
    constexpr std::uint64_t kNsPerS = 1000000000U;
    out.stamp_ns =
        static_cast<std::uint64_t>(m.header.stamp.sec) * kNsPerS + m.header.stamp.nanosec;
    return true;
  }
  c->refuse(std::string(c->names->odom_topic).append(": ").append(why));
  return false;
}

bool convert_scan(const void* sample, io::RangeScan<double>& out, const void* ctx) {
  const auto* c = static_cast<const ReaderContext*>(ctx);
  std::string why;
  if (!dds::from_laser_scan(*static_cast<const sensor_msgs_msg_dds__LaserScan_*>(sample),
                            c->scan_sequence + 1U, out, why)) {
    c->refuse(std::string(c->names->scan_topic).append(": ").append(why));
    return false;
  }
  ++c->scan_sequence;
  return true;
}

/// Monotonic publisher-side counters, read by counters_json() from the tick's thread.
struct PublishCounters {
  std::atomic<std::uint64_t> commands{0};        ///< commands published (all seven + tick)
  std::atomic<std::uint64_t> write_failures{0};  ///< DDS writes refused
  std::atomic<std::uint64_t> held{0};            ///< commands published as a hold
};

class Ros2Bus;

/// The publisher thread's callable: sends one command through the bus's writers.
struct Publish {
  Ros2Bus* bus;
  void operator()(const BusCommand& c) const;
};

class Ros2Bus final : public RobotBus {
 public:
  Ros2Bus() : publisher_(Publish{this}) {}
  Ros2Bus(const Ros2Bus&) = delete;
  Ros2Bus& operator=(const Ros2Bus&) = delete;
  ~Ros2Bus() override {
    publisher_.stop();
    joints_.close();
    odom_.close();
    scan_.close();
    camera_.close();
  }

  std::string open(const dds::BusConfig& config) {
    if (config.profile != "tiago") {
      return std::string("--robot ros2 drives a TIAGo++ (profile tiago), not profile '")
          .append(config.profile)
          .append("'");
    }
    if (!(config.period_s > 0.0)) {
      return "--robot ros2 needs a positive tick period";
    }
    names_ = dds::default_ros2_names();
    std::string err = dds::apply_ros2_settings(config.settings, names_);
    if (!err.empty()) {
      return err;
    }
    domain_id_ = config.domain.domain_id;
    ctx_.names = &names_;
    samples_.open(names_, config.period_s);
    err = participant_.open(config.domain);
    if (err.empty()) {
      err = joints_.open(participant_, dds::dds_topic_name(names_.joint_states_topic),
                         sensor_msgs_msg_dds__JointState__desc, dds::kRosDefaultQos,
                         &convert_joints, &ctx_);
    }
    if (err.empty()) {
      err = odom_.open(participant_, dds::dds_topic_name(names_.odom_topic),
                       nav_msgs_msg_dds__Odometry__desc, dds::kRosDefaultQos, &convert_odom, &ctx_);
    }
    if (err.empty()) {
      err = scan_.open(participant_, dds::dds_topic_name(names_.scan_topic),
                       sensor_msgs_msg_dds__LaserScan__desc, dds::kRosSensorQos, &convert_scan,
                       &ctx_);
    }
    for (std::size_t p = 0; p < dds::kRos2Parts && err.empty(); ++p) {
      err = trajectories_[p].open(participant_, dds::dds_topic_name(names_.controllers[p].topic),
                                  trajectory_msgs_msg_dds__JointTrajectory__desc,
                                  dds::kLatestCommandQos);
    }
    if (err.empty()) {
      err = twist_.open(participant_, dds::dds_topic_name(names_.cmd_vel_topic),
                        geometry_msgs_msg_dds__Twist__desc, dds::kLatestCommandQos);
    }
    if (err.empty()) {
      err = tick_.open(participant_, dds::kCoreTickTopic, teleop_msgs_msg_dds__CoreTick__desc,
                       dds::kLatestCommandQos);
    }
    if (err.empty()) {
      err = camera_.open(participant_, dds::dds_topic_name(names_.camera_topic),
                         sensor_msgs_msg_dds__CompressedImage__desc, dds::kRosSensorQos,
                         &Ros2Bus::on_camera, this);
    }
    if (err.empty()) {
      publisher_.start();
    }
    return err;
  }

  bool read_state(BusState& out) override {
    // The base and the laser come at their own rates: the newest of each joins the joints.
    if (odom_.read(odom_frame_) == dds::ReadResult::kFresh) {
      have_odom_ = true;
    }
    (void)scan_.read(scan_frame_);
    if (joints_.read(joint_frame_) != dds::ReadResult::kFresh) {
      return false;
    }
    // The base's motion is part of a usable state: joints with no odometry, or with odometry
    // older than kOdomMaxAgeNs by the robot's own clock, are refused (the base may be moving
    // while its last odometry says it stands).
    const std::uint64_t j = joint_frame_.stamp_ns;
    const std::uint64_t b = odom_frame_.stamp_ns;
    if (!have_odom_ || (j > b && j - b > kOdomMaxAgeNs)) {
      ctx_.refuse(have_odom_ ? std::string(names_.odom_topic)
                                   .append(" is ")
                                   .append(std::to_string((j - b) / 1000000U))
                                   .append(" ms older than the joint state")
                             : std::string("no odometry on ").append(names_.odom_topic));
      stale_odom_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    out.state = joint_frame_.state;
    out.state.base = odom_frame_.base;
    out.state.scan = scan_frame_;
    out.stamp_ns = joint_frame_.stamp_ns;
    return true;
  }

  void set_frame_sink(hal::FrameMailbox* sink) override {
    frame_sink_.store(sink, std::memory_order_release);
  }

  bool wait_state(std::chrono::milliseconds timeout) override {
    return joints_.wait_fresh(timeout);
  }

  std::string refusal() const override {
    const std::lock_guard<std::mutex> lock(ctx_.mutex);
    return ctx_.refusal;
  }
  std::uint64_t states_received() const override { return joints_.counters().received; }
  std::uint64_t states_refused() const override { return joints_.counters().refused; }

  void post(const BusCommand& c) override {
    last_ = c;
    publisher_.post(c);
  }
  void flush() override { publisher_.flush(); }
  /// PAL's controllers hold the last trajectory point; the base is sent a zero twist before
  /// the thread ends, so however the run ended (time cap, a full disk, the sim clock's
  /// silence) the base stops now rather than at the controller's command timeout.
  void release() override {
    if (released_) {
      return;
    }
    released_ = true;
    BusCommand stop = last_;
    stop.holding = true;
    publisher_.post(stop);
    publisher_.flush();
    publisher_.stop();
  }

  std::string describe() const override {
    return std::string("ros2 (TIAGo++ through PAL's controllers, Cyclone DDS domain ")
        .append(std::to_string(domain_id_))
        .append(", joint states ")
        .append(names_.joint_states_topic)
        .append(")");
  }

  std::string counters_json() const override {
    const dds::ReaderCounters j = joints_.counters();
    const dds::ReaderCounters o = odom_.counters();
    const dds::ReaderCounters s = scan_.counters();
    auto reader = [](const char* name, const dds::ReaderCounters& r) {
      return std::string("\"")
          .append(name)
          .append("\": {\"received\": ")
          .append(std::to_string(r.received))
          .append(", \"refused\": ")
          .append(std::to_string(r.refused))
          .append("}");
    };
    return std::string("\"bus\": {\"middleware\": \"ros2\", ")
        .append(reader("joint_states", j))
        .append(", ")
        .append(reader("odom", o))
        .append(", ")
        .append(reader("scan", s))
        .append(", \"camera\": {\"received\": ")
        .append(std::to_string(camera_received_.load(std::memory_order_relaxed)))
        .append(", \"refused\": ")
        .append(std::to_string(camera_refused_.load(std::memory_order_relaxed)))
        .append("}")
        .append(", \"stale_odometry\": ")
        .append(std::to_string(stale_odom_.load(std::memory_order_relaxed)))
        .append(", \"published\": ")
        .append(std::to_string(counters_.commands.load()))
        .append(", \"held\": ")
        .append(std::to_string(counters_.held.load()))
        .append(", \"replaced\": ")
        .append(std::to_string(publisher_.replaced()))
        .append(", \"write_failures\": ")
        .append(std::to_string(counters_.write_failures.load()))
        .append("}");
  }

  /// The publisher thread's work: the six trajectories, the twist, then the tick record.
  void publish(const BusCommand& c) {
    samples_.fill(c.command, c.holding);
    std::uint64_t failed = 0;
    for (std::size_t p = 0; p < dds::kRos2Parts; ++p) {
      if (!trajectories_[p].write(&samples_.trajectory(static_cast<dds::Ros2Part>(p)))) {
        ++failed;
      }
    }
    if (!twist_.write(&samples_.twist())) {
      ++failed;
    }
    const teleop_msgs_msg_dds__CoreTick_ tick = dds::to_core_tick(c.record, c.state_stamp_ns);
    if (!tick_.write(&tick)) {
      ++failed;
    }
    counters_.write_failures += failed;
    if (c.holding) {
      ++counters_.held;
    }
    ++counters_.commands;
  }

 private:
  /// DDS's thread: each picture straight into the page's mailbox (never near the tick).
  static void on_camera(dds_entity_t reader, void* arg) {
    auto* self = static_cast<Ros2Bus*>(arg);
    dds::take_each(reader, [self](const void* sample) {
      const auto& m = *static_cast<const sensor_msgs_msg_dds__CompressedImage_*>(sample);
      self->camera_received_.fetch_add(1, std::memory_order_relaxed);
      hal::FrameMailbox* sink = self->frame_sink_.load(std::memory_order_acquire);
      if (sink == nullptr) {
        return;
      }
      constexpr std::uint64_t kNsPerS = 1000000000U;
      const std::uint64_t stamp =
          m.header.stamp.sec < 0
              ? 0
              : static_cast<std::uint64_t>(m.header.stamp.sec) * kNsPerS + m.header.stamp.nanosec;
      const std::span<const std::uint8_t> bytes(m.data._buffer, m.data._length);
      if (hal::sniff_image(bytes).format == hal::ImageFormat::kUnknown ||
          !sink->offer(bytes, stamp)) {
        self->camera_refused_.fetch_add(1, std::memory_order_relaxed);
      }
    });
  }

  dds::Ros2Names names_;
  std::uint32_t domain_id_ = 0;
  ReaderContext ctx_;
  dds::Participant participant_;
  BusCommand last_{};  ///< the tick thread's only
  bool released_ = false;
  dds::LatestSample<JointFrame> joints_;
  dds::LatestSample<OdomFrame> odom_;
  dds::LatestSample<io::RangeScan<double>> scan_;
  dds::ListenedReader camera_;
  std::atomic<hal::FrameMailbox*> frame_sink_{nullptr};
  std::atomic<std::uint64_t> camera_received_{0};
  std::atomic<std::uint64_t> camera_refused_{0};
  std::array<dds::TopicWriter, dds::kRos2Parts> trajectories_;
  dds::TopicWriter twist_;
  dds::TopicWriter tick_;
  dds::CommandSamples samples_;  ///< the publisher thread's only
  PublishCounters counters_;
  // The tick's own copies of the newest of each reading.
  JointFrame joint_frame_{};
  OdomFrame odom_frame_{};  ///< the tick thread's only, as the joint and scan frames
  bool have_odom_ = false;
  std::atomic<std::uint64_t> stale_odom_{0};  ///< joint states refused for their odometry
  /// How much older than the joint state the odometry may be, by the robot's clock (both
  /// come from the controller manager, at 50 Hz in PAL's configuration) [ns].
  static constexpr std::uint64_t kOdomMaxAgeNs = 200'000'000;
  io::RangeScan<double> scan_frame_{};
  dds::PublisherThread<BusCommand, Publish> publisher_;
};

void Publish::operator()(const BusCommand& c) const {
  bus->publish(c);
}

}  // namespace

std::unique_ptr<RobotBus> make_ros2_bus(const dds::BusConfig& config, std::string& error) {
  auto bus = std::make_unique<Ros2Bus>();
  error = bus->open(config);
  if (!error.empty()) {
    return nullptr;
  }
  return bus;
}

}  // namespace teleop::onboard
