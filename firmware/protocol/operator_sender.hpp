#pragma once
// The operator side of the authenticated link (the VR PC): numbers and tags the operator
// packets of one session, and checks the robot's status packets: their tag, that they
// answer this session, a replay window on the robot's counter, and freshness. It learns the
// robot's nonce from the first authentic status that answers it, and rebinds when a status
// carries a different robot session id (the robot restarted or rotated its nonce). No heap,
// no clock (times are arguments).
//
// A small ring remembers the robot nonces it left, so a replayed status of an earlier robot
// session cannot pull the operator back to it; the ring holds the last kRetiredRobotNonces.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/authenticator.hpp"
#include "firmware/protocol/freshness.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/packet.hpp"
#include "firmware/protocol/replay_window.hpp"
#include "firmware/protocol/status_packet.hpp"

namespace teleop::protocol {

/// Earlier robot nonces an operator refuses to go back to.
inline constexpr std::size_t kRetiredRobotNonces = 4;

/// The outcome of OperatorSender::accept_status, in the order the checks run.
enum class StatusVerdict : std::uint8_t {
  kAccepted = 0,    ///< the newest status of the bound robot session
  kRebound = 1,     ///< accepted, and the robot nonce changed (first status or restart)
  kTooShort = 2,    ///< fewer bytes than a header and a tag
  kBadMagic = 3,    ///< not a status packet
  kBadLength = 4,   ///< length field differs from the datagram or layout size
  kBadVersion = 5,  ///< not version 2
  kBadTag = 6,      ///< forged or corrupted
  kWrongPeer = 7,   ///< authentic, but answers another operator session
  kOldSession = 8,  ///< a robot nonce this operator left
  kReplayed = 9,    ///< robot counter seen already or older than the window
  kLate = 10,       ///< robot counter not seen but older than the newest: not used
  kStale = 11,      ///< older than max_age by the freshness estimate
  kBadValue = 12,   ///< a field out of range, or a reserved bit set
};
inline constexpr std::size_t kStatusVerdictCount = 13;

/// A short name for logs.
constexpr const char* to_string(StatusVerdict v) noexcept {
  constexpr std::array<const char*, kStatusVerdictCount> kNames = {
      "accepted",   "rebound",     "too_short", "bad_magic", "bad_length", "bad_version", "bad_tag",
      "wrong_peer", "old_session", "replayed",  "late",      "stale",      "bad_value"};
  const auto i = static_cast<std::size_t>(v);
  return i < kNames.size() ? kNames[i] : "unknown";
}

/// Freshness limits of the status packets the operator accepts.
struct SenderConfig {
  std::uint64_t max_age_ns = 100'000'000;  ///< [ns]
  std::uint32_t drift_ppm = 1000;          ///< [ppm]
};

/// One operator session for a core of scalar S. Holds a reference to `auth`.
template <class S, MessageAuthenticator A>
class OperatorSender {
 public:
  /// `session_id`: chosen at random at start, never 0.
  OperatorSender(const A& auth, std::uint64_t session_id, const SenderConfig& cfg = {}) noexcept
      : auth_(&auth), session_(session_id), cfg_(cfg) {}

  /// Encodes the next operator packet of this session, stamped `now_ns` [ns, the sender's
  /// monotonic clock] and bound to the robot nonce learned so far (0 before). The counter
  /// advances only on success.
  EncodeResult encode(const io::OperatorInput<S>& in, std::uint64_t now_ns,
                      std::span<std::uint8_t> out) noexcept {
    const Header h{0, session_, counter_ + 1, now_ns, robot_nonce_};
    const EncodeResult r = encode_operator_input(in, h, *auth_, out);
    if (r.status == ProtocolStatus::kOk) {
      ++counter_;
    }
    return r;
  }

