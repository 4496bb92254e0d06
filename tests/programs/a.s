# A self-checking program: lr/sc success and failure (a store between clears the reservation),
# every AMO's result and memory effect, signed vs unsigned min/max.
RVTEST_CODE_BEGIN
    la s0, word
    li a1, 5
    sw a1, 0(s0)
    lr.w a0, (s0)
    CHECK 2, a0, 5
    li a2, 9
    sc.w a3, a2, (s0)
    CHECK 3, a3, 0
    lw a0, 0(s0)
    CHECK 4, a0, 9
    sc.w a3, a2, (s0)
    CHECK 5, a3, 1
    lr.w a0, (s0)
    sw a1, 0(s0)
    sc.w a3, a2, (s0)
    CHECK 6, a3, 1
    lw a0, 0(s0)
    CHECK 7, a0, 5

    .macro TEST_AMO n, op, init, operand, result
    li a1, \init
    sw a1, 0(s0)
    li a2, \operand
    \op a0, a2, (s0)
    CHECK \n, a0, \init
    lw a0, 0(s0)
    CHECK (\n + 100), a0, \result
    .endm
    TEST_AMO 8, amoswap.w, 0x11, 0x22, 0x22
    TEST_AMO 9, amoadd.w, 0xffffffff, 2, 1
    TEST_AMO 10, amoxor.w, 0xff00, 0x0ff0, 0xf0f0
    TEST_AMO 11, amoand.w, 0xff00, 0x0ff0, 0x0f00
    TEST_AMO 12, amoor.w, 0xff00, 0x0ff0, 0xfff0
    TEST_AMO 13, amomin.w, 0xffffffff, 1, 0xffffffff
    TEST_AMO 14, amomax.w, 0xffffffff, 1, 1
    TEST_AMO 15, amominu.w, 0xffffffff, 1, 1
    TEST_AMO 16, amomaxu.w, 0xffffffff, 1, 0xffffffff
    TEST_AMO 17, amoadd.w.aqrl, 40, 2, 42
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
    .align 4
word: .word 0
