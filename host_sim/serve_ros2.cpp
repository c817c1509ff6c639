// host_sim --serve ros2: the simulated TIAGo++ on PAL's ROS 2 topics. Publishes the plant's
// odometry, laser scan and joint states (in that order each tick, so a robot side woken by
// the joint state finds the base and laser of the same tick), and collects the six joint
// trajectories, the base twist and the study topic's tick records that teleop_onboard
// --robot ros2 (or any ROS 2 node) publishes.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "hal/dds/core_tick.hpp"
#include "hal/dds/dds_domain.hpp"
#include "hal/dds/latest_sample.hpp"
#include "hal/dds/qos.hpp"
#include "hal/dds/ros2_messages.hpp"
#include "hal/dds/ros2_names.hpp"
#include "hal/dds/topic_writer.hpp"
#include "host_sim/serve_factory.hpp"
#include "host_sim/served_tick_reader.hpp"

namespace teleop::host_sim {

namespace {

/// A received command topic's conversion context: which part it is, and whether its first
/// refusal has been reported (host_sim says so once per topic on stderr).
struct PartContext {
  const dds::Ros2Controller* controller = nullptr;
  dds::Ros2Part part = dds::Ros2Part::kArmLeft;
  mutable std::atomic<bool> reported{false};
};

void report_once(std::atomic<bool>& reported, const std::string& topic, const std::string& why) {
  if (!reported.exchange(true)) {
    std::fprintf(stderr, "host_sim --serve ros2: %s refused: %s\n", topic.c_str(), why.c_str());
  }
}

bool convert_part(const void* sample, io::Command<double>& out, const void* ctx) {
  const auto* c = static_cast<const PartContext*>(ctx);
  std::string why;
  if (!dds::to_command_part(*static_cast<const trajectory_msgs_msg_dds__JointTrajectory_*>(sample),
                            *c->controller, c->part, out, why)) {
    report_once(c->reported, c->controller->topic, why);
    return false;
  }
  return true;
}

struct TwistContext {
  std::string topic;
  mutable std::atomic<bool> reported{false};
};

bool convert_twist(const void* sample, io::BaseTwist<double>& out, const void* ctx) {
  const auto* c = static_cast<const TwistContext*>(ctx);
  std::string why;
  if (!dds::to_base_twist(*static_cast<const geometry_msgs_msg_dds__Twist_*>(sample), out, why)) {
    report_once(c->reported, c->topic, why);
    return false;
  }
  return true;
}

/// Copies the fields of `part` from `from` to `to`.
void copy_part(const io::Command<double>& from, dds::Ros2Part part, io::Command<double>& to) {
  switch (part) {
    case dds::Ros2Part::kArmLeft:
      to.arm_q_rad[0] = from.arm_q_rad[0];
      break;
    case dds::Ros2Part::kArmRight:
      to.arm_q_rad[1] = from.arm_q_rad[1];
      break;
    case dds::Ros2Part::kTorso:
      to.torso_lift_m = from.torso_lift_m;
      break;
    case dds::Ros2Part::kHead:
      to.head_pan_tilt_rad = from.head_pan_tilt_rad;
      break;
    case dds::Ros2Part::kGripperLeft:
      to.gripper_closed[0] = from.gripper_closed[0];
      break;
    case dds::Ros2Part::kGripperRight:
      to.gripper_closed[1] = from.gripper_closed[1];
      break;
  }
}

class Ros2ServeBus final : public ServeBus {
 public:
  Ros2ServeBus() = default;
  Ros2ServeBus(const Ros2ServeBus&) = delete;
  Ros2ServeBus& operator=(const Ros2ServeBus&) = delete;
  ~Ros2ServeBus() override {
    ticks_.close_and_report("host_sim --serve ros2");
    for (auto& r : parts_) {
      r.close();
    }
    twist_.close();
  }

  std::string open(const dds::BusConfig& config) {
    if (config.profile != "tiago") {
      return std::string("--serve ros2 serves a TIAGo++ (profile tiago), not profile '")
          .append(config.profile)
          .append("'");
    }
    names_ = dds::default_ros2_names();
    std::string err = dds::apply_ros2_settings(config.settings, names_);
    if (!err.empty()) {
      return err;
    }
    domain_id_ = config.domain.domain_id;
    samples_.open(names_);
    twist_ctx_.topic = names_.cmd_vel_topic;
    err = participant_.open(config.domain);
    // The robot's publishers are reliable (ROS 2's system default under Cyclone), which
    // serves both reliable and best-effort readers.
    if (err.empty()) {
      err = joints_out_.open(participant_, dds::dds_topic_name(names_.joint_states_topic),
                             sensor_msgs_msg_dds__JointState__desc, dds::kRosDefaultQos);
    }
    if (err.empty()) {
      err = odom_out_.open(participant_, dds::dds_topic_name(names_.odom_topic),
                           nav_msgs_msg_dds__Odometry__desc, dds::kRosDefaultQos);
    }
    if (err.empty()) {
      err = scan_out_.open(participant_, dds::dds_topic_name(names_.scan_topic),
                           sensor_msgs_msg_dds__LaserScan__desc, dds::kRosDefaultQos);
    }
    for (std::size_t p = 0; p < dds::kRos2Parts && err.empty(); ++p) {
      part_ctx_[p].controller = &names_.controllers[p];
      part_ctx_[p].part = static_cast<dds::Ros2Part>(p);
      err = parts_[p].open(participant_, dds::dds_topic_name(names_.controllers[p].topic),
                           trajectory_msgs_msg_dds__JointTrajectory__desc, dds::kRosDefaultQos,
                           &convert_part, &part_ctx_[p]);
    }
    if (err.empty()) {
      err = twist_.open(participant_, dds::dds_topic_name(names_.cmd_vel_topic),
                        geometry_msgs_msg_dds__Twist__desc, dds::kRosDefaultQos, &convert_twist,
                        &twist_ctx_);
    }
    if (err.empty()) {
      err = camera_out_.open(participant_, dds::dds_topic_name(names_.camera_topic),
                             sensor_msgs_msg_dds__CompressedImage__desc, dds::kRosSensorQos);
    }
    if (err.empty()) {
      err = ticks_.open(participant_);
    }
    return err;
  }

