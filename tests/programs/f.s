# RV32F self-checking program: every F instruction, each rounding mode (static rm and dynamic
# through frm), the exact fflags value after each operation, NaN generation (canonical NaN
# 0x7fc00000) and signaling NaN inputs, signed zeros, infinities, subnormals, overflow and
# underflow edges, fcvt saturation, fmin/fmax on -0/+0 and NaN, fclass of every class, flw/fsw,
# fcsr/frm/fflags, and illegal rounding modes.
# Expected bits are worked out by hand from IEEE 754-2008 and the RISC-V unprivileged spec
# v20191213 chapter 11 ("F" 2.2): 11.2 fcsr (table 11.1 rounding modes, table 11.2 flags),
# 11.3 NaN generation, 11.4 subnormals (tininess is detected after rounding), 11.6 fmin/fmax and
# the fused multiply-adds, 11.7 conversions (table 11.4 saturation), 11.8 compares, 11.9 fclass.
#
# Every test sets its operands from bit patterns (li + fmv.w.x), clears fflags, runs one
# instruction and checks both the result bits and the whole fflags value under its test number.
# fflags: NV 0x10, DZ 0x08, OF 0x04, UF 0x02, NX 0x01.
# binary32: 1.0 3f800000, 2.0 40000000, 3.0 40400000, 0.5 3f000000, 1.5 3fc00000, 2.5 40200000,
# max normal MAX = (2-2^-23)*2^127 = 7f7fffff, min normal MINN = 2^-126 = 00800000, min subnormal
# MINS = 2^-149 = 00000001, max subnormal 007fffff, inf 7f800000, sNaN 7f800001, qNaN 7fc00000.
# ulp(1) = 2^-23; 2^-24 = 33800000 (half an ulp of 1), 2^-25 = 33000000, 1.5*2^-24 = 33c00000.

# fa1 = the binary32 with bits \bits.
.macro FLI reg, bits
    li t0, \bits
    fmv.w.x \reg, t0
.endm

# fa0 holds \val and fflags is \flags (test \n).
.macro FRES n, val, flags
    csrr a1, fflags
    fmv.x.w a0, fa0
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# fa0 = op(a) with a rounding mode (dyn: frm).
.macro TF1 n, op, val, flags, a, rm=dyn
    FLI fa1, \a
    csrwi fflags, 0
    \op fa0, fa1, \rm
    FRES \n, \val, \flags
.endm

# fa0 = op(a), an instruction without a rounding mode.
.macro TN1 n, op, val, flags, a
    FLI fa1, \a
    csrwi fflags, 0
    \op fa0, fa1
    FRES \n, \val, \flags
.endm

# fa0 = op(a, b) with a rounding mode.
.macro TF2 n, op, val, flags, a, b, rm=dyn
    FLI fa1, \a
    FLI fa2, \b
    csrwi fflags, 0
    \op fa0, fa1, fa2, \rm
    FRES \n, \val, \flags
.endm

# fa0 = op(a, b) without a rounding mode (fsgnj*, fmin, fmax).
.macro TN2 n, op, val, flags, a, b
    FLI fa1, \a
    FLI fa2, \b
    csrwi fflags, 0
    \op fa0, fa1, fa2
    FRES \n, \val, \flags
.endm

# fa0 = op(a, b, c): the fused multiply-adds.
.macro TF3 n, op, val, flags, a, b, c, rm=dyn
    FLI fa1, \a
    FLI fa2, \b
    FLI fa3, \c
    csrwi fflags, 0
    \op fa0, fa1, fa2, fa3, \rm
    FRES \n, \val, \flags
.endm

# a0 = op(a, b): feq/flt/fle and the fgt/fge pseudo-instructions.
.macro TCMP n, op, val, flags, a, b
    FLI fa1, \a
    FLI fa2, \b
    csrwi fflags, 0
    \op a0, fa1, fa2
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# a0 = fclass.s(a); fclass never raises a flag.
.macro TCLASS n, val, a
    FLI fa1, \a
    csrwi fflags, 0
    fclass.s a0, fa1
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, 0
.endm

# a0 = op(a): fcvt.w.s / fcvt.wu.s.
.macro TTOI n, op, val, flags, a, rm=dyn
    FLI fa1, \a
    csrwi fflags, 0
    \op a0, fa1, \rm
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# fa0 = op(integer a): fcvt.s.w / fcvt.s.wu.
.macro TFROMI n, op, val, flags, a, rm=dyn
    li a2, \a
    csrwi fflags, 0
    \op fa0, a2, \rm
    FRES \n, \val, \flags
.endm

RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    li s4, 0
    # mstatus.FS = Initial, so the F instructions are enabled on any implementation.
    li t0, 0x2000
    csrs mstatus, t0
    csrwi frm, 0

    # ---- fadd.s (frm = RNE) ----
    TF2 100, fadd.s, 0x40400000, 0, 0x3f800000, 0x40000000
    TF2 101, fadd.s, 0x40800000, 0, 0x3fc00000, 0x40200000
    TF2 102, fadd.s, 0x40000000, 0, 0xbf800000, 0x40400000
    # x + -x is +0 in every mode but RDN; -0 + -0 = -0; +0 + -0 = +0 (11.x follows IEEE 6.3)
    TF2 103, fadd.s, 0x00000000, 0, 0x3f800000, 0xbf800000
    TF2 104, fadd.s, 0x80000000, 0, 0x80000000, 0x80000000
    TF2 105, fadd.s, 0x00000000, 0, 0x00000000, 0x80000000
    # subnormal sums are exact: no UF (UF needs tiny and inexact)
    TF2 106, fadd.s, 0x00000002, 0, 0x00000001, 0x00000001
    TF2 107, fadd.s, 0x00800000, 0, 0x007fffff, 0x00000001
    TF2 108, fadd.s, 0x00000001, 0, 0x00800000, 0x807fffff
    # 1 + 2^-24 is the midpoint of 1 and 1+2^-23: ties to the even 1.0
    TF2 109, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33800000
    # (1+2^-23) + 2^-24: midpoint of ...01 (odd) and ...02 (even)
    TF2 110, fadd.s, 0x3f800002, 0x01, 0x3f800001, 0x33800000
    # 1 + 0.75 ulp rounds up, 1 + 0.25 ulp down
    TF2 111, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33c00000
    TF2 112, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33000000
    # MAX + MAX overflows: inf, OF|NX
    TF2 113, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x7f7fffff
    # ulp(MAX) = 2^104; MAX + 2^103 (73000000) is the midpoint of MAX (odd significand) and
    # 2^128: RNE gives 2^128, which overflows
    TF2 114, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x73000000
    # MAX + 2^102 (72800000), a quarter ulp: MAX, inexact only
    TF2 115, fadd.s, 0x7f7fffff, 0x01, 0x7f7fffff, 0x72800000
    TF2 116, fadd.s, 0x7fc00000, 0x10, 0x7f800000, 0xff800000
    TF2 117, fadd.s, 0x7f800000, 0, 0x7f800000, 0x7f7fffff
    TF2 118, fadd.s, 0xff800000, 0, 0xff800000, 0xff800000
    # NaN results are canonical; a quiet NaN input raises nothing, a signaling one NV
    TF2 119, fadd.s, 0x7fc00000, 0, 0x7fc12345, 0x3f800000
    TF2 120, fadd.s, 0x7fc00000, 0x10, 0x7f800001, 0x3f800000
    TF2 121, fadd.s, 0x7fc00000, 0x10, 0x3f800000, 0xff800001
    TF2 122, fadd.s, 0x7fc00000, 0, 0xffc00000, 0xffc00000

    # ---- fsub.s ----
    TF2 200, fsub.s, 0x40000000, 0, 0x40400000, 0x3f800000
    TF2 201, fsub.s, 0x00000000, 0, 0x3f800000, 0x3f800000
    TF2 202, fsub.s, 0x80000000, 0, 0x80000000, 0x00000000
    TF2 203, fsub.s, 0x00000000, 0, 0x00000000, 0x00000000
    # 1 - (1-2^-24) = 2^-24 exactly
    TF2 204, fsub.s, 0x33800000, 0, 0x3f800000, 0x3f7fffff
    TF2 205, fsub.s, 0x7fc00000, 0x10, 0x7f800000, 0x7f800000
    TF2 206, fsub.s, 0xff800000, 0, 0xff800000, 0x7f800000
    # below 1 the ulp is 2^-24: 1 - 2^-25 is the midpoint of 3f7fffff (odd) and 1.0 (even)
    TF2 207, fsub.s, 0x3f800000, 0x01, 0x3f800000, 0x33000000
    # 1 - 1.5*2^-25 (33400000) is 0.25 ulp from 3f7fffff
    TF2 208, fsub.s, 0x3f7fffff, 0x01, 0x3f800000, 0x33400000
    TF2 209, fsub.s, 0xff800000, 0x05, 0xff7fffff, 0x7f7fffff
    TF2 210, fsub.s, 0x7fc00000, 0x10, 0x7f800001, 0x7fc00000

    # ---- fmul.s ----
    TF2 300, fmul.s, 0x40c00000, 0, 0x40000000, 0x40400000
    TF2 301, fmul.s, 0xc0400000, 0, 0xbfc00000, 0x40000000
    TF2 302, fmul.s, 0x80000000, 0, 0x80000000, 0x3f800000
    TF2 303, fmul.s, 0x00000000, 0, 0xbf800000, 0x80000000
    TF2 304, fmul.s, 0x7fc00000, 0x10, 0x00000000, 0x7f800000
    TF2 305, fmul.s, 0x7f800000, 0, 0xff800000, 0xc0000000
    TF2 306, fmul.s, 0xff800000, 0, 0x7f800000, 0xc0000000
    # 2^127 * 2 = 2^128 overflows
    TF2 307, fmul.s, 0x7f800000, 0x05, 0x7f000000, 0x40000000
    TF2 308, fmul.s, 0xff800000, 0x05, 0xff7fffff, 0x40000000
    # 2^-126 * 0.5 = 2^-127 = 00400000, tiny but exact: no UF
    TF2 309, fmul.s, 0x00400000, 0, 0x00800000, 0x3f000000
    # MINS * 0.5 = 2^-150, midpoint of 0 (even) and MINS: +0, UF|NX
    TF2 310, fmul.s, 0x00000000, 0x03, 0x00000001, 0x3f000000
    # MINS * 1.5: midpoint of 1 and 2 units of 2^-149, to the even 2
    TF2 311, fmul.s, 0x00000002, 0x03, 0x00000001, 0x3fc00000
    # 2^-126 * (1-2^-24) = 2^-126 - 2^-150: RNE gives MINN (midpoint of 007fffff and 00800000,
    # to even) but with an unbounded exponent the product is exactly representable below
    # 2^-126, so it is tiny after rounding: UF|NX although the result is normal
    TF2 312, fmul.s, 0x00800000, 0x03, 0x00800000, 0x3f7fffff
    # 2^-126*(1+2^-23)*(1-2^-24) = 2^-126*(1 + 2^-24 - 2^-47): not tiny, rounds to MINN, NX only
    TF2 313, fmul.s, 0x00800000, 0x01, 0x00800001, 0x3f7fffff
    TF2 314, fmul.s, 0x7f7fffff, 0, 0x7f7fffff, 0x3f800000
    TF2 315, fmul.s, 0x7fc00000, 0x10, 0x7f800001, 0x00000000
    TF2 316, fmul.s, 0x7fc00000, 0, 0x7fc00000, 0x7f800000
    # (1+2^-23)^2 = 1 + 2^-22 + 2^-46 -> 1 + 2^-22
    TF2 317, fmul.s, 0x3f800002, 0x01, 0x3f800001, 0x3f800001

    # ---- fdiv.s ----
    TF2 400, fdiv.s, 0x40400000, 0, 0x40c00000, 0x40000000
    # 1/3 = 1.010101...b * 2^-2: exponent 125 (3e800000), fraction 0101...01|0101... rounds up
    # to 2aaaab
    TF2 401, fdiv.s, 0x3eaaaaab, 0x01, 0x3f800000, 0x40400000
    TF2 402, fdiv.s, 0x3f2aaaab, 0x01, 0x40000000, 0x40400000
    TF2 403, fdiv.s, 0xbeaaaaab, 0x01, 0xbf800000, 0x40400000
    # division of a finite nonzero number by zero: DZ and a signed infinity
    TF2 404, fdiv.s, 0x7f800000, 0x08, 0x3f800000, 0x00000000
    TF2 405, fdiv.s, 0xff800000, 0x08, 0xbf800000, 0x00000000
    TF2 406, fdiv.s, 0xff800000, 0x08, 0x3f800000, 0x80000000
    TF2 407, fdiv.s, 0x7fc00000, 0x10, 0x00000000, 0x00000000
    TF2 408, fdiv.s, 0x7fc00000, 0x10, 0x7f800000, 0xff800000
    # inf / 0 is an exact infinity, not DZ
    TF2 409, fdiv.s, 0x7f800000, 0, 0x7f800000, 0x00000000
    TF2 410, fdiv.s, 0x80000000, 0, 0xbf800000, 0x7f800000
    TF2 411, fdiv.s, 0x7f800000, 0x05, 0x7f7fffff, 0x3f000000
    # 2^-126 / 4 = 2^-128 = 00200000, exact
    TF2 412, fdiv.s, 0x00200000, 0, 0x00800000, 0x40800000
    TF2 413, fdiv.s, 0x00000000, 0x03, 0x00000001, 0x40000000
    # 1/MAX = 2^-128 * (1 + 2^-24 + ...): 00200000 plus far less than half a subnormal ulp
    TF2 414, fdiv.s, 0x00200000, 0x03, 0x3f800000, 0x7f7fffff
    TF2 415, fdiv.s, 0x7fc00000, 0x10, 0x7f800001, 0x3f800000
    TF2 416, fdiv.s, 0x7fc00000, 0, 0x00000000, 0x7fc00000

    # ---- fsqrt.s ----
    TF1 500, fsqrt.s, 0x40000000, 0, 0x40800000
    # sqrt 2 = 1.6a09e667f3...h: 23 fraction bits 3504f3, next bit 0: round down
    TF1 501, fsqrt.s, 0x3fb504f3, 0x01, 0x40000000
    TF1 502, fsqrt.s, 0x7fc00000, 0x10, 0xbf800000
    TF1 503, fsqrt.s, 0x80000000, 0, 0x80000000
    TF1 504, fsqrt.s, 0x00000000, 0, 0x00000000
    TF1 505, fsqrt.s, 0x7f800000, 0, 0x7f800000
    TF1 506, fsqrt.s, 0x7fc00000, 0x10, 0xff800000
    TF1 507, fsqrt.s, 0x7fc00000, 0, 0x7fc12345
    TF1 508, fsqrt.s, 0x7fc00000, 0x10, 0x7f800001
    # sqrt 2^-149 = sqrt2 * 2^-75: exponent 52 (1a000000) with the fraction of sqrt 2
    TF1 509, fsqrt.s, 0x1a3504f3, 0x01, 0x00000001
    TF1 510, fsqrt.s, 0x20000000, 0, 0x00800000
    # sqrt MAX = 2^64 * sqrt(1-2^-24) = 2^64 * (1 - 2^-25 - 2^-51 - ...): just below the
    # midpoint of 5f7fffff and 2^64, so 5f7fffff
    TF1 511, fsqrt.s, 0x5f7fffff, 0x01, 0x7f7fffff
    TF1 512, fsqrt.s, 0x7fc00000, 0x10, 0x80000001

    # ---- fused multiply-adds: one rounding ----
    TF3 600, fmadd.s, 0x40a00000, 0, 0x3f800000, 0x40000000, 0x40400000
    TF3 601, fmsub.s, 0xbf800000, 0, 0x3f800000, 0x40000000, 0x40400000
    TF3 602, fnmsub.s, 0x3f800000, 0, 0x3f800000, 0x40000000, 0x40400000
    TF3 603, fnmadd.s, 0xc0a00000, 0, 0x3f800000, 0x40000000, 0x40400000
    # a = 1+2^-12 (3f800800): a*a - 1 = 2^-11 + 2^-24 = 2^-11*(1+2^-13) = 3a000400 exactly
    # (a separate multiply would round a*a to 1+2^-11 and give 3a000000)
    TF3 604, fmadd.s, 0x3a000400, 0, 0x3f800800, 0x3f800800, 0xbf800000
    TF3 605, fmsub.s, 0x3a000400, 0, 0x3f800800, 0x3f800800, 0x3f800000
    TF3 606, fnmadd.s, 0xba000400, 0, 0x3f800800, 0x3f800800, 0xbf800000
    TF3 607, fnmsub.s, 0xba000400, 0, 0x3f800800, 0x3f800800, 0x3f800000
    # inf * 0 + qNaN raises NV (11.6)
    TF3 608, fmadd.s, 0x7fc00000, 0x10, 0x00000000, 0x7f800000, 0x7fc00000
    TF3 609, fmadd.s, 0x7fc00000, 0x10, 0x7f800000, 0x00000000, 0x3f800000
    TF3 610, fmadd.s, 0x7fc00000, 0x10, 0x7f800000, 0x3f800000, 0xff800000
    TF3 611, fmadd.s, 0x7fc00000, 0, 0x3f800000, 0x3f800000, 0x7fc00000
    TF3 612, fmadd.s, 0x7fc00000, 0x10, 0x3f800000, 0x3f800000, 0x7f800001
    # signed zeros: (-0) + (-0) = -0; (+0) + (-0) = +0; fnmadd 1*0+0 = -(+0) - (+0) = -0;
    # fnmsub = -(+0) + (+0) = +0; fmsub = (+0) - (+0) = +0
    TF3 613, fmadd.s, 0x80000000, 0, 0x3f800000, 0x80000000, 0x80000000
    TF3 614, fmadd.s, 0x00000000, 0, 0x3f800000, 0x00000000, 0x80000000
    TF3 615, fnmadd.s, 0x80000000, 0, 0x3f800000, 0x00000000, 0x00000000
    TF3 616, fnmsub.s, 0x00000000, 0, 0x3f800000, 0x00000000, 0x00000000
    TF3 617, fmsub.s, 0x00000000, 0, 0x3f800000, 0x00000000, 0x00000000
    TF3 618, fmadd.s, 0x3f800000, 0x01, 0x3f800000, 0x3f800000, 0x33800000
    # MAX*2 - MAX = MAX exactly: no intermediate overflow
    TF3 619, fmadd.s, 0x7f7fffff, 0, 0x7f7fffff, 0x40000000, 0xff7fffff
    TF3 620, fmadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x40000000, 0x00000000
    # -2^-80 * 2^-80 + 2^-126 = 2^-126 - 2^-160: with an unbounded exponent RNE gives 2^-126,
    # not tiny: MINN with NX only (tininess after rounding)
    TF3 621, fmadd.s, 0x00800000, 0x01, 0x97800000, 0x17800000, 0x00800000
    TF3 622, fmadd.s, 0x00000000, 0x03, 0x00000001, 0x3f000000, 0x00000000
    TF3 623, fmadd.s, 0x00000000, 0, 0x3f800000, 0x3f800000, 0xbf800000

    # ---- static rounding modes (frm = RNE stays in place) ----
    # 1 + 2^-24: a tie
    TF2 700, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33800000, rne
    TF2 701, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33800000, rtz
    TF2 702, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33800000, rdn
    TF2 703, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33800000, rup
    TF2 704, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33800000, rmm
    # -1 - 2^-24: RDN and RMM go away from zero
    TF2 705, fadd.s, 0xbf800000, 0x01, 0xbf800000, 0xb3800000, rne
    TF2 706, fadd.s, 0xbf800000, 0x01, 0xbf800000, 0xb3800000, rtz
    TF2 707, fadd.s, 0xbf800001, 0x01, 0xbf800000, 0xb3800000, rdn
    TF2 708, fadd.s, 0xbf800000, 0x01, 0xbf800000, 0xb3800000, rup
    TF2 709, fadd.s, 0xbf800001, 0x01, 0xbf800000, 0xb3800000, rmm
    # 1 + 0.75 ulp: not a tie
    TF2 710, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33c00000, rne
    TF2 711, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33c00000, rtz
    TF2 712, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33c00000, rdn
    TF2 713, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33c00000, rup
    TF2 714, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33c00000, rmm
    # an exact zero sum is -0 only in RDN
    TF2 715, fadd.s, 0x80000000, 0, 0x3f800000, 0xbf800000, rdn
    TF2 716, fadd.s, 0x00000000, 0, 0x3f800000, 0xbf800000, rup
    TF2 717, fadd.s, 0x00000000, 0, 0x3f800000, 0xbf800000, rtz
    TF2 718, fadd.s, 0x00000000, 0, 0x3f800000, 0xbf800000, rmm
    TF2 719, fsub.s, 0x80000000, 0, 0x3f800000, 0x3f800000, rdn
    # overflow: RTZ, and the directed mode towards zero, deliver MAX (still OF|NX)
    TF2 720, fadd.s, 0x7f7fffff, 0x05, 0x7f7fffff, 0x7f7fffff, rtz
    TF2 721, fadd.s, 0x7f7fffff, 0x05, 0x7f7fffff, 0x7f7fffff, rdn
    TF2 722, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x7f7fffff, rup
    TF2 723, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x7f7fffff, rmm
    TF2 724, fadd.s, 0xff7fffff, 0x05, 0xff7fffff, 0xff7fffff, rtz
    TF2 725, fadd.s, 0xff800000, 0x05, 0xff7fffff, 0xff7fffff, rdn
    TF2 726, fadd.s, 0xff7fffff, 0x05, 0xff7fffff, 0xff7fffff, rup
    # MAX + half an ulp: RTZ and RDN round to MAX with an unbounded exponent too: no OF
    TF2 727, fadd.s, 0x7f7fffff, 0x01, 0x7f7fffff, 0x73000000, rtz
    TF2 728, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x73000000, rmm
    TF2 729, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x73000000, rup
    TF2 730, fadd.s, 0x7f7fffff, 0x01, 0x7f7fffff, 0x73000000, rdn
    TF2 731, fadd.s, 0x7f800000, 0x05, 0x7f7fffff, 0x72800000, rup
    # MINS * 0.5 = 2^-150
    TF2 732, fmul.s, 0x00000000, 0x03, 0x00000001, 0x3f000000, rtz
    TF2 733, fmul.s, 0x00000000, 0x03, 0x00000001, 0x3f000000, rdn
    TF2 734, fmul.s, 0x00000001, 0x03, 0x00000001, 0x3f000000, rup
    TF2 735, fmul.s, 0x00000001, 0x03, 0x00000001, 0x3f000000, rmm
    TF2 736, fmul.s, 0x80000001, 0x03, 0x80000001, 0x3f000000, rdn
    TF2 737, fmul.s, 0x80000000, 0x03, 0x80000001, 0x3f000000, rup
    TF2 738, fmul.s, 0x80000000, 0x03, 0x80000001, 0x3f000000, rne
    # 1/3 = 3eaaaaaa + 0.666 ulp
    TF2 739, fdiv.s, 0x3eaaaaaa, 0x01, 0x3f800000, 0x40400000, rtz
    TF2 740, fdiv.s, 0x3eaaaaaa, 0x01, 0x3f800000, 0x40400000, rdn
    TF2 741, fdiv.s, 0x3eaaaaab, 0x01, 0x3f800000, 0x40400000, rup
    TF2 742, fdiv.s, 0x3eaaaaab, 0x01, 0x3f800000, 0x40400000, rmm
    TF2 743, fdiv.s, 0xbeaaaaab, 0x01, 0xbf800000, 0x40400000, rdn
    TF2 744, fdiv.s, 0xbeaaaaaa, 0x01, 0xbf800000, 0x40400000, rup
    TF2 745, fdiv.s, 0xbeaaaaaa, 0x01, 0xbf800000, 0x40400000, rtz
    # sqrt 2 = 3fb504f3 + less than half an ulp
    TF1 746, fsqrt.s, 0x3fb504f4, 0x01, 0x40000000, rup
    TF1 747, fsqrt.s, 0x3fb504f3, 0x01, 0x40000000, rtz
    TF1 748, fsqrt.s, 0x3fb504f3, 0x01, 0x40000000, rdn
    TF1 749, fsqrt.s, 0x3fb504f3, 0x01, 0x40000000, rmm
    TF1 750, fsqrt.s, 0x5f800000, 0x01, 0x7f7fffff, rup
    TF1 751, fsqrt.s, 0x5f7fffff, 0x01, 0x7f7fffff, rmm
    # 2^-126 - 2^-160: RTZ/RDN give 007fffff, and 2^-126 - 2^-150 with an unbounded exponent
    # is tiny: UF|NX; RUP/RMM give MINN, not tiny
    TF3 752, fmadd.s, 0x007fffff, 0x03, 0x97800000, 0x17800000, 0x00800000, rtz
    TF3 753, fmadd.s, 0x007fffff, 0x03, 0x97800000, 0x17800000, 0x00800000, rdn
    TF3 754, fmadd.s, 0x00800000, 0x01, 0x97800000, 0x17800000, 0x00800000, rup
    TF3 755, fmadd.s, 0x00800000, 0x01, 0x97800000, 0x17800000, 0x00800000, rmm
    TF3 756, fmadd.s, 0x80000000, 0, 0x3f800000, 0x3f800000, 0xbf800000, rdn
    TF3 757, fmadd.s, 0x3f800001, 0x01, 0x3f800000, 0x3f800000, 0x33800000, rup
    TF3 758, fmadd.s, 0x3f800001, 0x01, 0x3f800000, 0x3f800000, 0x33800000, rmm
    # fnmadd: -(1*1) - 2^-24 = -(1 + 2^-24)
    TF3 759, fnmadd.s, 0xbf800001, 0x01, 0x3f800000, 0x3f800000, 0x33800000, rdn
    TF3 760, fnmadd.s, 0xbf800000, 0x01, 0x3f800000, 0x3f800000, 0x33800000, rup
    # 2^-126 - 2^-150 (test 312) in RTZ and RUP: tiny in every mode
    TF2 761, fmul.s, 0x007fffff, 0x03, 0x00800000, 0x3f7fffff, rtz
    TF2 762, fmul.s, 0x00800000, 0x03, 0x00800000, 0x3f7fffff, rup

    # ---- dynamic rounding: frm ----
    csrwi frm, 1
    TF2 800, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33c00000
    TTOI 801, fcvt.w.s, 2, 0x01, 0x40200000
    csrwi frm, 2
    TF2 802, fadd.s, 0xbf800001, 0x01, 0xbf800000, 0xb3800000
    TF2 803, fadd.s, 0x80000000, 0, 0x3f800000, 0xbf800000
    TTOI 804, fcvt.w.s, 0xffffffff, 0x01, 0xbf000000
    TFROMI 805, fcvt.s.w, 0x4effffff, 0x01, 0x7fffffff
    csrwi frm, 3
    TF2 806, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33000000
    TF2 807, fdiv.s, 0x3eaaaaab, 0x01, 0x3f800000, 0x40400000
    TF1 808, fsqrt.s, 0x3fb504f4, 0x01, 0x40000000
    TF3 809, fmadd.s, 0x3f800001, 0x01, 0x3f800000, 0x3f800000, 0x33000000
    # a static mode overrides frm
    TF2 810, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33000000, rne
    TTOI 811, fcvt.w.s, 2, 0x01, 0x40200000, rtz
    csrr a0, frm
    CHECK 812, a0, 3
    csrr a0, fcsr
    CHECK 813, a0, 0x61
    csrwi frm, 4
    TF2 814, fadd.s, 0x3f800001, 0x01, 0x3f800000, 0x33800000
    TTOI 815, fcvt.w.s, 3, 0x01, 0x40200000
    TFROMI 816, fcvt.s.w, 0x4b800001, 0x01, 0x01000001
    csrwi frm, 0
    TF2 817, fadd.s, 0x3f800000, 0x01, 0x3f800000, 0x33800000
    TTOI 818, fcvt.w.s, 2, 0x01, 0x40200000

    # ---- fsgnj.s, fsgnjn.s, fsgnjx.s: sign manipulation only, no flags, NaNs kept as they are ----
    TN2 900, fsgnj.s, 0xbf800000, 0, 0x3f800000, 0xc0000000
    TN2 901, fsgnj.s, 0x3f800000, 0, 0xbf800000, 0x40000000
    TN2 902, fsgnjn.s, 0x3f800000, 0, 0x3f800000, 0xc0000000
    TN2 903, fsgnjn.s, 0xbf800000, 0, 0x3f800000, 0x40000000
    TN2 904, fsgnjx.s, 0x3f800000, 0, 0xbf800000, 0xc0000000
    TN2 905, fsgnjx.s, 0xbf800000, 0, 0xbf800000, 0x40000000
    TN2 906, fsgnjx.s, 0xbf800000, 0, 0x3f800000, 0xc0000000
    TN2 907, fsgnjx.s, 0x3f800000, 0, 0x3f800000, 0x40000000
    TN2 908, fsgnjn.s, 0xff800001, 0, 0x7f800001, 0x7f800001
    TN2 909, fsgnj.s, 0xffc12345, 0, 0x7fc12345, 0x80000000
    TN2 910, fsgnjx.s, 0x7fc12345, 0, 0xffc12345, 0xff800000
    TN2 911, fsgnj.s, 0x80000000, 0, 0x00000000, 0xff800000
    # the pseudo-instructions fmv.s (fsgnj rs, rs), fneg.s (fsgnjn), fabs.s (fsgnjx)
    TN1 912, fmv.s, 0xff800001, 0, 0xff800001
    TN1 913, fneg.s, 0x00000000, 0, 0x80000000
    TN1 914, fneg.s, 0xff800001, 0, 0x7f800001
    TN1 915, fabs.s, 0x7fc00000, 0, 0xffc00000
    TN1 916, fabs.s, 0x7f800000, 0, 0xff800000

    # ---- fmin.s, fmax.s: -0 < +0; one NaN gives the other operand; NV only for sNaN ----
    TN2 1000, fmin.s, 0x3f800000, 0, 0x3f800000, 0x40000000
    TN2 1001, fmin.s, 0x3f800000, 0, 0x40000000, 0x3f800000
    TN2 1002, fmax.s, 0x40000000, 0, 0x3f800000, 0x40000000
    TN2 1003, fmin.s, 0xbf800000, 0, 0xbf800000, 0x3f800000
    TN2 1004, fmax.s, 0xbf800000, 0, 0xbf800000, 0xc0000000
    TN2 1005, fmin.s, 0x80000000, 0, 0x80000000, 0x00000000
    TN2 1006, fmin.s, 0x80000000, 0, 0x00000000, 0x80000000
    TN2 1007, fmax.s, 0x00000000, 0, 0x80000000, 0x00000000
    TN2 1008, fmax.s, 0x00000000, 0, 0x00000000, 0x80000000
    TN2 1009, fmin.s, 0x3f800000, 0, 0x7fc00000, 0x3f800000
    TN2 1010, fmin.s, 0x3f800000, 0, 0x3f800000, 0x7fc00000
    TN2 1011, fmax.s, 0xbf800000, 0, 0xffc00000, 0xbf800000
    TN2 1012, fmin.s, 0x3f800000, 0x10, 0x7f800001, 0x3f800000
    TN2 1013, fmax.s, 0x3f800000, 0x10, 0x3f800000, 0x7f800001
    # two NaNs: the canonical NaN
    TN2 1014, fmin.s, 0x7fc00000, 0, 0x7fc12345, 0xffc00001
    TN2 1015, fmax.s, 0x7fc00000, 0x10, 0x7f800001, 0x7f800001
    TN2 1016, fmax.s, 0x7fc00000, 0x10, 0x7f800001, 0x7fc00000
    TN2 1017, fmin.s, 0xff800000, 0, 0xff800000, 0xff7fffff
    TN2 1018, fmax.s, 0x7f800000, 0, 0x7f800000, 0x7f7fffff
    TN2 1019, fmin.s, 0x80000001, 0, 0x00000001, 0x80000001
    TN2 1020, fmax.s, 0x80000000, 0, 0x80000001, 0x80000000
    TN2 1021, fmin.s, 0xff800000, 0, 0xff800000, 0x7fc00000
    TN2 1022, fmax.s, 0x00800000, 0, 0x007fffff, 0x00800000

    # ---- fcvt.w.s: round, then saturate with NV (table 11.4), NV without NX ----
    TTOI 1100, fcvt.w.s, 1, 0, 0x3f800000, rtz
    TTOI 1101, fcvt.w.s, 0xffffffff, 0, 0xbf800000, rtz
    TTOI 1102, fcvt.w.s, 2, 0x01, 0x40200000, rne
    TTOI 1103, fcvt.w.s, 2, 0x01, 0x40200000, rtz
    TTOI 1104, fcvt.w.s, 2, 0x01, 0x40200000, rdn
    TTOI 1105, fcvt.w.s, 3, 0x01, 0x40200000, rup
    TTOI 1106, fcvt.w.s, 3, 0x01, 0x40200000, rmm
    TTOI 1107, fcvt.w.s, 0xfffffffe, 0x01, 0xc0200000, rne
    TTOI 1108, fcvt.w.s, 0xfffffffe, 0x01, 0xc0200000, rtz
    TTOI 1109, fcvt.w.s, 0xfffffffd, 0x01, 0xc0200000, rdn
    TTOI 1110, fcvt.w.s, 0xfffffffe, 0x01, 0xc0200000, rup
    TTOI 1111, fcvt.w.s, 0xfffffffd, 0x01, 0xc0200000, rmm
    TTOI 1112, fcvt.w.s, 2, 0x01, 0x3fc00000, rne
    TTOI 1113, fcvt.w.s, 0, 0x01, 0x3f000000, rne
    TTOI 1114, fcvt.w.s, 1, 0x01, 0x3f000000, rmm
    TTOI 1115, fcvt.w.s, 0, 0x01, 0xbf000000, rne
    TTOI 1116, fcvt.w.s, 0xffffffff, 0x01, 0xbf000000, rdn
    TTOI 1117, fcvt.w.s, 0, 0, 0x80000000, rtz
    TTOI 1118, fcvt.w.s, 1, 0x01, 0x00000001, rup
    TTOI 1119, fcvt.w.s, 0xffffffff, 0x01, 0x80000001, rdn
    TTOI 1120, fcvt.w.s, 0, 0x01, 0x00000001, rne
    # 4effffff = 2^31 - 128, the largest binary32 below 2^31: exact
    TTOI 1121, fcvt.w.s, 0x7fffff80, 0, 0x4effffff, rtz
    TTOI 1122, fcvt.w.s, 0x7fffffff, 0x10, 0x4f000000, rtz
    TTOI 1123, fcvt.w.s, 0x80000000, 0, 0xcf000000, rtz
    # cf000001 = -(2^31 + 256)
    TTOI 1124, fcvt.w.s, 0x80000000, 0x10, 0xcf000001, rtz
    TTOI 1125, fcvt.w.s, 0x7fffffff, 0x10, 0x7f800000, rtz
    TTOI 1126, fcvt.w.s, 0x80000000, 0x10, 0xff800000, rtz
    # NaN of either sign: 2^31 - 1
    TTOI 1127, fcvt.w.s, 0x7fffffff, 0x10, 0x7fc00000, rtz
    TTOI 1128, fcvt.w.s, 0x7fffffff, 0x10, 0xffc00000, rtz
    TTOI 1129, fcvt.w.s, 0x7fffffff, 0x10, 0x7f800001, rtz
    TTOI 1130, fcvt.w.s, 0x7fffffff, 0x10, 0x7f7fffff, rne
    TTOI 1131, fcvt.w.s, 0x80000000, 0x10, 0xff7fffff, rne
    TTOI 1132, fcvt.w.s, 1, 0x01, 0x3f7fffff, rup
    # 4b000001 = 2^23 + 1
    TTOI 1133, fcvt.w.s, 0x00800001, 0, 0x4b000001, rne

    # ---- fcvt.wu.s: negative values that round to 0 are in range (NX), below that 0 with NV ----
    TTOI 1200, fcvt.wu.s, 1, 0, 0x3f800000, rtz
    TTOI 1201, fcvt.wu.s, 3, 0, 0x40400000, rtz
    TTOI 1202, fcvt.wu.s, 2, 0x01, 0x40200000, rne
    TTOI 1203, fcvt.wu.s, 3, 0x01, 0x40200000, rup
    TTOI 1204, fcvt.wu.s, 3, 0x01, 0x40200000, rmm
    TTOI 1205, fcvt.wu.s, 0, 0x10, 0xbf800000, rtz
    TTOI 1206, fcvt.wu.s, 0, 0x01, 0xbf000000, rtz
    TTOI 1207, fcvt.wu.s, 0, 0x01, 0xbf000000, rne
    TTOI 1208, fcvt.wu.s, 0, 0x10, 0xbf000000, rdn
    TTOI 1209, fcvt.wu.s, 0, 0x01, 0xbf000000, rup
    # -0.5 in RMM rounds away to -1: out of range
    TTOI 1210, fcvt.wu.s, 0, 0x10, 0xbf000000, rmm
    TTOI 1211, fcvt.wu.s, 0, 0, 0x80000000, rtz
    # 4f7fffff = 2^32 - 256
    TTOI 1212, fcvt.wu.s, 0xffffff00, 0, 0x4f7fffff, rtz
    TTOI 1213, fcvt.wu.s, 0xffffffff, 0x10, 0x4f800000, rtz
    TTOI 1214, fcvt.wu.s, 0x80000000, 0, 0x4f000000, rtz
    TTOI 1215, fcvt.wu.s, 0xffffffff, 0x10, 0x7f800000, rtz
    TTOI 1216, fcvt.wu.s, 0, 0x10, 0xff800000, rtz
    TTOI 1217, fcvt.wu.s, 0xffffffff, 0x10, 0x7fc00000, rtz
    TTOI 1218, fcvt.wu.s, 0xffffffff, 0x10, 0x7f800001, rtz
    TTOI 1219, fcvt.wu.s, 0xffffffff, 0x10, 0xffc00000, rtz
    TTOI 1220, fcvt.wu.s, 0, 0x10, 0x80000001, rdn
    TTOI 1221, fcvt.wu.s, 0, 0x01, 0x80000001, rtz
    TTOI 1222, fcvt.wu.s, 0xffffffff, 0x10, 0x7f7fffff, rne

    # ---- fcvt.s.w ----
    TFROMI 1300, fcvt.s.w, 0x3f800000, 0, 1
    TFROMI 1301, fcvt.s.w, 0xbf800000, 0, 0xffffffff
    TFROMI 1302, fcvt.s.w, 0x00000000, 0, 0
    # 2^31 - 1: 24 bits kept, between 4effffff (2^31 - 128) and 4f000000 (2^31)
    TFROMI 1303, fcvt.s.w, 0x4f000000, 0x01, 0x7fffffff, rne
    TFROMI 1304, fcvt.s.w, 0x4effffff, 0x01, 0x7fffffff, rtz
    TFROMI 1305, fcvt.s.w, 0x4effffff, 0x01, 0x7fffffff, rdn
    TFROMI 1306, fcvt.s.w, 0x4f000000, 0x01, 0x7fffffff, rup
    TFROMI 1307, fcvt.s.w, 0xcf000000, 0, 0x80000000
    # 2^24 + 1: midpoint of 2^24 (4b800000) and 2^24 + 2 (4b800001)
    TFROMI 1308, fcvt.s.w, 0x4b800000, 0x01, 0x01000001, rne
    TFROMI 1309, fcvt.s.w, 0x4b800001, 0x01, 0x01000001, rmm
    TFROMI 1310, fcvt.s.w, 0x4b800001, 0x01, 0x01000001, rup
    TFROMI 1311, fcvt.s.w, 0x4b800000, 0x01, 0x01000001, rtz
    TFROMI 1312, fcvt.s.w, 0xcb800000, 0x01, 0xfeffffff, rne
    TFROMI 1313, fcvt.s.w, 0xcb800001, 0x01, 0xfeffffff, rdn
    TFROMI 1314, fcvt.s.w, 0xcb800000, 0x01, 0xfeffffff, rup
    # 2^24 + 3: midpoint of 2^24 + 2 (odd significand) and 2^24 + 4
    TFROMI 1315, fcvt.s.w, 0x4b800002, 0x01, 0x01000003, rne
    TFROMI 1316, fcvt.s.w, 0x4b7fffff, 0, 0x00ffffff
    TFROMI 1317, fcvt.s.w, 0x40400000, 0, 3

    # ---- fcvt.s.wu ----
    TFROMI 1400, fcvt.s.wu, 0x3f800000, 0, 1
    TFROMI 1401, fcvt.s.wu, 0x4f800000, 0x01, 0xffffffff, rne
    TFROMI 1402, fcvt.s.wu, 0x4f7fffff, 0x01, 0xffffffff, rtz
    TFROMI 1403, fcvt.s.wu, 0x4f7fffff, 0x01, 0xffffffff, rdn
    TFROMI 1404, fcvt.s.wu, 0x4f000000, 0, 0x80000000
    TFROMI 1405, fcvt.s.wu, 0x00000000, 0, 0
    # 2^31 + 128: midpoint of 2^31 and 2^31 + 256 (ulp 256)
    TFROMI 1406, fcvt.s.wu, 0x4f000000, 0x01, 0x80000080, rne
    TFROMI 1407, fcvt.s.wu, 0x4f000001, 0x01, 0x80000080, rmm
    # 2^32 - 128: midpoint of 4f7fffff (odd) and 2^32
    TFROMI 1408, fcvt.s.wu, 0x4f800000, 0x01, 0xffffff80, rne

    # ---- fmv.w.x, fmv.x.w: raw bits both ways, no flags ----
    li a2, 0x7f800001
    csrwi fflags, 0
    fmv.w.x fa0, a2
    FRES 1500, 0x7f800001, 0
    li a2, 0x12345678
    fmv.w.x fa0, a2
    fmv.x.w a0, fa0
    CHECK 1501, a0, 0x12345678
    li a2, 0xffffffff
    fmv.w.x fa0, a2
    fmv.x.w a0, fa0
    CHECK 1502, a0, 0xffffffff

    # ---- feq.s (quiet), flt.s and fle.s (signaling: NV for any NaN) ----
    TCMP 1600, feq.s, 1, 0, 0x3f800000, 0x3f800000
    TCMP 1601, feq.s, 0, 0, 0x3f800000, 0x40000000
    TCMP 1602, flt.s, 1, 0, 0x3f800000, 0x40000000
    TCMP 1603, flt.s, 0, 0, 0x40000000, 0x3f800000
    TCMP 1604, flt.s, 0, 0, 0x3f800000, 0x3f800000
    TCMP 1605, fle.s, 1, 0, 0x3f800000, 0x3f800000
    TCMP 1606, fle.s, 0, 0, 0x40000000, 0x3f800000
    TCMP 1607, fle.s, 1, 0, 0x3f800000, 0x40000000
    TCMP 1608, feq.s, 1, 0, 0x00000000, 0x80000000
    TCMP 1609, flt.s, 0, 0, 0x80000000, 0x00000000
    TCMP 1610, fle.s, 1, 0, 0x80000000, 0x00000000
    TCMP 1611, fle.s, 1, 0, 0x00000000, 0x80000000
    TCMP 1612, flt.s, 1, 0, 0xff800000, 0x7f800000
    TCMP 1613, flt.s, 0, 0, 0xff7fffff, 0xff800000
    TCMP 1614, feq.s, 0, 0, 0x7fc00000, 0x3f800000
    TCMP 1615, feq.s, 0, 0, 0x7fc00000, 0x7fc00000
    TCMP 1616, feq.s, 0, 0x10, 0x7f800001, 0x3f800000
    TCMP 1617, feq.s, 0, 0x10, 0x3f800000, 0x7f800001
    TCMP 1618, flt.s, 0, 0x10, 0x7fc00000, 0x3f800000
    TCMP 1619, flt.s, 0, 0x10, 0x3f800000, 0x7fc00000
    TCMP 1620, fle.s, 0, 0x10, 0x7fc00000, 0x7fc00000
    TCMP 1621, fle.s, 0, 0x10, 0x7f800001, 0x3f800000
    TCMP 1622, flt.s, 1, 0, 0x80000001, 0x00000001
    TCMP 1623, feq.s, 1, 0, 0x00000001, 0x00000001
    TCMP 1624, flt.s, 1, 0, 0x007fffff, 0x00800000
    # fgt.s/fge.s are flt.s/fle.s with the operands swapped
    TCMP 1625, fgt.s, 1, 0, 0x40000000, 0x3f800000
    TCMP 1626, fge.s, 1, 0, 0x3f800000, 0x3f800000
    TCMP 1627, fgt.s, 0, 0x10, 0x7fc00000, 0x3f800000

    # ---- fclass.s: one bit per class (table 11.5) ----
    TCLASS 1700, 0x001, 0xff800000
    TCLASS 1701, 0x002, 0xbf800000
    TCLASS 1702, 0x002, 0xff7fffff
    TCLASS 1703, 0x004, 0x807fffff
    TCLASS 1704, 0x004, 0x80000001
    TCLASS 1705, 0x008, 0x80000000
    TCLASS 1706, 0x010, 0x00000000
    TCLASS 1707, 0x020, 0x00000001
    TCLASS 1708, 0x020, 0x007fffff
    TCLASS 1709, 0x040, 0x00800000
    TCLASS 1710, 0x040, 0x7f7fffff
    TCLASS 1711, 0x080, 0x7f800000
    TCLASS 1712, 0x100, 0x7f800001
    TCLASS 1713, 0x100, 0x7fbfffff
    TCLASS 1714, 0x100, 0xff800001
    TCLASS 1715, 0x200, 0x7fc00000
    TCLASS 1716, 0x200, 0xffffffff
    TCLASS 1717, 0x040, 0x3f800000

    # ---- flw, fsw: raw bits, no flags ----
    la t1, fdata
    csrwi fflags, 0
    flw fa0, 0(t1)
    FRES 1800, 0x3f800000, 0
    flw fa0, 4(t1)
    FRES 1801, 0x7f800001, 0
    addi t1, t1, 8
    flw fa0, -8(t1)
    FRES 1802, 0x3f800000, 0
    flw fa0, 4(t1)
    FRES 1803, 0x12345678, 0
    la t1, fbuf
    FLI fa1, 0x7f800001
    fsw fa1, 0(t1)
    lw a0, 0(t1)
    CHECK 1804, a0, 0x7f800001
    FLI fa2, 0xffc12345
    addi t1, t1, 8
    fsw fa2, -4(t1)
    lw a0, -4(t1)
    CHECK 1805, a0, 0xffc12345
    lw a0, -8(t1)
    CHECK 1806, a0, 0x7f800001
    lw a0, 0(t1)
    CHECK 1807, a0, 0
    # through memory: 1.0 + 1.0 = 2.0
    la t1, fdata
    flw fa1, 0(t1)
    fadd.s fa0, fa1, fa1
    la t1, fbuf
    fsw fa0, 12(t1)
    lw a0, 12(t1)
    CHECK 1808, a0, 0x40000000

    # ---- fcsr = frm << 5 | fflags; frm 3 bits, fflags 5 bits; flags accrue ----
    li a2, 0xffffffff
    fscsr a0, a2
    csrr a0, fcsr
    CHECK 1900, a0, 0xff
    csrr a0, fflags
    CHECK 1901, a0, 0x1f
    csrr a0, frm
    CHECK 1902, a0, 7
    li a2, 0x05
    fsflags a0, a2
    CHECK 1903, a0, 0x1f
    csrr a0, fcsr
    CHECK 1904, a0, 0xe5
    fsrmi a0, 2
    CHECK 1905, a0, 7
    csrr a0, fcsr
    CHECK 1906, a0, 0x45
    li a2, 0xff
    csrw fflags, a2
    csrr a0, fflags
    CHECK 1907, a0, 0x1f
    csrw frm, a2
    csrr a0, frm
    CHECK 1908, a0, 7
    csrwi fcsr, 0
    csrr a0, fcsr
    CHECK 1909, a0, 0
    # 1/0 (DZ), then 1 + 2^-24 (NX), then sqrt -1 (NV); an exact add keeps them
    FLI fa1, 0x3f800000
    FLI fa2, 0x00000000
    fdiv.s fa0, fa1, fa2
    FLI fa2, 0x33800000
    fadd.s fa0, fa1, fa2
    csrr a0, fflags
    CHECK 1910, a0, 0x09
    FLI fa2, 0xbf800000
    fsqrt.s fa0, fa2
    csrr a0, fflags
    CHECK 1911, a0, 0x19
    fadd.s fa0, fa1, fa1
    csrr a0, fflags
    CHECK 1912, a0, 0x19
    csrci fflags, 0x10
    csrr a0, fflags
    CHECK 1913, a0, 0x09
    csrsi fflags, 0x02
    frflags a0
    CHECK 1914, a0, 0x0b
    csrwi fcsr, 0

    # ---- illegal rounding modes: frm 5, 6, 7 with a dynamic rm, static rm 5 and 6 ----
    # The handler counts traps (s4), records mcause (s7) and mepc (s8), and skips the
    # instruction; fa0 must keep its value.
    FLI fa1, 0x3f800000
    FLI fa2, 0x40000000
    csrwi frm, 5
    FLI fa0, 0x12345678
