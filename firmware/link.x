/* Memory layout of the firmware on the GAP9 cluster (pulp-cluster-map.md):
   code and data in L2 (the shared interleaved part, 0x1C010000), stacks at the top of L1 TCDM. */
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
  /DISCARD/ : { *(.eh_frame .eh_frame_hdr) }
}
