// The example packet in docs/protocol.md is what the code produces: the key, the packet's
// bytes and its tag are parsed from the doc (between the example-* markers) and compared
// with an encode of the example input described there. A layout change that forgets the
// doc fails here.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "firmware/protocol/operator_input_packet.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::protocol {
namespace {

std::string read_doc() {
  std::string text;
  std::FILE* f = std::fopen(TELEOP_PROTOCOL_DOC, "rb");
  if (f == nullptr) {
    return text;
  }
  std::array<char, 4096> chunk{};
  std::size_t n = 0;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), f)) > 0) {
    text.append(chunk.data(), n);
  }
  std::fclose(f);
  return text;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// The bytes of the dump between <!-- example-NAME:begin --> and <!-- example-NAME:end -->:
/// every line "OFFSET: hh hh ..." contributes the pairs after its colon.
std::vector<std::uint8_t> dump(const std::string& doc, const std::string& name) {
  std::vector<std::uint8_t> out;
  const std::string begin = std::string("<!-- example-").append(name).append(":begin -->");
  const std::string end = std::string("<!-- example-").append(name).append(":end -->");
  const std::size_t b = doc.find(begin);
  const std::size_t e = doc.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) {
    return out;
  }
  std::size_t at = b + begin.size();
  while (at < e) {
    std::size_t eol = doc.find('\n', at);
    eol = eol == std::string::npos || eol > e ? e : eol;
    const std::size_t colon = doc.find(':', at);
    if (colon != std::string::npos && colon < eol) {
      int hi = -1;
      for (std::size_t i = colon + 1; i < eol; ++i) {
        const int v = hex_value(doc[i]);
        if (v < 0) {
          hi = -1;
          continue;
        }
        if (hi < 0) {
          hi = v;
        } else {
          out.push_back(static_cast<std::uint8_t>(hi * 16 + v));
          hi = -1;
        }
      }
    }
    at = eol + 1;
  }
  return out;
}

std::string as_dump(std::span<const std::uint8_t> bytes) {
  std::string s;
  std::array<char, 32> buf{};
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (i % 16 == 0) {
      std::snprintf(buf.data(), buf.size(), "%04zu:", i);
      s.append(i == 0 ? "" : "\n").append(buf.data());
    }
    std::snprintf(buf.data(), buf.size(), " %02x", bytes[i]);
    s.append(buf.data());
  }
  return s;
}

/// The example input as docs/protocol.md describes it.
io::OperatorInput<double> example_input() {
  io::OperatorInput<double> in;
  in.device = io::InputDevice::kQuest3;
  in.head.tracked = true;
  in.head.pose.position_m = {0.0, 1.5, 0.0};
  in.head.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  for (auto& h : in.hands) {
    h.pose.tracked = true;
    h.pose.pose.orientation_wxyz = {1.0, 0.0, 0.0, 0.0};
  }
  in.hands[0].pose.pose.position_m = {-0.25, 1.0, -0.5};
  in.hands[1].pose.pose.position_m = {0.25, 1.0, -0.5};
  in.hands[1].grip = 1.0;
  in.hands[1].trigger = 0.5;
  return in;
}

constexpr Header kExampleHeader{0, 0x0123456789ABCDEFULL, 1, 1'000'000'000ULL,
                                0xFEDCBA9876543210ULL};

TEST(ProtocolDoc, ExamplePacketAndTag_MatchTheCode) {
  const std::string doc = read_doc();
  ASSERT_FALSE(doc.empty()) << TELEOP_PROTOCOL_DOC;
  const std::vector<std::uint8_t> key = dump(doc, "key");
  ASSERT_EQ(key.size(), 32U) << "the key dump in the doc";
  std::array<std::uint8_t, 32> k{};
  std::copy(key.begin(), key.end(), k.begin());
  const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(k)};
  std::array<std::uint8_t, kOperatorInputBytes> b{};
  ASSERT_EQ(encode_operator_input(example_input(), kExampleHeader, auth, std::span<std::uint8_t>(b))
                .status,
            ProtocolStatus::kOk);
  const std::vector<std::uint8_t> packet = dump(doc, "packet");
  const std::vector<std::uint8_t> tag = dump(doc, "tag");
  const std::vector<std::uint8_t> expected(b.begin(), b.end());
  EXPECT_EQ(packet, expected) << "the code produces:\n" << as_dump(b);
  const std::vector<std::uint8_t> expected_tag(b.end() - kTagBytes, b.end());
  EXPECT_EQ(tag, expected_tag) << "the tag is:\n" << as_dump(std::span(b).last<kTagBytes>());
}

}  // namespace
}  // namespace teleop::protocol
