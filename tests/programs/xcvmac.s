# XCVmac self-checking program: every instruction of the CORE-V multiply-accumulate extension,
# and the four 16-bit multiply pseudo-instructions (cv.muls/mulhhs/mulu/mulhhu = the N forms
# with Is3 = 0). Expected values follow the CV32E40P v2 user manual ("Multiply-Accumulate"):
#   cv.mac/cv.msu:  rD = rD +- rs1 * rs2 (32 bits, wrapping)
#   cv.mul{s,hhs,u,hhu}{N,RN}: (ext(half(rs1)) * ext(half(rs2)) [+ 2^(Is3-1)]) >> Is3
#   cv.mac{s,hhs,u,hhu}{N,RN}: the same with rD added before rounding and shifting
# with s/hhs sign-extended and arithmetic shifts, u/hhu zero-extended and logical shifts, the
# rounding term 0 for Is3 = 0. A 16-bit multiply-accumulate whose sum overflows 32 bits is only
# checked with Is3 = 0, where rD[31:0] of the sum is unambiguous.

# a0 = op(a1, a2, imm).
.macro TEST_RRI n, op, val, a, b, imm
    li a1, \a
    li a2, \b
    \op a0, a1, a2, \imm
    CHECK \n, a0, \val
.endm

# a0 = d; a0 = op(a0, a1, a2): cv.mac, cv.msu.
.macro TEST_RRD n, op, val, d, a, b
    li a0, \d
    li a1, \a
    li a2, \b
    \op a0, a1, a2
    CHECK \n, a0, \val
.endm

# a0 = d; a0 = op(a0, a1, a2, imm): the 16-bit multiply-accumulates.
.macro TEST_RRDI n, op, val, d, a, b, imm
    li a0, \d
    li a1, \a
    li a2, \b
    \op a0, a1, a2, \imm
    CHECK \n, a0, \val
.endm

