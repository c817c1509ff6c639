// The robot's side of the link on any stream of datagrams (datagram_stream.hpp): the
// operator-payload decoder and one OperatorLinkGuard (tag budget kTagChecksPerTick) fed
// every datagram of the input at its receive time, the nonce rotated whenever the guard asks,
// as OperatorLink does, unless the record holds it back (so a full table is reached too).
// Nothing crashes or trips a sanitizer, and after each datagram (abort() otherwise):
//  - the verdict agrees with an independent look at the bytes: a frame verdict exactly when
//    check_frame fails, kRateLimited exactly when this tick already checked the budget's
//    tags, kBadTag exactly when the tag is not the key's, every later verdict only on a
//    genuine tag, kUnbound exactly when the peer is not the current nonce, kOldSession
//    only for a session the model retired, kSessionTableFull only when its table is full;
//  - the payload decoder accepts a genuine frame only if encode writes exactly its bytes for
//    the decoded value; kBadValue only when it refuses, acceptance only when it accepts;
//  - an accepted packet re-encodes to the same bytes, is newer than the last accepted one of
//    its session, is not of a session retired under the current nonce, and only kAccepted
//    writes the output;
// and at the end the counters sum to the number of datagrams and match the model's.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "tests/fuzz/datagram_stream.hpp"
#include "tests/fuzz/frame_mutator.hpp"
#include "tests/fuzz/fuzz_link.hpp"

namespace {

namespace p = teleop::protocol;
namespace f = teleop::fuzz;
namespace io = teleop::io;
using Auth = teleop::hal::SodiumHmac128;
using Guard = p::OperatorLinkGuard<double, Auth>;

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

/// True when `in` under header `h` encodes to exactly the bytes of `d`.
bool encodes_to(const io::OperatorInput<double>& in, const p::Header& h,
                std::span<const std::uint8_t> d) {
  std::array<std::uint8_t, p::kOperatorInputBytes> out{};
  const p::EncodeResult e = p::encode_operator_input(in, h, f::fuzz_auth(), out);
  return e.status == p::ProtocolStatus::kOk && e.size == d.size() &&
         std::equal(out.begin(), out.end(), d.begin());
}

p::Verdict frame_verdict(p::ProtocolStatus s) {
  switch (s) {
    case p::ProtocolStatus::kTooShort:
      return p::Verdict::kTooShort;
    case p::ProtocolStatus::kBadMagic:
      return p::Verdict::kBadMagic;
    case p::ProtocolStatus::kBadVersion:
      return p::Verdict::kBadVersion;
    default:
      return p::Verdict::kBadLength;
  }
}

std::uint32_t counter_sum(const p::GuardCounters& c) {
  return c.accepted + c.too_short + c.bad_magic + c.bad_length + c.bad_version + c.rate_limited +
         c.bad_tag + c.unbound + c.old_session + c.session_table_full + c.replayed + c.late +
         c.stale + c.bad_value;
}

/// What the guard must have done so far, kept independently of its code.
struct Model {
  bool has_session = false;
  std::uint64_t session = 0;
  std::uint64_t newest = 0;  ///< the newest accepted counter of `session`
  std::array<std::uint64_t, p::kRetiredSessions> retired{};
  std::size_t retired_count = 0;
  std::uint32_t tag_checks = 0;  ///< this tick
  std::uint32_t accepted = 0;
  std::uint32_t sessions = 0;
  std::uint32_t rotations = 0;

  bool is_retired(std::uint64_t id) const {
    return std::find(retired.begin(), retired.begin() + static_cast<std::ptrdiff_t>(retired_count),
                     id) != retired.begin() + static_cast<std::ptrdiff_t>(retired_count);
  }
};

void check_accepted(const Guard& g, Model& m, std::span<const std::uint8_t> d, std::uint64_t nonce,
                    const io::OperatorInput<double>& out) {
  const p::Header h = p::get_header(d);
  require(h.peer == nonce && out.sequence == static_cast<std::uint32_t>(h.counter));
  require(encodes_to(out, h, d));
  if (m.has_session && h.session_id == m.session) {
    require(h.counter > m.newest);
  } else {
    require(!m.is_retired(h.session_id));
    if (m.has_session) {
      require(m.retired_count < m.retired.size());
      m.retired[m.retired_count++] = m.session;
    }
    m.has_session = true;
    m.session = h.session_id;
    ++m.sessions;
  }
  m.newest = h.counter;
  ++m.accepted;
  require(g.session() == h.session_id && g.newest_counter() == h.counter);
}

void check_one(Guard& g, Model& m, std::span<const std::uint8_t> d, const f::Record& r) {
  constexpr std::uint32_t kUntouched = 0xC0FFEEU;
  const std::uint64_t nonce = g.nonce();
  io::OperatorInput<double> out;
  out.sequence = kUntouched;
  const p::Verdict v = g.check(d, r.rx_ns, out);

  const p::ProtocolStatus frame = p::check_frame(d, p::kOperatorInputMagic, p::kOperatorInputBytes);
  if (frame != p::ProtocolStatus::kOk) {
    require(v == frame_verdict(frame));
  } else if (m.tag_checks >= g.config().max_tag_checks_per_tick) {
    require(v == p::Verdict::kRateLimited);
  } else {
    ++m.tag_checks;
    const bool genuine = tag_is_genuine(d);
    require(genuine == (v != p::Verdict::kBadTag));
    if (genuine) {
      require((p::get_header(d).peer != nonce) == (v == p::Verdict::kUnbound));
      io::OperatorInput<double> decoded;
      const bool decodes = p::decode_operator_payload(d, decoded);
      require(!decodes || encodes_to(decoded, p::get_header(d), d));
      require(v != p::Verdict::kBadValue || !decodes);
      require(v != p::Verdict::kAccepted || decodes);
      const std::uint64_t session = p::get_header(d).session_id;
      const bool other = !m.has_session || session != m.session;
      require(v != p::Verdict::kOldSession || (other && m.is_retired(session)));
      require(v != p::Verdict::kSessionTableFull ||
              (other && m.retired_count == p::kRetiredSessions));
    }
  }
  if (v == p::Verdict::kAccepted) {
    check_accepted(g, m, d, nonce, out);
  } else {
    require(out.sequence == kUntouched);
  }
  require(g.retired_count() == m.retired_count);
  if (g.nonce_rotation_due() && !r.hold) {
    require(g.rotate_nonce(f::next_nonce(nonce)));
    m.retired_count = 0;  // every packet of a retired session is bound to the old nonce
    ++m.rotations;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);
  const f::Records records = f::parse_records(input);
  p::GuardConfig cfg;
  cfg.max_tag_checks_per_tick = f::kTagChecksPerTick;
  Guard guard(f::fuzz_auth(), f::kRobotNonce, cfg);
  Model model;
  std::uint64_t tick = 0;
  for (std::size_t i = 0; i < records.count; ++i) {
    const f::Record& r = records.at[i];
    if (i == 0 || r.rx_ns / f::kTickNs != tick) {
      tick = r.rx_ns / f::kTickNs;
      guard.begin_tick();
      model.tag_checks = 0;
    }
    check_one(guard, model, input.subspan(r.offset, r.size), r);
  }
  const p::GuardCounters& c = guard.counters();
  require(counter_sum(c) == records.count);
  require(c.accepted == model.accepted && c.sessions_started == model.sessions &&
          c.nonce_rotations == model.rotations);
  return 0;
}
