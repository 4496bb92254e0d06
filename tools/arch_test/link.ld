/* Linker script of the RISC-V architectural tests on mclsim (and, the same ELF, on QEMU's virt
 * machine): everything in the test RAM at 0x80000000, the entry point of arch_test.h's tests. */
OUTPUT_ARCH("riscv")
ENTRY(rvtest_entry_point)
SECTIONS
{
  . = 0x80000000;
  .text.init : { *(.text.init) }
  . = ALIGN(0x1000);
  .tohost : { *(.tohost) }
  . = ALIGN(0x1000);
  .text : { *(.text .text.*) }
  . = ALIGN(0x1000);
  .data : { *(.data .data.*) *(.sdata .sdata.*) *(.rodata .rodata.*) }
  .bss : { *(.bss .bss.*) *(.sbss .sbss.*) }
  _end = .;
}
