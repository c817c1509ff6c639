#pragma once
// Activity at the time scale of a person's control. Tick-level activity flickers (a hand
// slowing through a threshold, the head filter's trickle, a pad released for a few ticks):
// a pause shorter than a person's reaction is not a decision to stop. PauseBridge delays the
// io::ActiveFlag bits by at most `kCapacity` ticks and fills every gap of a component that
// is shorter than the minimum pause and lies between two of its active ticks; the bits it
// releases are final. A sixth bit, "any component", is filled the same way, so that
// switching from one component to another within the minimum pause is not a pause either. Gaps at
// the start of a run (before the first activity) or cut by its end are not filled: nothing says the
// operator was still in control there.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::measures {

/// Gap filling on the five ActiveFlag bits; fixed memory (`kCapacity` bytes of ring).
template <std::size_t kCapacity>
class PauseBridge {
 public:
  static constexpr std::size_t kBits = 6;        ///< kActiveHead ... kActiveBase (bits 0-4), kAny
  static constexpr std::uint8_t kAny = 1U << 5;  ///< set on push when any of bits 0-4 is

  /// `max_gap_ticks`: the longest gap that is filled (clamped to the capacity); 0 disables.
  explicit constexpr PauseBridge(std::size_t max_gap_ticks) noexcept
      : max_gap_(max_gap_ticks < kCapacity ? max_gap_ticks : kCapacity) {}

  std::size_t max_gap_ticks() const noexcept { return max_gap_; }

  /// Takes one tick's bits; calls `release(bits)` for the tick that leaves the delay (if
  /// any), with its gaps filled.
  template <class Release>
  void push(std::uint8_t bits, Release&& release) noexcept {
    bits = static_cast<std::uint8_t>(bits & 0x1FU);
    if (bits != 0) {
      bits = static_cast<std::uint8_t>(bits | kAny);
    }
    for (std::size_t c = 0; c < kBits; ++c) {
      const auto bit = static_cast<std::uint8_t>(1U << c);
      if ((bits & bit) == 0) {
        if (since_[c] <= max_gap_) {
          ++since_[c];
        }
        continue;
      }
      // A gap of g ticks since this component was last active: fill it when short enough.
      const std::size_t gap = since_[c];
      if (seen_[c] && gap > 0 && gap <= max_gap_) {
        for (std::size_t back = 1; back <= gap; ++back) {
          ring_[index_back(back)] |= bit;
        }
      }
      seen_[c] = true;
      since_[c] = 0;
    }
    if (max_gap_ == 0) {
      release(bits);
      return;
    }
    if (size_ == max_gap_) {
      release(ring_[head_]);  // the oldest: no later tick can fill it any more
      --size_;
      head_ = (head_ + 1) % kCapacity;
    }
    ring_[(head_ + size_) % kCapacity] = bits;
    ++size_;
  }

  /// Releases every delayed tick, oldest first (the end of the run: gaps stay unfilled).
  template <class Release>
  void flush(Release&& release) noexcept {
    while (size_ > 0) {
      release(ring_[head_]);
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
  }

 private:
  // The slot `back` ticks before the next one to be written (1: the newest).
  std::size_t index_back(std::size_t back) const noexcept {
    return (head_ + size_ + kCapacity - back) % kCapacity;
  }

  std::size_t max_gap_;
  std::array<std::uint8_t, kCapacity> ring_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::array<std::size_t, kBits> since_{};  // ticks since last active, saturating past max
  std::array<bool, kBits> seen_{};
};

/// Counts episodes of a flag at a person's time scale: a raise after a gap shorter than
/// the minimum pause continues the episode before it. Causal: nothing is delayed.
class EpisodeCounter {
 public:
  explicit constexpr EpisodeCounter(std::uint32_t max_gap_ticks) noexcept
      : max_gap_(max_gap_ticks) {}

  constexpr void add(bool raised) noexcept {
    if (raised) {
      if (!seen_ || since_ > max_gap_) {
        ++episodes_;
      }
      seen_ = true;
      since_ = 0;
    } else if (since_ <= max_gap_) {
      ++since_;
    }
  }
  constexpr std::uint32_t episodes() const noexcept { return episodes_; }

 private:
  std::uint32_t max_gap_;
  std::uint32_t since_ = 0;  // ticks since the last raise, saturating past max_gap_
  std::uint32_t episodes_ = 0;
  bool seen_ = false;
};

}  // namespace teleop::measures
