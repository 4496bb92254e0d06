/* Start-up of the gdb test program: every core starts here; each takes a 1 KiB stack below
 * `stacks_end` (core k at stacks_end - 1024 * k) and calls cstart(core). */
    .section .text.init, "ax", @progbits
    .globl _start
_start:
    csrr    a0, mhartid
    andi    a0, a0, 0x1f
    la      sp, stacks_end
    slli    t0, a0, 10
    sub     sp, sp, t0
    call    cstart
1:  j       1b

    .bss
    .balign 16
stacks:
    .space  4 * 1024
stacks_end:
