// Bare-metal startup for the Cortex-M images: the vector table, the reset handler and the
// few runtime hooks the compiler or newlib may call. This is the only file with
// link-time globals, and each exists because the hardware or the C++ runtime requires it:
// the vector table (read by the core at reset), and the linker-script symbols that say
// where .data, .bss and the stack are. No heap: see linker/cortex_m_sections.ld.

#include <cstdint>

#include "hal/bare_metal/semihosting.hpp"

extern "C" {
// Defined by linker/cortex_m_sections.ld.
extern std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern std::uint32_t __stack_top[];
using InitFunction = void (*)();
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

// The application's main, declared under another name: ISO C++ forbids calling main
// itself, but the reset handler is exactly the caller a hosted main would have.
int teleop_application_main() asm("main");
[[noreturn]] void teleop_reset_handler();
}

namespace {

using Handler = void (*)();

/// Any fault or unexpected interrupt: report it and stop with a distinct exit code, so a
/// crash under QEMU is a failed run, not a hang.
[[noreturn]] void fault_handler() {
  teleop::hal::bare_metal::write0("teleop: fault or unexpected exception\n");
  teleop::hal::bare_metal::exit(0xFA);
}

/// The Armv7-M vector table: initial stack pointer, then the 15 system exception vectors
/// (reset first). No device interrupts are enabled, so none are listed.
struct VectorTable {
  std::uint32_t* initial_stack_pointer;
  Handler exceptions[15];
};

[[gnu::section(".isr_vector"), gnu::used]] constinit const VectorTable kVectorTable = {
    __stack_top,
    {
        teleop_reset_handler,  // Reset
        fault_handler,         // NMI
        fault_handler,         // HardFault
        fault_handler,         // MemManage
        fault_handler,         // BusFault
        fault_handler,         // UsageFault
        nullptr,               // reserved
        nullptr,               // reserved
        nullptr,               // reserved
        nullptr,               // reserved
        fault_handler,         // SVCall
        fault_handler,         // DebugMonitor
        nullptr,               // reserved
        fault_handler,         // PendSV
        fault_handler,         // SysTick (the tick counter polls it; its interrupt stays off)
    },
};

}  // namespace

extern "C" [[noreturn]] void teleop_reset_handler() {
#if defined(__ARM_FP)
  // Grant full access to coprocessors 10 and 11 (the FPU) before any float instruction;
  // the barriers make the change visible to the very next instruction.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
#endif
  // Plain word loops rather than memcpy/memset: nothing from libc runs before .data and
  // .bss exist.
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) {
    *dst++ = *src++;
  }
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) {
    *dst++ = 0;
  }
  for (InitFunction* init = __init_array_start; init < __init_array_end; ++init) {
    (*init)();
  }
  const int status = teleop_application_main();
  teleop::hal::bare_metal::exit(static_cast<std::uint32_t>(status));
}

// Runtime hooks. assert() (Eigen's, with NDEBUG unset) lands in newlib's __assert_func,
// whose fiprintf needs malloc; this one reports through semihosting instead.
extern "C" [[noreturn]] void __assert_func(const char* file, int /*line*/, const char* function,
                                           const char* expression) {
  using teleop::hal::bare_metal::write0;
  write0("teleop: assertion failed: ");
  write0(expression);
  write0(" in ");
  write0(function);
  write0(" at ");
  write0(file);
  write0("\n");
  teleop::hal::bare_metal::exit(0xAE);
}

// A pure virtual call can only be a programmer error; libsupc++'s version is not linked.
extern "C" [[noreturn]] void __cxa_pure_virtual() {
  teleop::hal::bare_metal::write0("teleop: pure virtual call\n");
  teleop::hal::bare_metal::exit(0xAF);
}
