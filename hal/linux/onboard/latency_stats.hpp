#pragma once
// Percentiles of a stream of durations without storing the samples: a fixed histogram of
// 1 µs bins up to 20 ms (and one bin for anything longer) plus the exact maximum. Sized at
// compile time, so adding a sample inside the tick never allocates.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace teleop::onboard {

class LatencyStats {
 public:
  static constexpr std::size_t kBins = 20000;                ///< 1 µs each
  static constexpr std::uint64_t kBinNs = 1000;              ///< [ns]
  static constexpr std::uint64_t kRangeNs = kBins * kBinNs;  ///< beyond: the overflow bin

  /// Adds one duration [ns].
  void add(std::uint64_t ns) noexcept {
    const std::uint64_t bin = ns / kBinNs;
    ++bins_[bin < kBins ? static_cast<std::size_t>(bin) : kBins];
    ++count_;
    max_ns_ = ns > max_ns_ ? ns : max_ns_;
  }

  std::uint64_t count() const noexcept { return count_; }
  std::uint64_t max_ns() const noexcept { return max_ns_; }

  /// The `p`-quantile (p in [0, 1]) as the upper edge of its bin [ns] (the exact maximum
  /// when it falls in the overflow bin); 0 without samples.
  std::uint64_t quantile_ns(double p) const noexcept {
    if (count_ == 0) {
      return 0;
    }
    const double clamped = p < 0.0 ? 0.0 : (p > 1.0 ? 1.0 : p);
    auto rank = static_cast<std::uint64_t>(std::llround(clamped * static_cast<double>(count_)));
    rank = rank < 1 ? 1 : (rank > count_ ? count_ : rank);
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= rank) {
        const std::uint64_t edge = (static_cast<std::uint64_t>(i) + 1) * kBinNs;
        return edge < max_ns_ ? edge : max_ns_;
      }
    }
    return max_ns_;
  }

 private:
  std::array<std::uint32_t, kBins + 1> bins_{};
  std::uint64_t count_ = 0;
  std::uint64_t max_ns_ = 0;
};

}  // namespace teleop::onboard
