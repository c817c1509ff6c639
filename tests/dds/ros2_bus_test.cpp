// The onboard ROS 2 bus over the loopback, with the test playing the TIAGo++ (its own
// participant: joint_state_broadcaster's, the base controller's and the laser's writers, the
// trajectory controllers' and the base controller's readers), and host_sim's served robot
// against both a test peer and the onboard bus itself. Each test has its own DDS domain.

#include "hal/linux/onboard/ros2_bus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "hal/dds/core_tick.hpp"
#include "hal/dds/ros2_messages.hpp"
#include "hal/dds/ros2_names.hpp"
#include "hal/dds/topic_writer.hpp"
#include "hal/linux/frame_mailbox.hpp"
#include "host_sim/serve_factory.hpp"
#include "tests/dds/dds_test_support.hpp"
#include "tests/dds/ros2_samples.hpp"
#include "tests/dds/test_reader.hpp"

namespace teleop::onboard {
namespace {

using dds::Ros2Part;
using dds::test::TestReader;
using std::chrono::milliseconds;

dds::BusConfig config(std::uint32_t domain, dds::Settings settings = {}) {
  dds::BusConfig c;
  c.domain = dds::test::loopback_domain(domain);
  c.settings = std::move(settings);
  c.profile = "tiago";
  c.period_s = 0.01;
  return c;
}

std::unique_ptr<RobotBus> open_bus(const dds::BusConfig& c) {
  std::string error;
  std::unique_ptr<RobotBus> bus = make_ros2_bus(c, error);
  EXPECT_NE(bus, nullptr) << error;
  return bus;
}

/// The robot's publishers of its state.
struct RobotPublishers {
  dds::Participant participant;
  dds::TopicWriter joints, odom, scan;

