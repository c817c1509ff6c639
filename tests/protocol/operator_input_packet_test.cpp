// The operator-input packet, version 2: byte layout, round trips, the frame checks and
// every value and reserved-bit check behind the tag.

#include "firmware/protocol/operator_input_packet.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "firmware/math/fixed_math.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/protocol/test_packets.hpp"

namespace teleop::protocol {
namespace {

using Buffer = std::array<std::uint8_t, kOperatorInputBytes>;
using testing::sample_input;

const hal::SodiumHmac128& auth() {
  static const auto key = testing::test_key();
  static const hal::SodiumHmac128 a{std::span<const std::uint8_t, 32>(key)};
  return a;
}

constexpr Header kHeader{0, 0x1122334455667788ULL, 7, 123456789ULL, 0x99AABBCCDDEEFF00ULL};

template <class S>
Buffer encoded(const io::OperatorInput<S>& in, Header h = kHeader) {
  Buffer b{};
  const EncodeResult r = encode_operator_input(in, h, auth(), std::span<std::uint8_t>(b));
  EXPECT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.size, kOperatorInputBytes);
  return b;
}

/// Frame, tag and payload as the guard checks them, without its session state.
bool decode(const Buffer& b, io::OperatorInput<double>& out) {
  const std::span<const std::uint8_t> s(b);
  return check_frame(s, kOperatorInputMagic, kOperatorInputBytes) == ProtocolStatus::kOk &&
         auth().verify(tagged_part(s), tag_part(s)) && decode_operator_payload(s, out);
}

void expect_same(const io::OperatorInput<double>& a, const io::OperatorInput<double>& b) {
  EXPECT_EQ(a.device, b.device);
  EXPECT_EQ(a.estop, b.estop);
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
  io::OperatorInput<double> out;
  ASSERT_TRUE(decode(encoded(in), out));
  expect_same(in, out);
}

TEST(OperatorInputPacket, RoundTrip_EstopFlag) {
  auto in = sample_input<double>();
  in.estop = true;
  const Buffer b = encoded(in);
  EXPECT_EQ(b[kOffFlags], kFlagEstop);
  io::OperatorInput<double> out;
  ASSERT_TRUE(decode(b, out));
  EXPECT_TRUE(out.estop);
}

TEST(OperatorInputPacket, RoundTrip_FloatToDouble_AndDefault) {
  io::OperatorInput<double> out;
  ASSERT_TRUE(decode(encoded(sample_input<float>()), out));
  expect_same(sample_input<double>(), out);
  ASSERT_TRUE(decode(encoded(io::OperatorInput<double>{}), out));
  expect_same(io::OperatorInput<double>{}, out);
}

TEST(OperatorInputPacket, Layout_HeaderAndFieldBytes) {
  const Buffer b = encoded(sample_input<double>());
  // "TOPI", version 2, flags 0, length 184 (0xB8) little-endian.
  const std::array<std::uint8_t, 8> kFixed{'T', 'O', 'P', 'I', 2, 0, 0xB8, 0x00};
  for (std::size_t i = 0; i < kFixed.size(); ++i) {
    EXPECT_EQ(b[i], kFixed[i]) << i;
  }
  EXPECT_EQ(get_u64(b, 8), kHeader.session_id);
  EXPECT_EQ(b[8], 0x88);  // little-endian
  EXPECT_EQ(get_u64(b, 16), 7U);
  EXPECT_EQ(get_u64(b, 24), kHeader.timestamp_ns);
  EXPECT_EQ(get_u64(b, 32), kHeader.peer);
  EXPECT_EQ(b[40], 1);                          // device kQuest3
  EXPECT_EQ(b[41], 0x01);                       // head tracked
  EXPECT_EQ(get_u32(b, 44), 0x3E800000U);       // head px = 0.25f
  EXPECT_EQ(get_u32(b, 72 + 28), 0x3F800000U);  // left grip 1.0f
  EXPECT_EQ(b[72 + 44], 0x05);                  // left: tracked + pad pressed
  EXPECT_EQ(b[120 + 44], 0x02);                 // right: menu
  std::array<std::uint8_t, 16> tag{};
  auth().tag(std::span<const std::uint8_t>(b).first(168), tag);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(b[168 + i], tag[i]) << i;
  }
}

TEST(OperatorInputPacket, Encode_TooShortBuffer) {
  std::array<std::uint8_t, kOperatorInputBytes - 1> small{};
  const EncodeResult r = encode_operator_input(sample_input<double>(), kHeader, auth(),
                                               std::span<std::uint8_t>(small));
  EXPECT_EQ(r.status, ProtocolStatus::kTooShort);
  EXPECT_EQ(r.size, 0U);
}

