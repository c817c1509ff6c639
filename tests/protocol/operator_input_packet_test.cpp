// The operator-input packet: byte layout, round trips and every error path.

#include "firmware/protocol/operator_input_packet.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "firmware/math/fixed_math.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "tests/protocol/test_packets.hpp"

namespace teleop::protocol {
namespace {

using Buffer = std::array<std::uint8_t, kOperatorInputBytes>;
using testing::sample_input;

Buffer encoded(const io::OperatorInput<double>& in) {
  Buffer b{};
  const EncodeResult r = encode(in, std::span<std::uint8_t>(b));
  EXPECT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.size, kOperatorInputBytes);
  return b;
}

/// Rewrites the CRC after a deliberate edit, so the edit reaches the value checks.
void recrc(Buffer& b) {
  put_crc(std::span<std::uint8_t>(b), b.size());
}

ProtocolStatus decode_status_of(std::span<const std::uint8_t> b) {
  return decode_operator_input<double>(b).status;
}

void expect_same(const io::OperatorInput<double>& a, const io::OperatorInput<double>& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.device, b.device);
  EXPECT_EQ(a.head.tracked, b.head.tracked);
  EXPECT_EQ(a.head.pose.position_m, b.head.pose.position_m);
  EXPECT_EQ(a.head.pose.orientation_wxyz, b.head.pose.orientation_wxyz);
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& x = a.hands[s];
    const auto& y = b.hands[s];
    EXPECT_EQ(x.pose.tracked, y.pose.tracked) << s;
    EXPECT_EQ(x.pose.pose.position_m, y.pose.pose.position_m) << s;
    EXPECT_EQ(x.pose.pose.orientation_wxyz, y.pose.pose.orientation_wxyz) << s;
    EXPECT_EQ(x.grip, y.grip) << s;
    EXPECT_EQ(x.trigger, y.trigger) << s;
    EXPECT_EQ(x.menu, y.menu) << s;
    EXPECT_EQ(x.pad, y.pad) << s;
    EXPECT_EQ(x.pad_pressed, y.pad_pressed) << s;
  }
}

TEST(OperatorInputPacket, RoundTrip_Double) {
  const auto in = sample_input<double>();
  const Buffer b = encoded(in);
  const auto r = decode_operator_input<double>(b);
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  expect_same(in, r.value);
}

TEST(OperatorInputPacket, RoundTrip_FloatToDouble) {
  const auto in = sample_input<float>();
  Buffer b{};
  ASSERT_EQ(encode(in, std::span<std::uint8_t>(b)).status, ProtocolStatus::kOk);
  const auto r = decode_operator_input<double>(b);
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  expect_same(sample_input<double>(), r.value);
}

TEST(OperatorInputPacket, RoundTrip_DefaultInput) {
  const io::OperatorInput<double> in;
  const auto r = decode_operator_input<double>(encoded(in));
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  expect_same(in, r.value);
}

TEST(OperatorInputPacket, Layout_HeaderAndFieldBytes) {
  const Buffer b = encoded(sample_input<double>());
  // "TOPI", version 1, flags 0, length 144 LE, sequence 0xA1B2C3D4 LE.
  const std::array<std::uint8_t, 12> kHeader{'T',  'O',  'P',  'I',  1,    0,
                                             0x90, 0x00, 0xD4, 0xC3, 0xB2, 0xA1};
  for (std::size_t i = 0; i < kHeader.size(); ++i) {
    EXPECT_EQ(b[i], kHeader[i]) << i;
  }
  EXPECT_EQ(b[12], 1);     // device kQuest3
  EXPECT_EQ(b[13], 0x01);  // head tracked
  // head px = 0.25f = 0x3E800000 at offset 16, little-endian.
  EXPECT_EQ(b[16], 0x00);
  EXPECT_EQ(b[17], 0x00);
  EXPECT_EQ(b[18], 0x80);
  EXPECT_EQ(b[19], 0x3E);
  // left grip 1.0f = 0x3F800000 at 44 + 28.
  EXPECT_EQ(get_u32(b, 72), 0x3F800000U);
  // buttons: left tracked + pad pressed (0b101), right menu (0b010).
  EXPECT_EQ(b[44 + 44], 0x05);
  EXPECT_EQ(b[92 + 44], 0x02);
  EXPECT_EQ(get_u32(b, 140), crc32(std::span<const std::uint8_t>(b).first(140)));
}

