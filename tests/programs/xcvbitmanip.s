# XCVbitmanip self-checking program: every instruction of the CORE-V bit-manipulation
# extension. Expected values follow the CV32E40P v2 user manual ("Bit Manipulation operations"
# and "Bit Reverse Instruction"): the field forms work on rs1[min(Is3+Is2,31):Is2] (register
# forms: Is3 = rs2[9:5], Is2 = rs2[4:0]); ff1/fl1 give 32 for 0; clb counts the leading bits
# equal to bit 31 minus one (0 for 0); bitrev shifts left by Is2, then reverses groups of
# Is3+1 bits. cv.insert is only used with Is3 + Is2 < 32, as the manual requires.

# a0 = op(a1, is3, is2).
.macro TEST_RII n, op, val, a, is3, is2
    li a1, \a
    \op a0, a1, \is3, \is2
    CHECK \n, a0, \val
.endm

# a0 = d; a0 = op(a0, a1, is3, is2): cv.insert keeps the other bits of rD.
.macro TEST_INS n, val, d, a, is3, is2
    li a0, \d
    li a1, \a
    cv.insert a0, a1, \is3, \is2
    CHECK \n, a0, \val
.endm

# a0 = d; a0 = op(a0, a1, a2): cv.insertr.
.macro TEST_RRD n, op, val, d, a, b
    li a0, \d
    li a1, \a
    li a2, \b
    \op a0, a1, a2
    CHECK \n, a0, \val
.endm

# a0 = op(a1): counts.
.macro TEST_R1 n, op, val, a
    li a1, \a
    \op a0, a1
    CHECK \n, a0, \val
.endm

