#pragma once
// Elapsed processor clocks from the Armv7-M SysTick timer, polled (its interrupt stays
// off). Under QEMU with `-icount shift=0` every instruction advances virtual time by
// exactly 1 ns, so a SysTick count is a repeatable instruction count: at the mps2 boards'
// 25 MHz processor clock one count is 40 instructions. The app calibrates that factor at
// run time on a loop of known length (docs/targets.md) rather than trusting the constant.

#include <cstdint>

namespace teleop::hal::bare_metal {

/// A free-running 24-bit down-counter at the processor clock.
class SysTickCounter {
 public:
  /// Starts the counter at its full 24-bit range.
  SysTickCounter() noexcept {
    reg(kCsr) = 0;
    reg(kRvr) = kMask;
    reg(kCvr) = 0;                          // any write reloads the counter from RVR
    reg(kCsr) = kClockSourceCpu | kEnable;  // processor clock, no interrupt
  }

  /// The current count; differences through elapsed() are modulo 2^24, so one measured
  /// interval must stay under 2^24 counts (0.67 s of virtual time at 25 MHz).
  std::uint32_t now() const noexcept { return reg(kCvr) & kMask; }

  /// Counts from `earlier` to `later` (both from now()), wrapping once at most.
  static constexpr std::uint32_t elapsed(std::uint32_t earlier, std::uint32_t later) noexcept {
    return (earlier - later) & kMask;  // a down-counter: time runs towards smaller values
  }

 private:
  static constexpr std::uintptr_t kCsr = 0xE000E010u;  ///< control and status
  static constexpr std::uintptr_t kRvr = 0xE000E014u;  ///< reload value
  static constexpr std::uintptr_t kCvr = 0xE000E018u;  ///< current value
  static constexpr std::uint32_t kMask = 0x00FFFFFFu;
  static constexpr std::uint32_t kEnable = 1u << 0;
  static constexpr std::uint32_t kClockSourceCpu = 1u << 2;

  static volatile std::uint32_t& reg(std::uintptr_t address) noexcept {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
  }
};

/// Burns exactly 2 * iterations instructions (subs + bne per turn) plus a constant: the
/// calibration load for SysTickCounter under -icount.
inline void spin_instructions(std::uint32_t iterations) noexcept {
  asm volatile(
      "1:\n\t"
      "subs %0, %0, #1\n\t"
      "bne 1b"
      : "+r"(iterations)
      :
      : "cc");
}

}  // namespace teleop::hal::bare_metal