TEST(OperatorInputPacket, Encode_TooShortBuffer) {
  std::array<std::uint8_t, kOperatorInputBytes - 1> small{};
  const EncodeResult r = encode(sample_input<double>(), std::span<std::uint8_t>(small));
  EXPECT_EQ(r.status, ProtocolStatus::kTooShort);
  EXPECT_EQ(r.size, 0U);
}

TEST(OperatorInputPacket, Encode_RejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Buffer b{};
  auto expect_bad = [&](io::OperatorInput<double> in, const char* what) {
    EXPECT_EQ(encode(in, std::span<std::uint8_t>(b)).status, ProtocolStatus::kBadValue) << what;
  };
  auto in = sample_input<double>();
  in.hands[0].grip = nan;
  expect_bad(in, "nan grip");
  in = sample_input<double>();
  in.hands[1].trigger = 1.5;
  expect_bad(in, "trigger > 1");
  in = sample_input<double>();
  in.hands[1].pad[0] = -1.01;
  expect_bad(in, "pad < -1");
  in = sample_input<double>();
  in.head.pose.position_m[2] = 1e300;  // beyond float: must not be narrowed
  expect_bad(in, "huge position");
  in = sample_input<double>();
  in.head.pose.position_m[0] = std::numeric_limits<double>::infinity();
  expect_bad(in, "inf position");
  in = sample_input<double>();
  in.hands[0].pose.pose.orientation_wxyz[3] = 2.0;
  expect_bad(in, "quaternion component 2");
  in = sample_input<double>();
  in.device = static_cast<io::InputDevice>(7);
  expect_bad(in, "unknown device");
}

TEST(OperatorInputPacket, Decode_TooShort) {
  const Buffer b = encoded(sample_input<double>());
  const std::span<const std::uint8_t> all(b);
  EXPECT_EQ(decode_status_of(all.first(0)), ProtocolStatus::kTooShort);
  EXPECT_EQ(decode_status_of(all.first(15)), ProtocolStatus::kTooShort);
  EXPECT_EQ(decode_status_of(all.first(16)), ProtocolStatus::kTooShort);
  EXPECT_EQ(decode_status_of(all.first(143)), ProtocolStatus::kTooShort);
}

TEST(OperatorInputPacket, Decode_BadMagic_IncludingAStatusPacket) {
  Buffer b = encoded(sample_input<double>());
  b[3] = 'X';
  EXPECT_EQ(decode_status_of(b), ProtocolStatus::kBadMagic);
  std::array<std::uint8_t, kStatusBytes> s{};
  ASSERT_EQ(encode(testing::sample_status<double>(), std::span<std::uint8_t>(s)).status,
            ProtocolStatus::kOk);
  EXPECT_EQ(decode_status_of(s), ProtocolStatus::kBadMagic);
}

TEST(OperatorInputPacket, Decode_BadVersion) {
  Buffer b = encoded(sample_input<double>());
  b[4] = 2;
  recrc(b);
  EXPECT_EQ(decode_status_of(b), ProtocolStatus::kBadVersion);
}

TEST(OperatorInputPacket, Decode_BadLength_FieldOrTrailingBytes) {
  Buffer b = encoded(sample_input<double>());
  b[6] = 0x91;
  EXPECT_EQ(decode_status_of(b), ProtocolStatus::kBadLength);
  std::array<std::uint8_t, kOperatorInputBytes + 1> longer{};
  const Buffer good = encoded(sample_input<double>());
  for (std::size_t i = 0; i < good.size(); ++i) {
    longer[i] = good[i];
  }
  EXPECT_EQ(decode_status_of(longer), ProtocolStatus::kBadLength);
}