1:  fadd.s fa0, fa1, fa2
    CHECK 2000, s4, 1
    CHECK 2001, s7, 2
    la t0, 1b
    CHECK_REG 2002, s8, t0
    fmv.x.w a0, fa0
    CHECK 2003, a0, 0x12345678
    csrwi frm, 6
1:  fmadd.s fa0, fa1, fa2, fa2
    CHECK 2004, s4, 2
    la t0, 1b
    CHECK_REG 2005, s8, t0
    csrwi frm, 7
    # even a conversion whose result no mode can change
    li a2, 1
1:  fcvt.s.w fa0, a2
    CHECK 2006, s4, 3
    la t0, 1b
    CHECK_REG 2007, s8, t0
    fmv.x.w a0, fa0
    CHECK 2008, a0, 0x12345678
    # instructions without an rm field do not look at frm
    fmin.s fa0, fa1, fa2
    fmv.x.w a0, fa0
    CHECK 2009, a0, 0x3f800000
    CHECK 2010, s4, 3
    csrwi frm, 0
    # fadd.s fa0, fa1, fa2 with rm = 5 and rm = 6
1:  .word 0x00c5d553
    CHECK 2011, s4, 4
    CHECK 2012, s7, 2
    la t0, 1b
    CHECK_REG 2013, s8, t0
