// The status packet: byte layout, round trips and every error path.

#include "firmware/protocol/status_packet.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "firmware/protocol/operator_input_packet.hpp"
#include "tests/protocol/test_packets.hpp"

namespace teleop::protocol {
namespace {

using Buffer = std::array<std::uint8_t, kStatusBytes>;
using testing::sample_status;

Buffer encoded(const io::Status<double>& s) {
  Buffer b{};
  const EncodeResult r = encode(s, std::span<std::uint8_t>(b));
  EXPECT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.size, kStatusBytes);
  return b;
}

void recrc(Buffer& b) {
  put_crc(std::span<std::uint8_t>(b), b.size());
}

void expect_same(const io::Status<double>& a, const io::Status<double>& b) {
  EXPECT_EQ(a.tick, b.tick);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(a.arms[s].engaged, b.arms[s].engaged) << s;
    EXPECT_EQ(a.arms[s].homing, b.arms[s].homing) << s;
    EXPECT_EQ(a.arms[s].gripper_closed, b.arms[s].gripper_closed) << s;
    EXPECT_EQ(a.arms[s].extension_warning, b.arms[s].extension_warning) << s;
    EXPECT_EQ(a.arms[s].extension_m, b.arms[s].extension_m) << s;
    EXPECT_EQ(a.arms[s].ik_status, b.arms[s].ik_status) << s;
  }
  EXPECT_EQ(a.torso_lift_m, b.torso_lift_m);
  EXPECT_EQ(a.torso_fraction, b.torso_fraction);
  EXPECT_EQ(a.damping_active, b.damping_active);
  EXPECT_EQ(a.minimap.count, b.minimap.count);
  EXPECT_EQ(a.minimap.points_m, b.minimap.points_m);
  EXPECT_EQ(a.minimap.min_distance_m, b.minimap.min_distance_m);
  EXPECT_EQ(a.minimap.proximity, b.minimap.proximity);
  EXPECT_EQ(a.has_time_limit, b.has_time_limit);
  EXPECT_EQ(a.remaining_s, b.remaining_s);
  EXPECT_EQ(a.limits_hit, b.limits_hit);
  EXPECT_EQ(a.input_flags, b.input_flags);
}

TEST(StatusPacket, RoundTrip_Double) {
  const auto s = sample_status<double>();
  const auto r = decode_status<double>(encoded(s));
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  expect_same(s, r.value);
}

TEST(StatusPacket, RoundTrip_FullMiniMapAndDefault) {
  auto s = sample_status<double>();
  s.minimap.count = io::kMiniMapPoints;
  for (std::size_t i = 0; i < io::kMiniMapPoints; ++i) {
    s.minimap.points_m[i] = {0.125 * static_cast<double>(i), -2.0};
  }
  const auto r = decode_status<double>(encoded(s));
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  expect_same(s, r.value);
  const io::Status<double> d;
  const auto rd = decode_status<double>(encoded(d));
  ASSERT_EQ(rd.status, ProtocolStatus::kOk);
  expect_same(d, rd.value);
}

TEST(StatusPacket, PointsPastCount_TravelAsZeros) {
  auto s = sample_status<double>();
  s.minimap.points_m[40] = {3.0, 4.0};  // not in use (count 5)
  const Buffer b = encoded(s);
  EXPECT_EQ(get_u32(b, 56 + 8 * 40), 0U);
  const auto r = decode_status<double>(b);
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.value.minimap.points_m[40][0], 0.0);
}

TEST(StatusPacket, Layout_HeaderAndFieldBytes) {
  const Buffer b = encoded(sample_status<double>());
  EXPECT_EQ(b[0], 'T');
  EXPECT_EQ(b[3], 'S');
  EXPECT_EQ(get_u16(b, 6), kStatusBytes);
  EXPECT_EQ(get_u32(b, 8), 123456789U);
  EXPECT_EQ(b[12], 0x05);  // left engaged + gripper closed
  EXPECT_EQ(b[13], 2);     // left ik_status
  EXPECT_EQ(b[20], 0x0A);  // right homing + extension warning
  EXPECT_EQ(get_f32(b, 16), 0.625F);
  EXPECT_EQ(get_f32(b, 36), 287.5F);
  EXPECT_EQ(get_u32(b, 40), io::kLimitHeadPan | io::kLimitLeftArmExtension);
  EXPECT_EQ(b[48], 0x03);  // damping + time limit
  EXPECT_EQ(b[49], 2);     // red
  EXPECT_EQ(get_u16(b, 50), 5U);
  EXPECT_EQ(get_f32(b, 56 + 8 * 2), 1.0F);
}

