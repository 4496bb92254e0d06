# Macros of mclsim's self-checking test programs, in the style of the RISC-V ISA tests
# (riscv-tests' test_macros.h, written anew for this project): `gp` holds the number of the
# current test; a failed check writes (gp << 1) | 1 to `tohost`, the end writes 1.
# The harness (tests/common/mod.rs) prepends this file to every program.
#
# With the symbol QEMU_VIRT defined before this file (`.set QEMU_VIRT, 1`), the same program is
# built for QEMU's `virt` machine instead (tools/compare_qemu.sh): pass and fail go to the SiFive
# test device at 0x100000 (0x5555 = pass, (code << 16) | 0x3333 = fail with exit status `code`), the
# start-up code enables the FPU (mstatus.FS) and installs a trap handler that exits with status 255.
# Only the start-up and exit code differ; the code in between is assembled byte for byte the same.

.macro RVTEST_CODE_BEGIN
    .section .text.init, "ax"
    .globl _start
_start:
.ifdef QEMU_VIRT
    la t0, qemu_trap
    csrw mtvec, t0
    li t0, 0x2000
    csrs mstatus, t0
.endif
    li gp, 0
.endm

# Check that register \reg holds \val in test number \n (uses t6).
.macro CHECK n, reg, val
    li gp, \n
    li t6, \val
    bne \reg, t6, fail
.endm

# Check two registers are equal in test number \n.
.macro CHECK_REG n, reg, other
    li gp, \n
    bne \reg, \other, fail
.endm

# rd = op(\a, \b) with \a, \b in a1, a2; expect \val (test \n).
.macro TEST_RR n, op, val, a, b
    li a1, \a
    li a2, \b
    \op a0, a1, a2
    CHECK \n, a0, \val
.endm

# rd = op(\a, imm) with \a in a1; expect \val (test \n).
.macro TEST_RI n, op, val, a, imm
    li a1, \a
    \op a0, a1, \imm
    CHECK \n, a0, \val
.endm

.macro RVTEST_PASS
.ifdef QEMU_VIRT
    li t0, 0x5555
    li t1, 0x100000
.else
    li t0, 1
    la t1, tohost
.endif
    sw t0, 0(t1)
1:  j 1b
.endm

.macro RVTEST_CODE_END
fail:
    slli gp, gp, 1
    ori gp, gp, 1
.ifdef QEMU_VIRT
    slli gp, gp, 16
    li t0, 0x3333
    or gp, gp, t0
    li t1, 0x100000
.else
    la t1, tohost
.endif
    sw gp, 0(t1)
2:  j 2b
.ifdef QEMU_VIRT
    .balign 4
qemu_trap:
    li t0, 0xff3333
    li t1, 0x100000
    sw t0, 0(t1)
3:  j 3b
.endif
.endm

.macro RVTEST_DATA_BEGIN
    .section .tohost, "aw"
    .align 6
    .globl tohost
tohost: .word 0, 0
    .align 6
    .globl fromhost
fromhost: .word 0, 0
    .section .data
    .align 4
.endm
