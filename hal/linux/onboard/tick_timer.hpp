#pragma once
// The onboard loop's clock. Wall: absolute deadlines on CLOCK_MONOTONIC with
// clock_nanosleep(TIMER_ABSTIME), so the period does not drift with the work done in a tick;
// a tick that starts later than its deadline by a whole period or more is an overrun, and the
// next deadline is re-anchored after it instead of bursting to catch up. Sim: time is the tick
// count times the period and waiting is free (the caller paces itself on its input).

#include <time.h>

#include <cerrno>
#include <cstdint>

namespace teleop::onboard {

enum class ClockMode : std::uint8_t { kWall = 0, kSim = 1 };

class TickTimer {
 public:
  TickTimer(ClockMode mode, std::uint64_t period_ns) noexcept
      : mode_(mode), period_ns_(period_ns) {}

  /// The clock's time now [ns]: CLOCK_MONOTONIC, or the simulated time.
  std::uint64_t now_ns() const noexcept {
    if (mode_ == ClockMode::kSim) {
      return sim_ns_;
    }
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ULL +
           static_cast<std::uint64_t>(ts.tv_nsec);
  }

  /// Sets the first deadline to now (call once before the first wait()).
  void start() noexcept { deadline_ns_ = now_ns(); }

  /// Waits for the next deadline and returns how late it woke [ns] (its jitter).
  std::uint64_t wait() noexcept {
    deadline_ns_ += period_ns_;
    if (mode_ == ClockMode::kSim) {
      sim_ns_ = deadline_ns_;
      return 0;
    }
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_ns_ / 1000000000ULL);
    ts.tv_nsec = static_cast<long>(deadline_ns_ % 1000000000ULL);
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    const std::uint64_t now = now_ns();
    const std::uint64_t late = now > deadline_ns_ ? now - deadline_ns_ : 0;
    if (late >= period_ns_) {
      ++overruns_;
      deadline_ns_ = now;  // skip the missed deadlines instead of running them back to back
    }
    return late;
  }

  ClockMode mode() const noexcept { return mode_; }
  std::uint64_t period_ns() const noexcept { return period_ns_; }
  /// Ticks that started a whole period or more after their deadline.
  std::uint64_t overruns() const noexcept { return overruns_; }

 private:
  ClockMode mode_;
  std::uint64_t period_ns_;
  std::uint64_t deadline_ns_ = 0;
  std::uint64_t sim_ns_ = 0;
  std::uint64_t overruns_ = 0;
};

}  // namespace teleop::onboard
