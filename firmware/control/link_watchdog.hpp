#pragma once
// The operator link's watchdog, without a clock: a sample is new when its sequence changes,
// and the link is lost once more than `timeout_ticks` ticks passed without a new one.

#include <cstdint>

namespace teleop::control {

struct LinkState {
  bool new_sample = false;  ///< the sequence changed this tick
  bool alive = false;       ///< a new sample arrived within the timeout
};

class LinkWatchdog {
 public:
  explicit LinkWatchdog(std::uint32_t timeout_ticks) noexcept : timeout_(timeout_ticks) {}

  /// Takes the first sample's sequence as seen (starting is not a new sample).
  void reset(std::uint32_t sequence) noexcept {
    last_ = sequence;
    ticks_since_ = 0;
  }

  LinkState step(std::uint32_t sequence) noexcept {
    LinkState s;
    s.new_sample = sequence != last_;
    if (s.new_sample) {
      last_ = sequence;
      ticks_since_ = 0;
    } else if (ticks_since_ < timeout_ + 1U) {
      ++ticks_since_;  // saturates: a link lost for days never wraps back to alive
    }
    s.alive = !(timeout_ < ticks_since_);
    return s;
  }

 private:
  std::uint32_t timeout_;
  std::uint32_t last_ = 0;
  std::uint32_t ticks_since_ = 0;
};

}  // namespace teleop::control