1:  .word 0x00c5e553
    CHECK 2014, s4, 5
    la t0, 1b
    CHECK_REG 2015, s8, t0
    fmv.x.w a0, fa0
    CHECK 2016, a0, 0x3f800000

    # ---- mstatus.FS: a write to the F state makes it Dirty, and SD reads 1 ----
    li t0, 0x6000
    csrc mstatus, t0
    li t0, 0x2000
    csrs mstatus, t0
    csrr a0, mstatus
    li t0, 0x80006000
    and a0, a0, t0
    CHECK 2100, a0, 0x00002000
    fadd.s fa0, fa1, fa2
    csrr a0, mstatus
    and a0, a0, t0
    CHECK 2101, a0, 0x80006000

    RVTEST_PASS

    .align 2
# Counts traps in s4, records mcause (s7) and mepc (s8), resumes after the instruction (2 or 4
# bytes).
handler:
    csrr s7, mcause
    csrr s8, mepc
    addi s4, s4, 1
    lhu t2, 0(s8)
    andi t2, t2, 3
    li t3, 3
    addi t0, s8, 2
    bne t2, t3, 1f
    addi t0, t0, 2
1:  csrw mepc, t0
    mret
RVTEST_CODE_END
RVTEST_DATA_BEGIN
fdata: .word 0x3f800000, 0x7f800001, 0x3f800000, 0x12345678
fbuf: .word 0, 0, 0, 0
