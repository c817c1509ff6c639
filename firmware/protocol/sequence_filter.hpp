#pragma once
// Tells a new packet from a duplicate, a late (reordered) one and a sender restart, by
// serial-number arithmetic on the 32-bit sequence (RFC 1982), so wraparound at 2^32 is just
// another step forward.

#include <cstdint>

namespace teleop::protocol {

/// What one sequence number is, relative to the newest accepted so far.
enum class SequenceVerdict : std::uint8_t {
  kFirst = 0,      ///< the first packet since construction or reset: accepted
  kNewer = 1,      ///< ahead of the last accepted (gaps allowed): accepted
  kDuplicate = 2,  ///< equal to the last accepted: dropped
  kStale = 3,      ///< behind by at most the restart window (reordered or late): dropped
  kRestart = 4,    ///< behind by more than the window: the sender restarted, accepted
};

/// True for the verdicts whose packet should be used.
constexpr bool accepted(SequenceVerdict v) noexcept {
  return v == SequenceVerdict::kFirst || v == SequenceVerdict::kNewer ||
         v == SequenceVerdict::kRestart;
}

/// Tracks the newest accepted sequence number. Counts what it drops and the numbers that
/// never arrived (gaps of newer packets).
class SequenceFilter {
 public:
  /// `restart_window`: how far behind [packets] a number may be and still count as late;
  /// farther back means the sender restarted from a lower number (at 500 Hz the default
  /// 1024 is two seconds of reordering, far more than a local link produces).
  explicit constexpr SequenceFilter(std::uint32_t restart_window = 1024) noexcept
      : window_(restart_window) {}

  /// Classifies `sequence` and, when accepted, makes it the newest.
  constexpr SequenceVerdict check(std::uint32_t sequence) noexcept {
    if (!has_last_) {
      has_last_ = true;
      last_ = sequence;
      return SequenceVerdict::kFirst;
    }
    const std::uint32_t ahead = sequence - last_;  // modulo 2^32
    if (ahead == 0) {
      ++duplicates_;
      return SequenceVerdict::kDuplicate;
    }
    if (ahead < 0x80000000U) {
      const std::uint32_t gap = ahead - 1;
      missed_ = gap > 0xFFFFFFFFU - missed_ ? 0xFFFFFFFFU : missed_ + gap;  // saturate
      last_ = sequence;
      return SequenceVerdict::kNewer;
    }
    const std::uint32_t behind = last_ - sequence;  // in [1, 2^31]
    if (behind <= window_) {
      ++stale_;
      return SequenceVerdict::kStale;
    }
    ++restarts_;
    last_ = sequence;
    return SequenceVerdict::kRestart;
  }

  /// Forgets the last accepted number and the counters.
  constexpr void reset() noexcept { *this = SequenceFilter(window_); }

  constexpr bool has_last() const noexcept { return has_last_; }
  /// The newest accepted sequence number (0 before the first).
  constexpr std::uint32_t last() const noexcept { return last_; }
  constexpr std::uint32_t duplicates() const noexcept { return duplicates_; }
  constexpr std::uint32_t stale() const noexcept { return stale_; }
  constexpr std::uint32_t restarts() const noexcept { return restarts_; }
  /// Sequence numbers skipped by accepted packets (lost, or still to come as stale);
  /// saturates at 2^32 - 1.
  constexpr std::uint32_t missed() const noexcept { return missed_; }

 private:
  std::uint32_t window_;
  std::uint32_t last_ = 0;
  bool has_last_ = false;
  std::uint32_t duplicates_ = 0;
  std::uint32_t stale_ = 0;
  std::uint32_t restarts_ = 0;
  std::uint32_t missed_ = 0;
};

}  // namespace teleop::protocol
