#pragma once
// How old a packet is, without synchronised clocks. Each packet carries the sender's
// monotonic timestamp; the offset rx - timestamp is the clock difference plus the delay. The
// smallest offset seen in a session (the least-delayed packet) is the baseline, so
// offset - baseline estimates the extra delay of this packet. Clocks drift, so the baseline
// may creep up by drift_ppm of the time elapsed since it was set: a slow sender clock is
// tracked, while an attacker holding packets back can add at most that much delay per
// unit time (1 ms per second at 1000 ppm) before they go stale. All arithmetic is modulo
// 2^64, so any clock origins work as long as the true offsets differ by less than 2^63 ns.

#include <cstdint>

namespace teleop::protocol {

/// Bound on the time the drift allowance integrates over [ns] (about 13 days).
inline constexpr std::uint64_t kMaxDriftSpanNs = std::uint64_t{1} << 50;
/// Largest drift allowance [ppm] (100%: the baseline follows any sender).
inline constexpr std::uint32_t kMaxDriftPpm = 1000000;

/// The baseline of one session.
class Freshness {
 public:
  /// The age estimate of a packet stamped `timestamp_ns` received at `rx_ns` [ns]; negative
  /// when it is the least-delayed yet (or the first: 0). Changes nothing.
  constexpr std::int64_t age_ns(std::uint64_t timestamp_ns, std::uint64_t rx_ns,
                                std::uint32_t drift_ppm) const noexcept {
    if (!has_baseline_) {
      return 0;
    }
    const std::uint64_t offset = rx_ns - timestamp_ns;
    return static_cast<std::int64_t>(offset - crept_baseline(rx_ns, drift_ppm));
  }

  /// Records an accepted packet: it becomes the baseline when it is the least delayed.
  constexpr void accept(std::uint64_t timestamp_ns, std::uint64_t rx_ns,
                        std::uint32_t drift_ppm) noexcept {
    if (!has_baseline_ || age_ns(timestamp_ns, rx_ns, drift_ppm) < 0) {
      baseline_ = rx_ns - timestamp_ns;
      baseline_rx_ns_ = rx_ns;
      has_baseline_ = true;
    }
  }

  constexpr bool has_baseline() const noexcept { return has_baseline_; }
  constexpr void reset() noexcept { *this = Freshness{}; }

 private:
  constexpr std::uint64_t crept_baseline(std::uint64_t rx_ns,
                                         std::uint32_t drift_ppm) const noexcept {
    const std::uint64_t ppm = drift_ppm < kMaxDriftPpm ? drift_ppm : kMaxDriftPpm;
    std::uint64_t elapsed = rx_ns - baseline_rx_ns_;
    // A receive time before the baseline's (a caller's clock error) earns no allowance.
    if (static_cast<std::int64_t>(elapsed) < 0) {
      elapsed = 0;
    }
    elapsed = elapsed < kMaxDriftSpanNs ? elapsed : kMaxDriftSpanNs;
    // Split so that elapsed * ppm never overflows.
    return baseline_ + elapsed / 1000000U * ppm + elapsed % 1000000U * ppm / 1000000U;
  }

  std::uint64_t baseline_ = 0;  ///< rx - timestamp of the least-delayed packet [ns, mod 2^64]
  std::uint64_t baseline_rx_ns_ = 0;
  bool has_baseline_ = false;
};

}  // namespace teleop::protocol
