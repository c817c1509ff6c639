#pragma once
// Stack high-water mark by painting: fill the unused stack with a pattern, run, then find
// the deepest word that no longer holds it. A run-time cross-check of the static bound from
// tools/stack-usage-elf (a measured peak can only be at or below the true worst case).

#include <cstddef>
#include <cstdint>

extern "C" std::uint32_t __stack_bottom[];  // linker/cortex_m_sections.ld

namespace teleop::hal::bare_metal {

/// The paint: unlikely as data, and an odd address if it is ever used as a pointer.
inline constexpr std::uint32_t kStackPaint = 0xDEADBEEFu;

/// The current stack pointer.
inline std::uintptr_t stack_pointer() noexcept {
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/// Paints the stack from its bottom up to a margin below this function's own frame.
[[gnu::noinline]] inline void paint_stack() noexcept {
  constexpr std::uintptr_t kMarginBytes = 256;  // this frame and a spare
  const std::uintptr_t top = stack_pointer() - kMarginBytes;
  for (volatile std::uint32_t* p = __stack_bottom; reinterpret_cast<std::uintptr_t>(p) < top; ++p) {
    *p = kStackPaint;
  }
}

/// The lowest stack address written since paint_stack() (the stack grows down).
inline std::uintptr_t deepest_stack_address() noexcept {
  const volatile std::uint32_t* p = __stack_bottom;
  while (*p == kStackPaint) {
    ++p;
  }
  return reinterpret_cast<std::uintptr_t>(p);
}

}  // namespace teleop::hal::bare_metal
