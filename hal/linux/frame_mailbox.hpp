#pragma once
// The newest camera picture, from the robot side's camera thread (the middleware's listener)
// to the operator page server's thread. A mutex guards one fixed buffer: both threads are
// off the control tick, a copy of a compressed picture takes microseconds, and an older
// picture nobody has taken yet is simply replaced (a camera is a live view, not a log).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>

namespace teleop::hal {

/// Holds at most one picture of up to kMaxBytes.
class FrameMailbox {
 public:
  /// A VGA JPEG is 30-80 kB; a top-down PNG of the simulator under 100 kB.
  static constexpr std::size_t kMaxBytes = 512 * 1024;

  /// Replaces the picture; false (and nothing kept) when it is larger than kMaxBytes.
  bool offer(std::span<const std::uint8_t> image, std::uint64_t stamp_ns) noexcept {
    if (image.size() > kMaxBytes || image.empty()) {
      ++refused_;
      return false;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    std::copy(image.begin(), image.end(), bytes_.begin());
    size_ = image.size();
    stamp_ns_ = stamp_ns;
    ++sequence_;
    return true;
  }

  /// Copies the picture into `out` when it is newer than `seen` (the sequence number the
  /// caller took last; updated). Returns its size, or 0 when there is nothing new.
  std::size_t take(std::uint64_t& seen, std::span<std::uint8_t> out,
                   std::uint64_t& stamp_ns) const noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (sequence_ == seen || size_ > out.size()) {
      return 0;
    }
    std::copy_n(bytes_.begin(), size_, out.begin());
    seen = sequence_;
    stamp_ns = stamp_ns_;
    return size_;
  }

  /// How many pictures were offered and kept so far (compare with take()'s `seen`).
  std::uint64_t sequence() const noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }

  /// Pictures refused as too large or empty (the producer's thread only).
  std::uint64_t refused() const noexcept { return refused_; }

 private:
  mutable std::mutex mutex_;
  std::array<std::uint8_t, kMaxBytes> bytes_{};
  std::size_t size_ = 0;
  std::uint64_t stamp_ns_ = 0;
  std::uint64_t sequence_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace teleop::hal
