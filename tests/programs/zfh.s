# Zfh self-checking program: every half-precision instruction (arithmetic, fused multiply-adds,
# sign injection, fmin/fmax, compares, fclass, conversions to and from integers and binary32,
# fmv.x.h/fmv.h.x, flh/fsh), each rounding mode (static and through frm), the exact fflags value,
# canonical NaN 0x7e00, signaling NaNs, signed zeros, infinities, subnormals, overflow and
# underflow edges, and NaN boxing.
# Expected bits are worked out by hand from IEEE 754-2008 binary16, the RISC-V unprivileged
# spec chapter 11 ("F": rounding modes, flags, NaN rules, tininess after rounding, fcvt
# saturation), the "Zfh" chapter 1.0 (canonical NaN 0x7e00; fmv.x.h fills the upper bits with
# the sign; fmv.h.x/flh NaN-box) and the NaN-boxing rules of the "D" chapter (12.2): a half
# operand whose upper 16 register bits are not all ones is read as the canonical NaN, while the
# transfers out (fmv.x.h, fsh) take the low 16 bits whatever the upper ones are.
#
# Every test sets its operands from bit patterns (li + fmv.h.x, which NaN-boxes; li + fmv.w.x for
# unboxed values), clears fflags, runs one instruction and checks the whole result register (the
# half NaN-boxed: 0xffff0000 | value, read with fmv.x.w) and the whole fflags value.
# fflags: NV 0x10, DZ 0x08, OF 0x04, UF 0x02, NX 0x01.
# binary16: 1.0 3c00, 2.0 4000, 3.0 4200, 0.5 3800, 1.5 3e00, 2.5 4100, 5.0 4500, 6.0 4600,
# max normal MAX = 65504 = 7bff, min normal MINN = 2^-14 = 0400, min subnormal MINS = 2^-24 = 0001,
# max subnormal 03ff, inf 7c00, sNaN 7c01, qNaN 7e00. ulp(1) = 2^-10 (3c01 = 1 + 2^-10);
# 2^-11 = 1000 (half an ulp of 1), 1.5*2^-11 = 1200, 2^-12 = 0c00, 1 - 2^-11 = 3bff;
# ulp(MAX) = 32, 16 = 4c00, 8 = 4800.

# Half \bits into \reg, NaN-boxed by fmv.h.x.
.macro HLI reg, bits
    li t0, \bits
    fmv.h.x \reg, t0
.endm

# Raw 32 bits into \reg (binary32 operands and unboxed values).
.macro FLI reg, bits
    li t0, \bits
    fmv.w.x \reg, t0
.endm

# fa0 holds the NaN-boxed half \val and fflags is \flags (test \n).
.macro HRES n, val, flags
    csrr a1, fflags
    fmv.x.w a0, fa0
    CHECK \n, a0, 0xffff0000|\val
    CHECK \n, a1, \flags
.endm

# fa0 holds the 32 bits \val and fflags is \flags (test \n).
.macro FRES n, val, flags
    csrr a1, fflags
    fmv.x.w a0, fa0
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# fa0 = op(a) with a rounding mode (dyn: frm).
.macro TH1 n, op, val, flags, a, rm=dyn
    HLI fa1, \a
    csrwi fflags, 0
    \op fa0, fa1, \rm
    HRES \n, \val, \flags
.endm

# fa0 = op(a) without a rounding mode (fmv.h, fneg.h, fabs.h).
.macro THN1 n, op, val, flags, a
    HLI fa1, \a
    csrwi fflags, 0
    \op fa0, fa1
    HRES \n, \val, \flags
.endm

# fa0 = op(a, b) with a rounding mode.
.macro TH2 n, op, val, flags, a, b, rm=dyn
    HLI fa1, \a
    HLI fa2, \b
    csrwi fflags, 0
    \op fa0, fa1, fa2, \rm
    HRES \n, \val, \flags
.endm

# fa0 = op(a, b) without a rounding mode (fsgnj*, fmin, fmax).
.macro THN2 n, op, val, flags, a, b
    HLI fa1, \a
    HLI fa2, \b
    csrwi fflags, 0
    \op fa0, fa1, fa2
    HRES \n, \val, \flags
.endm

# fa0 = op(a, b, c): the fused multiply-adds.
.macro TH3 n, op, val, flags, a, b, c, rm=dyn
    HLI fa1, \a
    HLI fa2, \b
    HLI fa3, \c
    csrwi fflags, 0
    \op fa0, fa1, fa2, fa3, \rm
    HRES \n, \val, \flags
.endm

# a0 = op(a, b): feq.h/flt.h/fle.h.
.macro THCMP n, op, val, flags, a, b
    HLI fa1, \a
    HLI fa2, \b
    csrwi fflags, 0
    \op a0, fa1, fa2
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# a0 = fclass.h(a), no flags.
.macro THCLASS n, val, a
    HLI fa1, \a
    csrwi fflags, 0
    fclass.h a0, fa1
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, 0
.endm

# a0 = op(a): fcvt.w.h / fcvt.wu.h.
.macro THTOI n, op, val, flags, a, rm=dyn
    HLI fa1, \a
    csrwi fflags, 0
    \op a0, fa1, \rm
    csrr a1, fflags
    CHECK \n, a0, \val
    CHECK \n, a1, \flags
.endm

# fa0 = op(integer a): fcvt.h.w / fcvt.h.wu.
.macro THFROMI n, op, val, flags, a, rm=dyn
    li a2, \a
    csrwi fflags, 0
    \op fa0, a2, \rm
    HRES \n, \val, \flags
.endm

