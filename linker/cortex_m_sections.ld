/* Sections shared by the Cortex-M images (included by each board's script after it has
 * defined the FLASH and RAM regions and __stack_size). The regions are the project's
 * budgets (128 KiB flash, 32 KiB RAM), not the boards' larger memories, so an image that
 * outgrows its budget fails to link instead of passing unnoticed. */

ENTRY(teleop_reset_handler)

SECTIONS
{
  /* The vector table must sit at address 0: the core loads SP and PC from it at reset. */
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    /* Static constructors, called by the reset handler before main. */
    __init_array_start = .;
    KEEP(*(.preinit_array))
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  /* Unwind index entries from libgcc/newlib objects; kept so the linker can place them,
   * never used (no exceptions). */
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  /* The one stack (main and handlers), 8-byte aligned as the AAPCS requires, placed at
   * the BOTTOM of RAM so that an overflow runs off the start of RAM into unmapped memory
   * and faults, instead of silently overwriting .bss. Its size is part of the RAM figure
   * (arm-none-eabi-size reports it as .stack). */
  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_bottom = .;
    . += __stack_size;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  /* Initialised data: stored in flash, copied to RAM by the reset handler. */
  .data :
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  /* Zero-initialised data: cleared by the reset handler. */
  .bss (NOLOAD) :
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* No heap region exists: nothing here defines end/_end/__heap_start, so even a
   * hand-written sbrk has nothing to grow into. */
}

/* No allocator may be linked (docs/targets.md). A reference to any of these from our
 * objects pulls the definition out of newlib's libc (or fails as undefined for operator
 * new, since libsupc++ is never linked); either way the link stops here with a message
 * that names the reason. tests/targets/ checks that a program calling malloc fails. */
ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r), "no-heap image: malloc is referenced")
ASSERT(!DEFINED(free) && !DEFINED(_free_r), "no-heap image: free is referenced")
ASSERT(!DEFINED(calloc) && !DEFINED(_calloc_r), "no-heap image: calloc is referenced")
ASSERT(!DEFINED(realloc) && !DEFINED(_realloc_r), "no-heap image: realloc is referenced")
ASSERT(!DEFINED(memalign) && !DEFINED(_memalign_r) && !DEFINED(aligned_alloc) && !DEFINED(posix_memalign), "no-heap image: an aligned allocator is referenced")
ASSERT(!DEFINED(_sbrk) && !DEFINED(sbrk) && !DEFINED(_sbrk_r), "no-heap image: sbrk is referenced")
ASSERT(!DEFINED(_Znwj) && !DEFINED(_Znaj) && !DEFINED(_ZnwjRKSt9nothrow_t) && !DEFINED(_ZnajRKSt9nothrow_t), "no-heap image: operator new is referenced")
ASSERT(!DEFINED(_ZdlPv) && !DEFINED(_ZdaPv) && !DEFINED(_ZdlPvj) && !DEFINED(_ZdaPvj), "no-heap image: operator delete is referenced")
