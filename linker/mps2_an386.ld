/* QEMU mps2-an386 (Cortex-M4F, ARM MPS2 FPGA image AN386). The board has 4 MiB of ZBT
 * SSRAM at 0x00000000 (code, where the vector table must be) and 4 MiB at 0x20000000
 * (data); the regions below are the project's budgets inside them. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 128K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 32K
}
__stack_size = 12K;  /* the static worst case of a tick is checked against it */
INCLUDE cortex_m_sections.ld