# fa0 = fcvt.s.h(half a): a binary32 result.
.macro TSH n, val, flags, a, rm=rne
    HLI fa1, \a
    csrwi fflags, 0
    fcvt.s.h fa0, fa1, \rm
    FRES \n, \val, \flags
.endm

# fa0 = fcvt.h.s(binary32 a): a NaN-boxed half result.
.macro THS n, val, flags, a, rm=dyn
    FLI fa1, \a
    csrwi fflags, 0
    fcvt.h.s fa0, fa1, \rm
    HRES \n, \val, \flags
.endm

RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    li s4, 0
    # mstatus.FS = Initial, so the float instructions are enabled on any implementation.
    li t0, 0x2000
    csrs mstatus, t0
    csrwi frm, 0

    # ---- fadd.h (frm = RNE) ----
    TH2 100, fadd.h, 0x4200, 0, 0x3c00, 0x4000
    TH2 101, fadd.h, 0x4400, 0, 0x3e00, 0x4100
    TH2 102, fadd.h, 0x0000, 0, 0x3c00, 0xbc00
    TH2 103, fadd.h, 0x8000, 0, 0x8000, 0x8000
    TH2 104, fadd.h, 0x0000, 0, 0x0000, 0x8000
    # subnormal sums are exact: no UF
    TH2 105, fadd.h, 0x0002, 0, 0x0001, 0x0001
    TH2 106, fadd.h, 0x0400, 0, 0x03ff, 0x0001
    TH2 107, fadd.h, 0x0001, 0, 0x0400, 0x83ff
    # 1 + 2^-11: midpoint of 1 (even) and 3c01
    TH2 108, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1000
    # 3c01 + 2^-11: midpoint of 3c01 (odd) and 3c02
    TH2 109, fadd.h, 0x3c02, 0x01, 0x3c01, 0x1000
    # 1 + 0.75 ulp up, 1 + 0.25 ulp down
    TH2 110, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1200
    TH2 111, fadd.h, 0x3c00, 0x01, 0x3c00, 0x0c00
    TH2 112, fadd.h, 0x7c00, 0x05, 0x7bff, 0x7bff
    # MAX + 16 = 65520: midpoint of MAX (odd significand) and 2^16, RNE overflows
    TH2 113, fadd.h, 0x7c00, 0x05, 0x7bff, 0x4c00
    # MAX + 8: a quarter ulp, MAX
    TH2 114, fadd.h, 0x7bff, 0x01, 0x7bff, 0x4800
    TH2 115, fadd.h, 0x7e00, 0x10, 0x7c00, 0xfc00
    TH2 116, fadd.h, 0x7c00, 0, 0x7c00, 0x7bff
    TH2 117, fadd.h, 0x7e00, 0, 0x7e55, 0x3c00
    TH2 118, fadd.h, 0x7e00, 0x10, 0x7c01, 0x3c00
    TH2 119, fadd.h, 0x7e00, 0x10, 0x3c00, 0xfc01
    TH2 120, fadd.h, 0x7e00, 0, 0xfe00, 0xfe00

    # ---- fsub.h ----
    TH2 200, fsub.h, 0x4000, 0, 0x4200, 0x3c00
    TH2 201, fsub.h, 0x0000, 0, 0x3c00, 0x3c00
    TH2 202, fsub.h, 0x8000, 0, 0x8000, 0x0000
    # 1 - (1 - 2^-11) = 2^-11 exactly
    TH2 203, fsub.h, 0x1000, 0, 0x3c00, 0x3bff
    TH2 204, fsub.h, 0x7e00, 0x10, 0x7c00, 0x7c00
    # below 1 the ulp is 2^-11: 1 - 2^-12 is the midpoint of 3bff (odd) and 1.0
    TH2 205, fsub.h, 0x3c00, 0x01, 0x3c00, 0x0c00
    # 1 - 1.5*2^-12 (0e00): 0.25 ulp above 3bff
    TH2 206, fsub.h, 0x3bff, 0x01, 0x3c00, 0x0e00
    TH2 207, fsub.h, 0xfc00, 0x05, 0xfbff, 0x7bff
    TH2 208, fsub.h, 0x7e00, 0x10, 0x7c01, 0x7e00

    # ---- fmul.h ----
    TH2 300, fmul.h, 0x4600, 0, 0x4000, 0x4200
    TH2 301, fmul.h, 0xc200, 0, 0xbe00, 0x4000
    TH2 302, fmul.h, 0x8000, 0, 0x8000, 0x3c00
    TH2 303, fmul.h, 0x7e00, 0x10, 0x0000, 0x7c00
    TH2 304, fmul.h, 0xfc00, 0, 0x7c00, 0xc000
    # 256 (5c00) squared = 2^16 overflows
    TH2 305, fmul.h, 0x7c00, 0x05, 0x5c00, 0x5c00
    # 2^-14 * 0.5 = 2^-15 = 0200, tiny but exact
    TH2 306, fmul.h, 0x0200, 0, 0x0400, 0x3800
    # MINS * 0.5 = 2^-25: midpoint of 0 and MINS, to 0
    TH2 307, fmul.h, 0x0000, 0x03, 0x0001, 0x3800
    TH2 308, fmul.h, 0x0002, 0x03, 0x0001, 0x3e00
    # 2^-14 * (1 - 2^-11) = 2^-14 - 2^-25: RNE gives MINN (midpoint of 03ff and 0400, to even),
    # but with an unbounded exponent it is representable below 2^-14: tiny, UF|NX
    TH2 309, fmul.h, 0x0400, 0x03, 0x0400, 0x3bff
    # 2^-14 * (1 + 2^-10) * (1 - 2^-11) = 2^-14 * (1 + 2^-11 - 2^-21): not tiny, NX only
    TH2 310, fmul.h, 0x0400, 0x01, 0x0401, 0x3bff
    # (1 + 2^-10)^2 = 1 + 2^-9 + 2^-20 -> 3c02
    TH2 311, fmul.h, 0x3c02, 0x01, 0x3c01, 0x3c01
    TH2 312, fmul.h, 0x7e00, 0x10, 0x7c01, 0x0000

    # ---- fdiv.h ----
    TH2 400, fdiv.h, 0x4200, 0, 0x4600, 0x4000
    # 1/3 = 1.0101010101|0101...b * 2^-2: exponent 13 (3400), fraction 155, remainder below half
    TH2 401, fdiv.h, 0x3555, 0x01, 0x3c00, 0x4200
    TH2 402, fdiv.h, 0x3955, 0x01, 0x4000, 0x4200
    TH2 403, fdiv.h, 0xb555, 0x01, 0xbc00, 0x4200
    TH2 404, fdiv.h, 0x7c00, 0x08, 0x3c00, 0x0000
    TH2 405, fdiv.h, 0xfc00, 0x08, 0xbc00, 0x0000
    TH2 406, fdiv.h, 0x7e00, 0x10, 0x0000, 0x0000
    TH2 407, fdiv.h, 0x7e00, 0x10, 0x7c00, 0x7c00
    TH2 408, fdiv.h, 0x7c00, 0, 0x7c00, 0x0000
    TH2 409, fdiv.h, 0x0000, 0, 0x3c00, 0x7c00
    TH2 410, fdiv.h, 0x7c00, 0x05, 0x7bff, 0x3800
    TH2 411, fdiv.h, 0x0000, 0x03, 0x0001, 0x4000
    # 1/65504 = 2^-16 * (1 + 2^-11 + ...): 2^-16 = 0100 plus far less than half a subnormal ulp
    TH2 412, fdiv.h, 0x0100, 0x03, 0x3c00, 0x7bff
    TH2 413, fdiv.h, 0x7e00, 0x10, 0x7c01, 0x3c00

    # ---- fsqrt.h ----
    TH1 500, fsqrt.h, 0x4000, 0, 0x4400
    # sqrt 2 = 1.0110101000|0010...b: fraction 1a8, next bit 0
    TH1 501, fsqrt.h, 0x3da8, 0x01, 0x4000
    TH1 502, fsqrt.h, 0x7e00, 0x10, 0xbc00
    TH1 503, fsqrt.h, 0x8000, 0, 0x8000
    TH1 504, fsqrt.h, 0x7c00, 0, 0x7c00
    TH1 505, fsqrt.h, 0x7e00, 0x10, 0xfc00
    TH1 506, fsqrt.h, 0x7e00, 0, 0x7e55
    TH1 507, fsqrt.h, 0x7e00, 0x10, 0x7c01
    # sqrt 2^-24 = 2^-12 exactly; sqrt 2^-23 = sqrt2 * 2^-12 (exponent 3: 0c00 | 1a8)
    TH1 508, fsqrt.h, 0x0c00, 0, 0x0001
    TH1 509, fsqrt.h, 0x0da8, 0x01, 0x0002
    # sqrt 65504 = 2^8 * sqrt(1 - 2^-11) = 2^8 * (1 - 2^-12 - ...): just below the midpoint of
    # 5bff and 2^8
    TH1 510, fsqrt.h, 0x5bff, 0x01, 0x7bff
    TH1 511, fsqrt.h, 0x7e00, 0x10, 0x8001

    # ---- fused multiply-adds ----
    TH3 600, fmadd.h, 0x4500, 0, 0x3c00, 0x4000, 0x4200
    TH3 601, fmsub.h, 0xbc00, 0, 0x3c00, 0x4000, 0x4200
    TH3 602, fnmsub.h, 0x3c00, 0, 0x3c00, 0x4000, 0x4200
    TH3 603, fnmadd.h, 0xc500, 0, 0x3c00, 0x4000, 0x4200
    # a = 1 + 2^-6 (3c10): a*a - 1 = 2^-5 + 2^-12 = 2^-5 * (1 + 2^-7) = 2808 exactly (a rounded
    # product 1 + 2^-5 would give 2800)
    TH3 604, fmadd.h, 0x2808, 0, 0x3c10, 0x3c10, 0xbc00
    TH3 605, fmsub.h, 0x2808, 0, 0x3c10, 0x3c10, 0x3c00
    TH3 606, fnmadd.h, 0xa808, 0, 0x3c10, 0x3c10, 0xbc00
    TH3 607, fnmsub.h, 0xa808, 0, 0x3c10, 0x3c10, 0x3c00
    TH3 608, fmadd.h, 0x7e00, 0x10, 0x0000, 0x7c00, 0x7e00
    TH3 609, fmadd.h, 0x7e00, 0x10, 0x7c00, 0x3c00, 0xfc00
    TH3 610, fmadd.h, 0x7e00, 0x10, 0x3c00, 0x3c00, 0x7c01
    TH3 611, fmadd.h, 0x8000, 0, 0x3c00, 0x8000, 0x8000
    TH3 612, fmadd.h, 0x0000, 0, 0x3c00, 0x0000, 0x8000
    TH3 613, fnmadd.h, 0x8000, 0, 0x3c00, 0x0000, 0x0000
    TH3 614, fnmsub.h, 0x0000, 0, 0x3c00, 0x0000, 0x0000
    TH3 615, fmadd.h, 0x7bff, 0, 0x7bff, 0x4000, 0xfbff
    TH3 616, fmadd.h, 0x7c00, 0x05, 0x7bff, 0x4000, 0x0000
    # -2^-15 * 2^-15 + 2^-14 = 2^-14 - 2^-30: not tiny after rounding, MINN with NX only
    TH3 617, fmadd.h, 0x0400, 0x01, 0x8200, 0x0200, 0x0400
    TH3 618, fmadd.h, 0x0000, 0, 0x3c00, 0x3c00, 0xbc00
    TH3 619, fmadd.h, 0x3c00, 0x01, 0x3c00, 0x3c00, 0x1000
    # 1*1 + 2^-24: exact sum 1 + 2^-24, far below half an ulp
    TH3 620, fmadd.h, 0x3c00, 0x01, 0x3c00, 0x3c00, 0x0001

    # ---- static rounding modes ----
    TH2 700, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1000, rne
    TH2 701, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1000, rtz
    TH2 702, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1000, rdn
    TH2 703, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1000, rup
    TH2 704, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1000, rmm
    TH2 705, fadd.h, 0xbc00, 0x01, 0xbc00, 0x9000, rne
    TH2 706, fadd.h, 0xbc00, 0x01, 0xbc00, 0x9000, rtz
    TH2 707, fadd.h, 0xbc01, 0x01, 0xbc00, 0x9000, rdn
    TH2 708, fadd.h, 0xbc00, 0x01, 0xbc00, 0x9000, rup
    TH2 709, fadd.h, 0xbc01, 0x01, 0xbc00, 0x9000, rmm
    TH2 710, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1200, rne
    TH2 711, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1200, rtz
    TH2 712, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1200, rdn
    TH2 713, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1200, rup
    TH2 714, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1200, rmm
    TH2 715, fadd.h, 0x8000, 0, 0x3c00, 0xbc00, rdn
    TH2 716, fadd.h, 0x0000, 0, 0x3c00, 0xbc00, rup
    TH2 717, fadd.h, 0x7bff, 0x05, 0x7bff, 0x7bff, rtz
    TH2 718, fadd.h, 0x7bff, 0x05, 0x7bff, 0x7bff, rdn
    TH2 719, fadd.h, 0x7c00, 0x05, 0x7bff, 0x7bff, rup
    TH2 720, fadd.h, 0x7c00, 0x05, 0x7bff, 0x7bff, rmm
    TH2 721, fadd.h, 0xfbff, 0x05, 0xfbff, 0xfbff, rtz
    TH2 722, fadd.h, 0xfc00, 0x05, 0xfbff, 0xfbff, rdn
    TH2 723, fadd.h, 0xfbff, 0x05, 0xfbff, 0xfbff, rup
    # 65520 towards zero is MAX with an unbounded exponent too: no OF
    TH2 724, fadd.h, 0x7bff, 0x01, 0x7bff, 0x4c00, rtz
    TH2 725, fadd.h, 0x7c00, 0x05, 0x7bff, 0x4c00, rmm
    TH2 726, fadd.h, 0x7bff, 0x01, 0x7bff, 0x4c00, rdn
    TH2 727, fadd.h, 0x7c00, 0x05, 0x7bff, 0x4c00, rup
    TH2 728, fadd.h, 0x7c00, 0x05, 0x7bff, 0x4800, rup
    TH2 729, fmul.h, 0x0000, 0x03, 0x0001, 0x3800, rtz
    TH2 730, fmul.h, 0x0001, 0x03, 0x0001, 0x3800, rup
    TH2 731, fmul.h, 0x0001, 0x03, 0x0001, 0x3800, rmm
    TH2 732, fmul.h, 0x8001, 0x03, 0x8001, 0x3800, rdn
    TH2 733, fmul.h, 0x8000, 0x03, 0x8001, 0x3800, rne
    # 1/3 = 3555 + 0.333 ulp
    TH2 734, fdiv.h, 0x3555, 0x01, 0x3c00, 0x4200, rtz
    TH2 735, fdiv.h, 0x3556, 0x01, 0x3c00, 0x4200, rup
    TH2 736, fdiv.h, 0x3555, 0x01, 0x3c00, 0x4200, rdn
    TH2 737, fdiv.h, 0x3555, 0x01, 0x3c00, 0x4200, rmm
    TH2 738, fdiv.h, 0xb556, 0x01, 0xbc00, 0x4200, rdn
    TH2 739, fdiv.h, 0xb555, 0x01, 0xbc00, 0x4200, rup
    TH1 740, fsqrt.h, 0x3da9, 0x01, 0x4000, rup
    TH1 741, fsqrt.h, 0x3da8, 0x01, 0x4000, rtz
    TH1 742, fsqrt.h, 0x5c00, 0x01, 0x7bff, rup
    # 2^-14 - 2^-30 towards zero: 03ff, and 2^-14 - 2^-25 with an unbounded exponent is tiny
    TH3 743, fmadd.h, 0x03ff, 0x03, 0x8200, 0x0200, 0x0400, rtz
    TH3 744, fmadd.h, 0x03ff, 0x03, 0x8200, 0x0200, 0x0400, rdn
    TH3 745, fmadd.h, 0x0400, 0x01, 0x8200, 0x0200, 0x0400, rup
    TH2 746, fmul.h, 0x03ff, 0x03, 0x0400, 0x3bff, rtz
    TH3 747, fmadd.h, 0x3c01, 0x01, 0x3c00, 0x3c00, 0x0001, rup

    # ---- dynamic rounding: frm ----
    csrwi frm, 1
    TH2 800, fadd.h, 0x3c00, 0x01, 0x3c00, 0x1200
    THTOI 801, fcvt.w.h, 2, 0x01, 0x4100
    csrwi frm, 2
    TH2 802, fadd.h, 0xbc01, 0x01, 0xbc00, 0x9000
    TH2 803, fadd.h, 0x8000, 0, 0x3c00, 0xbc00
    csrwi frm, 3
    TH2 804, fadd.h, 0x3c01, 0x01, 0x3c00, 0x0c00
    # 3f800800 = 1 + 2^-12 in binary32
    THS 805, 0x3c01, 0x01, 0x3f800800
    TH1 806, fsqrt.h, 0x3da9, 0x01, 0x4000
    # a static mode overrides frm
    TH2 807, fadd.h, 0x3c00, 0x01, 0x3c00, 0x0c00, rne
    csrwi frm, 4
    TH2 808, fadd.h, 0x3c01, 0x01, 0x3c00, 0x1000
    # 2049 = 2^11 + 1: midpoint of 2048 (6800) and 2050 (6801)
    THFROMI 809, fcvt.h.w, 0x6801, 0x01, 2049
    csrwi frm, 0
    THFROMI 810, fcvt.h.w, 0x6800, 0x01, 2049

    # ---- fsgnj.h, fsgnjn.h, fsgnjx.h ----
    THN2 900, fsgnj.h, 0xbc00, 0, 0x3c00, 0xc000
    THN2 901, fsgnj.h, 0x3c00, 0, 0xbc00, 0x4000
    THN2 902, fsgnjn.h, 0x3c00, 0, 0x3c00, 0xc000
    THN2 903, fsgnjn.h, 0xbc00, 0, 0x3c00, 0x4000
    THN2 904, fsgnjx.h, 0x3c00, 0, 0xbc00, 0xc000
    THN2 905, fsgnjx.h, 0xbc00, 0, 0xbc00, 0x4000
    THN2 906, fsgnjn.h, 0xfc01, 0, 0x7c01, 0x7c01
    THN2 907, fsgnjx.h, 0x7e55, 0, 0xfe55, 0xfc00
    THN1 908, fneg.h, 0x0000, 0, 0x8000
    THN1 909, fabs.h, 0x7e00, 0, 0xfe00
    THN1 910, fmv.h, 0xfc01, 0, 0xfc01

    # ---- fmin.h, fmax.h ----
    THN2 1000, fmin.h, 0x3c00, 0, 0x3c00, 0x4000
    THN2 1001, fmax.h, 0x4000, 0, 0x3c00, 0x4000
    THN2 1002, fmin.h, 0x8000, 0, 0x8000, 0x0000
    THN2 1003, fmin.h, 0x8000, 0, 0x0000, 0x8000
    THN2 1004, fmax.h, 0x0000, 0, 0x8000, 0x0000
    THN2 1005, fmax.h, 0x0000, 0, 0x0000, 0x8000
    THN2 1006, fmin.h, 0x3c00, 0, 0x7e00, 0x3c00
    THN2 1007, fmax.h, 0x3c00, 0, 0x3c00, 0x7e00
    THN2 1008, fmin.h, 0x3c00, 0x10, 0x7c01, 0x3c00
    THN2 1009, fmax.h, 0x3c00, 0x10, 0x3c00, 0x7c01
    THN2 1010, fmin.h, 0x7e00, 0, 0x7e55, 0xfe01
    THN2 1011, fmax.h, 0x7e00, 0x10, 0x7c01, 0x7c01
    THN2 1012, fmin.h, 0xfc00, 0, 0xfc00, 0xfbff
    THN2 1013, fmax.h, 0x8000, 0, 0x8001, 0x8000
    THN2 1014, fmin.h, 0x8001, 0, 0x0001, 0x8001

    # ---- fcvt.w.h, fcvt.wu.h (every finite half fits in 32 bits: only inf/NaN saturate) ----
    THTOI 1100, fcvt.w.h, 1, 0, 0x3c00, rtz
    THTOI 1101, fcvt.w.h, 0xffffffff, 0, 0xbc00, rtz
    THTOI 1102, fcvt.w.h, 2, 0x01, 0x4100, rne
    THTOI 1103, fcvt.w.h, 3, 0x01, 0x4100, rup
    THTOI 1104, fcvt.w.h, 3, 0x01, 0x4100, rmm
    THTOI 1105, fcvt.w.h, 0xfffffffd, 0x01, 0xc100, rdn
    THTOI 1106, fcvt.w.h, 0xfffffffe, 0x01, 0xc100, rne
    THTOI 1107, fcvt.w.h, 0xfffffffe, 0x01, 0xc100, rtz
    THTOI 1108, fcvt.w.h, 0, 0x01, 0x3800, rne
    THTOI 1109, fcvt.w.h, 1, 0x01, 0x3800, rmm
    THTOI 1110, fcvt.w.h, 0xffffffff, 0x01, 0xb800, rdn
    THTOI 1111, fcvt.w.h, 0xffe0, 0, 0x7bff, rtz
    THTOI 1112, fcvt.w.h, 0xffff0020, 0, 0xfbff, rtz
    THTOI 1113, fcvt.w.h, 0x7fffffff, 0x10, 0x7c00, rtz
    THTOI 1114, fcvt.w.h, 0x80000000, 0x10, 0xfc00, rtz
    THTOI 1115, fcvt.w.h, 0x7fffffff, 0x10, 0x7e00, rtz
    THTOI 1116, fcvt.w.h, 0x7fffffff, 0x10, 0xfe00, rtz
    THTOI 1117, fcvt.w.h, 0x7fffffff, 0x10, 0x7c01, rtz
    THTOI 1118, fcvt.w.h, 0, 0, 0x8000, rtz
    THTOI 1119, fcvt.w.h, 1, 0x01, 0x0001, rup
    THTOI 1120, fcvt.w.h, 0x802, 0, 0x6801, rne
    THTOI 1200, fcvt.wu.h, 1, 0, 0x3c00, rtz
    THTOI 1201, fcvt.wu.h, 0xffe0, 0, 0x7bff, rtz
    THTOI 1202, fcvt.wu.h, 0, 0x10, 0xbc00, rtz
    THTOI 1203, fcvt.wu.h, 0, 0x01, 0xb800, rtz
    THTOI 1204, fcvt.wu.h, 0, 0x10, 0xb800, rdn
    THTOI 1205, fcvt.wu.h, 0, 0x10, 0xb800, rmm
    THTOI 1206, fcvt.wu.h, 0, 0x01, 0xb800, rne
    THTOI 1207, fcvt.wu.h, 0xffffffff, 0x10, 0x7c00, rtz
    THTOI 1208, fcvt.wu.h, 0, 0x10, 0xfc00, rtz
    THTOI 1209, fcvt.wu.h, 0xffffffff, 0x10, 0x7e00, rtz
    THTOI 1210, fcvt.wu.h, 3, 0x01, 0x4100, rup
    THTOI 1211, fcvt.wu.h, 0, 0, 0x8000, rtz

    # ---- fcvt.h.w, fcvt.h.wu: integers beyond 65520 overflow ----
    THFROMI 1300, fcvt.h.w, 0x3c00, 0, 1
    THFROMI 1301, fcvt.h.w, 0xbc00, 0, 0xffffffff
    THFROMI 1302, fcvt.h.w, 0x0000, 0, 0
    THFROMI 1303, fcvt.h.w, 0x7bff, 0, 65504
    # 65519 = MAX + 15: below the midpoint 65520
    THFROMI 1304, fcvt.h.w, 0x7bff, 0x01, 65519, rne
    THFROMI 1305, fcvt.h.w, 0x7c00, 0x05, 65519, rup
    # 65520: midpoint of MAX (odd) and 2^16
    THFROMI 1306, fcvt.h.w, 0x7c00, 0x05, 65520, rne
    THFROMI 1307, fcvt.h.w, 0x7bff, 0x01, 65520, rtz
    THFROMI 1308, fcvt.h.w, 0x7c00, 0x05, 65520, rmm
    # 2^31 - 1 overflows in every mode; RTZ delivers MAX with OF|NX
    THFROMI 1309, fcvt.h.w, 0x7c00, 0x05, 0x7fffffff, rne
    THFROMI 1310, fcvt.h.w, 0x7bff, 0x05, 0x7fffffff, rtz
    THFROMI 1311, fcvt.h.w, 0xfc00, 0x05, 0x80000000, rne
    THFROMI 1312, fcvt.h.w, 0xfbff, 0x05, 0x80000000, rup
    THFROMI 1313, fcvt.h.w, 0xfc00, 0x05, 0xffff0010, rne
    THFROMI 1314, fcvt.h.w, 0x6800, 0x01, 2049, rne
    THFROMI 1315, fcvt.h.w, 0x6801, 0x01, 2049, rmm
    # 2051: midpoint of 2050 (odd) and 2052 (6802)
    THFROMI 1316, fcvt.h.w, 0x6802, 0x01, 2051, rne
    # 2047 = 1.1111111111b * 2^10: exact
    THFROMI 1317, fcvt.h.w, 0x67ff, 0, 2047
    THFROMI 1400, fcvt.h.wu, 0x3c00, 0, 1
    THFROMI 1401, fcvt.h.wu, 0x7c00, 0x05, 0xffffffff, rne
    THFROMI 1402, fcvt.h.wu, 0x7bff, 0x05, 0xffffffff, rtz
    THFROMI 1403, fcvt.h.wu, 0x7bff, 0, 65504
    THFROMI 1404, fcvt.h.wu, 0x7c00, 0x05, 0x80000000, rne
    THFROMI 1405, fcvt.h.wu, 0x7c00, 0x05, 65535, rne
    THFROMI 1406, fcvt.h.wu, 0x7bff, 0x01, 65535, rdn

    # ---- fcvt.s.h: exact, only sNaN raises NV ----
    TSH 1500, 0x3f800000, 0, 0x3c00
    TSH 1501, 0xbf800000, 0, 0xbc00
    # 2^-24 = binary32 exponent 103
    TSH 1502, 0x33800000, 0, 0x0001
    # 03ff = 1.111111111b * 2^-15: exponent 112, fraction 7fc000
    TSH 1503, 0x387fc000, 0, 0x03ff
    TSH 1504, 0x38800000, 0, 0x0400
    # 65504 = 1.1111111111b * 2^15: exponent 142, fraction 7fe000
    TSH 1505, 0x477fe000, 0, 0x7bff
    TSH 1506, 0x7f800000, 0, 0x7c00
    TSH 1507, 0xff800000, 0, 0xfc00
    TSH 1508, 0x80000000, 0, 0x8000
    TSH 1509, 0x7fc00000, 0, 0x7e00
    TSH 1510, 0x7fc00000, 0, 0x7e55
    TSH 1511, 0x7fc00000, 0x10, 0x7c01
    # 3555: fraction 155 << 13 = 2aa000
    TSH 1512, 0x3eaaa000, 0, 0x3555
    TSH 1513, 0x3eaaa000, 0, 0x3555, rtz

    # ---- fcvt.h.s ----
    THS 1600, 0x3c00, 0, 0x3f800000
    # 1 + 2^-12: a quarter ulp
    THS 1601, 0x3c00, 0x01, 0x3f800800, rne
    THS 1602, 0x3c01, 0x01, 0x3f800800, rup
    # 1 + 2^-11: a tie
    THS 1603, 0x3c00, 0x01, 0x3f801000, rne
    THS 1604, 0x3c01, 0x01, 0x3f801000, rmm
    # 1 + 3*2^-11: midpoint of 3c01 (odd) and 3c02
    THS 1605, 0x3c02, 0x01, 0x3f803000, rne
    # 477ff000 = 65520
    THS 1606, 0x7c00, 0x05, 0x477ff000, rne
    THS 1607, 0x7bff, 0x01, 0x477ff000, rtz
    THS 1608, 0x7bff, 0, 0x477fe000
    THS 1609, 0x7c00, 0x05, 0x7f7fffff, rne
    THS 1610, 0x7bff, 0x05, 0x7f7fffff, rtz
    THS 1611, 0xfbff, 0x05, 0xff7fffff, rup
    # 2^-25: midpoint of 0 and MINS
    THS 1612, 0x0000, 0x03, 0x33000000, rne
    THS 1613, 0x0001, 0x03, 0x33000000, rup
    THS 1614, 0x0001, 0, 0x33800000
    # 1.5*2^-24: midpoint of 1 and 2 MINS
    THS 1615, 0x0002, 0x03, 0x33c00000, rne
    THS 1616, 0x0000, 0x03, 0x00000001, rne
    THS 1617, 0x8001, 0x03, 0x80000001, rdn
    THS 1618, 0x0400, 0, 0x38800000
    # 387fe000 = 2^-14 - 2^-25: midpoint of 03ff and 0400, to 0400, but tiny (representable with
    # 11 bits and an unbounded exponent): UF|NX
    THS 1619, 0x0400, 0x03, 0x387fe000, rne
    # 387ff000 = 2^-14 - 2^-26: with an unbounded exponent it is the midpoint of 2^-14 - 2^-25
    # (odd) and 2^-14, so rounds to 2^-14: not tiny, NX only
    THS 1620, 0x0400, 0x01, 0x387ff000, rne
    THS 1621, 0x7c00, 0, 0x7f800000
    THS 1622, 0x8000, 0, 0x80000000
    THS 1623, 0x7e00, 0x10, 0x7f800001
    THS 1624, 0x7e00, 0, 0x7fc12345
    THS 1625, 0x7c00, 0x05, 0x7f000000, rne

    # ---- fmv.h.x NaN-boxes the low 16 bits; fmv.x.h sign-extends; no flags ----
    li a2, 0x3c00
    csrwi fflags, 0
    fmv.h.x fa0, a2
    HRES 1700, 0x3c00, 0
    li a2, 0x12347c00
    fmv.h.x fa0, a2
    HRES 1701, 0x7c00, 0
    HLI fa1, 0x8000
    fmv.x.h a0, fa1
    CHECK 1702, a0, 0xffff8000
    HLI fa1, 0x7bff
    fmv.x.h a0, fa1
    CHECK 1703, a0, 0x00007bff
    HLI fa1, 0xfc01
    fmv.x.h a0, fa1
    csrr a1, fflags
    CHECK 1704, a0, 0xfffffc01
    CHECK 1705, a1, 0
    # transfers out take the low 16 bits of an unboxed register as they are
    FLI fa1, 0x00003c00
    fmv.x.h a0, fa1
    CHECK 1706, a0, 0x00003c00
    FLI fa1, 0x1234bc00
    fmv.x.h a0, fa1
    CHECK 1707, a0, 0xffffbc00

    # ---- NaN boxing: an operand whose upper 16 bits are not all ones is the canonical NaN ----
    HLI fa2, 0x3c00
    FLI fa1, 0x00003c00
    csrwi fflags, 0
    fadd.h fa0, fa1, fa2
    HRES 1800, 0x7e00, 0
    FLI fa1, 0x7fff3c00
    fadd.h fa0, fa1, fa2
    HRES 1801, 0x7e00, 0
    FLI fa1, 0xfffe3c00
    fadd.h fa0, fa1, fa2
    HRES 1802, 0x7e00, 0
    # properly boxed by fmv.w.x: 1 + 1
    FLI fa1, 0xffff3c00
    fadd.h fa0, fa1, fa2
    HRES 1803, 0x4000, 0
    # sign injection reads the canonical NaN (positive) too
    FLI fa1, 0x00003c00
    fsgnj.h fa0, fa1, fa2
    HRES 1804, 0x7e00, 0
    fsgnjn.h fa0, fa1, fa2
    HRES 1805, 0xfe00, 0
    fsgnj.h fa0, fa2, fa1
    HRES 1806, 0x3c00, 0
    fsgnjn.h fa0, fa2, fa1
    HRES 1807, 0xbc00, 0
    fclass.h a0, fa1
    CHECK 1808, a0, 0x200
    feq.h a0, fa1, fa1
    csrr a1, fflags
    CHECK 1809, a0, 0
    CHECK 1810, a1, 0
    flt.h a0, fa1, fa2
    csrr a1, fflags
    CHECK 1811, a0, 0
    CHECK 1812, a1, 0x10
    csrwi fflags, 0
    fcvt.s.h fa0, fa1
    FRES 1813, 0x7fc00000, 0
    fcvt.w.h a0, fa1, rtz
    csrr a1, fflags
    CHECK 1814, a0, 0x7fffffff
    CHECK 1815, a1, 0x10
    csrwi fflags, 0
    fmin.h fa0, fa1, fa2
    HRES 1816, 0x3c00, 0
    # the low half is a sNaN pattern, but the unboxed register reads as the quiet canonical NaN
    FLI fa1, 0x00007c01
    fmax.h fa0, fa1, fa2
    HRES 1817, 0x3c00, 0
    fsqrt.h fa0, fa1
    HRES 1818, 0x7e00, 0
    fmadd.h fa0, fa2, fa2, fa1
    HRES 1819, 0x7e00, 0
    # a boxed half is a binary32 qNaN (ffff3c00) to the F instructions
    fadd.s fa0, fa2, fa2
    FRES 1820, 0x7fc00000, 0

    # ---- fclass.h ----
    THCLASS 1900, 0x001, 0xfc00
    THCLASS 1901, 0x002, 0xbc00
    THCLASS 1902, 0x004, 0x83ff
    THCLASS 1903, 0x008, 0x8000
    THCLASS 1904, 0x010, 0x0000
    THCLASS 1905, 0x020, 0x0001
    THCLASS 1906, 0x020, 0x03ff
    THCLASS 1907, 0x040, 0x0400
    THCLASS 1908, 0x040, 0x7bff
    THCLASS 1909, 0x080, 0x7c00
    THCLASS 1910, 0x100, 0x7c01
    THCLASS 1911, 0x100, 0x7dff
    THCLASS 1912, 0x100, 0xfc01
    THCLASS 1913, 0x200, 0x7e00
    THCLASS 1914, 0x200, 0xffff
    THCLASS 1915, 0x002, 0xfbff

    # ---- feq.h, flt.h, fle.h ----
    THCMP 2000, feq.h, 1, 0, 0x3c00, 0x3c00
    THCMP 2001, feq.h, 0, 0, 0x3c00, 0x4000
    THCMP 2002, flt.h, 1, 0, 0x3c00, 0x4000
    THCMP 2003, flt.h, 0, 0, 0x4000, 0x3c00
    THCMP 2004, fle.h, 1, 0, 0x3c00, 0x3c00
    THCMP 2005, fle.h, 0, 0, 0x4000, 0x3c00
    THCMP 2006, feq.h, 1, 0, 0x0000, 0x8000
    THCMP 2007, flt.h, 0, 0, 0x8000, 0x0000
    THCMP 2008, fle.h, 1, 0, 0x8000, 0x0000
    THCMP 2009, flt.h, 1, 0, 0xfc00, 0x7c00
    THCMP 2010, flt.h, 1, 0, 0x8001, 0x0001
    THCMP 2011, feq.h, 0, 0, 0x7e00, 0x7e00
    THCMP 2012, feq.h, 0, 0x10, 0x7c01, 0x3c00
    THCMP 2013, flt.h, 0, 0x10, 0x7e00, 0x3c00
    THCMP 2014, fle.h, 0, 0x10, 0x3c00, 0x7e00
    THCMP 2015, fle.h, 0, 0x10, 0x7c01, 0x7c01
    THCMP 2016, flt.h, 1, 0, 0x03ff, 0x0400

    # ---- flh NaN-boxes, fsh stores the low 16 bits ----
    la t1, hdata
    csrwi fflags, 0
    flh fa0, 0(t1)
    HRES 2100, 0x3c00, 0
    flh fa0, 2(t1)
    HRES 2101, 0x7c01, 0
    flh fa0, 4(t1)
    fmv.x.h a0, fa0
    CHECK 2102, a0, 0xffffbc00
    addi t1, t1, 6
    flh fa0, -6(t1)
    HRES 2103, 0x3c00, 0
    flh fa0, 0(t1)
    HRES 2104, 0x1234, 0
    la t1, hbuf
    HLI fa1, 0xbc00
    fsh fa1, 2(t1)
    lw a0, 0(t1)
    CHECK 2105, a0, 0xbc002222
    lw a0, 4(t1)
    CHECK 2106, a0, 0x33334444
    # fsh of an unboxed register stores its low half as it is
    FLI fa1, 0x12347c01
    fsh fa1, 4(t1)
    lw a0, 4(t1)
    CHECK 2107, a0, 0x33337c01
    # through memory: 1 + 1 = 2
    la t1, hdata
    flh fa1, 0(t1)
    fadd.h fa0, fa1, fa1
    la t1, hbuf
    fsh fa0, 8(t1)
    lhu a0, 8(t1)
    CHECK 2108, a0, 0x4000

    # ---- illegal rounding modes ----
    HLI fa1, 0x3c00
    HLI fa2, 0x4000
    FLI fa0, 0x12345678
    csrwi frm, 5
1:  fadd.h fa0, fa1, fa2
    CHECK 2200, s4, 1
    CHECK 2201, s7, 2
    la t0, 1b
    CHECK_REG 2202, s8, t0
    fmv.x.w a0, fa0
    CHECK 2203, a0, 0x12345678
    csrwi frm, 6
1:  fcvt.h.s fa0, fa1
    CHECK 2204, s4, 2
    la t0, 1b
    CHECK_REG 2205, s8, t0
    csrwi frm, 0
    # fadd.h fa0, fa1, fa2 with rm = 5 and rm = 6
1:  .word 0x04c5d553
    CHECK 2206, s4, 3
    la t0, 1b
    CHECK_REG 2207, s8, t0
1:  .word 0x04c5e553
    CHECK 2208, s4, 4
    la t0, 1b
    CHECK_REG 2209, s8, t0
    fmv.x.w a0, fa0
    CHECK 2210, a0, 0x12345678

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
hdata: .half 0x3c00, 0x7c01, 0xbc00, 0x1234
    .align 2
hbuf: .word 0x11112222, 0x33334444, 0
