#pragma once
// The robot's camera on the operator page's WebSocket: one compressed image (JPEG or PNG, as
// the robot's camera topic carries it) in a "TOPC" message, tagged like a status with the
// link key, bound to the robot's session and to the operator session it answers, and
// numbered, so that a page shows only pictures of this robot, for it, in order. A picture can
// mislead an operator as much as a status can.
//
// Layout (little-endian): 0 "TOPC", 4 u8 version 2, 5 u8 format (1 JPEG, 2 PNG), 6 u16 0,
// 8 u32 whole length with the tag, 12 u64 robot nonce, 20 u64 counter, 28 u64 timestamp
// [ns, robot monotonic], 36 u64 operator session, 44 u16 width, 46 u16 height [px, 0 when
// the image does not say], 48 the image, then 16 bytes of HMAC-SHA-256/128 over all before.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/byte_codec.hpp"

namespace teleop::hal {

enum class ImageFormat : std::uint8_t { kUnknown = 0, kJpeg = 1, kPng = 2 };

inline constexpr std::size_t kFrameHeaderBytes = 48;
inline constexpr std::size_t kFrameTagBytes = 16;
inline constexpr std::array<std::uint8_t, 4> kFrameMagic = {'T', 'O', 'P', 'C'};

/// What an image's own bytes say: its format and size [px] (0 when not found).
struct ImageInfo {
  ImageFormat format = ImageFormat::kUnknown;
  std::uint16_t width = 0;
  std::uint16_t height = 0;
};

/// Sniffs JPEG (SOI, then the first SOFn marker's size) and PNG (signature, then IHDR).
inline ImageInfo sniff_image(std::span<const std::uint8_t> b) noexcept {
  ImageInfo info;
  constexpr std::array<std::uint8_t, 8> kPngSig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 24 && std::equal(kPngSig.begin(), kPngSig.end(), b.begin())) {
    info.format = ImageFormat::kPng;
    const auto be32 = [&b](std::size_t o) {
      return (std::uint32_t{b[o]} << 24U) | (std::uint32_t{b[o + 1]} << 16U) |
             (std::uint32_t{b[o + 2]} << 8U) | b[o + 3];
    };
    const std::uint32_t w = be32(16);
    const std::uint32_t h = be32(20);
    info.width = w <= 0xffffU ? static_cast<std::uint16_t>(w) : 0;
    info.height = h <= 0xffffU ? static_cast<std::uint16_t>(h) : 0;
    return info;
  }
  if (b.size() < 4 || b[0] != 0xff || b[1] != 0xd8) {
    return info;
  }
  info.format = ImageFormat::kJpeg;
  // Markers after SOI: FF xx, then a big-endian length that covers itself.
  for (std::size_t o = 2; o + 9 <= b.size();) {
    if (b[o] != 0xff) {
      break;
    }
    const std::uint8_t m = b[o + 1];
    const std::size_t len = (std::size_t{b[o + 2]} << 8U) | b[o + 3];
    const bool sof = m >= 0xc0 && m <= 0xcf && m != 0xc4 && m != 0xc8 && m != 0xcc;
    if (sof) {
      info.height = static_cast<std::uint16_t>((b[o + 5] << 8U) | b[o + 6]);
      info.width = static_cast<std::uint16_t>((b[o + 7] << 8U) | b[o + 8]);
      break;
    }
    if (len < 2) {
      break;
    }
    o += 2 + len;
  }
  return info;
}

/// The frame's header fields.
struct FrameHeader {
  std::uint64_t robot_nonce = 0;
  std::uint64_t counter = 0;
  std::uint64_t timestamp_ns = 0;
  std::uint64_t operator_session = 0;
};

/// Writes the frame of `image` into `out`; its size, or 0 when `out` is too small, the image
/// is neither JPEG nor PNG, or it would not fit the u32 length.
template <class A>
std::size_t encode_camera_frame(std::span<const std::uint8_t> image, const FrameHeader& h,
                                const A& auth, std::span<std::uint8_t> out) noexcept {
  const ImageInfo info = sniff_image(image);
  const std::size_t size = kFrameHeaderBytes + image.size() + kFrameTagBytes;
  if (info.format == ImageFormat::kUnknown || out.size() < size || size > 0xffffffffU) {
    return 0;
  }
  std::copy(kFrameMagic.begin(), kFrameMagic.end(), out.begin());
  out[4] = 2;
  out[5] = static_cast<std::uint8_t>(info.format);
  protocol::put_u16(out, 6, 0);
  protocol::put_u32(out, 8, static_cast<std::uint32_t>(size));
  protocol::put_u64(out, 12, h.robot_nonce);
  protocol::put_u64(out, 20, h.counter);
  protocol::put_u64(out, 28, h.timestamp_ns);
  protocol::put_u64(out, 36, h.operator_session);
  protocol::put_u16(out, 44, info.width);
  protocol::put_u16(out, 46, info.height);
  std::copy(image.begin(), image.end(), out.begin() + kFrameHeaderBytes);
  const std::size_t body = size - kFrameTagBytes;
  auth.tag(out.first(body), out.subspan(body).template first<kFrameTagBytes>());
  return size;
}

}  // namespace teleop::hal
