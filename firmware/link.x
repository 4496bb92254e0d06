/* Memory layout of the firmware on the GAP9 cluster (pulp-cluster-map.md):
   code and data in L2 (the shared interleaved part, 0x1C010000), with the L2 arena in .bss;
   the L1 arena in .l1 from the start of the TCDM, and the 9 stacks of 1 KiB at its top. */
MEMORY
{
  L2 (rwx) : ORIGIN = 0x1C010000, LENGTH = 1536K
  L1 (rw)  : ORIGIN = 0x10000000, LENGTH = 128K
}

ENTRY(_start)

SECTIONS
{
  .text : { KEEP(*(.text.start)) *(.text .text.*) } > L2
  .rodata : { *(.rodata .rodata.*) *(.srodata .srodata.*) } > L2
  .data : { *(.data .data.*) *(.sdata .sdata.*) } > L2
  .bss (NOLOAD) : { *(.bss .bss.*) *(.sbss .sbss.*) *(COMMON) } > L2
  .l1 (NOLOAD) : { *(.l1 .l1.*) } > L1
  __stack_top = ORIGIN(L1) + LENGTH(L1);
  __stacks_bottom = __stack_top - 9 * 1024;
  ASSERT(ADDR(.l1) + SIZEOF(.l1) <= __stacks_bottom, "the L1 statics overlap the stacks")
  /DISCARD/ : { *(.eh_frame .eh_frame_hdr) }
}
