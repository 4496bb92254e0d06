# M self-checking program: products (low and high halves, signed/unsigned mixes), division and
# remainder including division by zero and the signed overflow case.
RVTEST_CODE_BEGIN
    TEST_RR 2, mul, 0x00000006, 2, 3
    TEST_RR 3, mul, 0x00000001, 0xffffffff, 0xffffffff
    TEST_RR 4, mulh, 0x00000000, 0xffffffff, 0xffffffff
    TEST_RR 5, mulh, 0xffffffff, 0xffffffff, 1
    TEST_RR 6, mulhu, 0xfffffffe, 0xffffffff, 0xffffffff
    TEST_RR 7, mulhsu, 0xffffffff, 0xffffffff, 0xffffffff
    TEST_RR 8, mulhsu, 0x00000000, 1, 0xffffffff
    TEST_RR 9, mulh, 0xc0000000, 0x80000000, 0x7fffffff
    TEST_RR 10, div, 0xfffffffd, 20, -6
    TEST_RR 11, div, 0xffffffff, 7, 0
    TEST_RR 12, div, 0x80000000, 0x80000000, -1
    TEST_RR 13, divu, 0x00000003, 20, 6
    TEST_RR 14, divu, 0xffffffff, 7, 0
    TEST_RR 15, rem, 0x00000002, 20, -6
    TEST_RR 16, rem, 0xfffffffe, -20, 6
    TEST_RR 17, rem, 0x00000007, 7, 0
    TEST_RR 18, rem, 0x00000000, 0x80000000, -1
    TEST_RR 19, remu, 0x00000002, 20, 6
    TEST_RR 20, remu, 0x00000007, 7, 0
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
