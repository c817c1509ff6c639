#pragma once
// A sliding anti-replay window over a 64-bit packet counter (the IPsec scheme): the newest
// accepted counter and a bitmap of which of the kBits counters up to it were seen. Tells a
// newer packet from a reordered one (kLate: never seen, older than the newest) and from a
// replay (seen, or too old to tell). Fixed size, no heap; 256 counters is half a second at
// 500 Hz, far more reordering than a local link produces.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::protocol {

/// Where one counter stands relative to the window.
enum class WindowVerdict : std::uint8_t {
  kNewer = 0,     ///< above the newest: the only kind whose packet is used
  kLate = 1,      ///< inside the window, not seen yet: reordered
  kReplayed = 2,  ///< seen already, or older than the window (or 0, never sent)
};

/// The window of one session. Counters start at 1; 0 is never valid.
template <std::size_t kBits = 256>
class ReplayWindow {
  static_assert(kBits % 64 == 0 && kBits >= 64);

 public:
  /// Classifies `counter` without changing anything.
  constexpr WindowVerdict classify(std::uint64_t counter) const noexcept {
    if (counter > newest_) {
      return WindowVerdict::kNewer;
    }
    const std::uint64_t behind = newest_ - counter;
    if (counter == 0 || behind >= kBits || seen(behind)) {
      return WindowVerdict::kReplayed;
    }
    return WindowVerdict::kLate;
  }

  /// Marks a kLate counter as seen, so a second copy is a replay.
  constexpr void mark_late(std::uint64_t counter) noexcept {
    const std::uint64_t behind = newest_ - counter;
    if (counter <= newest_ && behind < kBits) {
      set(behind);
    }
  }

  /// Makes a kNewer counter the newest (the bitmap slides by the gap).
  constexpr void accept(std::uint64_t counter) noexcept {
    if (counter <= newest_) {
      return;
    }
    shift(counter - newest_);
    newest_ = counter;
    set(0);
  }

  /// The newest accepted counter (0 before the first).
  constexpr std::uint64_t newest() const noexcept { return newest_; }

  constexpr void reset() noexcept { *this = ReplayWindow{}; }

 private:
  static constexpr std::size_t kWords = kBits / 64;

  constexpr bool seen(std::uint64_t behind) const noexcept {
    return (words_[behind / 64] >> (behind % 64) & 1U) != 0;
  }
  constexpr void set(std::uint64_t behind) noexcept {
    words_[behind / 64] |= std::uint64_t{1} << (behind % 64);
  }
  // Bit i moves to bit i + by: every counter gets `by` further behind the newest.
  constexpr void shift(std::uint64_t by) noexcept {
    if (by >= kBits) {
      words_ = {};
      return;
    }
    const auto whole = static_cast<std::size_t>(by / 64);
    const auto part = static_cast<unsigned>(by % 64);
    for (std::size_t i = kWords; i-- > 0;) {
      std::uint64_t w = i >= whole ? words_[i - whole] << part : 0;
      if (part != 0 && i >= whole + 1) {
        w |= words_[i - whole - 1] >> (64U - part);
      }
      words_[i] = w;
    }
  }

  std::uint64_t newest_ = 0;
  std::array<std::uint64_t, kWords> words_{};
};

}  // namespace teleop::protocol
