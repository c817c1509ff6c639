# Warnings are errors everywhere; the set is the house minimum plus a few that catch real bugs.
add_library(teleop_warnings INTERFACE)
target_compile_options(teleop_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference -Wimplicit-fallthrough
  -Werror)

# Embedded rules for firmware/ and hal/: no exceptions, no RTTI.
add_library(teleop_embedded_flags INTERFACE)
target_compile_options(teleop_embedded_flags INTERFACE -fno-exceptions -fno-rtti)

# No FMA fusion anywhere (firmware, tests, targets): GCC fuses a*b+c by default where the
# ISA has FMA (aarch64, Cortex-M4F) but not on x86-64, and compared bits must not depend on it.
add_compile_options(-ffp-contract=off)
