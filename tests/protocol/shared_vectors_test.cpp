// The packet vectors shared with the operator's page (tests/protocol/vectors/): the C++
// encoders produce exactly the bytes each vector holds, and the C++ decoders (the frame, the
// tag, the payload checks; for statuses the operator's whole accept path) accept them with
// the values the vector describes. The page's tests (tools/operator/test/vectors.test.mjs)
// check its JavaScript against the same files, so the two sides agree byte for byte.

#include "tests/protocol/shared_vectors.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_sender.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::protocol {
namespace {

using testing::InputVector;
using testing::StatusVector;

std::string vectors_file(const char* name) {
  return std::string(TELEOP_PROTOCOL_VECTORS_DIR).append("/").append(name);
}

/// A value as the wire carries it: the binary32 nearest to the vector's decimal.
double f32(double v) {
  return static_cast<double>(static_cast<float>(v));
}

std::string where(const std::string& name, int line) {
  return std::string(name).append(" (line ").append(std::to_string(line)).append(")");
}

void expect_pose_eq(const io::TrackedPose<double>& got, const io::TrackedPose<double>& want,
                    const std::string& what) {
  EXPECT_EQ(got.tracked, want.tracked) << what;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got.pose.position_m[i], f32(want.pose.position_m[i])) << what << " p" << i;
  }
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(got.pose.orientation_wxyz[i], f32(want.pose.orientation_wxyz[i]))
        << what << " q" << i;
  }
}

TEST(SharedVectors, OperatorInput_TheEncoderProducesEveryVectorsBytes_AndTheDecoderAcceptsThem) {
  std::string error;
  const std::vector<InputVector> vectors =
      testing::load_input_vectors(vectors_file("operator_input_v2.txt"), error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_GE(vectors.size(), 8U);
  for (const InputVector& v : vectors) {
    const std::string what = where(v.name, v.line);
    ASSERT_EQ(v.packet.size(), kOperatorInputBytes) << what;
    const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(v.key)};
    std::array<std::uint8_t, kOperatorInputBytes> b{};
    const EncodeResult r = encode_operator_input(v.input, v.header, auth, std::span(b));
    ASSERT_EQ(r.status, ProtocolStatus::kOk) << what;
    EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.end()), v.packet) << what;

    const std::span<const std::uint8_t> p(v.packet);
    ASSERT_EQ(check_frame(p, kOperatorInputMagic, kOperatorInputBytes), ProtocolStatus::kOk)
        << what;
    EXPECT_TRUE(auth.verify(tagged_part(p), tag_part(p))) << what;
    const Header h = get_header(p);
    EXPECT_EQ(h.flags, v.input.estop ? kFlagEstop : 0U) << what;
    EXPECT_EQ(h.session_id, v.header.session_id) << what;
    EXPECT_EQ(h.counter, v.header.counter) << what;
    EXPECT_EQ(h.timestamp_ns, v.header.timestamp_ns) << what;
    EXPECT_EQ(h.peer, v.header.peer) << what;
    io::OperatorInput<double> got;
    ASSERT_TRUE(decode_operator_payload(p, got)) << what;
    EXPECT_EQ(got.device, v.input.device) << what;
    EXPECT_EQ(got.estop, v.input.estop) << what;
    expect_pose_eq(got.head, v.input.head, what + " head");
    for (std::size_t side = 0; side < 2; ++side) {
      const io::ControllerInput<double>& g = got.hands[side];
      const io::ControllerInput<double>& w = v.input.hands[side];
      const std::string hand = what + (side == 0 ? " left" : " right");
      expect_pose_eq(g.pose, w.pose, hand);
      EXPECT_EQ(g.grip, f32(w.grip)) << hand;
      EXPECT_EQ(g.trigger, f32(w.trigger)) << hand;
      EXPECT_EQ(g.pad[0], f32(w.pad[0])) << hand;
      EXPECT_EQ(g.pad[1], f32(w.pad[1])) << hand;
      EXPECT_EQ(g.menu, w.menu) << hand;
      EXPECT_EQ(g.pad_pressed, w.pad_pressed) << hand;
    }
  }
}

TEST(SharedVectors, Status_TheEncoderProducesEveryVectorsBytes_AndTheOperatorAcceptsThem) {
  std::string error;
  const std::vector<StatusVector> vectors =
      testing::load_status_vectors(vectors_file("status_v2.txt"), error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_GE(vectors.size(), 4U);
  for (const StatusVector& v : vectors) {
    const std::string what = where(v.name, v.line);
    ASSERT_EQ(v.packet.size(), kStatusBytes) << what;
    const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(v.key)};
    std::array<std::uint8_t, kStatusBytes> b{};
    const EncodeResult r = encode_status(v.status, v.header, auth, std::span(b));
    ASSERT_EQ(r.status, ProtocolStatus::kOk) << what;
    EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.end()), v.packet) << what;

    // A new operator session that the status answers takes it as its first (rebinding).
    OperatorSender<double, hal::SodiumHmac128> sender(auth, v.header.peer);
    io::Status<double> got;
    ASSERT_EQ(sender.accept_status(std::span<const std::uint8_t>(v.packet), 0, got),
              StatusVerdict::kRebound)
        << what;
    EXPECT_EQ(sender.robot_nonce(), v.header.session_id) << what;
    const io::Status<double>& w = v.status;
    EXPECT_EQ(got.tick, w.tick) << what;
    for (std::size_t side = 0; side < 2; ++side) {
      const io::ArmStatus<double>& ga = got.arms[side];
      const io::ArmStatus<double>& wa = w.arms[side];
      EXPECT_EQ(ga.engaged, wa.engaged) << what << " arm " << side;
      EXPECT_EQ(ga.homing, wa.homing) << what << " arm " << side;
      EXPECT_EQ(ga.gripper_closed, wa.gripper_closed) << what << " arm " << side;
      EXPECT_EQ(ga.extension_warning, wa.extension_warning) << what << " arm " << side;
      EXPECT_EQ(ga.ik_status, wa.ik_status) << what << " arm " << side;
      EXPECT_EQ(ga.extension_m, f32(wa.extension_m)) << what << " arm " << side;
    }
    EXPECT_EQ(got.torso_lift_m, f32(w.torso_lift_m)) << what;
    EXPECT_EQ(got.torso_fraction, f32(w.torso_fraction)) << what;
    EXPECT_EQ(got.remaining_s, f32(w.remaining_s)) << what;
    EXPECT_EQ(got.limits_hit, w.limits_hit) << what;
    EXPECT_EQ(got.input_flags, w.input_flags) << what;
    EXPECT_EQ(got.damping_active, w.damping_active) << what;
    EXPECT_EQ(got.has_time_limit, w.has_time_limit) << what;
    EXPECT_EQ(got.guard_active, w.guard_active) << what;
    EXPECT_EQ(got.estop, w.estop) << what;
    EXPECT_EQ(got.minimap.proximity, w.minimap.proximity) << what;
    EXPECT_EQ(got.minimap.min_distance_m, f32(w.minimap.min_distance_m)) << what;
    ASSERT_EQ(got.minimap.count, w.minimap.count) << what;
    for (std::size_t i = 0; i < got.minimap.count; ++i) {
      EXPECT_EQ(got.minimap.points_m[i][0], f32(w.minimap.points_m[i][0])) << what << " " << i;
      EXPECT_EQ(got.minimap.points_m[i][1], f32(w.minimap.points_m[i][1])) << what << " " << i;
    }
  }
}

}  // namespace
}  // namespace teleop::protocol
