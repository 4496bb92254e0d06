# XCVmem self-checking program: every addressing form of the CORE-V loads and stores, for every
# width and sign (CV32E40P v2 user manual, "Post-Increment Load & Store Instructions and
# Register-Register Load & Store Instructions"):
#   cv.lX rD, (rs1), Imm   rD = Mem(rs1); rs1 += Sext(Imm[11:0])
#   cv.lX rD, (rs1), rs2   rD = Mem(rs1); rs1 += rs2
#   cv.lX rD, rs2(rs1)     rD = Mem(rs1 + rs2)
#   cv.sX rs2, (rs1), Imm  Mem(rs1) = rs2; rs1 += Sext(Imm[11:0])
#   cv.sX rs2, (rs1), rs3  Mem(rs1) = rs2; rs1 += rs3
#   cv.sX rs2, rs3(rs1)    Mem(rs1 + rs3) = rs2
# and the register rules: with rD == rs1 a post-increment load leaves the loaded data in the
# register (the manual's note); every source register is read before any write (so an
# increment register equal to rD adds its old value, and a store whose data register is the
# base stores the old address); a load or store that faults traps without writing rs1.
#
# Data at src (bytes): 81 7f 80 ff 01 70 34 92, preceded by the word 0xc3000000 (so the byte
# at src - 1 is 0xc3) and with 0xe5 at src + 2047. Little-endian words: src+0 = 0xff807f81,
# src+4 = 0x92347001; half-words: src+0 = 0x7f81, +2 = 0xff80, +4 = 0x7001, +6 = 0x9234.

# Check that \reg == \sym + \off (test \n; uses t4, t5).
.macro CHECK_ADDR n, reg, sym, off
    la t5, \sym
    li t4, \off
    add t5, t5, t4
    li gp, \n
    bne \reg, t5, fail
.endm

# Check the word at \sym + \off (test \n; uses t3, t4, t5, t6).
.macro CHECK_MEM n, sym, off, val
    la t5, \sym
    li t4, \off
    add t5, t5, t4
    lw t3, 0(t5)
    CHECK \n, t3, \val
.endm

