# RV32I self-checking program: arithmetic, logic, shifts, compares, loads and stores of every
# width and sign, branches taken and not, jal/jalr links, lui/auipc, fence.
RVTEST_CODE_BEGIN
    TEST_RR 2, add, 0x00000003, 1, 2
    TEST_RR 3, add, 0x00000000, 0xffffffff, 1
    TEST_RR 4, sub, 0xfffffffe, 1, 3
    TEST_RR 5, sub, 0x80000000, 0x7fffffff, 0xffffffff
    TEST_RR 6, sll, 0x80000000, 1, 31
    TEST_RR 7, sll, 0x00000002, 1, 33
    TEST_RR 8, srl, 0x00000001, 0x80000000, 31
    TEST_RR 9, sra, 0xffffffff, 0x80000000, 31
    TEST_RR 10, sra, 0xfffffff8, 0xffffff80, 4
    TEST_RR 11, slt, 1, 0xffffffff, 0
    TEST_RR 12, slt, 0, 0, 0xffffffff
    TEST_RR 13, sltu, 0, 0xffffffff, 0
    TEST_RR 14, sltu, 1, 0, 0xffffffff
    TEST_RR 15, xor, 0x0f0f0f0f, 0xff00ff00, 0xf00ff00f
    TEST_RR 16, or, 0xff0fff0f, 0xff00ff00, 0xf00ff00f
    TEST_RR 17, and, 0xf000f000, 0xff00ff00, 0xf00ff00f
    TEST_RI 18, addi, 0xfffff800, 0, -2048
    TEST_RI 19, addi, 0x800007fe, 0x7fffffff, 2047
    TEST_RI 20, slti, 1, 0xfffff000, -1
    TEST_RI 21, sltiu, 1, 5, -1
    TEST_RI 22, sltiu, 0, 0xffffffff, -1
    TEST_RI 23, xori, 0xff00f00f, 0x00ff0ff0, -1
    TEST_RI 24, ori, 0xff00ff0f, 0xff00ff00, 0x70f
    TEST_RI 25, andi, 0x00000700, 0xff00ff00, 0x70f
    TEST_RI 26, slli, 0x80000000, 1, 31
    TEST_RI 27, srli, 0x00000001, 0x80000000, 31
    TEST_RI 28, srai, 0xffffffff, 0x80000000, 31
    TEST_RI 29, srai, 0x3fffffff, 0x7fffffff, 1

    # lui, auipc
    lui a0, 0xfffff
    CHECK 30, a0, 0xfffff000
1:  auipc a0, 0
    la a1, 1b
    CHECK_REG 31, a0, a1

    # Loads and stores of every width, sign extension, misaligned word access.
    la s0, data
    li a1, 0x8180ff7f
    sw a1, 0(s0)
    lb a0, 0(s0)
    CHECK 32, a0, 0x7f
    lb a0, 1(s0)
    CHECK 33, a0, 0xffffffff
    lbu a0, 1(s0)
    CHECK 34, a0, 0xff
    lh a0, 2(s0)
    CHECK 35, a0, 0xffff8180
    lhu a0, 2(s0)
    CHECK 36, a0, 0x8180
    lw a0, 0(s0)
    CHECK 37, a0, 0x8180ff7f
    sb zero, 1(s0)
    lw a0, 0(s0)
    CHECK 38, a0, 0x8180007f
    li a1, 0x1234
    sh a1, 2(s0)
    lw a0, 0(s0)
    CHECK 39, a0, 0x1234007f
    li a1, 0xdeadbeef
    sw a1, 5(s0)
    lw a0, 5(s0)
    CHECK 40, a0, 0xdeadbeef
    lhu a0, 7(s0)
    CHECK 41, a0, 0xdead
    lw a0, -4(s0)
    CHECK 42, a0, 0x55aa55aa

    # Branches: each taken and not taken.
    li a1, -1
    li a2, 1
    li gp, 43
    beq a1, a2, fail
    bne a1, a1, fail
    blt a2, a1, fail
    bge a1, a2, fail
    bltu a1, a2, fail
    bgeu a2, a1, fail
    li gp, 44
    beq a1, a1, 2f
    j fail
2:  bne a1, a2, 2f
    j fail
2:  blt a1, a2, 2f
    j fail
2:  bge a2, a1, 2f
    j fail
2:  bltu a2, a1, 2f
    j fail
2:  bgeu a1, a2, 2f
    j fail
2:
    # jal and jalr links, jalr clears bit 0 of the target.
    jal ra, 3f
4:  j 5f
3:  la a0, 4b
    CHECK_REG 45, ra, a0
    la t0, 6f
    addi t0, t0, 1
    jalr t1, 0(t0)
7:  j fail
6:  la a1, 7b
    CHECK_REG 46, t1, a1
    ret
5:  fence
    fence.i
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
    .word 0x55aa55aa
data:
    .word 0, 0, 0, 0
