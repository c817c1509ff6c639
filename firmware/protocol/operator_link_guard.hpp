#pragma once
// The robot side of the authenticated operator link: decides, for each received datagram,
// whether it is the newest genuine input of the current operator session. No heap, no clock
// (the receive time is an argument), bounded work per datagram and per tick.
//
// Checks run in a fixed order, each with its own counter (docs/protocol.md): frame, version,
// the per-tick tag budget, the tag, the robot nonce, the session and replay window,
// freshness, the values. A datagram that fails any check changes nothing but that check's
// counter (a kLate one also marks its counter seen, after its tag passed).
//
// Sessions: the first authentic, bound session is accepted; a packet of a different,
// not-retired session replaces it ("the newest operator session wins", a restarted VR PC)
// and the old one is retired for good. The retired table is fixed (kRetiredSessions); when
// it is full, nonce_rotation_due() is true and the caller must rotate_nonce() with a fresh
// random nonce: that unbinds every session recorded so far (their packets carry the old
// nonce), so the table can be emptied safely. Until then a further new session is refused
// (kSessionTableFull) while the current one continues.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/protocol/authenticator.hpp"
#include "firmware/protocol/freshness.hpp"
#include "firmware/protocol/guard_verdict.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/packet.hpp"
#include "firmware/protocol/replay_window.hpp"

namespace teleop::protocol {

/// Operator sessions remembered as retired per robot nonce.
inline constexpr std::size_t kRetiredSessions = 8;

/// Guard of the operator packets for a core of scalar S, authenticated by A. Holds a
/// reference to `auth`, which must outlive it.
template <class S, MessageAuthenticator A>
class OperatorLinkGuard {
 public:
  /// `robot_nonce`: this robot session's random nonce, never 0 (0 means "not learned yet"
  /// in an operator packet).
  OperatorLinkGuard(const A& auth, std::uint64_t robot_nonce, const GuardConfig& cfg) noexcept
      : auth_(&auth), nonce_(robot_nonce), cfg_(cfg) {}

  /// Starts a new tick: the tag-check budget is full again.
  void begin_tick() noexcept { tag_checks_ = 0; }

  /// Runs every check on one datagram received at `rx_ns` [ns, the receiver's monotonic
  /// clock]. Only kAccepted writes `out` (its `sequence` is the counter's low 32 bits, which
  /// changes with every accepted packet of a session).
  Verdict check(std::span<const std::uint8_t> datagram, std::uint64_t rx_ns,
                io::OperatorInput<S>& out) noexcept {
    switch (check_frame(datagram, kOperatorInputMagic, kOperatorInputBytes)) {
      case ProtocolStatus::kOk:
        break;
      case ProtocolStatus::kTooShort:
        return count(Verdict::kTooShort);
      case ProtocolStatus::kBadMagic:
        return count(Verdict::kBadMagic);
      case ProtocolStatus::kBadVersion:
        return count(Verdict::kBadVersion);
      default:
        return count(Verdict::kBadLength);
    }
    if (tag_checks_ >= cfg_.max_tag_checks_per_tick) {
      return count(Verdict::kRateLimited);
    }
    ++tag_checks_;
    if (!auth_->verify(tagged_part(datagram), tag_part(datagram))) {
      return count(Verdict::kBadTag);
    }
    const Header h = get_header(datagram);
    if (h.peer != nonce_) {
      return count(Verdict::kUnbound);
    }
    const bool new_session = !has_session_ || h.session_id != session_;
    if (new_session) {
      if (is_retired(h.session_id)) {
        return count(Verdict::kOldSession);
      }
      if (has_session_ && retired_count_ == kRetiredSessions) {
        return count(Verdict::kSessionTableFull);
      }
      if (h.counter == 0) {
        return count(Verdict::kReplayed);  // never sent: counters start at 1
      }
      // The first packet of a session sets its freshness baseline: its age is 0.
    } else {
      const WindowVerdict w = window_.classify(h.counter);
      if (w == WindowVerdict::kReplayed) {
        return count(Verdict::kReplayed);
      }
      if (w == WindowVerdict::kLate) {
        window_.mark_late(h.counter);
        return count(Verdict::kLate);
      }
      const std::int64_t age = fresh_.age_ns(h.timestamp_ns, rx_ns, cfg_.drift_ppm);
      if (age > 0 && static_cast<std::uint64_t>(age) > cfg_.max_age_ns) {
        return count(Verdict::kStale);
      }
    }
    io::OperatorInput<S> v;
    if (!decode_operator_payload(datagram, v)) {
      return count(Verdict::kBadValue);
    }
    if (new_session) {
      start_session(h.session_id);
    }
    window_.accept(h.counter);
    fresh_.accept(h.timestamp_ns, rx_ns, cfg_.drift_ppm);
    v.sequence = static_cast<std::uint32_t>(h.counter);
    out = v;
    return count(Verdict::kAccepted);
  }

