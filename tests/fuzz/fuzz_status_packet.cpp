// The operator's side of the link on any stream of datagrams (datagram_stream.hpp): the
// status-payload decoder and one OperatorSender whose accept_status sees every datagram of
// the input at its receive time. Nothing crashes or trips a sanitizer, and after each
// datagram (abort() otherwise):
//  - the verdict agrees with an independent look at the bytes: a frame verdict exactly when
//    check_frame fails, kBadTag exactly when the tag is not the key's, every later verdict
//    only on a genuine tag, kWrongPeer exactly when the status answers another session;
//  - the payload decoder accepts a genuine frame only if encode writes exactly its bytes for
//    the decoded value; kBadValue only when it refuses, acceptance only when it accepts;
//  - an accepted status re-encodes to the same bytes and is never of robot session 0 (no
//    robot's nonce); kAccepted is newer than the last one of the bound robot session;
//    kRebound is of a new robot session, not one of the last kRetiredRobotNonces the
//    operator left; only these two write the output; the next operator packet is bound to
//    the robot session learned;
// and at the end the verdict counts sum to the number of datagrams.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "firmware/protocol/operator_sender.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "tests/fuzz/datagram_stream.hpp"
#include "tests/fuzz/frame_mutator.hpp"
#include "tests/fuzz/fuzz_link.hpp"

namespace {

namespace p = teleop::protocol;
namespace f = teleop::fuzz;
namespace io = teleop::io;
using Auth = teleop::hal::SodiumHmac128;
using Sender = p::OperatorSender<double, Auth>;

void require(bool ok) {
  if (!ok) {
    std::abort();
  }
}

bool tag_is_genuine(std::span<const std::uint8_t> d) {
  std::array<std::uint8_t, p::kTagBytes> tag{};
  f::fuzz_auth().tag(p::tagged_part(d), tag);
  const auto got = p::tag_part(d);
  return std::equal(tag.begin(), tag.end(), got.begin());
}

/// True when `s` under header `h` encodes to exactly the bytes of `d`.
bool encodes_to(const io::Status<double>& s, const p::Header& h, std::span<const std::uint8_t> d) {
  std::array<std::uint8_t, p::kStatusBytes> out{};
  const p::EncodeResult e = p::encode_status(s, h, f::fuzz_auth(), out);
  return e.status == p::ProtocolStatus::kOk && e.size == d.size() &&
         std::equal(out.begin(), out.end(), d.begin());
}

p::StatusVerdict frame_verdict(p::ProtocolStatus s) {
  switch (s) {
    case p::ProtocolStatus::kTooShort:
      return p::StatusVerdict::kTooShort;
    case p::ProtocolStatus::kBadMagic:
      return p::StatusVerdict::kBadMagic;
    case p::ProtocolStatus::kBadVersion:
      return p::StatusVerdict::kBadVersion;
    default:
      return p::StatusVerdict::kBadLength;
  }
}

/// What the sender must have done so far, kept independently of its code.
struct Model {
  std::uint64_t robot = 0;   ///< the bound robot session (0: none yet)
  std::uint64_t newest = 0;  ///< its newest accepted counter
  std::array<std::uint64_t, p::kRetiredRobotNonces> left{};  ///< oldest first
  std::size_t left_count = 0;

  bool has_left(std::uint64_t nonce) const {
    return std::find(left.begin(), left.begin() + static_cast<std::ptrdiff_t>(left_count), nonce) !=
           left.begin() + static_cast<std::ptrdiff_t>(left_count);
  }
  void leave(std::uint64_t nonce) {
    if (left_count == left.size()) {
      std::rotate(left.begin(), left.begin() + 1, left.end());
      --left_count;
    }
    left[left_count++] = nonce;
  }
};

void check_accepted(Sender& s, Model& m, std::span<const std::uint8_t> d, p::StatusVerdict v,
                    const io::Status<double>& out, std::uint64_t rx_ns) {
  const p::Header h = p::get_header(d);
  require(h.peer == f::kOperatorSession && h.session_id != 0 && encodes_to(out, h, d));
  if (v == p::StatusVerdict::kAccepted) {
    require(h.session_id == m.robot && h.counter > m.newest);
  } else {
    require(h.session_id != m.robot && h.session_id != 0 && !m.has_left(h.session_id));
    if (m.robot != 0) {
      m.leave(m.robot);
    }
    m.robot = h.session_id;
  }
  m.newest = h.counter;
  require(s.robot_nonce() == m.robot);
  // The next operator packet is bound to the robot session just learned.
  std::array<std::uint8_t, p::kOperatorInputBytes> b{};
  const std::uint64_t counter = s.counter();
  require(s.encode(io::OperatorInput<double>{}, rx_ns, b).status == p::ProtocolStatus::kOk);
  require(p::get_header(b).peer == m.robot && s.counter() == counter + 1);
}

void check_one(Sender& s, Model& m, std::span<const std::uint8_t> d, std::uint64_t rx_ns) {
  constexpr std::uint32_t kUntouched = 0xC0FFEEU;
  io::Status<double> out;
  out.tick = kUntouched;
  const p::StatusVerdict v = s.accept_status(d, rx_ns, out);

  const p::ProtocolStatus frame = p::check_frame(d, p::kStatusMagic, p::kStatusBytes);
  if (frame != p::ProtocolStatus::kOk) {
    require(v == frame_verdict(frame));
  } else {
    const bool genuine = tag_is_genuine(d);
    require(genuine == (v != p::StatusVerdict::kBadTag));
    if (genuine) {
      const p::Header h = p::get_header(d);
      require((h.peer != f::kOperatorSession) == (v == p::StatusVerdict::kWrongPeer));
      io::Status<double> decoded;
      const bool decodes = p::decode_status_payload(d, decoded);
      require(!decodes || encodes_to(decoded, h, d));
      require(v != p::StatusVerdict::kBadValue || !decodes);
      require((v != p::StatusVerdict::kAccepted && v != p::StatusVerdict::kRebound) || decodes);
      require(v != p::StatusVerdict::kOldSession || h.session_id == 0 ||
              (h.session_id != m.robot && m.has_left(h.session_id)));
    }
  }
  if (v == p::StatusVerdict::kAccepted || v == p::StatusVerdict::kRebound) {
    check_accepted(s, m, d, v, out, rx_ns);
  } else {
    require(out.tick == kUntouched && s.robot_nonce() == m.robot);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  const f::Records records = f::parse_records(input);
  Sender sender(f::fuzz_auth(), f::kOperatorSession);
  Model model;
  for (std::size_t i = 0; i < records.count; ++i) {
    const f::Record& r = records.at[i];
    check_one(sender, model, input.subspan(r.offset, r.size), r.rx_ns);
  }
  std::uint32_t sum = 0;
  for (std::size_t v = 0; v < p::kStatusVerdictCount; ++v) {
    sum += sender.count_of(static_cast<p::StatusVerdict>(v));
  }
  require(sum == records.count);
  return 0;
}