RVTEST_CODE_BEGIN
    # cv.extract / cv.extractu. 0x80 bits 7:4 = 1000: sign-extended from the field's MSB
    # that is -8 = 0xfffffff8; zero-extended 8.
    TEST_RII 2, cv.extract, 0xfffffff8, 0x80, 3, 4
    TEST_RII 3, cv.extractu, 8, 0x80, 3, 4
    TEST_RII 4, cv.extract, 7, 0x70, 3, 4
    # A one-bit field (Is3 = 0): bit 0 = 1 sign-extends to all ones.
    TEST_RII 5, cv.extract, 0xffffffff, 1, 0, 0
    TEST_RII 6, cv.extractu, 1, 1, 0, 0
    TEST_RII 7, cv.extract, 0xffffffff, 0x80000000, 0, 31
    TEST_RII 8, cv.extractu, 1, 0x80000000, 0, 31
    # The whole word (Is3 = 31, Is2 = 0).
    TEST_RII 9, cv.extract, 0x87654321, 0x87654321, 31, 0
    TEST_RII 10, cv.extractu, 0x87654321, 0x87654321, 31, 0
    # Is3 + Is2 = 35 > 31: the field is bits 31:28 = 1001, its MSB is bit 31.
    TEST_RII 11, cv.extract, 0xfffffff9, 0x90000000, 7, 28
    TEST_RII 12, cv.extractu, 9, 0x90000000, 7, 28
    # Byte and half-word fields.
    TEST_RII 13, cv.extract, 0x56, 0x12345678, 7, 8
    TEST_RII 14, cv.extract, 0xffffffa6, 0x1234a678, 7, 8
    TEST_RII 15, cv.extractu, 0x1234, 0x1234a678, 15, 16
    TEST_RII 16, cv.extract, 0xffffdead, 0xdead0000, 15, 16

    # Register forms: rs2 = Is3 << 5 | Is2, e.g. 0x64 = (3, 4), 0xfc = (7, 28), 0x3e0 = (31, 0).
    TEST_RR 17, cv.extractr, 0xfffffff8, 0x80, 0x64
    TEST_RR 18, cv.extractur, 8, 0x80, 0x64
    TEST_RR 19, cv.extractr, 0xfffffff9, 0x90000000, 0xfc
    # Only rs2[9:0] counts: 0xfffffdf0 has rs2[9:5] = 15, rs2[4:0] = 16.
    TEST_RR 20, cv.extractur, 0x1234, 0x1234a678, 0xfffffdf0
    TEST_RR 21, cv.extractr, 0x87654321, 0x87654321, 0x3e0

    # cv.insert rD, rs1, Is3, Is2: rD[Is3+Is2:Is2] = rs1[Is3:0], the rest of rD kept.
    TEST_INS 22, 0xffffff5f, 0xffffffff, 0x5, 3, 4
    TEST_INS 23, 0x00000050, 0, 0xfff5, 3, 4
    TEST_INS 24, 0xdeadbeef, 0x12345678, 0xdeadbeef, 31, 0
    TEST_INS 25, 0x80000000, 0, 1, 0, 31
    TEST_INS 26, 0xfffffffe, 0xffffffff, 0, 0, 0
    TEST_INS 27, 0xab345678, 0x12345678, 0xab, 7, 24
    TEST_RRD 28, cv.insertr, 0xffffff5f, 0xffffffff, 0x5, 0x64
    TEST_RRD 29, cv.insertr, 0xab345678, 0x12345678, 0xab, 0xf8

    # cv.bclr / cv.bset: rs1 with the field cleared / set.
    TEST_RII 30, cv.bclr, 0xffffff0f, 0xffffffff, 3, 4
    TEST_RII 31, cv.bclr, 0, 0xffffffff, 31, 0
    # Is3 + Is2 = 35: only bits 31:30 are cleared.
    TEST_RII 32, cv.bclr, 0x3fffffff, 0xffffffff, 5, 30
    TEST_RII 33, cv.bclr, 0xfffffffe, 0xffffffff, 0, 0
    TEST_RII 34, cv.bclr, 0x12345678, 0x12345678, 0, 31
    TEST_RII 35, cv.bset, 0xf0, 0, 3, 4
    TEST_RII 36, cv.bset, 0x80000000, 0, 0, 31
    # Is3 + Is2 = 32: bits 31:1 set.
    TEST_RII 37, cv.bset, 0xfffffffe, 0, 31, 1
    TEST_RII 38, cv.bset, 0x123456ff, 0x12345678, 7, 0
    TEST_RR 39, cv.bclrr, 0xffffff0f, 0xffffffff, 0x64
    TEST_RR 40, cv.bsetr, 0xf0, 0, 0x64
    TEST_RR 41, cv.bsetr, 0x80000000, 0, 31
    TEST_RR 42, cv.bclrr, 0, 0xffffffff, 0x3e0

    # cv.bitrev: the manual's three examples (Is2 = 4; radix 2, 4, 8).
    TEST_RII 43, cv.bitrev, 0x0cc9a526, 0xc64a5933, 0, 4
    TEST_RII 44, cv.bitrev, 0x0cc65a19, 0xc64a5933, 1, 4
    TEST_RII 45, cv.bitrev, 0x216b244b, 0xc64a5933, 2, 4
    # Is3 = 3 behaves as 0 (the manual's note).
    TEST_RII 46, cv.bitrev, 0x0cc9a526, 0xc64a5933, 3, 4
    # Radix 2 with no shift: bit 0 <-> bit 31; 0x12345678 reversed is 0x1e6a2c48.
    TEST_RII 47, cv.bitrev, 0x80000000, 1, 0, 0
    TEST_RII 48, cv.bitrev, 1, 0x80000000, 0, 0
    TEST_RII 49, cv.bitrev, 0x1e6a2c48, 0x12345678, 0, 0
    # Shift of 31: only bit 0 survives, at bit 31, and is reversed to bit 0.
    TEST_RII 50, cv.bitrev, 1, 1, 0, 31
    # Radix 4: the group of bits 1:0 goes to bits 31:30.
    TEST_RII 51, cv.bitrev, 0xc0000000, 3, 1, 0
    # Radix 8: ten groups from bit 31 down land from bit 0 up, bits 1:0 are lost and bits
    # 31:30 are 0: bits 31:29 -> 2:0, bits 4:2 -> 29:27.
    TEST_RII 52, cv.bitrev, 7, 0xe0000000, 2, 0
    TEST_RII 53, cv.bitrev, 0x08000000, 4, 2, 0
    TEST_RII 54, cv.bitrev, 0, 3, 2, 0

    # cv.ror: rotate right by rs2; rotating by 36 is rotating by 4, by 31 is a left rotation
    # by 1.
    TEST_RR 55, cv.ror, 0x80000000, 1, 1
    TEST_RR 56, cv.ror, 0x12345678, 0x12345678, 0
    TEST_RR 57, cv.ror, 0x81234567, 0x12345678, 4
    TEST_RR 58, cv.ror, 0x2468acf0, 0x12345678, 31
    TEST_RR 59, cv.ror, 0x81234567, 0x12345678, 36
    TEST_RR 60, cv.ror, 0x00018000, 0x80000001, 16

    # cv.ff1: position of the lowest set bit, 32 for 0.
    TEST_R1 61, cv.ff1, 32, 0
    TEST_R1 62, cv.ff1, 0, 1
    TEST_R1 63, cv.ff1, 31, 0x80000000
    TEST_R1 64, cv.ff1, 8, 0x00010100
    TEST_R1 65, cv.ff1, 0, 0xffffffff
    # cv.fl1: position of the highest set bit, 32 for 0.
    TEST_R1 66, cv.fl1, 32, 0
    TEST_R1 67, cv.fl1, 0, 1
    TEST_R1 68, cv.fl1, 31, 0x80000001
    TEST_R1 69, cv.fl1, 16, 0x00010100
    TEST_R1 70, cv.fl1, 31, 0xffffffff
    # cv.clb: 0 for 0; otherwise (number of leading bits equal to bit 31) - 1.
    TEST_R1 71, cv.clb, 0, 0
    TEST_R1 72, cv.clb, 31, 0xffffffff
    TEST_R1 73, cv.clb, 30, 1
    TEST_R1 74, cv.clb, 0, 0x80000000
    TEST_R1 75, cv.clb, 0, 0x40000000
    TEST_R1 76, cv.clb, 3, 0xf0000000
    TEST_R1 77, cv.clb, 15, 0x0000ffff
    TEST_R1 78, cv.clb, 0, 0x7fffffff
    TEST_R1 79, cv.clb, 30, 0xfffffffe
    # cv.cnt: population count; 0x12345678 has 1+1+2+1+2+2+3+1 = 13 bits set.
    TEST_R1 80, cv.cnt, 0, 0
    TEST_R1 81, cv.cnt, 32, 0xffffffff
    TEST_R1 82, cv.cnt, 3, 0x80000101
    TEST_R1 83, cv.cnt, 13, 0x12345678

    # rD == rs1: the source is read before the result is written.
    li a1, 0x00f00000
    cv.ff1 a1, a1
    CHECK 84, a1, 20
    li a1, 0x12345678
    cv.extractu a1, a1, 7, 24
    CHECK 85, a1, 0x12
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