  /// True when the retired table is full: call rotate_nonce() before another operator
  /// session can be accepted.
  bool nonce_rotation_due() const noexcept { return retired_count_ == kRetiredSessions; }

  /// Makes `new_nonce` this robot's nonce and empties the retired table: every packet
  /// bound to the old nonce is kUnbound from now on, retired sessions included. The current
  /// session (its window and baseline) continues once its operator rebinds. Returns false,
  /// changing nothing, for 0 or the current nonce.
  bool rotate_nonce(std::uint64_t new_nonce) noexcept {
    if (new_nonce == 0 || new_nonce == nonce_) {
      return false;
    }
    nonce_ = new_nonce;
    retired_ = {};
    retired_count_ = 0;
    ++counters_.nonce_rotations;
    return true;
  }

  /// This robot session's nonce (the status packets' session id).
  std::uint64_t nonce() const noexcept { return nonce_; }
  /// True once an operator session was accepted.
  bool has_session() const noexcept { return has_session_; }
  /// The current operator session id (0 before the first).
  std::uint64_t session() const noexcept { return has_session_ ? session_ : 0; }
  /// The newest accepted counter of the current session.
  std::uint64_t newest_counter() const noexcept { return window_.newest(); }
  /// Operator sessions retired under the current nonce.
  std::size_t retired_count() const noexcept { return retired_count_; }
  const GuardCounters& counters() const noexcept { return counters_; }
  const GuardConfig& config() const noexcept { return cfg_; }

 private:
  bool is_retired(std::uint64_t id) const noexcept {
    for (std::size_t i = 0; i < retired_count_; ++i) {
      if (retired_[i] == id) {
        return true;
      }
    }
    return false;
  }

  void start_session(std::uint64_t id) noexcept {
    if (has_session_) {
      retired_[retired_count_++] = session_;  // room: check() refused kSessionTableFull
    }
    session_ = id;
    has_session_ = true;
    window_.reset();
    fresh_.reset();
    ++counters_.sessions_started;
  }

  Verdict count(Verdict v) noexcept {
    std::uint32_t* c = nullptr;
    switch (v) {
      case Verdict::kAccepted:
        c = &counters_.accepted;
        break;
      case Verdict::kTooShort:
        c = &counters_.too_short;
        break;
      case Verdict::kBadMagic:
        c = &counters_.bad_magic;
        break;
      case Verdict::kBadLength:
        c = &counters_.bad_length;
        break;
      case Verdict::kBadVersion:
        c = &counters_.bad_version;
        break;
      case Verdict::kRateLimited:
        c = &counters_.rate_limited;
        break;
      case Verdict::kBadTag:
        c = &counters_.bad_tag;
        break;
      case Verdict::kUnbound:
        c = &counters_.unbound;
        break;
      case Verdict::kOldSession:
        c = &counters_.old_session;
        break;
      case Verdict::kSessionTableFull:
        c = &counters_.session_table_full;
        break;
      case Verdict::kReplayed:
        c = &counters_.replayed;
        break;
      case Verdict::kLate:
        c = &counters_.late;
        break;
      case Verdict::kStale:
        c = &counters_.stale;
        break;
      case Verdict::kBadValue:
        c = &counters_.bad_value;
        break;
    }
    if (c != nullptr) {
      ++*c;
    }
    return v;
  }

  const A* auth_;
  std::uint64_t nonce_;
  GuardConfig cfg_;
  std::uint32_t tag_checks_ = 0;
  bool has_session_ = false;
  std::uint64_t session_ = 0;
  ReplayWindow<256> window_{};
  Freshness fresh_{};
  std::array<std::uint64_t, kRetiredSessions> retired_{};
  std::size_t retired_count_ = 0;
  GuardCounters counters_{};
};

}  // namespace teleop::protocol
