// The camera picture's message and the mailbox it waits in: what the sniffing reads of a
// JPEG and a PNG, the layout and tag byte for byte, the refusals (not a picture, too small a
// buffer), and the mailbox's newest-wins hand-over.

#include "hal/linux/camera_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "firmware/protocol/byte_codec.hpp"
#include "hal/linux/frame_mailbox.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::hal {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// A baseline JPEG's first markers: SOI, an APP0 of 16 bytes, then SOF0 of 640 x 480.
Bytes jpeg_start() {
  Bytes b(70, 0x11);
  const std::array<std::uint8_t, 6> soi_app0 = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10};
  const std::array<std::uint8_t, 10> sof0 = {0xff, 0xc0, 0x00, 0x11, 0x08,
                                             0x01, 0xe0, 0x02, 0x80, 0x03};
  std::copy(soi_app0.begin(), soi_app0.end(), b.begin());
  std::fill(b.begin() + 6, b.begin() + 20, 0x00);  // the APP0 payload
  std::copy(sof0.begin(), sof0.end(), b.begin() + 20);
  return b;
}

Bytes png_start(std::uint32_t w, std::uint32_t h) {
  Bytes b(54, 0x22);
  const std::array<std::uint8_t, 16> sig_ihdr = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                                 0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  std::copy(sig_ihdr.begin(), sig_ihdr.end(), b.begin());
  protocol::put_u32(b, 16, w);
  protocol::put_u32(b, 20, h);
  std::reverse(b.begin() + 16, b.begin() + 20);  // PNG is big-endian
  std::reverse(b.begin() + 20, b.begin() + 24);
  return b;
}

TEST(CameraFrame, Sniffing_ReadsTheFormatAndSize_OfJpegAndPng) {
  const ImageInfo j = sniff_image(jpeg_start());
  EXPECT_EQ(j.format, ImageFormat::kJpeg);
  EXPECT_EQ(j.width, 640);
  EXPECT_EQ(j.height, 480);
  const ImageInfo p = sniff_image(png_start(320, 200));
  EXPECT_EQ(p.format, ImageFormat::kPng);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 200);
  EXPECT_EQ(sniff_image(png_start(70000, 10)).width, 0);  // beyond a u16: unknown, not wrong
  EXPECT_EQ(sniff_image(Bytes{'G', 'I', 'F', '8', '9', 'a'}).format, ImageFormat::kUnknown);
  EXPECT_EQ(sniff_image(Bytes{}).format, ImageFormat::kUnknown);
  Bytes truncated = jpeg_start();
  truncated.resize(12);  // SOI and part of APP0: a JPEG of unknown size
  const ImageInfo t = sniff_image(truncated);
  EXPECT_EQ(t.format, ImageFormat::kJpeg);
  EXPECT_EQ(t.width, 0);
}

TEST(CameraFrame, Encoding_LaysOutTheHeader_AndTagsEverythingBefore) {
  std::array<std::uint8_t, 32> key{};
  key[0] = 7;
  const SodiumHmac128 auth(key);
  const Bytes image = png_start(16, 9);
  std::vector<std::uint8_t> out(kFrameHeaderBytes + image.size() + kFrameTagBytes);
  const FrameHeader h{0x1122334455667788ULL, 5, 123456789ULL, 0x99};
  ASSERT_EQ(encode_camera_frame(image, h, auth, out), out.size());
  EXPECT_EQ(Bytes(out.begin(), out.begin() + 4), (Bytes{'T', 'O', 'P', 'C'}));
  EXPECT_EQ(out[4], 2);
  EXPECT_EQ(out[5], 2);  // PNG
  EXPECT_EQ(protocol::get_u16(out, 6), 0);
  EXPECT_EQ(protocol::get_u32(out, 8), out.size());
  EXPECT_EQ(protocol::get_u64(out, 12), h.robot_nonce);
  EXPECT_EQ(protocol::get_u64(out, 20), 5U);
  EXPECT_EQ(protocol::get_u64(out, 28), 123456789U);
  EXPECT_EQ(protocol::get_u64(out, 36), 0x99U);
  EXPECT_EQ(protocol::get_u16(out, 44), 16);
  EXPECT_EQ(protocol::get_u16(out, 46), 9);
  const std::span<const std::uint8_t> all(out);
  const std::size_t body = out.size() - kFrameTagBytes;
  EXPECT_TRUE(auth.verify(all.first(body), all.subspan(body).first<kFrameTagBytes>()));
  out[60] ^= 1U;  // one bit of the picture
  EXPECT_FALSE(auth.verify(all.first(body), all.subspan(body).first<kFrameTagBytes>()));
}

TEST(CameraFrame, NotAPicture_OrTooSmallABuffer_IsRefused) {
  std::array<std::uint8_t, 32> key{};
  const SodiumHmac128 auth(key);
  std::vector<std::uint8_t> out(4096);
  EXPECT_EQ(encode_camera_frame(Bytes{'n', 'o', 'p', 'e'}, FrameHeader{}, auth, out), 0U);
  const Bytes image = jpeg_start();
  std::vector<std::uint8_t> small(kFrameHeaderBytes + image.size() + kFrameTagBytes - 1);
  EXPECT_EQ(encode_camera_frame(image, FrameHeader{}, auth, small), 0U);
}

TEST(FrameMailbox, KeepsTheNewestPicture_AndRefusesOversize) {
  const auto box = std::make_unique<FrameMailbox>();
  std::vector<std::uint8_t> out(FrameMailbox::kMaxBytes);
  std::uint64_t seen = 0;
  std::uint64_t stamp = 0;
  EXPECT_EQ(box->take(seen, out, stamp), 0U);  // nothing yet
  ASSERT_TRUE(box->offer(Bytes(10, 1), 100));
  ASSERT_TRUE(box->offer(Bytes(20, 2), 200));  // replaces the one nobody took
  EXPECT_EQ(box->take(seen, out, stamp), 20U);
  EXPECT_EQ(out[0], 2);
  EXPECT_EQ(stamp, 200U);
  EXPECT_EQ(box->take(seen, out, stamp), 0U);  // already taken
  EXPECT_FALSE(box->offer(Bytes(FrameMailbox::kMaxBytes + 1, 3), 300));
  EXPECT_FALSE(box->offer(Bytes{}, 300));
  EXPECT_EQ(box->refused(), 2U);
  EXPECT_EQ(box->take(seen, out, stamp), 0U);  // the refused ones changed nothing
  ASSERT_TRUE(box->offer(Bytes(5, 4), 400));
  std::vector<std::uint8_t> tiny(4);
  EXPECT_EQ(box->take(seen, tiny, stamp), 0U);  // does not fit: left for a larger buffer
  EXPECT_EQ(box->take(seen, out, stamp), 5U);
}

}  // namespace
}  // namespace teleop::hal