RVTEST_CODE_BEGIN
    # A trap handler for the faulting accesses at the end: it records mcause and mtval in s2
    # and s3 and steps over the 4-byte instruction.
    la t0, handler
    csrw mtvec, t0

    # ---- Immediate post-increment loads.
    la a1, src
    cv.lb a0, (a1), 1           # src[0] = 0x81 sign-extended; a1 = src + 1
    CHECK 2, a0, 0xffffff81
    CHECK_ADDR 3, a1, src, 1
    cv.lb a0, (a1), 1           # src[1] = 0x7f; a1 = src + 2
    CHECK 4, a0, 0x7f
    cv.lbu a0, (a1), 1          # src[2] = 0x80 zero-extended; a1 = src + 3
    CHECK 5, a0, 0x80
    cv.lbu a0, (a1), -3         # src[3] = 0xff; a1 = src
    CHECK 6, a0, 0xff
    CHECK_ADDR 7, a1, src, 0
    cv.lh a0, (a1), 2           # half at src = 0x7f81 (positive); a1 = src + 2
    CHECK 8, a0, 0x7f81
    cv.lh a0, (a1), 4           # half at src + 2 = 0xff80 sign-extended; a1 = src + 6
    CHECK 9, a0, 0xffffff80
    cv.lhu a0, (a1), -4         # half at src + 6 = 0x9234 zero-extended; a1 = src + 2
    CHECK 10, a0, 0x9234
    cv.lhu a0, (a1), 0          # half at src + 2 = 0xff80; increment 0
    CHECK 11, a0, 0xff80
    CHECK_ADDR 12, a1, src, 2
    # The ends of the 12-bit immediate: +2047 then -2048.
    la a1, src
    cv.lw a0, (a1), 2047        # word at src; a1 = src + 2047
    CHECK 13, a0, 0xff807f81
    CHECK_ADDR 14, a1, src, 2047
    cv.lb a0, (a1), -2048       # src[2047] = 0xe5 sign-extended; a1 = src - 1
    CHECK 15, a0, 0xffffffe5
    CHECK_ADDR 16, a1, src, -1
    cv.lbu a0, (a1), 5          # src[-1] = 0xc3; a1 = src + 4
    CHECK 17, a0, 0xc3
    cv.lw a0, (a1), -4          # word at src + 4; a1 = src
    CHECK 18, a0, 0x92347001
    CHECK_ADDR 19, a1, src, 0

    # ---- Register post-increment loads: the increment is a register, unchanged.
    la a1, src
    li a2, 3
    cv.lb a0, (a1), a2          # src[0]; a1 = src + 3
    CHECK 20, a0, 0xffffff81
    cv.lb a0, (a1), a2          # src[3] = 0xff; a1 = src + 6
    CHECK 21, a0, 0xffffffff
    CHECK 22, a2, 3
    li a2, -5
    cv.lbu a0, (a1), a2         # src[6] = 0x34; a1 = src + 1
    CHECK 23, a0, 0x34
    cv.lbu a0, (a1), a2         # src[1] = 0x7f; a1 = src - 4
    CHECK 24, a0, 0x7f
    CHECK_ADDR 25, a1, src, -4
    li a2, 6
    cv.lh a0, (a1), a2          # half at src - 4 = 0x0000; a1 = src + 2
    CHECK 26, a0, 0
    li a2, 4
    cv.lh a0, (a1), a2          # half at src + 2 = 0xff80; a1 = src + 6
    CHECK 27, a0, 0xffffff80
    li a2, -6
    cv.lh a0, (a1), a2          # half at src + 6 = 0x9234; a1 = src
    CHECK 28, a0, 0xffff9234
    li a2, 6
    cv.lhu a0, (a1), a2         # half at src = 0x7f81; a1 = src + 6
    CHECK 29, a0, 0x7f81
    li a2, -4
    cv.lhu a0, (a1), a2         # half at src + 6 = 0x9234 zero-extended; a1 = src + 2
    CHECK 30, a0, 0x9234
    CHECK_ADDR 31, a1, src, 2
    la a1, src
    li a2, 4
    cv.lw a0, (a1), a2          # word at src; a1 = src + 4
    CHECK 32, a0, 0xff807f81
    li a2, -8
    cv.lw a0, (a1), a2          # word at src + 4; a1 = src - 4
    CHECK 33, a0, 0x92347001
    cv.lw a0, (a1), zero        # word at src - 4; increment x0 = 0
    CHECK 34, a0, 0xc3000000
    CHECK_ADDR 35, a1, src, -4

    # ---- Register-register loads: address rs1 + rs2, no write-back.
    la a1, src
    addi a1, a1, 8              # a1 = src + 8
    li a2, -1
    cv.lb a0, a2(a1)            # src[7] = 0x92
    CHECK 36, a0, 0xffffff92
    cv.lbu a0, a2(a1)
    CHECK 37, a0, 0x92
    li a2, -7
    cv.lb a0, a2(a1)            # src[1] = 0x7f
    CHECK 38, a0, 0x7f
    li a2, -6
    cv.lh a0, a2(a1)            # half at src + 2 = 0xff80
    CHECK 39, a0, 0xffffff80
    cv.lhu a0, a2(a1)
    CHECK 40, a0, 0xff80
    li a2, -8
    cv.lh a0, a2(a1)            # half at src = 0x7f81
    CHECK 41, a0, 0x7f81
    li a2, -4
    cv.lw a0, a2(a1)            # word at src + 4
    CHECK 42, a0, 0x92347001
    li a2, -12
    cv.lw a0, a2(a1)            # word at src - 4
    CHECK 43, a0, 0xc3000000
    CHECK_ADDR 44, a1, src, 8
    CHECK 45, a2, -12
    # A large offset, and base and offset swapped (the address is their sum).
    la a1, src
    li a2, 2047
    cv.lbu a0, a2(a1)           # src[2047] = 0xe5
    CHECK 46, a0, 0xe5
    cv.lb a0, a1(a2)
    CHECK 47, a0, 0xffffffe5

    # ---- Immediate post-increment stores (dst starts zeroed).
    la a1, dst
    li a0, 0x11223344
    cv.sw a0, (a1), 4           # dst[0..3] = 44 33 22 11; a1 = dst + 4
    cv.sh a0, (a1), 2           # dst[4..5] = 44 33; a1 = dst + 6
    cv.sb a0, (a1), 1           # dst[6] = 44; a1 = dst + 7
    CHECK_ADDR 48, a1, dst, 7
    CHECK_MEM 49, dst, 0, 0x11223344
    CHECK_MEM 50, dst, 4, 0x00443344
    la a1, dst
    addi a1, a1, 8
    li a0, 0xa5
    cv.sb a0, (a1), 2047        # dst[8] = a5; a1 = dst + 2055
    CHECK_ADDR 51, a1, dst, 2055
    li a0, 0x5a
    cv.sb a0, (a1), -2048       # dst[2055] = 5a; a1 = dst + 7
    CHECK_ADDR 52, a1, dst, 7
    CHECK_MEM 53, dst, 8, 0x000000a5
    CHECK_MEM 54, dst, 2052, 0x5a000000
    la a1, dst
    addi a1, a1, 16
    li a0, 0xcafef00d
    cv.sw a0, (a1), -4          # dst[16..19] = 0xcafef00d; a1 = dst + 12
    cv.sh a0, (a1), -2          # dst[12..13] = 0d f0; a1 = dst + 10
    CHECK_ADDR 55, a1, dst, 10
    CHECK_MEM 56, dst, 16, 0xcafef00d
    CHECK_MEM 57, dst, 12, 0x0000f00d

    # ---- Register post-increment stores: cv.sX rs2, (rs1), rs3.
    la a1, dst
    addi a1, a1, 32
    li a0, 0x8899aabb
    li a3, 1
    cv.sb a0, (a1), a3          # dst[32] = bb; a1 = dst + 33
    li a3, 3
    cv.sb a0, (a1), a3          # dst[33] = bb; a1 = dst + 36
    li a3, 2
    cv.sh a0, (a1), a3          # dst[36..37] = bb aa; a1 = dst + 38
    cv.sh a0, (a1), a3          # dst[38..39] = bb aa; a1 = dst + 40
    li a3, -8
    cv.sw a0, (a1), a3          # dst[40..43] = 0x8899aabb; a1 = dst + 32
    CHECK_ADDR 58, a1, dst, 32
    CHECK 59, a3, -8
    CHECK_MEM 60, dst, 32, 0x0000bbbb
    CHECK_MEM 61, dst, 36, 0xaabbaabb
    CHECK_MEM 62, dst, 40, 0x8899aabb

    # ---- Register-register stores: cv.sX rs2, rs3(rs1), no write-back.
    la a1, dst
    addi a1, a1, 64             # a1 = dst + 64
    li a0, 0x01020304
    li a3, -16
    cv.sw a0, a3(a1)            # dst[48..51] = 0x01020304
    li a0, 0xfffffe05
    li a3, -12
    cv.sh a0, a3(a1)            # dst[52..53] = 05 fe
    li a3, -10
    cv.sb a0, a3(a1)            # dst[54] = 05
    li a0, 0x77
    li a3, -9
    cv.sb a0, a3(a1)            # dst[55] = 77
    CHECK_ADDR 63, a1, dst, 64
    CHECK 64, a3, -9
    CHECK_MEM 65, dst, 48, 0x01020304
    CHECK_MEM 66, dst, 52, 0x7705fe05

    # ---- rD == rs1 on post-increment loads: the loaded data is what the register keeps.
    la a0, src
    cv.lw a0, (a0), 4           # not src + 4
    CHECK 67, a0, 0xff807f81
    la a0, src
    addi a0, a0, 1
    cv.lbu a0, (a0), 1          # src[1]
    CHECK 68, a0, 0x7f
    la a0, src
    addi a0, a0, 6
    cv.lh a0, (a0), -2          # half at src + 6
    CHECK 69, a0, 0xffff9234
    la a0, src
    addi a0, a0, 7
    li a2, 1
    cv.lb a0, (a0), a2          # src[7]
    CHECK 70, a0, 0xffffff92
    la a0, src
    addi a0, a0, 2
    cv.lhu a0, (a0), a2         # half at src + 2
    CHECK 71, a0, 0xff80
    # rD == rs2 (the increment): the increment is rs2's value before the load.
    la a1, src
    li a0, 4
    cv.lw a0, (a1), a0          # a1 = src + 4, a0 = the word at src
    CHECK 72, a0, 0xff807f81
    CHECK_ADDR 73, a1, src, 4
    # rD = zero: the data is discarded, the base still advances.
    cv.lw zero, (a1), -4
    CHECK 74, zero, 0
    CHECK_ADDR 75, a1, src, 0
    # rD == rs1 on a register-register load (no write-back to compete with).
    li a2, 4
    cv.lw a1, a2(a1)
    CHECK 76, a1, 0x92347001

    # ---- Stores whose data register is the base (or the increment): the old value is stored.
    la a1, dst
    addi a1, a1, 80
    mv s1, a1
    cv.sw a1, (a1), 4           # Mem[dst + 80] = dst + 80; a1 = dst + 84
    lw t1, 0(s1)
    CHECK_REG 77, t1, s1
    CHECK_ADDR 78, a1, dst, 84
    li a3, 8
    cv.sw a3, (a1), a3          # Mem[dst + 84] = 8; a1 = dst + 92
    CHECK_MEM 79, dst, 84, 8
    CHECK_ADDR 80, a1, dst, 92
    mv s1, a1
    li a3, 2
    cv.sh a1, (a1), a3          # low half of dst + 92 at dst + 92; a1 = dst + 94
    lhu t1, 0(s1)
    slli t2, s1, 16
    srli t2, t2, 16
    CHECK_REG 81, t1, t2
    CHECK_ADDR 82, a1, dst, 94
    # One register as data, base and increment: Mem[dst + 96] = dst + 96; a1 = 2 * (dst + 96).
    la a1, dst
    addi a1, a1, 96
    mv s1, a1
    cv.sw a1, (a1), a1
    lw t1, 0(s1)
    CHECK_REG 83, t1, s1
    add t2, s1, s1
    CHECK_REG 84, a1, t2
    # One register as destination, base and increment: the loaded data is kept.
    la a0, src
    addi a0, a0, 4
    cv.lw a0, (a0), a0
    CHECK 85, a0, 0x92347001
    # The same with the immediate form and a store of the base (cv.sh with Imm).
    la a1, dst
    addi a1, a1, 100
    mv s1, a1
    cv.sh a1, (a1), -2
    lhu t1, 0(s1)
    slli t2, s1, 16
    srli t2, t2, 16
    CHECK_REG 86, t1, t2

    # ---- A faulting access traps (load access fault 5, store access fault 7, mtval = the
    # address) and writes neither rD nor rs1 (traps are precise). 0x20000000 is unmapped.
    li a1, 0x20000000
    li a0, 0x1234
    cv.lw a0, (a1), 4
    CHECK 87, s2, 5
    CHECK 88, s3, 0x20000000
    CHECK 89, a1, 0x20000000
    CHECK 90, a0, 0x1234
    li a2, 8
    li s2, 0
    cv.lbu a0, (a1), a2
    CHECK 91, s2, 5
    CHECK 92, a1, 0x20000000
    cv.lhu a0, a2(a1)
    CHECK 93, s3, 0x20000008
    CHECK 94, a0, 0x1234
    cv.sw a0, (a1), 4
    CHECK 95, s2, 7
    CHECK 96, s3, 0x20000000
    CHECK 97, a1, 0x20000000
    li s2, 0
    cv.sh a0, (a1), a2
    CHECK 98, s2, 7
    CHECK 99, a1, 0x20000000
    li s2, 0
    cv.sb a0, a2(a1)
    CHECK 100, s2, 7
    CHECK 101, s3, 0x20000008
    RVTEST_PASS

    .align 2
handler:
    csrr s2, mcause
    csrr s3, mtval
    csrr t0, mepc
    addi t0, t0, 4
    csrw mepc, t0
    mret
RVTEST_CODE_END

RVTEST_DATA_BEGIN
    .word 0xc3000000
src:
    .byte 0x81, 0x7f, 0x80, 0xff, 0x01, 0x70, 0x34, 0x92
    .space 2047 - 8
    .byte 0xe5
    .align 4
dst:
    .space 2112
