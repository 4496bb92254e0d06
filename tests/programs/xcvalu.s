# XCValu self-checking program: every instruction of the CORE-V miscellaneous ALU extension.
# Expected values follow the definitions of the CV32E40P v2 user manual ("CORE-V Instruction
# Set Custom Extensions", "General ALU operations"): abs, sle[u], min[u], max[u], the four
# extensions, the clips with their bounds (Is2 = 0, 1, 8, 31), and the add/sub normalize and
# round forms with shifts of 0 and 31. Sums that overflow 32 bits before the shift are left
# out: the manual's `(rs1 + rs2) >>> Is3` does not say at which width the sum is taken.

# a0 = op(a1): unary forms.
.macro TEST_R1 n, op, val, a
    li a1, \a
    \op a0, a1
    CHECK \n, a0, \val
.endm

# a0 = op(a1, a2, imm): cv.addN and friends.
.macro TEST_RRI n, op, val, a, b, imm
    li a1, \a
    li a2, \b
    \op a0, a1, a2, \imm
    CHECK \n, a0, \val
.endm

# a0 = op(a0 = d, a1, a2): the register forms that read rD.
.macro TEST_RRD n, op, val, d, a, b
    li a0, \d
    li a1, \a
    li a2, \b
    \op a0, a1, a2
    CHECK \n, a0, \val
.endm

