#pragma once
// What the robot's link guard (operator_link_guard.hpp) says about one datagram, its
// configuration and its counters: one verdict per check, in the order the checks run, and
// one counter per verdict, so a log names exactly what was refused and why.

#include <cstdint>

namespace teleop::protocol {

/// The outcome of OperatorLinkGuard::check, in the order the checks run.
enum class Verdict : std::uint8_t {
  kAccepted = 0,          ///< every check passed: the newest input
  kTooShort = 1,          ///< 1. fewer bytes than a header and a tag
  kBadMagic = 2,          ///< 1. not an operator packet
  kBadLength = 3,         ///< 1. length field differs from the datagram or layout size
  kBadVersion = 4,        ///< 2. not version 2
  kRateLimited = 5,       ///< 3. this tick's tag-check budget is spent: dropped unverified
  kBadTag = 6,            ///< 4. the tag is wrong: forged or corrupted
  kUnbound = 7,           ///< 5. authentic, but bound to another robot nonce (or none yet)
  kOldSession = 8,        ///< 6. a retired operator session
  kSessionTableFull = 9,  ///< 6. a new session while the nonce rotation is overdue
  kReplayed = 10,         ///< 6. counter seen already or older than the window
  kLate = 11,             ///< 6. counter not seen but older than the newest: reordered
  kStale = 12,            ///< 7. older than max_age by the freshness estimate
  kBadValue = 13,         ///< 8. a field out of range, NaN, or a reserved bit set
};

/// A short name for logs ("accepted", "bad_tag", ...).
constexpr const char* to_string(Verdict v) noexcept {
  switch (v) {
    case Verdict::kAccepted:
      return "accepted";
    case Verdict::kTooShort:
      return "too_short";
    case Verdict::kBadMagic:
      return "bad_magic";
    case Verdict::kBadLength:
      return "bad_length";
    case Verdict::kBadVersion:
      return "bad_version";
    case Verdict::kRateLimited:
      return "rate_limited";
    case Verdict::kBadTag:
      return "bad_tag";
    case Verdict::kUnbound:
      return "unbound";
    case Verdict::kOldSession:
      return "old_session";
    case Verdict::kSessionTableFull:
      return "session_table_full";
    case Verdict::kReplayed:
      return "replayed";
    case Verdict::kLate:
      return "late";
    case Verdict::kStale:
      return "stale";
    case Verdict::kBadValue:
      return "bad_value";
  }
  return "unknown";
}

/// Limits of the guard.
struct GuardConfig {
  /// Tag verifications per tick (between begin_tick() calls): bounds a flood's CPU cost.
  /// As many as the Linux link drains per tick (256), about 400 µs of HMAC in a 2 ms tick:
  /// a flood of well-formed forgeries must exceed what one tick receives to crowd the real
  /// operator out, and then it costs the same bounded work.
  std::uint32_t max_tag_checks_per_tick = 256;
  /// Oldest packet accepted by the freshness estimate [ns].
  std::uint64_t max_age_ns = 100'000'000;
  /// How fast the freshness baseline may creep up [ppm of elapsed time].
  std::uint32_t drift_ppm = 1000;
};

/// One counter per verdict, plus the session events. Saturation is not needed: 2^32
/// packets is 99 days at 500 Hz.
struct GuardCounters {
  std::uint32_t accepted = 0;
  std::uint32_t too_short = 0;
  std::uint32_t bad_magic = 0;
  std::uint32_t bad_length = 0;
  std::uint32_t bad_version = 0;
  std::uint32_t rate_limited = 0;
  std::uint32_t bad_tag = 0;
  std::uint32_t unbound = 0;
  std::uint32_t old_session = 0;
  std::uint32_t session_table_full = 0;
  std::uint32_t replayed = 0;
  std::uint32_t late = 0;
  std::uint32_t stale = 0;
  std::uint32_t bad_value = 0;
  std::uint32_t sessions_started = 0;  ///< operator sessions accepted (the first included)
  std::uint32_t nonce_rotations = 0;   ///< rotate_nonce() calls that took effect
};

}  // namespace teleop::protocol
