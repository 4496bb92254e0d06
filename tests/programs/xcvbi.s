# XCVbi self-checking program: cv.beqimm and cv.bneimm (CV32E40P v2 user manual, "Immediate
# Branching operations"): branch when rs1 == / != Imm5, Imm5 signed (-16..15, sign-extended to
# 32 bits), offset as for beq. Each is taken and not taken at both ends of Imm5, forwards and
# backwards, and at the ends of the branch range.
#
# A taken test branches over `j fail`; a not-taken test branches to `fail`. The far-branch
# tests come first, so that the later branches to `fail` stay within the +-4 KiB range.

RVTEST_CODE_BEGIN
    # Forward offset 4092, the largest multiple of 4 (without C): the branch, `j fail` and
    # 1021 words of nops lie between the branch and its target.
    li gp, 2
    li a0, 7
    cv.beqimm a0, 7, 1f
    j fail
    .fill 1021, 4, 0x00000013
1:
    # Backward offset -4096, the smallest: from the branch back to label 2 are `j 4f`,
    # 1022 words of nops and `li a0, -3` (one addi without C).
    li gp, 3
    j 3f
2:  j 4f
    .fill 1022, 4, 0x00000013
3:  li a0, -3
    cv.bneimm a0, 5, 2b
    j fail
4:
    # cv.beqimm taken: -16, 15, 0, -1.
    li gp, 4
    li a0, -16
    cv.beqimm a0, -16, 1f
    j fail
1:  li gp, 5
    li a0, 15
    cv.beqimm a0, 15, 1f
    j fail
1:  li gp, 6
    cv.beqimm zero, 0, 1f
    j fail
1:  li gp, 7
    li a0, -1
    cv.beqimm a0, -1, 1f
    j fail
1:
    # cv.beqimm not taken. 16 = 0b10000 is -16 read as unsigned 5 bits; 0xfff0 is -16
    # sign-extended to 16 bits only; 0x1f is -1 as unsigned 5 bits.
    li gp, 8
    li a0, 16
    cv.beqimm a0, -16, fail
    li gp, 9
    li a0, 0xfff0
    cv.beqimm a0, -16, fail
    li gp, 10
    li a0, 14
    cv.beqimm a0, 15, fail
    li gp, 11
    li a0, 0x1f
    cv.beqimm a0, -1, fail
    li gp, 12
    li a0, 0x8000000f
    cv.beqimm a0, 15, fail

    # cv.bneimm not taken: equal values at both ends.
    li gp, 13
    li a0, -16
    cv.bneimm a0, -16, fail
    li gp, 14
    li a0, 15
    cv.bneimm a0, 15, fail
    li gp, 15
    li a0, -1
    cv.bneimm a0, -1, fail
    li gp, 16
    cv.bneimm zero, 0, fail
    # cv.bneimm taken.
    li gp, 17
    li a0, 0x1f
    cv.bneimm a0, -1, 1f
    j fail
1:  li gp, 18
    li a0, -15
    cv.bneimm a0, 15, 1f
    j fail
1:  li gp, 19
    li a0, 0x0010000f
    cv.bneimm a0, 15, 1f
    j fail
1:  li gp, 20
    li a0, 16
    cv.bneimm a0, -16, 1f
    j fail
1:
    # Short backward branches in loops: count a0 down from 5 to 0 (bneimm taken 4 times,
    # then falls through), and a1 from 0 down to -16 with beqimm ending the loop.
    li a0, 5
    li a2, 0
5:  addi a2, a2, 1
    addi a0, a0, -1
    cv.bneimm a0, 0, 5b
    CHECK 21, a2, 5
    li a1, 0
    li a2, 0
6:  addi a2, a2, 1
    addi a1, a1, -1
    cv.beqimm a1, -16, 7f
    j 6b
7:  CHECK 22, a2, 16
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