  void publish_state(const io::RobotState<double>& state, std::uint64_t stamp_ns) override {
    now_ns_ = stamp_ns;
    samples_.fill(state, stamp_ns);
    (void)odom_out_.write(&samples_.odometry());
    // The laser publishes at its own rate: a scan goes out when the plant has a new one.
    if (state.scan.count > 0 && (!scan_sent_ || state.scan.sequence != last_scan_sequence_)) {
      (void)scan_out_.write(&samples_.scan());
      scan_sent_ = true;
      last_scan_sequence_ = state.scan.sequence;
    }
    (void)joints_out_.write(&samples_.joint_state());
  }

  bool take_command(io::Command<double>& command) override {
    bool any = false;
    for (std::size_t p = 0; p < dds::kRos2Parts; ++p) {
      if (parts_[p].read(part_frame_) == dds::ReadResult::kFresh) {
        copy_part(part_frame_, static_cast<dds::Ros2Part>(p), command);
        any = true;
      }
    }
    if (twist_.read(twist_frame_) == dds::ReadResult::kFresh) {
      command.base = twist_frame_;
      twist_at_ns_ = now_ns_;
      base_moving_ = true;
      any = true;
    } else if (base_moving_ && now_ns_ - twist_at_ns_ > kCmdVelTimeoutNs) {
      // PAL's base controller stops the base when no twist has come for its timeout.
      command.base = io::BaseTwist<double>{};
      base_moving_ = false;
      any = true;
    }
    return any;
  }

  bool has_camera() const override { return true; }
  /// image_transport's compressed format: the picture's own bytes, "png" in `format`.
  bool publish_camera(const std::string& png, std::uint64_t stamp_ns) override {
    sensor_msgs_msg_dds__CompressedImage_ m{};
    constexpr std::uint64_t kNsPerS = 1000000000U;
    m.header.stamp.sec = static_cast<std::int32_t>(stamp_ns / kNsPerS);
    m.header.stamp.nanosec = static_cast<std::uint32_t>(stamp_ns % kNsPerS);
    m.header.frame_id = const_cast<char*>("head_front_camera_rgb_optical_frame");
    m.format = const_cast<char*>("png");
    m.data._length = static_cast<std::uint32_t>(png.size());
    m.data._maximum = m.data._length;
    m.data._buffer = reinterpret_cast<std::uint8_t*>(const_cast<char*>(png.data()));
    m.data._release = false;
    return camera_out_.write(&m);
  }

  bool take_tick(ServedTick& tick) override { return ticks_.take(tick); }
  bool wait_tick(std::chrono::milliseconds timeout) override { return ticks_.wait(timeout); }

  std::string describe() const override {
    return std::string("ros2 (the simulated TIAGo++ on PAL's topics, Cyclone DDS domain ")
        .append(std::to_string(domain_id_))
        .append(", joint states ")
        .append(names_.joint_states_topic)
        .append(")");
  }

 private:
  dds::Ros2Names names_;
  std::uint32_t domain_id_ = 0;
  dds::Participant participant_;
  dds::StateSamples samples_;
  dds::TopicWriter joints_out_;
  dds::TopicWriter odom_out_;
  dds::TopicWriter scan_out_;
  dds::TopicWriter camera_out_;
  std::array<PartContext, dds::kRos2Parts> part_ctx_{};
  std::array<dds::LatestSample<io::Command<double>>, dds::kRos2Parts> parts_;
  TwistContext twist_ctx_;
  dds::LatestSample<io::BaseTwist<double>> twist_;
  ServedTickReader ticks_;
  io::Command<double> part_frame_{};
  io::BaseTwist<double> twist_frame_{};
  /// The base controller's cmd_vel_timeout in PAL's configuration (0.25 s).
  static constexpr std::uint64_t kCmdVelTimeoutNs = 250'000'000;
  std::uint64_t now_ns_ = 0;       ///< the stamp of the state published last
  std::uint64_t twist_at_ns_ = 0;  ///< when the last twist was taken
  bool base_moving_ = false;
  bool scan_sent_ = false;
  std::uint32_t last_scan_sequence_ = 0;
};

}  // namespace

std::unique_ptr<ServeBus> make_ros2_serve_bus(const dds::BusConfig& config, std::string& error) {
  auto bus = std::make_unique<Ros2ServeBus>();
  error = bus->open(config);
  if (!error.empty()) {
    return nullptr;
  }
  return bus;
}

}  // namespace teleop::host_sim
