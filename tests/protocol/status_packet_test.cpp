// The status packet, version 2: byte layout, round trips and every value and reserved-bit
// check behind the tag.

#include "firmware/protocol/status_packet.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "firmware/protocol/operator_input_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"
#include "tests/protocol/test_packets.hpp"

namespace teleop::protocol {
namespace {

using Buffer = std::array<std::uint8_t, kStatusBytes>;
using testing::sample_status;

const hal::SodiumHmac128& auth() {
  static const auto key = testing::test_key();
  static const hal::SodiumHmac128 a{std::span<const std::uint8_t, 32>(key)};
  return a;
}

constexpr Header kHeader{0, 0xFEDCBA9876543210ULL, 3, 5000ULL, 0x0123456789ABCDEFULL};

Buffer encoded(const io::Status<double>& s) {
  Buffer b{};
  const EncodeResult r = encode_status(s, kHeader, auth(), std::span<std::uint8_t>(b));
  EXPECT_EQ(r.status, ProtocolStatus::kOk);
  EXPECT_EQ(r.size, kStatusBytes);
  return b;
}

bool decode(const Buffer& b, io::Status<double>& out) {
  const std::span<const std::uint8_t> s(b);
  return check_frame(s, kStatusMagic, kStatusBytes) == ProtocolStatus::kOk &&
         auth().verify(tagged_part(s), tag_part(s)) && decode_status_payload(s, out);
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
  EXPECT_EQ(a.estop, b.estop);
  EXPECT_EQ(a.guard_active, b.guard_active);
}

TEST(StatusPacket, RoundTrip_Double) {
  const auto s = sample_status<double>();
  io::Status<double> out;
  ASSERT_TRUE(decode(encoded(s), out));
  expect_same(s, out);
}

TEST(StatusPacket, RoundTrip_FullMiniMap_Default_EveryEstopState) {
  auto s = sample_status<double>();
  s.minimap.count = io::kMiniMapPoints;
  for (std::size_t i = 0; i < io::kMiniMapPoints; ++i) {
    s.minimap.points_m[i] = {0.125 * static_cast<double>(i), -2.0};
  }
  io::Status<double> out;
  ASSERT_TRUE(decode(encoded(s), out));
  expect_same(s, out);
  const io::Status<double> d;
  ASSERT_TRUE(decode(encoded(d), out));
  expect_same(d, out);
  for (const auto e :
       {io::EstopState::kClear, io::EstopState::kLatched, io::EstopState::kReleased}) {
    s.estop = e;
    ASSERT_TRUE(decode(encoded(s), out));
    EXPECT_EQ(out.estop, e);
  }
}

TEST(StatusPacket, PointsPastCount_TravelAsZeros) {
  auto s = sample_status<double>();
  s.minimap.points_m[40] = {3.0, 4.0};  // not in use (count 5)
  const Buffer b = encoded(s);
  EXPECT_EQ(get_u32(b, 92 + 8 * 40), 0U);
  io::Status<double> out;
  ASSERT_TRUE(decode(b, out));
  EXPECT_EQ(out.minimap.points_m[40][0], 0.0);
}

TEST(StatusPacket, Layout_HeaderAndFieldBytes) {
  const Buffer b = encoded(sample_status<double>());
  EXPECT_EQ(b[0], 'T');
  EXPECT_EQ(b[3], 'S');
  EXPECT_EQ(b[4], 2);
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(get_u16(b, 6), kStatusBytes);
  EXPECT_EQ(get_u64(b, 8), kHeader.session_id);
  EXPECT_EQ(get_u64(b, 16), 3U);
  EXPECT_EQ(get_u64(b, 24), 5000U);
  EXPECT_EQ(get_u64(b, 32), kHeader.peer);
  EXPECT_EQ(get_u32(b, 40), 123456789U);  // tick
  EXPECT_EQ(b[44], 0x05);                 // left engaged + gripper closed
  EXPECT_EQ(b[45], 2);                    // left ik_status
  EXPECT_EQ(b[52], 0x0A);                 // right homing + extension warning
  EXPECT_EQ(get_f32(b, 48), 0.625F);
  EXPECT_EQ(get_f32(b, 68), 287.5F);
  EXPECT_EQ(get_u32(b, 72), io::kLimitHeadPan | io::kLimitLeftArmExtension);
  EXPECT_EQ(b[80], 0x07);  // damping + time limit + guard active
  EXPECT_EQ(b[81], 2);     // red
  EXPECT_EQ(get_u16(b, 82), 5U);
  EXPECT_EQ(b[84], 2);  // e-stop released
  EXPECT_EQ(get_f32(b, 92 + 8 * 2), 1.0F);
}

TEST(StatusPacket, Encode_TooShortAndBadValues) {
  std::array<std::uint8_t, kStatusBytes - 1> small{};
  EXPECT_EQ(encode_status(sample_status<double>(), kHeader, auth(), std::span<std::uint8_t>(small))
                .status,
            ProtocolStatus::kTooShort);
  Buffer b{};
  auto expect_bad = [&](const io::Status<double>& s, const char* what) {
    EXPECT_EQ(encode_status(s, kHeader, auth(), std::span<std::uint8_t>(b)).status,
              ProtocolStatus::kBadValue)
        << what;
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
  s = sample_status<double>();
  s.estop = static_cast<io::EstopState>(3);
  expect_bad(s, "e-stop state");
}

TEST(StatusPacket, FrameErrors) {
  const Buffer good = encoded(sample_status<double>());
  auto frame = [](std::span<const std::uint8_t> s) {
    return check_frame(s, kStatusMagic, kStatusBytes);
  };
  const std::span<const std::uint8_t> all(good);
  EXPECT_EQ(frame(all.first(10)), ProtocolStatus::kTooShort);
  EXPECT_EQ(frame(all.first(kStatusBytes - 4)), ProtocolStatus::kBadLength);
  Buffer b = good;
  b[0] = 'X';
  EXPECT_EQ(frame(b), ProtocolStatus::kBadMagic);
  b = good;
  b[4] = 1;
  EXPECT_EQ(frame(b), ProtocolStatus::kBadVersion);
  b = good;
  b[7] = 1;
  EXPECT_EQ(frame(b), ProtocolStatus::kBadLength);
  std::array<std::uint8_t, kOperatorInputBytes> in{};
  ASSERT_EQ(encode_operator_input(testing::sample_input<double>(), kHeader, auth(),
                                  std::span<std::uint8_t>(in))
                .status,
            ProtocolStatus::kOk);
  EXPECT_EQ(frame(in), ProtocolStatus::kBadMagic);
}

TEST(StatusPacket, BadValue_EachCheckAndReservedBit) {
  auto expect_bad = [](auto edit, const char* what) {
    Buffer b = encoded(sample_status<double>());
    edit(b);
    testing::retag(std::span<std::uint8_t>(b), auth());
    io::Status<double> out;
    EXPECT_FALSE(decode(b, out)) << what;
    EXPECT_EQ(out.tick, 0U) << "out untouched: " << what;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint8_t bit = 0; bit < 8; ++bit) {
    expect_bad([bit](Buffer& b) { b[5] = static_cast<std::uint8_t>(1U << bit); },
               "header flags reserved");
  }
  for (std::uint8_t bit = 4; bit < 8; ++bit) {
    expect_bad([bit](Buffer& b) { b[44] = static_cast<std::uint8_t>(1U << bit); },
               "arm flag bit 4..7");
  }
  for (std::uint8_t bit = 3; bit < 8; ++bit) {
    expect_bad([bit](Buffer& b) { b[80] = static_cast<std::uint8_t>(1U << bit); },
               "status flag bit 3..7");
  }
  expect_bad([](Buffer& b) { b[46] = 1; }, "left arm reserved");
  expect_bad([](Buffer& b) { b[55] = 1; }, "right arm reserved");
  expect_bad([&](Buffer& b) { put_f32(b, 56, nan); }, "nan right extension");
  expect_bad([&](Buffer& b) { put_f32(b, 60, 1e5F); }, "huge lift");
  expect_bad([&](Buffer& b) { put_f32(b, 64, -0.5F); }, "fraction < 0");
  expect_bad([&](Buffer& b) { put_f32(b, 68, -1.0F); }, "remaining < 0");
  expect_bad([](Buffer& b) { b[81] = 4; }, "proximity 4");
  expect_bad([](Buffer& b) { put_u16(b, 82, 73); }, "count 73");
  expect_bad([](Buffer& b) { b[84] = 3; }, "e-stop 3");
  for (std::size_t r = 85; r < 88; ++r) {
    expect_bad([r](Buffer& b) { b[r] = 1; }, "reserved byte");
  }
  expect_bad([&](Buffer& b) { put_f32(b, 88, nan); }, "nan min distance");
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 8, nan); }, "nan point in use");
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 8 * 60, 1.0F); }, "point past count not zero");
  // -0.0 == 0.0, but encode() writes +0.0: accepting it would let two datagrams mean one status.
  expect_bad([&](Buffer& b) { put_f32(b, 92 + 8 * 60, -0.0F); }, "point past count -0.0");
}

}  // namespace
}  // namespace teleop::protocol