RVTEST_CODE_BEGIN
    # cv.mac: 10 + 3 * -4 = -2; 0x10001^2 = 0x1_0002_0001 keeps 0x00020001, plus 0xffffffff
    # wraps to 0x00020000; 0x7fffffff + 1 wraps to 0x80000000; (-1)(-1) = 1;
    # 0x80000000 * 2 = 2^32 is 0.
    TEST_RRD 2, cv.mac, 0xfffffffe, 10, 3, -4
    TEST_RRD 3, cv.mac, 0x00020000, 0xffffffff, 0x10001, 0x10001
    TEST_RRD 4, cv.mac, 0x80000000, 0x7fffffff, 1, 1
    TEST_RRD 5, cv.mac, 1, 0, 0xffffffff, 0xffffffff
    TEST_RRD 6, cv.mac, 0x80000000, 0x80000000, 0x80000000, 2
    TEST_RRD 7, cv.mac, 5, 5, 0x12345678, 0
    # cv.msu: 10 - (-12) = 22; 0x80000000 * 3 = 0x1_8000_0000 keeps 0x80000000, 0 - that is
    # 0x80000000; 2^16 * 2^16 = 2^32 is 0; 0 - 1 wraps; 0x80000000 - 1 = 0x7fffffff.
    TEST_RRD 8, cv.msu, 22, 10, 3, -4
    TEST_RRD 9, cv.msu, 0x80000000, 0, 0x80000000, 3
    TEST_RRD 10, cv.msu, 5, 5, 0x10000, 0x10000
    TEST_RRD 11, cv.msu, 0xffffffff, 0, 1, 1
    TEST_RRD 12, cv.msu, 0x7fffffff, 0x80000000, 1, 1
    # rD == rs1: rD is read once, before the write: 3 + 3 * 4 = 15, 3 - 3 * 4 = -9.
    li a0, 3
    li a1, 4
    cv.mac a0, a0, a1
    CHECK 13, a0, 15
    li a0, 3
    cv.msu a0, a0, a1
    CHECK 14, a0, 0xfffffff7

    # 16-bit multiplies; a1 = 0x8000fffe (high -32768 / 0x8000, low -2 / 0xfffe) and
    # a2 = 0x7fff0003 (high 32767, low 3).
    # cv.mulsN: -2 * 3 = -6, >>> 1 = -3; -32768 * -32768 = 2^30; -32768 * 32767 = -1073709056
    # = 0xc0008000, >>> 31 = -1; the high halves are ignored; -1 * 16 >>> 4 = -1.
    TEST_RRI 15, cv.mulsn, 0xfffffffa, 0x8000fffe, 0x7fff0003, 0
    TEST_RRI 16, cv.mulsn, 0xfffffffd, 0x8000fffe, 0x7fff0003, 1
    TEST_RRI 17, cv.mulsn, 0x40000000, 0x8000, 0x8000, 0
    TEST_RRI 18, cv.mulsn, 0xffffffff, 0x8000, 0x7fff, 31
    TEST_RRI 19, cv.mulsn, 8, 0x00010002, 0x00030004, 0
    TEST_RRI 20, cv.mulsn, 0xffffffff, 0xffff, 0x10, 4
    # cv.mulhhsN: -32768 * 32767 = 0xc0008000; >>> 15 = -32767 = 0xffff8001 (exact);
    # -1 * 5 = -5.
    TEST_RRI 21, cv.mulhhsn, 0xc0008000, 0x8000fffe, 0x7fff0003, 0
    TEST_RRI 22, cv.mulhhsn, 0xffff8001, 0x8000fffe, 0x7fff0003, 15
    TEST_RRI 23, cv.mulhhsn, 0xfffffffb, 0xffff0000, 0x00050000, 0
    # cv.mulsRN: (5 + 2) >> 2 = 1, (6 + 2) >> 2 = 2, (-6 + 2) >>> 2 = -1,
    # (-7 + 2) >>> 2 = floor(-1.25) = -2, no rounding term for Is3 = 0.
    TEST_RRI 24, cv.mulsrn, 1, 5, 1, 2
    TEST_RRI 25, cv.mulsrn, 2, 6, 1, 2
    TEST_RRI 26, cv.mulsrn, 0xffffffff, 0xfffa, 1, 2
    TEST_RRI 27, cv.mulsrn, 0xfffffffe, 0xfff9, 1, 2
    TEST_RRI 28, cv.mulsrn, 15, 5, 3, 0
    # cv.mulhhsRN: (3 + 1) >> 1 = 2, (-3 + 1) >>> 1 = -1.
    TEST_RRI 29, cv.mulhhsrn, 2, 0x00030000, 0x00010000, 1
    TEST_RRI 30, cv.mulhhsrn, 0xffffffff, 0xfffd0000, 0x00010000, 1
    # cv.muluN: 0xfffe * 3 = 0x2fffa; 0xffff^2 = 0xfffe0001, >> 31 = 1; 0xffff * 16 >> 4.
    TEST_RRI 31, cv.mulun, 0x0002fffa, 0x8000fffe, 0x7fff0003, 0
    TEST_RRI 32, cv.mulun, 0xfffe0001, 0xffff, 0xffff, 0
    TEST_RRI 33, cv.mulun, 1, 0xffff, 0xffff, 31
    TEST_RRI 34, cv.mulun, 0x0000ffff, 0xffffffff, 0x10, 4
    # cv.mulhhuN: 0x8000 * 0x7fff = 0x3fff8000; 0xffff^2 >> 16 = 0xfffe.
    TEST_RRI 35, cv.mulhhun, 0x3fff8000, 0x8000fffe, 0x7fff0003, 0
    TEST_RRI 36, cv.mulhhun, 0x0000fffe, 0xffff0000, 0xffff1234, 16
    # cv.muluRN: (12 + 4) >> 3 = 2, (11 + 4) >> 3 = 1, (0xfffe0001 + 0x8000) >> 16 = 0xfffe.
    TEST_RRI 37, cv.mulurn, 2, 12, 1, 3
    TEST_RRI 38, cv.mulurn, 1, 11, 1, 3
    TEST_RRI 39, cv.mulurn, 0x0000fffe, 0xffff, 0xffff, 16
    # cv.mulhhuRN: (11 + 4) >> 3 = 1; (0xffff * 2 + 1) >> 1 = 0x1ffff >> 1 = 0xffff.
    TEST_RRI 40, cv.mulhhurn, 1, 0x000b0000, 0x00010000, 3
    TEST_RRI 41, cv.mulhhurn, 0x0000ffff, 0xffff0000, 0x00020000, 1
    # The pseudo-instructions, as the N forms with Is3 = 0 (same operands as 15, 21, 31, 35).
    TEST_RR 42, cv.muls, 0xfffffffa, 0x8000fffe, 0x7fff0003
    TEST_RR 43, cv.mulhhs, 0xc0008000, 0x8000fffe, 0x7fff0003
    TEST_RR 44, cv.mulu, 0x0002fffa, 0x8000fffe, 0x7fff0003
    TEST_RR 45, cv.mulhhu, 0x3fff8000, 0x8000fffe, 0x7fff0003

    # 16-bit multiply-accumulates; a1 = 0x0002fffd (high 2, low -3 / 0xfffd) and
    # a2 = 0x00050004 (high 5, low 4): low product -12 signed, 0x3fff4 unsigned; high 10.
    # cv.macsN: -12 + 100 = 88; (-12 + 2) >>> 2 = floor(-2.5) = -3; 0x7fffffff + 1 wraps.
    TEST_RRDI 46, cv.macsn, 88, 100, 0x0002fffd, 0x00050004, 0
    TEST_RRDI 47, cv.macsn, 0xfffffffd, 2, 0x0002fffd, 0x00050004, 2
    TEST_RRDI 48, cv.macsn, 0x80000000, 0x7fffffff, 1, 1, 0
    # cv.machhsN: (10 - 20) >>> 1 = -5; -32768 * -32768 + 0 = 2^30.
    TEST_RRDI 49, cv.machhsn, 0xfffffffb, -20, 0x0002fffd, 0x00050004, 1
    TEST_RRDI 50, cv.machhsn, 0x40000000, 0, 0x80000000, 0x80000000, 0
    # cv.macsRN: (-12 + 14 + 2) >> 2 = 1; Is3 = 0: -12 + 0 = -12.
    TEST_RRDI 51, cv.macsrn, 1, 14, 0x0002fffd, 0x00050004, 2
    TEST_RRDI 52, cv.macsrn, 0xfffffff4, 0, 0x0002fffd, 0x00050004, 0
    # cv.machhsRN: (10 + 1 + 2) >> 2 = 3; (10 - 14 + 2) >>> 2 = -2 >>> 2 = -1.
    TEST_RRDI 53, cv.machhsrn, 3, 1, 0x0002fffd, 0x00050004, 2
    TEST_RRDI 54, cv.machhsrn, 0xffffffff, -14, 0x0002fffd, 0x00050004, 2
    # cv.macuN: 0x3fff4 + 1; 0x3fff4 + 0xffffffff wraps to 0x3fff3; 0xfffe0001 >> 31 = 1.
    TEST_RRDI 55, cv.macun, 0x0003fff5, 1, 0x0002fffd, 0x00050004, 0
    TEST_RRDI 56, cv.macun, 0x0003fff3, 0xffffffff, 0x0002fffd, 0x00050004, 0
    TEST_RRDI 57, cv.macun, 1, 0, 0xffff, 0xffff, 31
    # cv.machhuN: (10 + 6) >> 4 = 1; 0xffff^2 + 0x1fffe = 0xffffffff (no overflow).
    TEST_RRDI 58, cv.machhun, 1, 6, 0x0002fffd, 0x00050004, 4
    TEST_RRDI 59, cv.machhun, 0xffffffff, 0x1fffe, 0xffff0000, 0xffff0000, 0
    # cv.macuRN: (0x3fff4 + 0 + 1) >> 1 = 0x1fffa; (3 + 4 + 4) >> 3 = 1.
    TEST_RRDI 60, cv.macurn, 0x0001fffa, 0, 0x0002fffd, 0x00050004, 1
    TEST_RRDI 61, cv.macurn, 1, 4, 3, 1, 3
    # cv.machhuRN: (10 + 1 + 2) >> 2 = 3; Is3 = 0: 1 + 0xfffffff0.
    TEST_RRDI 62, cv.machhurn, 3, 1, 0x0002fffd, 0x00050004, 2
    TEST_RRDI 63, cv.machhurn, 0xfffffff1, 0xfffffff0, 0x00010000, 0x00010000, 0
    RVTEST_PASS
RVTEST_CODE_END

RVTEST_DATA_BEGIN