RVTEST_CODE_BEGIN
    # cv.abs: rD = rs1 < 0 ? -rs1 : rs1; -(-2^31) is 2^31 = 0x80000000 modulo 2^32.
    TEST_R1 2, cv.abs, 5, -5
    TEST_R1 3, cv.abs, 7, 7
    TEST_R1 4, cv.abs, 0, 0
    TEST_R1 5, cv.abs, 0x80000000, 0x80000000
    TEST_R1 6, cv.abs, 0x7fffffff, 0x80000001
    TEST_R1 7, cv.abs, 1, -1

    # cv.sle (signed) and cv.sleu (unsigned): rD = rs1 <= rs2.
    TEST_RR 8, cv.sle, 1, -1, 0
    TEST_RR 9, cv.sle, 1, 3, 3
    TEST_RR 10, cv.sle, 0, 4, 3
    TEST_RR 11, cv.sle, 0, 0x7fffffff, 0x80000000
    TEST_RR 12, cv.sle, 1, 0x80000000, 0x7fffffff
    TEST_RR 13, cv.sleu, 0, 0xffffffff, 0
    TEST_RR 14, cv.sleu, 1, 0, 0xffffffff
    TEST_RR 15, cv.sleu, 1, 5, 5
    TEST_RR 16, cv.sleu, 0, 0x80000000, 0x7fffffff

    # cv.min/minu/max/maxu at the sign boundary: -1 and 0x80000000 are small signed, large
    # unsigned.
    TEST_RR 17, cv.min, 0xffffffff, -1, 1
    TEST_RR 18, cv.min, 0x80000000, 0x80000000, 0x7fffffff
    TEST_RR 19, cv.min, 0xfffffffd, -2, -3
    TEST_RR 20, cv.minu, 1, -1, 1
    TEST_RR 21, cv.minu, 0x7fffffff, 0x80000000, 0x7fffffff
    TEST_RR 22, cv.max, 1, -1, 1
    TEST_RR 23, cv.max, 0x7fffffff, 0x80000000, 0x7fffffff
    TEST_RR 24, cv.maxu, 0xffffffff, -1, 1
    TEST_RR 25, cv.maxu, 0x80000000, 0x80000000, 0x7fffffff

    # Sign and zero extension of the low half-word and byte; the upper bits are ignored.
    TEST_R1 26, cv.exths, 0xffff8000, 0x12348000
    TEST_R1 27, cv.exths, 0x00007fff, 0xffff7fff
    TEST_R1 28, cv.exthz, 0x00008000, 0x12348000
    TEST_R1 29, cv.exthz, 0x0000ffff, 0xffffffff
    TEST_R1 30, cv.extbs, 0xffffff80, 0x12345680
    TEST_R1 31, cv.extbs, 0x0000007f, 0xffffff7f
    TEST_R1 32, cv.extbz, 0x000000ff, 0x123456ff
    TEST_R1 33, cv.extbz, 0x00000080, 0xffffff80

    # cv.clip rD, rs1, Is2: clamp to [-2^(Is2-1), 2^(Is2-1)-1], lower bound tested first.
    # Is2 = 8: [-128, 127].
    TEST_RI 34, cv.clip, 127, 200, 8
    TEST_RI 35, cv.clip, 127, 127, 8
    TEST_RI 36, cv.clip, 126, 126, 8
    TEST_RI 37, cv.clip, 0xffffff80, -128, 8
    TEST_RI 38, cv.clip, 0xffffff80, -129, 8
    TEST_RI 39, cv.clip, 0xffffff81, -127, 8
    # Is2 = 0: the manual's note makes the bounds -1 and 0.
    TEST_RI 40, cv.clip, 0, 5, 0
    TEST_RI 41, cv.clip, 0xffffffff, -5, 0
    TEST_RI 42, cv.clip, 0, 0, 0
    # Is2 = 1: [-1, 0].
    TEST_RI 43, cv.clip, 0, 1, 1
    TEST_RI 44, cv.clip, 0xffffffff, -2, 1
    # Is2 = 31: [-2^30, 2^30 - 1] = [0xc0000000, 0x3fffffff].
    TEST_RI 45, cv.clip, 0x3fffffff, 0x7fffffff, 31
    TEST_RI 46, cv.clip, 0xc0000000, 0x80000000, 31
    TEST_RI 47, cv.clip, 0x3ffffffe, 0x3ffffffe, 31
    # cv.clipu rD, rs1, Is2: clamp to [0, 2^(Is2-1)-1] (rs1 signed).
    TEST_RI 48, cv.clipu, 127, 200, 8
    TEST_RI 49, cv.clipu, 0, -1, 8
    TEST_RI 50, cv.clipu, 100, 100, 8
    TEST_RI 51, cv.clipu, 0, 0x80000000, 8
    TEST_RI 52, cv.clipu, 0, 100, 0
    TEST_RI 53, cv.clipu, 0x3fffffff, 0x7fffffff, 31
    TEST_RI 54, cv.clipu, 0, 1, 1
    # cv.clipr rD, rs1, rs2: clamp to [-(rs2 + 1), rs2].
    TEST_RR 55, cv.clipr, 255, 1000, 255
    TEST_RR 56, cv.clipr, 0xffffff00, -1000, 255
    TEST_RR 57, cv.clipr, 0xffffff00, -256, 255
    TEST_RR 58, cv.clipr, 0xffffff01, -255, 255
    TEST_RR 59, cv.clipr, 17, 17, 255
    TEST_RR 60, cv.clipr, 0, 5, 0
    # rs2 = 2^31 - 1: the lower bound -(rs2 + 1) is -2^31 itself.
    TEST_RR 61, cv.clipr, 0x80000000, 0x80000000, 0x7fffffff
    # cv.clipur rD, rs1, rs2: clamp to [0, rs2].
    TEST_RR 62, cv.clipur, 255, 1000, 255
    TEST_RR 63, cv.clipur, 0, -1000, 255
    TEST_RR 64, cv.clipur, 254, 254, 255
    TEST_RR 65, cv.clipur, 255, 255, 255
    TEST_RR 66, cv.clipur, 0, 0x80000000, 0x7fffffff

    # cv.addN: (rs1 + rs2) >>> Is3 (arithmetic): -7 >>> 1 = floor(-3.5) = -4.
    TEST_RRI 67, cv.addn, 0xfffffffc, -3, -4, 1
    TEST_RRI 68, cv.addn, 11, 5, 6, 0
    TEST_RRI 69, cv.addn, 0, 0x40000000, 0x3fffffff, 31
    TEST_RRI 70, cv.addn, 0xffffffff, -1, 0, 31
    TEST_RRI 71, cv.addn, 8, 100, 28, 4
    # cv.adduN: logical shift: 0xfffffff9 >> 1 = 0x7ffffffc.
    TEST_RRI 72, cv.addun, 0x7ffffffc, -3, -4, 1
    TEST_RRI 73, cv.addun, 1, 0x80000000, 0, 31
    TEST_RRI 74, cv.addun, 11, 5, 6, 0
    # cv.addRN: (rs1 + rs2 + 2^(Is3-1)) >>> Is3, no rounding term for Is3 = 0.
    TEST_RRI 75, cv.addrn, 1, 5, 0, 2
    TEST_RRI 76, cv.addrn, 2, 6, 0, 2
    TEST_RRI 77, cv.addrn, 0xffffffff, -6, 0, 2
    TEST_RRI 78, cv.addrn, 0xfffffffe, -7, 0, 2
    TEST_RRI 79, cv.addrn, 11, 5, 6, 0
    TEST_RRI 80, cv.addrn, 2, 1, 2, 1
    # cv.adduRN: (24 + 8) >> 4 = 2, (23 + 8) >> 4 = 1, (0xfffffffe + 1) >> 1 = 0x7fffffff.
    TEST_RRI 81, cv.addurn, 2, 0x18, 0, 4
    TEST_RRI 82, cv.addurn, 1, 0x17, 0, 4
    TEST_RRI 83, cv.addurn, 0x7fffffff, 0xfffffffe, 0, 1
    TEST_RRI 84, cv.addurn, 7, 3, 4, 0
    # cv.subN, cv.subuN: (rs1 - rs2) shifted; 3 - 10 = -7 = 0xfffffff9.
    TEST_RRI 85, cv.subn, 0xfffffffc, 3, 10, 1
    TEST_RRI 86, cv.subn, 7, 10, 3, 0
    TEST_RRI 87, cv.subn, 0xffffffff, 0, 1, 31
    TEST_RRI 88, cv.subun, 0x7ffffffc, 3, 10, 1
    TEST_RRI 89, cv.subun, 1, 0, 1, 31
    # cv.subRN: (-7 + 1) >>> 1 = -3, (100 + 4) >>> 3 = 13, (-5 + 1) >>> 1 = -2.
    TEST_RRI 90, cv.subrn, 0xfffffffd, 3, 10, 1
    TEST_RRI 91, cv.subrn, 13, 100, 0, 3
    TEST_RRI 92, cv.subrn, 0xfffffffe, 0, 5, 1
    # cv.subuRN: (0xfffffff9 + 1) >> 1 = 0x7ffffffd, (16 + 4) >> 3 = 2.
    TEST_RRI 93, cv.suburn, 0x7ffffffd, 3, 10, 1
    TEST_RRI 94, cv.suburn, 2, 20, 4, 3
    TEST_RRI 95, cv.suburn, 0, 9, 9, 0

    # Register forms: rD = (rD +- rs1 [+ 2^(rs2[4:0]-1)]) >> rs2[4:0]; only rs2[4:0] counts
    # (0x21 and 0x41 shift by 1).
    TEST_RRD 96, cv.addnr, 0xfffffffc, -3, -4, 1
    TEST_RRD 97, cv.addnr, 0xfffffffc, -3, -4, 0x21
    TEST_RRD 98, cv.addnr, 8, 7, 1, 0
    TEST_RRD 99, cv.addunr, 0x7ffffffc, -3, -4, 1
    TEST_RRD 100, cv.addunr, 1, 0x80000000, 0, 31
    TEST_RRD 101, cv.addrnr, 1, 5, 0, 2
    TEST_RRD 102, cv.addrnr, 0xfffffffe, -7, 0, 2
    TEST_RRD 103, cv.addrnr, 101, 100, 1, 0
    TEST_RRD 104, cv.addurnr, 2, 0x18, 0, 4
    TEST_RRD 105, cv.addurnr, 0x7fffffff, 0xfffffffe, 0, 0x41
    TEST_RRD 106, cv.subnr, 0xfffffffc, 3, 10, 1
    TEST_RRD 107, cv.subnr, 0xffffffff, 0, 1, 31
    TEST_RRD 108, cv.subunr, 0x7ffffffc, 3, 10, 1
    TEST_RRD 109, cv.subrnr, 0xfffffffd, 3, 10, 1
    TEST_RRD 110, cv.subrnr, 100, 100, 0, 0
    TEST_RRD 111, cv.suburnr, 0x7ffffffd, 3, 10, 1
    TEST_RRD 112, cv.suburnr, 2, 20, 4, 3

    # Source and destination the same register: operands are read before rD is written.
    li a1, -9
    cv.abs a1, a1
    CHECK 113, a1, 9
    li a1, 300
    li a2, 255
    cv.clipr a1, a1, a2
    CHECK 114, a1, 255
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