TEST(StatusPacket, Encode_TooShortAndBadValues) {
  std::array<std::uint8_t, kStatusBytes - 1> small{};
  EXPECT_EQ(encode(sample_status<double>(), std::span<std::uint8_t>(small)).status,
            ProtocolStatus::kTooShort);
  Buffer b{};
  auto expect_bad = [&](const io::Status<double>& s, const char* what) {
    EXPECT_EQ(encode(s, std::span<std::uint8_t>(b)).status, ProtocolStatus::kBadValue) << what;
  };
  auto s = sample_status<double>();
  s.minimap.count = io::kMiniMapPoints + 1;
  expect_bad(s, "count");
  s = sample_status<double>();
  s.torso_fraction = 1.25;
  expect_bad(s, "fraction");
  s = sample_status<double>();
  s.remaining_s = -1.0;
  expect_bad(s, "negative remaining");
  s = sample_status<double>();
  s.arms[1].extension_m = std::numeric_limits<double>::quiet_NaN();
  expect_bad(s, "nan extension");
  s = sample_status<double>();
  s.minimap.points_m[4][1] = std::numeric_limits<double>::infinity();
  expect_bad(s, "inf point");
  s = sample_status<double>();
  s.minimap.proximity = static_cast<io::Proximity>(4);
  expect_bad(s, "proximity");
}

TEST(StatusPacket, Decode_FrameErrors) {
  const Buffer good = encoded(sample_status<double>());
  const std::span<const std::uint8_t> all(good);
  EXPECT_EQ(decode_status<double>(all.first(10)).status, ProtocolStatus::kTooShort);
  EXPECT_EQ(decode_status<double>(all.first(kStatusBytes - 4)).status, ProtocolStatus::kTooShort);
  Buffer b = good;
  b[0] = 'X';
  EXPECT_EQ(decode_status<double>(b).status, ProtocolStatus::kBadMagic);
  b = good;
  b[4] = 0;
  EXPECT_EQ(decode_status<double>(b).status, ProtocolStatus::kBadVersion);
  b = good;
  b[7] = 1;
  EXPECT_EQ(decode_status<double>(b).status, ProtocolStatus::kBadLength);
  b = good;
  b[300] = static_cast<std::uint8_t>(b[300] ^ 1U);
  EXPECT_EQ(decode_status<double>(b).status, ProtocolStatus::kBadCrc);
  std::array<std::uint8_t, kOperatorInputBytes> in{};
  ASSERT_EQ(encode(testing::sample_input<double>(), std::span<std::uint8_t>(in)).status,
            ProtocolStatus::kOk);
  EXPECT_EQ(decode_status<double>(in).status, ProtocolStatus::kBadMagic);
}

TEST(StatusPacket, Decode_BadValue_EachCheck) {
  auto expect_bad = [](auto edit, const char* what) {
    Buffer b = encoded(sample_status<double>());
    edit(b);
    recrc(b);
    EXPECT_EQ(decode_status<double>(b).status, ProtocolStatus::kBadValue) << what;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_bad([](Buffer& b) { b[12] = 0x10; }, "arm flag bit 4");
  expect_bad([](Buffer& b) { b[14] = 1; }, "arm reserved");
  expect_bad([&](Buffer& b) { put_f32(b, 24, nan); }, "nan right extension");
  expect_bad([&](Buffer& b) { put_f32(b, 28, 1e5F); }, "huge lift");
  expect_bad([&](Buffer& b) { put_f32(b, 32, -0.5F); }, "fraction < 0");
  expect_bad([&](Buffer& b) { put_f32(b, 36, -1.0F); }, "remaining < 0");
  expect_bad([](Buffer& b) { b[48] = 0x04; }, "flag bit 2");
  expect_bad([](Buffer& b) { b[49] = 4; }, "proximity 4");
  expect_bad([](Buffer& b) { put_u16(b, 50, 73); }, "count 73");
  expect_bad([&](Buffer& b) { put_f32(b, 52, nan); }, "nan min distance");
  expect_bad([&](Buffer& b) { put_f32(b, 56 + 8, nan); }, "nan point in use");
  expect_bad([&](Buffer& b) { put_f32(b, 56 + 8 * 60, 1.0F); }, "point past count not zero");
  // -0.0 == 0.0, but encode() writes +0.0: accepting it would let two datagrams mean one status.
  expect_bad([&](Buffer& b) { put_f32(b, 56 + 8 * 60, -0.0F); }, "point past count -0.0");
}

}  // namespace
}  // namespace teleop::protocol
