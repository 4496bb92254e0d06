# XCVelw self-checking program: cv.elw rD, Imm(rs1) (CV32E40P v2 user manual, "Event Load
# Instruction"): rD = Mem32(Sext(Imm) + rs1), no write-back of rs1. Outside a cluster's event
# unit it behaves as lw; offsets 0, +-4, 2047 and -2048, rD == rs1 and rD = zero.

RVTEST_CODE_BEGIN
    la s0, data
    cv.elw a0, 0(s0)
    CHECK 2, a0, 0x80000001
    cv.elw a0, 4(s0)
    CHECK 3, a0, 0x7ffffffe
    cv.elw a0, -4(s0)
    CHECK 4, a0, 0xdeadbeef
    # No write-back: s0 still points at data.
    la t0, data
    CHECK_REG 5, s0, t0
    # Imm = 2047 from data + 1 and Imm = -2048 from far = data + 2048.
    addi s1, s0, 1
    cv.elw a0, 2047(s1)
    CHECK 6, a0, 0x0badf00d
    la s2, far
    cv.elw a0, -2048(s2)
    CHECK 7, a0, 0x80000001
    # The same word as lw, after a store to it.
    li t1, 0x13579bdf
    sw t1, 8(s0)
    cv.elw a0, 8(s0)
    lw a1, 8(s0)
    CHECK 8, a0, 0x13579bdf
    CHECK_REG 9, a0, a1
    # rD == rs1: the address is read, then replaced by the data.
    mv s3, s0
    cv.elw s3, 4(s3)
    CHECK 10, s3, 0x7ffffffe
    # rD = zero: the data is discarded.
    cv.elw zero, 0(s0)
    CHECK 11, zero, 0
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
    .word 0xdeadbeef
data:
    .word 0x80000001, 0x7ffffffe, 0
    .space 2048 - 12
far:
    .word 0x0badf00d