TEST(OperatorInputPacket, Decode_BadCrc_PayloadOrTrailer) {
  Buffer b = encoded(sample_input<double>());
  b[50] = static_cast<std::uint8_t>(b[50] ^ 0x10U);
  EXPECT_EQ(decode_status_of(b), ProtocolStatus::kBadCrc);
  Buffer c = encoded(sample_input<double>());
  c[143] = static_cast<std::uint8_t>(c[143] ^ 0x80U);
  EXPECT_EQ(decode_status_of(c), ProtocolStatus::kBadCrc);
}

TEST(OperatorInputPacket, Decode_BadValue_EachCheck) {
  auto expect_bad = [](auto edit, const char* what) {
    Buffer b = encoded(sample_input<double>());
    edit(b);
    recrc(b);
    const auto r = decode_operator_input<double>(b);
    EXPECT_EQ(r.status, ProtocolStatus::kBadValue) << what;
    EXPECT_EQ(r.value.sequence, 0U) << "no partial value on error: " << what;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expect_bad([&](Buffer& b) { put_f32(b, 16, nan); }, "nan head position");
  expect_bad([&](Buffer& b) { put_f32(b, 28, inf); }, "inf head quaternion");
  expect_bad([&](Buffer& b) { put_f32(b, 44 + 28, 1.5F); }, "left grip 1.5");
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 32, -0.1F); }, "right trigger -0.1");
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 40, nan); }, "right pad y nan");
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 0, 101.0F); }, "right position 101 m");
  expect_bad([](Buffer& b) { b[12] = 2; }, "device 2");
  expect_bad([](Buffer& b) { b[13] = 0x02; }, "head flag bit 1");
  expect_bad([](Buffer& b) { b[15] = 1; }, "reserved byte");
  expect_bad([](Buffer& b) { b[5] = 1; }, "header flags");
  expect_bad([](Buffer& b) { b[44 + 44] = 0x08; }, "left button bit 3");
  expect_bad([](Buffer& b) { b[92 + 47] = 1; }, "right reserved byte");
}

TEST(OperatorInputPacket, Decode_NonUnitQuaternionPasses_ForTheCoreToFlag) {
  auto in = sample_input<double>();
  in.head.pose.orientation_wxyz = {0.0, 0.0, 0.0, 0.0};
  const auto r = decode_operator_input<double>(encoded(in));
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.value.head.pose.orientation_wxyz[0], 0.0);
}

TEST(OperatorInputPacket, RoundTrip_FixedPoint) {
  using Q = math::Q16_16;
  const auto in = sample_input<Q>();  // every sample value is a multiple of 2^-16
  std::array<std::uint8_t, kOperatorInputBytes> b{};
  ASSERT_EQ(encode(in, std::span<std::uint8_t>(b)).status, ProtocolStatus::kOk);
  EXPECT_EQ(b, encoded(sample_input<double>())) << "same bytes whatever the scalar";
  const auto r = decode_operator_input<Q>(b);
  ASSERT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.value.head.pose.position_m, in.head.pose.position_m);
  EXPECT_EQ(r.value.hands[1].pad, in.hands[1].pad);
  EXPECT_EQ(r.value.hands[0].trigger, in.hands[0].trigger);
}

TEST(ProtocolStatus, Names) {
  EXPECT_STREQ(to_string(ProtocolStatus::kOk), "ok");
  EXPECT_STREQ(to_string(ProtocolStatus::kBadCrc), "bad_crc");
  EXPECT_STREQ(to_string(ProtocolStatus::kBadValue), "bad_value");
}

}  // namespace
}  // namespace teleop::protocol