  /// Checks one status datagram received at `rx_ns` [ns]. kAccepted and kRebound write
  /// `out`; nothing else changes any state but the verdict's counter (kLate also marks its
  /// counter seen).
  StatusVerdict accept_status(std::span<const std::uint8_t> datagram, std::uint64_t rx_ns,
                              io::Status<S>& out) noexcept {
    switch (check_frame(datagram, kStatusMagic, kStatusBytes)) {
      case ProtocolStatus::kOk:
        break;
      case ProtocolStatus::kTooShort:
        return count(StatusVerdict::kTooShort);
      case ProtocolStatus::kBadMagic:
        return count(StatusVerdict::kBadMagic);
      case ProtocolStatus::kBadVersion:
        return count(StatusVerdict::kBadVersion);
      default:
        return count(StatusVerdict::kBadLength);
    }
    if (!auth_->verify(tagged_part(datagram), tag_part(datagram))) {
      return count(StatusVerdict::kBadTag);
    }
    const Header h = get_header(datagram);
    if (h.peer != session_) {
      return count(StatusVerdict::kWrongPeer);
    }
    // Session 0 is no robot's nonce; checked first, because before the first status the
    // learned nonce is 0 too and the status would pass as the bound session's.
    if (h.session_id == 0) {
      return count(StatusVerdict::kOldSession);
    }
    const bool rebind = h.session_id != robot_nonce_;
    if (rebind) {
      if (is_retired(h.session_id)) {
        return count(StatusVerdict::kOldSession);
      }
      if (h.counter == 0) {
        return count(StatusVerdict::kReplayed);
      }
    } else {
      const WindowVerdict w = window_.classify(h.counter);
      if (w == WindowVerdict::kReplayed) {
        return count(StatusVerdict::kReplayed);
      }
      if (w == WindowVerdict::kLate) {
        window_.mark_late(h.counter);
        return count(StatusVerdict::kLate);
      }
      const std::int64_t age = fresh_.age_ns(h.timestamp_ns, rx_ns, cfg_.drift_ppm);
      if (age > 0 && static_cast<std::uint64_t>(age) > cfg_.max_age_ns) {
        return count(StatusVerdict::kStale);
      }
    }
    io::Status<S> s;
    if (!decode_status_payload(datagram, s)) {
      return count(StatusVerdict::kBadValue);
    }
    if (rebind) {
      if (robot_nonce_ != 0) {
        left_[left_next_] = robot_nonce_;
        left_next_ = (left_next_ + 1) % kRetiredRobotNonces;
      }
      robot_nonce_ = h.session_id;
      window_.reset();
      fresh_.reset();
    }
    window_.accept(h.counter);
    fresh_.accept(h.timestamp_ns, rx_ns, cfg_.drift_ppm);
    out = s;
    return count(rebind ? StatusVerdict::kRebound : StatusVerdict::kAccepted);
  }

  std::uint64_t session_id() const noexcept { return session_; }
  /// The counter of the last packet encoded (0 before the first).
  std::uint64_t counter() const noexcept { return counter_; }
  /// The robot nonce packets are bound to (0 until a status taught it).
  std::uint64_t robot_nonce() const noexcept { return robot_nonce_; }
  /// How many statuses got verdict `v`.
  std::uint32_t count_of(StatusVerdict v) const noexcept {
    return counts_[static_cast<std::size_t>(v)];
  }

 private:
  bool is_retired(std::uint64_t nonce) const noexcept {
    for (const std::uint64_t n : left_) {
      if (n == nonce) {
        return true;
      }
    }
    return false;
  }

  StatusVerdict count(StatusVerdict v) noexcept {
    ++counts_[static_cast<std::size_t>(v)];
    return v;
  }

  const A* auth_;
  std::uint64_t session_;
  SenderConfig cfg_;
  std::uint64_t counter_ = 0;
  std::uint64_t robot_nonce_ = 0;
  ReplayWindow<256> window_{};
  Freshness fresh_{};
  std::array<std::uint64_t, kRetiredRobotNonces> left_{};  // 0: empty (never a nonce)
  std::size_t left_next_ = 0;
  std::array<std::uint32_t, kStatusVerdictCount> counts_{};
};

}  // namespace teleop::protocol
