#pragma once
// ARM semihosting (the debugger/QEMU services a bare-metal image reaches through
// `bkpt 0xAB`): the image's only output channel and its way to report an exit code.
// Under QEMU it needs `-semihosting-config enable=on,target=native`; on a board without
// a debugger attached the breakpoint would fault, so this is for emulated runs and tests.

#include <cstdint>

namespace teleop::hal::bare_metal {

/// Semihosting operation numbers (ARM "Semihosting for AArch32 and AArch64", v2).
enum class SemihostingOp : std::uint32_t {
  kWrite0 = 0x04,        ///< write a NUL-terminated string to the host console
  kExit = 0x18,          ///< report an exception/exit reason (no exit code on AArch32)
  kExitExtended = 0x20,  ///< report a reason and an exit code
};

/// ADP_Stopped_ApplicationExit: "the program ended normally", the reason that carries a
/// status code with kExitExtended.
inline constexpr std::uint32_t kApplicationExit = 0x20026;

/// One semihosting call: r0 = operation, r1 = argument, result in r0. The "memory"
/// clobber keeps the compiler from moving stores to the argument block past the call.
inline std::uint32_t semihosting_call(SemihostingOp op, const void* arg) noexcept {
  register std::uint32_t r0 asm("r0") = static_cast<std::uint32_t>(op);
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

/// Writes a NUL-terminated string to the host's standard output.
inline void write0(const char* text) noexcept {
  semihosting_call(SemihostingOp::kWrite0, text);
}

/// Ends the emulation with `code` as the host process's exit status. Never returns; if
/// the host ignores the request, the core spins (a hung run is then caught by a timeout).
[[noreturn]] inline void exit(std::uint32_t code) noexcept {
  const std::uint32_t block[2] = {kApplicationExit, code};
  semihosting_call(SemihostingOp::kExitExtended, block);
  for (;;) {
    asm volatile("wfi");
  }
}

}  // namespace teleop::hal::bare_metal