  explicit RobotPublishers(std::uint32_t domain,
                           const std::string& joint_topic = "rt/joint_states") {
    EXPECT_EQ(participant.open(dds::test::loopback_domain(domain)), "");
    EXPECT_EQ(joints.open(participant, joint_topic, sensor_msgs_msg_dds__JointState__desc,
                          dds::kRosDefaultQos),
              "");
    EXPECT_EQ(odom.open(participant, "rt/mobile_base_controller/odom",
                        nav_msgs_msg_dds__Odometry__desc, dds::kRosDefaultQos),
              "");
    // PAL's laser driver's QoS is not known: a reliable writer, which the bus's best-effort
    // reader matches as it matches a best-effort one.
    EXPECT_EQ(scan.open(participant, "rt/scan_raw", sensor_msgs_msg_dds__LaserScan__desc,
                        dds::kRosDefaultQos),
              "");
  }
  bool matched() const {
    return dds::test::wait_until(
        [&] { return joints.matched() > 0 && odom.matched() > 0 && scan.matched() > 0; });
  }
};

TEST(Ros2Bus, StatePublished_ReadStateGetsJointsBaseAndScan) {
  std::unique_ptr<RobotBus> bus = open_bus(config(42));
  ASSERT_NE(bus, nullptr);
  RobotPublishers robot(42);
  ASSERT_TRUE(robot.matched());
  const dds::Ros2Names names = dds::default_ros2_names();

  nav_msgs_msg_dds__Odometry_ odom{};
  odom.header.stamp = {1, 0};
  odom.pose.pose.position = {1.5, 0.5, 0.0};
  odom.pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  odom.twist.twist.linear.x = 0.25;
  dds::test::LaserScanMsg scan(std::vector<float>(100, 4.0F), -1.0F, 0.02F, 0.05F, 25.0F);
  ASSERT_TRUE(robot.odom.write(&odom));
  ASSERT_TRUE(robot.scan.write(&scan.msg()));

  std::vector<std::string> n;
  std::vector<double> q;
  dds::test::tiago_joints(names, 0.2, n, q);
  BusState got{};
  // The base and laser come on their own topics: joint states are sent (each a new stamp)
  // until a state carrying both is read.
  std::uint32_t ns = 500;
  const bool seen = dds::test::wait_until([&] {
    const dds::test::JointStateMsg js(n, q, 1, ns);
    ns += 1000000U;  // 1 ms apart: the odometry stays within its age bound
    EXPECT_TRUE(robot.joints.write(&js.msg()));
    return bus->wait_state(milliseconds(100)) && bus->read_state(got) &&
           got.state.base.x_m == 1.5 && got.state.scan.count == 100;
  });
  ASSERT_TRUE(seen);
  EXPECT_EQ(got.stamp_ns % 1000000ULL, 500U);
  EXPECT_DOUBLE_EQ(got.state.arm_q_rad[0][0], 0.2);
  EXPECT_DOUBLE_EQ(got.state.torso_lift_m, 0.2 + 0.14);
  EXPECT_DOUBLE_EQ(got.state.base.vx_mps, 0.25);
  EXPECT_DOUBLE_EQ(got.state.scan.ranges_m[0], 4.0);
  EXPECT_GE(got.state.scan.sequence, 1U);
  EXPECT_FALSE(bus->read_state(got));  // nothing newer
  EXPECT_EQ(bus->refusal(), "");
  EXPECT_GE(bus->states_received(), 1U);
  EXPECT_EQ(bus->states_refused(), 0U);
}

TEST(Ros2Bus, JointStatesWithoutFreshOdometry_AreRefusedAndNamed) {
  std::unique_ptr<RobotBus> bus = open_bus(config(53));
  ASSERT_NE(bus, nullptr);
  RobotPublishers robot(53);
  ASSERT_TRUE(robot.matched());
  std::vector<std::string> n;
  std::vector<double> q;
  dds::test::tiago_joints(dds::default_ros2_names(), 0.0, n, q);
  BusState got{};
  // No odometry at all: the base's motion is unknown, so the state is not usable.
  const dds::test::JointStateMsg first(n, q, 2, 0);
  ASSERT_TRUE(robot.joints.write(&first.msg()));
  ASSERT_TRUE(bus->wait_state(milliseconds(5000)));
  EXPECT_FALSE(bus->read_state(got));
  EXPECT_EQ(bus->refusal(), "no odometry on /mobile_base_controller/odom");
  // Odometry one second behind the joints (its controller stopped): refused, with the age.
  nav_msgs_msg_dds__Odometry_ odom{};
  odom.header.stamp = {1, 0};
  odom.pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  ASSERT_TRUE(robot.odom.write(&odom));
  ASSERT_TRUE(dds::test::wait_until([&] {
    const dds::test::JointStateMsg js(n, q, 2, 1000);
    EXPECT_TRUE(robot.joints.write(&js.msg()));
    return bus->wait_state(milliseconds(100)) && !bus->read_state(got) &&
           bus->refusal() == "/mobile_base_controller/odom is 1000 ms older than the joint state";
  }));
}

TEST(Ros2Bus, WrongJointNames_AreRefusedAndNamed) {
  std::unique_ptr<RobotBus> bus = open_bus(config(43));
  ASSERT_NE(bus, nullptr);
  RobotPublishers robot(43);
  ASSERT_TRUE(robot.matched());
  // A G1's joint states on the TIAGo's topic.
  const dds::test::JointStateMsg js({"left_hip_pitch_joint", "left_knee_joint"}, {0.0, 0.1});
  ASSERT_TRUE(robot.joints.write(&js.msg()));
  ASSERT_TRUE(dds::test::wait_until([&] { return bus->states_refused() == 1; }));
  EXPECT_EQ(bus->refusal(),
            "/joint_states has no joint 'arm_left_1_joint' (got 2 names: left_hip_pitch_joint, "
            "left_knee_joint)");
  BusState got{};
  EXPECT_FALSE(bus->read_state(got));
  EXPECT_EQ(bus->states_received(), 1U);
  const std::string json = bus->counters_json();
  EXPECT_EQ(json.rfind("\"bus\": {", 0), 0U) << json;
  EXPECT_NE(json.find("\"joint_states\": {\"received\": 1, \"refused\": 1}"), std::string::npos)
      << json;
}

/// The robot's controllers: a reader per trajectory topic, the base's and the study topic's.
struct RobotReaders {
  dds::Participant participant;
  std::array<TestReader, dds::kRos2Parts> trajectories;
  TestReader twist, tick;

