/* Test programs whose code runs from L2 (through the instruction cache), as GAP9 cluster code does. */
ENTRY(_start)
SECTIONS
{
  . = 0x1C010000;
  .text.init : { *(.text.init) }
  .text : { *(.text .text.*) }
  .tohost ALIGN(0x40) : { *(.tohost) }
  .data ALIGN(0x10) : { *(.data .data.*) *(.sdata .sdata.*) *(.rodata .rodata.*) }
  .bss ALIGN(0x10) : { *(.bss .bss.*) *(.sbss .sbss.*) }
  _end = .;
}