TEST(OperatorInputPacket, Encode_RejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Buffer b{};
  auto expect_bad = [&](const io::OperatorInput<double>& in, const char* what) {
    EXPECT_EQ(encode_operator_input(in, kHeader, auth(), std::span<std::uint8_t>(b)).status,
              ProtocolStatus::kBadValue)
        << what;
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

TEST(OperatorInputPacket, Frame_TooShort_BadMagic_BadLength_BadVersion) {
  const Buffer b = encoded(sample_input<double>());
  const std::span<const std::uint8_t> all(b);
  auto frame = [](std::span<const std::uint8_t> s) {
    return check_frame(s, kOperatorInputMagic, kOperatorInputBytes);
  };
  EXPECT_EQ(frame(all.first(0)), ProtocolStatus::kTooShort);
  EXPECT_EQ(frame(all.first(55)), ProtocolStatus::kTooShort);
  EXPECT_EQ(frame(all.first(56)), ProtocolStatus::kBadLength) << "length field says 184";
  EXPECT_EQ(frame(all.first(183)), ProtocolStatus::kBadLength);
  std::array<std::uint8_t, kOperatorInputBytes + 1> longer{};
  std::copy(b.begin(), b.end(), longer.begin());
  EXPECT_EQ(frame(longer), ProtocolStatus::kBadLength) << "trailing byte";
  Buffer c = b;
  c[6] = 0xB9;
  EXPECT_EQ(frame(c), ProtocolStatus::kBadLength) << "length field";
  c = b;
  c[3] = 'X';
  EXPECT_EQ(frame(c), ProtocolStatus::kBadMagic);
  std::array<std::uint8_t, kStatusBytes> s{};
  ASSERT_EQ(
      encode_status(testing::sample_status<double>(), kHeader, auth(), std::span<std::uint8_t>(s))
          .status,
      ProtocolStatus::kOk);
  EXPECT_EQ(frame(s), ProtocolStatus::kBadMagic) << "a status fed to the input side";
  c = b;
  c[4] = 1;
  EXPECT_EQ(frame(c), ProtocolStatus::kBadVersion) << "a version-1 header";
}

TEST(OperatorInputPacket, AnyEditedByte_FailsTheTag) {
  const Buffer good = encoded(sample_input<double>());
  for (std::size_t i = 0; i < good.size(); ++i) {
    Buffer b = good;
    b[i] = static_cast<std::uint8_t>(b[i] ^ 0x01U);
    const std::span<const std::uint8_t> s(b);
    EXPECT_FALSE(auth().verify(tagged_part(s), tag_part(s))) << i;
  }
}

TEST(OperatorInputPacket, BadValue_EachCheckAndReservedBit) {
  auto expect_bad = [](auto edit, const char* what) {
    Buffer b = encoded(sample_input<double>());
    edit(b);
    testing::retag(std::span<std::uint8_t>(b), auth());
    io::OperatorInput<double> out;
    out.sequence = 77;
    EXPECT_FALSE(decode(b, out)) << what;
    EXPECT_EQ(out.sequence, 77U) << "out untouched: " << what;
    EXPECT_EQ(out.device, io::InputDevice::kViveWand) << "out untouched: " << what;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expect_bad([&](Buffer& b) { put_f32(b, 44, nan); }, "nan head position");
  expect_bad([&](Buffer& b) { put_f32(b, 56, inf); }, "inf head quaternion");
  expect_bad([&](Buffer& b) { put_f32(b, 72 + 28, 1.5F); }, "left grip 1.5");
  expect_bad([&](Buffer& b) { put_f32(b, 120 + 32, -0.1F); }, "right trigger -0.1");
  expect_bad([&](Buffer& b) { put_f32(b, 120 + 40, nan); }, "right pad y nan");
  expect_bad([&](Buffer& b) { put_f32(b, 120 + 0, 101.0F); }, "right position 101 m");
  expect_bad([](Buffer& b) { b[40] = 2; }, "device 2");
  for (std::uint8_t bit = 1; bit < 8; ++bit) {
    expect_bad([bit](Buffer& b) { b[5] = static_cast<std::uint8_t>(1U << bit); },
               "header flag bit 1..7");
    expect_bad([bit](Buffer& b) { b[41] = static_cast<std::uint8_t>(1U << bit); },
               "head flag bit 1..7");
  }
  expect_bad([](Buffer& b) { b[42] = 1; }, "reserved byte 42");
  expect_bad([](Buffer& b) { b[43] = 0x80; }, "reserved byte 43");
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t at = 72 + 48 * side;
    for (std::uint8_t bit = 3; bit < 8; ++bit) {
      expect_bad([=](Buffer& b) { b[at + 44] = static_cast<std::uint8_t>(1U << bit); },
                 "button bit 3..7");
    }
    for (std::size_t r = 45; r < 48; ++r) {
      expect_bad([=](Buffer& b) { b[at + r] = 1; }, "hand reserved byte");
    }
  }
}

TEST(OperatorInputPacket, NonUnitQuaternionPasses_ForTheCoreToFlag) {
  auto in = sample_input<double>();
  in.head.pose.orientation_wxyz = {0.0, 0.0, 0.0, 0.0};
  io::OperatorInput<double> out;
  ASSERT_TRUE(decode(encoded(in), out));
  EXPECT_EQ(out.head.pose.orientation_wxyz[0], 0.0);
}

TEST(OperatorInputPacket, RoundTrip_FixedPoint_SameBytes) {
  using Q = math::Q16_16;
  const auto in = sample_input<Q>();  // every sample value is a multiple of 2^-16
  const Buffer b = encoded(in);
  EXPECT_EQ(b, encoded(sample_input<double>())) << "same bytes whatever the scalar";
  io::OperatorInput<Q> out;
  const std::span<const std::uint8_t> s(b);
  ASSERT_TRUE(decode_operator_payload(s, out));
  EXPECT_EQ(out.head.pose.position_m, in.head.pose.position_m);
  EXPECT_EQ(out.hands[1].pad, in.hands[1].pad);
  EXPECT_EQ(out.hands[0].trigger, in.hands[0].trigger);
}

TEST(ProtocolStatus, Names) {
  EXPECT_STREQ(to_string(ProtocolStatus::kOk), "ok");
  EXPECT_STREQ(to_string(ProtocolStatus::kBadVersion), "bad_version");
  EXPECT_STREQ(to_string(ProtocolStatus::kBadValue), "bad_value");
}

}  // namespace
}  // namespace teleop::protocol