  explicit RobotReaders(std::uint32_t domain) {
    EXPECT_EQ(participant.open(dds::test::loopback_domain(domain)), "");
    const dds::Ros2Names names = dds::default_ros2_names();
    for (std::size_t p = 0; p < dds::kRos2Parts; ++p) {
      EXPECT_TRUE(trajectories[p].open(participant, dds::dds_topic_name(names.controllers[p].topic),
                                       trajectory_msgs_msg_dds__JointTrajectory__desc,
                                       dds::kRosDefaultQos));
    }
    EXPECT_TRUE(twist.open(participant, "rt/mobile_base_controller/cmd_vel_unstamped",
                           geometry_msgs_msg_dds__Twist__desc, dds::kRosDefaultQos));
    EXPECT_TRUE(tick.open(participant, dds::kCoreTickTopic, teleop_msgs_msg_dds__CoreTick__desc,
                          dds::kRosDefaultQos));
  }
  bool matched() const {
    for (const TestReader& r : trajectories) {
      if (!r.wait_matched()) {
        return false;
      }
    }
    return twist.wait_matched() && tick.wait_matched();
  }
};

BusCommand sample_command() {
  BusCommand c{};
  for (std::size_t j = 0; j < io::kArmJoints; ++j) {
    c.command.arm_q_rad[0][j] = 0.1 * static_cast<double>(j);
    c.command.arm_q_rad[1][j] = -0.1 * static_cast<double>(j);
  }
  c.command.head_pan_tilt_rad = {0.2, -0.3};
  c.command.torso_lift_m = 0.15;
  c.command.gripper_closed = {false, true};
  c.command.base = {0.3, 0.0, 0.5};
  c.record.tick = 77;
  c.record.command = c.command;
  c.state_stamp_ns = 123456789;
  return c;
}

TEST(Ros2Bus, CommandPosted_RobotReceivesSixTrajectoriesTwistAndTick) {
  std::unique_ptr<RobotBus> bus = open_bus(config(44));
  ASSERT_NE(bus, nullptr);
  RobotReaders robot(44);
  ASSERT_TRUE(robot.matched());
  const BusCommand sent = sample_command();
  bus->post(sent);
  bus->flush();
  const dds::Ros2Names names = dds::default_ros2_names();
  for (std::size_t p = 0; p < dds::kRos2Parts; ++p) {
    const auto part = static_cast<Ros2Part>(p);
    io::Command<double> got{};
    bool ok = false;
    ASSERT_TRUE(robot.trajectories[p].take<trajectory_msgs_msg_dds__JointTrajectory_>(
        [&](const trajectory_msgs_msg_dds__JointTrajectory_& m) {
          std::string why;
          ok = dds::to_command_part(m, dds::controller(names, part), part, got, why);
          EXPECT_TRUE(ok) << why;
          ASSERT_EQ(m.points._length, 1U);
          EXPECT_EQ(m.points._buffer[0].time_from_start.nanosec, 60000000U);
        }))
        << names.controllers[p].topic;
    EXPECT_TRUE(ok);
    if (part == Ros2Part::kArmRight) {
      EXPECT_EQ(got.arm_q_rad[1], sent.command.arm_q_rad[1]);
    }
    if (part == Ros2Part::kHead) {
      EXPECT_EQ(got.head_pan_tilt_rad, sent.command.head_pan_tilt_rad);
    }
    if (part == Ros2Part::kGripperRight) {
      EXPECT_TRUE(got.gripper_closed[1]);
    }
  }
  ASSERT_TRUE(
      robot.twist.take<geometry_msgs_msg_dds__Twist_>([&](const geometry_msgs_msg_dds__Twist_& t) {
        EXPECT_DOUBLE_EQ(t.linear.x, 0.3);
        EXPECT_DOUBLE_EQ(t.angular.z, 0.5);
      }));
  ASSERT_TRUE(
      robot.tick.take<teleop_msgs_msg_dds__CoreTick_>([&](const teleop_msgs_msg_dds__CoreTick_& t) {
        EXPECT_EQ(t.tick, 77U);
        EXPECT_EQ(t.state_stamp_ns, 123456789U);
        EXPECT_DOUBLE_EQ(t.torso_lift_m, 0.15);
      }));
  const std::string json = bus->counters_json();
  EXPECT_NE(json.find("\"published\": 1,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"write_failures\": 0"), std::string::npos) << json;
}

TEST(Ros2Bus, Holding_SendsAZeroTwistAndTheCommandsJoints) {
  std::unique_ptr<RobotBus> bus = open_bus(config(45));
  ASSERT_NE(bus, nullptr);
  RobotReaders robot(45);
  ASSERT_TRUE(robot.matched());
  BusCommand held = sample_command();
  held.holding = true;
  bus->post(held);
  bus->flush();
  ASSERT_TRUE(
      robot.twist.take<geometry_msgs_msg_dds__Twist_>([&](const geometry_msgs_msg_dds__Twist_& t) {
        EXPECT_EQ(t.linear.x, 0.0);
        EXPECT_EQ(t.linear.y, 0.0);
        EXPECT_EQ(t.angular.z, 0.0);
      }));
  ASSERT_TRUE(robot.trajectories[static_cast<std::size_t>(Ros2Part::kTorso)]
                  .take<trajectory_msgs_msg_dds__JointTrajectory_>(
                      [&](const trajectory_msgs_msg_dds__JointTrajectory_& m) {
                        EXPECT_DOUBLE_EQ(m.points._buffer[0].positions._buffer[0], 0.15);
                      }));
  EXPECT_NE(bus->counters_json().find("\"held\": 1"), std::string::npos);
}

TEST(Ros2Bus, SettingOverride_MovesTheTopic) {
  std::unique_ptr<RobotBus> bus =
      open_bus(config(46, {{"ros2.topic.joint_states", "/robot/joint_states", "p:1"}}));
  ASSERT_NE(bus, nullptr);
  RobotPublishers robot(46, "rt/robot/joint_states");
  ASSERT_TRUE(robot.matched());
  std::vector<std::string> n;
  std::vector<double> q;
  dds::test::tiago_joints(dds::default_ros2_names(), 0.0, n, q);
  nav_msgs_msg_dds__Odometry_ odom{};
  odom.header.stamp = {3, 0};
  odom.pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  ASSERT_TRUE(robot.odom.write(&odom));
  const dds::test::JointStateMsg js(n, q, 3, 0);
  ASSERT_TRUE(robot.joints.write(&js.msg()));
  ASSERT_TRUE(bus->wait_state(milliseconds(5000)));
  BusState got{};
  ASSERT_TRUE(bus->read_state(got));
  EXPECT_EQ(got.stamp_ns, 3000000000ULL);
  EXPECT_NE(bus->describe().find("/robot/joint_states"), std::string::npos) << bus->describe();
}

TEST(Ros2Bus, OpenFails_WhenProfileOrSettingIsWrong) {
  std::string error;
  dds::BusConfig c = config(47);
  c.profile = "g1";
  EXPECT_EQ(make_ros2_bus(c, error), nullptr);
  EXPECT_EQ(error, "--robot ros2 drives a TIAGo++ (profile tiago), not profile 'g1'");
  const dds::BusConfig bad = config(47, {{"ros2.topic.jointstates", "/x", "params.txt:9"}});
  EXPECT_EQ(make_ros2_bus(bad, error), nullptr);
  EXPECT_EQ(error.rfind("params.txt:9: ros2.topic.jointstates: unknown ROS 2 topic", 0), 0U)
      << error;
  std::string serve_error;
  EXPECT_EQ(host_sim::make_ros2_serve_bus(bad, serve_error), nullptr);
  EXPECT_EQ(serve_error, error);
}

// host_sim's served robot.

TEST(Ros2Serve, PublishState_ReachesAPlainRos2Reader) {
  std::string error;
  std::unique_ptr<host_sim::ServeBus> serve = host_sim::make_ros2_serve_bus(config(48), error);
  ASSERT_NE(serve, nullptr) << error;
  dds::Participant p;
  ASSERT_EQ(p.open(dds::test::loopback_domain(48)), "");
  TestReader joints;
  ASSERT_TRUE(joints.open(p, "rt/joint_states", sensor_msgs_msg_dds__JointState__desc,
                          dds::kRosDefaultQos));
  ASSERT_TRUE(joints.wait_matched());
  io::RobotState<double> s{};
  s.torso_lift_m = 0.25;
  s.gripper_opening_m = {0.08, 0.0};
  serve->publish_state(s, 2500000000ULL);
  const dds::Ros2Names names = dds::default_ros2_names();
  ASSERT_TRUE(
      joints.take<sensor_msgs_msg_dds__JointState_>([&](const sensor_msgs_msg_dds__JointState_& m) {
        io::RobotState<double> back{};
        std::uint64_t stamp = 0;
        std::string why;
        ASSERT_TRUE(dds::from_joint_state(m, names, back, stamp, why)) << why;
        EXPECT_EQ(stamp, 2500000000ULL);
        EXPECT_DOUBLE_EQ(back.torso_lift_m, 0.25);
        EXPECT_DOUBLE_EQ(back.gripper_opening_m[0], 0.08);
      }));
}

TEST(Ros2Serve, TakeCommand_MergesOnlyTheReceivedParts) {
  std::string error;
  std::unique_ptr<host_sim::ServeBus> serve = host_sim::make_ros2_serve_bus(config(49), error);
  ASSERT_NE(serve, nullptr) << error;
  dds::Participant p;
  ASSERT_EQ(p.open(dds::test::loopback_domain(49)), "");
  dds::TopicWriter head;
  ASSERT_EQ(head.open(p, "rt/head_controller/joint_trajectory",
                      trajectory_msgs_msg_dds__JointTrajectory__desc, dds::kRosDefaultQos),
            "");
  ASSERT_TRUE(dds::test::wait_until([&] { return head.matched() > 0; }));
  io::Command<double> c{};
  c.torso_lift_m = 0.3;
  c.arm_q_rad[0][2] = 1.0;
  EXPECT_FALSE(serve->take_command(c));  // nothing yet
  const dds::test::TrajectoryMsg m({"head_2_joint", "head_1_joint"}, {-0.5, 0.4});
  ASSERT_TRUE(head.write(&m.msg()));
  ASSERT_TRUE(dds::test::wait_until([&] { return serve->take_command(c); }));
  EXPECT_DOUBLE_EQ(c.head_pan_tilt_rad[0], 0.4);
  EXPECT_DOUBLE_EQ(c.head_pan_tilt_rad[1], -0.5);
  EXPECT_DOUBLE_EQ(c.torso_lift_m, 0.3);
  EXPECT_DOUBLE_EQ(c.arm_q_rad[0][2], 1.0);
  EXPECT_FALSE(serve->take_command(c));
  // A partial goal (PAL's controllers refuse it too) changes nothing.
  const dds::test::TrajectoryMsg partial({"head_1_joint"}, {0.9});
  ASSERT_TRUE(head.write(&partial.msg()));
  ASSERT_TRUE(head.write(&m.msg()));  // after it, so the refusal has been handled
  ASSERT_TRUE(dds::test::wait_until([&] { return serve->take_command(c); }));
  EXPECT_DOUBLE_EQ(c.head_pan_tilt_rad[0], 0.4);
}

TEST(Ros2Serve, Ticks_ComeInArrivalOrderAndTheRingDropsTheOldest) {
  std::string error;
  std::unique_ptr<host_sim::ServeBus> serve = host_sim::make_ros2_serve_bus(config(50), error);
  ASSERT_NE(serve, nullptr) << error;
  dds::Participant p;
  ASSERT_EQ(p.open(dds::test::loopback_domain(50)), "");
  dds::TopicWriter ticks;
  ASSERT_EQ(ticks.open(p, dds::kCoreTickTopic, teleop_msgs_msg_dds__CoreTick__desc,
                       dds::TopicQos{dds::Reliability::kReliable, 100}),
            "");
  ASSERT_TRUE(dds::test::wait_until([&] { return ticks.matched() > 0; }));
  host_sim::ServedTick t;
  EXPECT_FALSE(serve->take_tick(t));
  EXPECT_FALSE(serve->wait_tick(milliseconds(1)));
  for (std::uint32_t i = 1; i <= 70; ++i) {
    io::TickRecord<double> r{};
    r.tick = i;
    const teleop_msgs_msg_dds__CoreTick_ m = dds::to_core_tick(r, i * 10ULL);
    ASSERT_TRUE(ticks.write(&m));
  }
  ASSERT_TRUE(serve->wait_tick(milliseconds(5000)));
  // Every record reached the ring (the last one is there), then 64 remain, oldest first.
  std::vector<std::uint32_t> got;
  ASSERT_TRUE(dds::test::wait_until([&] {
    while (serve->take_tick(t)) {
      got.push_back(t.record.tick);
      EXPECT_EQ(t.state_stamp_ns, t.record.tick * 10ULL);
    }
    return !got.empty() && got.back() == 70U;
  }));
  // Local delivery is synchronous in Cyclone: all 70 were in before the first take.
  ASSERT_EQ(got.size(), 64U);
  EXPECT_EQ(got.front(), 7U);
  for (std::size_t i = 1; i < got.size(); ++i) {
    EXPECT_EQ(got[i], got[i - 1] + 1U);
  }
}

TEST(Ros2Serve, OnboardBusAndServedRobot_CloseTheLoop) {
  std::string error;
  std::unique_ptr<host_sim::ServeBus> serve = host_sim::make_ros2_serve_bus(config(51), error);
  ASSERT_NE(serve, nullptr) << error;
  std::unique_ptr<RobotBus> bus = open_bus(config(51));
  ASSERT_NE(bus, nullptr);
  io::RobotState<double> s{};
  s.arm_q_rad[1][3] = 1.25;
  s.base = {2.0, 1.0, 0.5, 0.1, 0.0, 0.0};
  s.scan.count = 90;
  s.scan.angle_increment_rad = 0.03125;
  s.scan.range_max_m = 10.0;
  s.scan.sequence = 1;
  for (std::size_t i = 0; i < 90; ++i) {
    s.scan.ranges_m[i] = 3.0;
  }
  BusState got{};
  std::uint64_t stamp = 0;
  ASSERT_TRUE(dds::test::wait_until([&] {
    stamp += 10000000ULL;
    s.scan.sequence++;
    serve->publish_state(s, stamp);
    return bus->wait_state(milliseconds(100)) && bus->read_state(got) &&
           got.state.base.x_m == 2.0 && got.state.scan.count == 90;
  }));
  EXPECT_DOUBLE_EQ(got.state.arm_q_rad[1][3], 1.25);
  EXPECT_NEAR(got.state.base.yaw_rad, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(got.state.scan.ranges_m[10], 3.0);

  BusCommand c = sample_command();
  c.state_stamp_ns = got.stamp_ns;
  // The served robot's readers must have matched the bus's writers before the command goes.
  host_sim::ServedTick tick;
  io::Command<double> cmd{};
  ASSERT_TRUE(dds::test::wait_until([&] {
    bus->post(c);
    bus->flush();
    return serve->wait_tick(milliseconds(100)) && serve->take_tick(tick);
  }));
  EXPECT_EQ(tick.record.tick, 77U);
  EXPECT_EQ(tick.state_stamp_ns, got.stamp_ns);
  // The tick record is published after the commands: they are there once it is.
  ASSERT_TRUE(serve->take_command(cmd));
  EXPECT_EQ(cmd.arm_q_rad, c.command.arm_q_rad);
  EXPECT_EQ(cmd.head_pan_tilt_rad, c.command.head_pan_tilt_rad);
  EXPECT_EQ(cmd.gripper_closed, c.command.gripper_closed);
  EXPECT_DOUBLE_EQ(cmd.torso_lift_m, 0.15);
  EXPECT_DOUBLE_EQ(cmd.base.vx_mps, 0.3);
  EXPECT_DOUBLE_EQ(cmd.base.wz_radps, 0.5);
}

TEST(Ros2Serve, CameraPictures_ReachTheBussSink_AndNonImagesAreRefused) {
  std::string error;
  std::unique_ptr<host_sim::ServeBus> serve = host_sim::make_ros2_serve_bus(config(54), error);
  ASSERT_NE(serve, nullptr) << error;
  std::unique_ptr<RobotBus> bus = open_bus(config(54));
  ASSERT_NE(bus, nullptr);
  const auto sink = std::make_unique<hal::FrameMailbox>();
  bus->set_frame_sink(sink.get());
  std::string png = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n', 0, 0, 0, 13,
                     'I',    'H', 'D', 'R', 0,    0,    0,      32,   0, 0, 0, 24};
  png.append(200, 'x');
  std::uint64_t stamp = 0;
  ASSERT_TRUE(dds::test::wait_until([&] {
    stamp += 1'000'000'000ULL;
    EXPECT_TRUE(serve->publish_camera(png, stamp));
    return sink->sequence() > 0;
  }));
  std::vector<std::uint8_t> got(hal::FrameMailbox::kMaxBytes);
  std::uint64_t seen = 0;
  std::uint64_t got_stamp = 0;
  const std::size_t n = sink->take(seen, got, got_stamp);
  ASSERT_EQ(n, png.size());
  EXPECT_TRUE(std::equal(png.begin(), png.end(), got.begin(),
                         [](char a, std::uint8_t b) { return static_cast<std::uint8_t>(a) == b; }));
  EXPECT_EQ(got_stamp % 1'000'000'000ULL, 0U);
  // Something that is neither JPEG nor PNG never reaches the page.
  const std::uint64_t before = sink->sequence();
  ASSERT_TRUE(dds::test::wait_until([&] {
    EXPECT_TRUE(serve->publish_camera("not a picture at all", stamp));
    const std::string j = bus->counters_json();
    const std::size_t at = j.find(R"("camera": {)");
    const std::string camera = at == std::string::npos ? "" : j.substr(at, j.find('}', at) - at);
    return !camera.empty() && camera.find(R"("refused": 0)") == std::string::npos;
  }));
  EXPECT_EQ(sink->sequence(), before);
}

}  // namespace
}  // namespace teleop::onboard
