//! F and Zfh corner cases, executed as decoded instructions on a hart: NaN generation and
//! propagation, infinities, signed zeros, subnormals and underflow, every rounding mode (static and
//! dynamic), overflow per mode, float-to-integer saturation, fmin/fmax and comparisons with NaNs
//! and zeros, classification, half conversions and rounding, NaN-boxing, and reserved rounding modes.
//! Expected values follow the unprivileged spec (chapters 11 and 20) and IEEE 754.

use emulator::hart::Hart;
use emulator::isa::{cause, decode, registry, Next};
use emulator::memory::Bus;

const NV: u8 = 16;
const DZ: u8 = 8;
const OF: u8 = 4;
const UF: u8 = 2;
const NX: u8 = 1;
const RNE: u8 = 0;
const RTZ: u8 = 1;
const RDN: u8 = 2;
const RUP: u8 = 3;
const RMM: u8 = 4;
const DYN: u8 = 7;

const QNAN: u32 = 0x7fc0_0000;
const SNAN: u32 = 0x7f80_0001;
const INF: u32 = 0x7f80_0000;
const NINF: u32 = 0xff80_0000;
const ONE: u32 = 0x3f80_0000;
const TWO: u32 = 0x4000_0000;
const THREE: u32 = 0x4040_0000;
const MAX: u32 = 0x7f7f_ffff;
const MIN_NORMAL: u32 = 0x0080_0000;
const MIN_SUB: u32 = 0x0000_0001;
const HALF: u32 = 0x3f00_0000;
const NEG: u32 = 0x8000_0000;

/// A boxed half.
const fn h(v: u16) -> u32 {
    0xffff_0000 | v as u32
}

/// Encode `name` (an OP-FP or fused multiply-add row) from the encoding table, filling the fields
/// its mask leaves free: rd = 10, rs1 = 11, rs2 = 12, rs3 = 13 (both register files), and the
/// rounding mode.
fn encode(name: &str, rm: u8) -> u32 {
    let e = registry()
        .rows
        .iter()
        .find(|e| e.name == name)
        .unwrap_or_else(|| panic!("no row {name}"));
    let mut w = e.matches;
    for (shift, width, v) in [
        (7, 5, 10),
        (15, 5, 11),
        (20, 5, 12),
        (27, 5, 13),
        (12, 3, rm as u32),
    ] {
        let field = ((1u32 << width) - 1) << shift;
        if e.mask & field == 0 {
            w |= v << shift;
        }
    }
    w
}

struct Cpu {
    h: Hart,
    bus: Bus,
}

impl Cpu {
    fn new() -> Cpu {
        Cpu {
            h: Hart::new(0, 0),
            bus: Bus::gap9(0),
        }
    }

    /// Execute `name` with float operands f11, f12, f13 and integer operand x11; clears `fflags`
    /// first.
    fn exec(&mut self, name: &str, rm: u8, ops: &[u32], x: u32) -> Next {
        for (k, &v) in ops.iter().enumerate() {
            self.h.f[11 + k] = v;
        }
        self.h.x[11] = x;
        self.h.fflags = 0;
        let word = encode(name, rm);
        let i = decode(word).unwrap_or_else(|| panic!("{name}: {word:#010x} does not decode"));
        assert_eq!(i.encoding().unwrap().name, name);
        (i.exec)(&mut self.h, &i, &mut self.bus)
    }

    /// A float result (f10) and the flags.
    fn f(&mut self, name: &str, rm: u8, ops: &[u32]) -> (u32, u8) {
        assert_eq!(self.exec(name, rm, ops, 0), Next::Seq, "{name}");
        (self.h.f[10], self.h.fflags)
    }

    /// An integer result (x10) and the flags.
    fn x(&mut self, name: &str, rm: u8, ops: &[u32]) -> (u32, u8) {
        assert_eq!(self.exec(name, rm, ops, 0), Next::Seq, "{name}");
        (self.h.x[10], self.h.fflags)
    }

    /// A float result from an integer operand.
    fn fx(&mut self, name: &str, rm: u8, x: u32) -> (u32, u8) {
        assert_eq!(self.exec(name, rm, &[], x), Next::Seq, "{name}");
        (self.h.f[10], self.h.fflags)
    }
}

/// `f32` bits of a value.
fn s(v: f32) -> u32 {
    v.to_bits()
}

#[test]
fn nan_results_are_canonical_and_snan_raises_invalid() {
    let mut c = Cpu::new();
    assert_eq!(c.f("fadd.s", RNE, &[0x7fc1_2345, ONE]), (QNAN, 0));
    assert_eq!(c.f("fadd.s", RNE, &[0xffc0_0000, ONE]), (QNAN, 0));
    assert_eq!(c.f("fadd.s", RNE, &[ONE, SNAN]), (QNAN, NV));
    assert_eq!(c.f("fmul.s", RNE, &[SNAN | NEG, QNAN]), (QNAN, NV));
    assert_eq!(c.f("fsub.s", RNE, &[INF, INF]), (QNAN, NV));
    assert_eq!(c.f("fadd.s", RNE, &[INF, NINF]), (QNAN, NV));
    assert_eq!(c.f("fmul.s", RNE, &[0, NINF]), (QNAN, NV));
    assert_eq!(c.f("fdiv.s", RNE, &[0, NEG]), (QNAN, NV));
    assert_eq!(c.f("fdiv.s", RNE, &[INF, NINF]), (QNAN, NV));
    assert_eq!(c.f("fsqrt.s", RNE, &[s(-1.0)]), (QNAN, NV));
    assert_eq!(c.f("fsqrt.s", RNE, &[NINF]), (QNAN, NV));
    assert_eq!(c.f("fsqrt.s", RNE, &[SNAN]), (QNAN, NV));
    assert_eq!(c.f("fsqrt.s", RNE, &[0xffc0_0001]), (QNAN, 0));
    // Half NaNs.
    assert_eq!(c.f("fadd.h", RNE, &[h(0x7e01), h(0x3c00)]), (h(0x7e00), 0));
    assert_eq!(c.f("fmul.h", RNE, &[h(0x7c01), h(0x3c00)]), (h(0x7e00), NV));
    assert_eq!(c.f("fsqrt.h", RNE, &[h(0xbc00)]), (h(0x7e00), NV));
    // Sign injection does not canonicalize and raises nothing.
    assert_eq!(c.f("fsgnjn.s", RNE, &[SNAN, 0]), (SNAN | NEG, 0));
    assert_eq!(
        c.f("fsgnjx.h", RNE, &[h(0xfc01), h(0x8000)]),
        (h(0x7c01), 0)
    );
}

#[test]
fn fused_multiply_add_special_cases() {
    let mut c = Cpu::new();
    // ∞ × 0 + qNaN raises NV (RISC-V requires it), with either operand order.
    assert_eq!(c.f("fmadd.s", RNE, &[INF, 0, QNAN]), (QNAN, NV));
    assert_eq!(c.f("fmadd.s", RNE, &[NEG, NINF, 0xffc0_1234]), (QNAN, NV));
    assert_eq!(
        c.f("fmadd.h", RNE, &[h(0x7c00), h(0), h(0x7e00)]),
        (h(0x7e00), NV)
    );
    // NaN operands otherwise: NV only for signaling ones.
    assert_eq!(c.f("fmadd.s", RNE, &[ONE, ONE, QNAN]), (QNAN, 0));
    assert_eq!(c.f("fmadd.s", RNE, &[QNAN, ONE, SNAN]), (QNAN, NV));
    assert_eq!(c.f("fmsub.s", RNE, &[INF, ONE, INF]), (QNAN, NV));
    assert_eq!(c.f("fnmadd.s", RNE, &[INF, ONE, NINF]), (QNAN, NV)); // −∞ + ∞
    assert_eq!(c.f("fnmsub.s", RNE, &[INF, TWO, ONE]), (NINF, 0));
    assert_eq!(c.f("fmadd.s", RNE, &[TWO, THREE, NINF]), (NINF, 0));
    // The four variants on finite values: 2×3 ± 1.
    assert_eq!(c.f("fmadd.s", RNE, &[TWO, THREE, ONE]), (s(7.0), 0));
    assert_eq!(c.f("fmsub.s", RNE, &[TWO, THREE, ONE]), (s(5.0), 0));
    assert_eq!(c.f("fnmsub.s", RNE, &[TWO, THREE, ONE]), (s(-5.0), 0));
    assert_eq!(c.f("fnmadd.s", RNE, &[TWO, THREE, ONE]), (s(-7.0), 0));
    // One rounding: (1 + 2^-23)(1 - 2^-23) - 1 = -2^-46 exactly (a separate rounding gives 0).
    assert_eq!(
        c.f("fmsub.s", RNE, &[0x3f80_0001, 0x3f7f_fffe, ONE]),
        (0xa880_0000, 0)
    );
    // Exact zero sums: +0 except in RDN; the RISC-V negations apply to the product and addend.
    assert_eq!(c.f("fmadd.s", RNE, &[ONE, ONE, s(-1.0)]), (0, 0));
    assert_eq!(c.f("fmadd.s", RDN, &[ONE, ONE, s(-1.0)]), (NEG, 0));
    assert_eq!(c.f("fnmadd.s", RNE, &[ONE, ONE, s(-1.0)]), (0, 0));
    assert_eq!(c.f("fmadd.s", RNE, &[0, NEG | ONE, 0]), (0, 0)); // −0 + +0
    assert_eq!(c.f("fmadd.s", RDN, &[0, NEG | ONE, 0]), (NEG, 0));
    assert_eq!(c.f("fmadd.s", RNE, &[0, NEG | ONE, NEG]), (NEG, 0)); // −0 + −0
    assert_eq!(c.f("fnmsub.s", RNE, &[0, ONE, 0]), (0, 0)); // −(+0) + +0
    assert_eq!(c.f("fnmadd.s", RNE, &[0, ONE, 0]), (NEG, 0)); // −(+0) − +0
}

#[test]
fn infinities_and_signed_zeros() {
    let mut c = Cpu::new();
    assert_eq!(c.f("fadd.s", RNE, &[INF, MAX]), (INF, 0));
    assert_eq!(c.f("fmul.s", RNE, &[INF, s(-2.0)]), (NINF, 0));
    assert_eq!(c.f("fdiv.s", RNE, &[ONE, NINF]), (NEG, 0));
    assert_eq!(c.f("fdiv.s", RNE, &[NINF, ONE]), (NINF, 0));
    assert_eq!(c.f("fdiv.s", RNE, &[INF, 0]), (INF, 0)); // ∞ ÷ 0 is exact
    assert_eq!(c.f("fdiv.s", RNE, &[ONE, 0]), (INF, DZ));
    assert_eq!(c.f("fdiv.s", RNE, &[s(-1.0), 0]), (NINF, DZ));
    assert_eq!(c.f("fdiv.s", RNE, &[ONE, NEG]), (NINF, DZ));
    assert_eq!(c.f("fdiv.h", RNE, &[h(0x3c00), h(0x8000)]), (h(0xfc00), DZ));
    assert_eq!(c.f("fsqrt.s", RNE, &[INF]), (INF, 0));
    assert_eq!(c.f("fsqrt.s", RNE, &[NEG]), (NEG, 0));
    assert_eq!(c.f("fsqrt.h", RNE, &[h(0x8000)]), (h(0x8000), 0));
    for rm in [RNE, RTZ, RUP, RMM] {
        assert_eq!(c.f("fadd.s", rm, &[0, NEG]), (0, 0), "rm {rm}");
        assert_eq!(c.f("fsub.s", rm, &[ONE, ONE]), (0, 0), "rm {rm}");
        assert_eq!(c.f("fsub.h", rm, &[h(0x3c00), h(0x3c00)]), (h(0), 0));
    }
    assert_eq!(c.f("fadd.s", RDN, &[0, NEG]), (NEG, 0));
    assert_eq!(c.f("fsub.s", RDN, &[ONE, ONE]), (NEG, 0));
    assert_eq!(c.f("fsub.h", RDN, &[h(0x3c00), h(0x3c00)]), (h(0x8000), 0));
    assert_eq!(c.f("fadd.s", RNE, &[NEG, NEG]), (NEG, 0));
    assert_eq!(c.f("fmul.s", RNE, &[NEG, s(5.0)]), (NEG, 0));
    assert_eq!(c.f("fdiv.s", RNE, &[0, s(-5.0)]), (NEG, 0));
}

#[test]
fn subnormals_and_underflow() {
    let mut c = Cpu::new();
    // Exact subnormal results raise nothing.
    assert_eq!(c.f("fmul.s", RNE, &[MIN_NORMAL, HALF]), (0x0040_0000, 0));
    assert_eq!(c.f("fadd.s", RNE, &[MIN_SUB, MIN_SUB]), (2, 0));
    assert_eq!(c.f("fadd.s", RNE, &[0x007f_ffff, MIN_SUB]), (MIN_NORMAL, 0));
    assert_eq!(c.f("fsub.s", RNE, &[MIN_NORMAL, MIN_SUB]), (0x007f_ffff, 0));
    // Half the smallest subnormal: a tie, to even (zero) in RNE; UF and NX in every mode.
    assert_eq!(c.f("fmul.s", RNE, &[MIN_SUB, HALF]), (0, UF | NX));
    assert_eq!(c.f("fmul.s", RMM, &[MIN_SUB, HALF]), (MIN_SUB, UF | NX));
    assert_eq!(c.f("fmul.s", RUP, &[MIN_SUB, HALF]), (MIN_SUB, UF | NX));
    assert_eq!(c.f("fmul.s", RDN, &[MIN_SUB, HALF]), (0, UF | NX));
    assert_eq!(
        c.f("fmul.s", RDN, &[MIN_SUB | NEG, HALF]),
        (MIN_SUB | NEG, UF | NX)
    );
    // 1.5 × smallest subnormal: a tie between 1 and 2 units, to even.
    assert_eq!(c.f("fmul.s", RNE, &[MIN_SUB, 0x3fc0_0000]), (2, UF | NX));
    // Tininess after rounding. 2^-126 (1 - 2^-24) = 0x7fffff.8 subnormal units: RNE ties to even,
    // the smallest normal; rounded to 24 bits with an unbounded exponent it is exact and below
    // 2^-126, so it is tiny: UF.
    assert_eq!(
        c.f("fmul.s", RNE, &[MIN_NORMAL, 0x3f7f_ffff]),
        (MIN_NORMAL, UF | NX)
    );
    assert_eq!(
        c.f("fmul.s", RNE, &[0x0100_0000, 0x3eff_ffff]),
        (MIN_NORMAL, UF | NX)
    );
    assert_eq!(
        c.f("fmadd.s", RNE, &[0x3f7f_ffff, MIN_NORMAL, 0]),
        (MIN_NORMAL, UF | NX)
    );
    // (1 + 2^-23) × 0x007fffff = 2^-126 − 2^-172: rounds up to 2^-126 with 24 bits too, so it is
    // not tiny in RNE and RUP (NX only), but tiny in RTZ.
    assert_eq!(
        c.f("fmul.s", RNE, &[0x3f80_0001, 0x007f_ffff]),
        (MIN_NORMAL, NX)
    );
    assert_eq!(
        c.f("fmul.s", RUP, &[0x3f80_0001, 0x007f_ffff]),
        (MIN_NORMAL, NX)
    );
    assert_eq!(
        c.f("fmul.s", RTZ, &[0x3f80_0001, 0x007f_ffff]),
        (0x007f_ffff, UF | NX)
    );
    // 2^-126 ÷ (1 + 2^-23) = 0x7fffff.ffffff.. units: RUP reaches 2^-126, but the 24-bit RUP
    // rounding stays below it: tiny.
    assert_eq!(
        c.f("fdiv.s", RNE, &[MIN_NORMAL, 0x3f80_0001]),
        (0x007f_ffff, UF | NX)
    );
    assert_eq!(
        c.f("fdiv.s", RUP, &[MIN_NORMAL, 0x3f80_0001]),
        (MIN_NORMAL, UF | NX)
    );
    assert_eq!(c.f("fadd.s", RNE, &[0x007f_ffff, 0]), (0x007f_ffff, 0));
    // Halves.
    assert_eq!(c.f("fmul.h", RNE, &[h(0x0001), h(0x3800)]), (h(0), UF | NX));
    assert_eq!(c.f("fmul.h", RUP, &[h(0x0001), h(0x3800)]), (h(1), UF | NX));
    assert_eq!(c.f("fadd.h", RNE, &[h(0x03ff), h(0x0001)]), (h(0x0400), 0));
    assert_eq!(c.f("fmul.h", RNE, &[h(0x0400), h(0x3800)]), (h(0x0200), 0));
}

#[test]
fn rounding_modes_one_third_ties_and_overflow() {
    let mut c = Cpu::new();
    let third = [
        (RNE, 0x3eaa_aaab),
        (RTZ, 0x3eaa_aaaa),
        (RDN, 0x3eaa_aaaa),
        (RUP, 0x3eaa_aaab),
        (RMM, 0x3eaa_aaab),
    ];
    for (rm, want) in third {
        assert_eq!(c.f("fdiv.s", rm, &[ONE, THREE]), (want, NX), "1/3 rm {rm}");
    }
    let neg_third = [
        (RNE, 0xbeaa_aaab),
        (RTZ, 0xbeaa_aaaa),
        (RDN, 0xbeaa_aaab),
        (RUP, 0xbeaa_aaaa),
        (RMM, 0xbeaa_aaab),
    ];
    for (rm, want) in neg_third {
        assert_eq!(
            c.f("fdiv.s", rm, &[ONE | NEG, THREE]),
            (want, NX),
            "-1/3 rm {rm}"
        );
    }
    // Dynamic mode from frm.
    for (rm, want) in third {
        c.h.frm = rm;
        assert_eq!(
            c.f("fdiv.s", DYN, &[ONE, THREE]),
            (want, NX),
            "1/3 frm {rm}"
        );
    }
    c.h.frm = 0;
    // Ties: 1 + 2^-24 lies halfway between 1 and 1 + 2^-23 (odd); 1 + 3×2^-24 between 1 + 2^-23
    // (odd) and 1 + 2^-22 (even).
    let tie_lo = [
        (RNE, ONE),
        (RTZ, ONE),
        (RDN, ONE),
        (RUP, ONE + 1),
        (RMM, ONE + 1),
    ];
    for (rm, want) in tie_lo {
        assert_eq!(
            c.f("fadd.s", rm, &[ONE, 0x3380_0000]),
            (want, NX),
            "tie rm {rm}"
        );
    }
    let tie_hi = [
        (RNE, ONE + 2),
        (RTZ, ONE + 1),
        (RDN, ONE + 1),
        (RUP, ONE + 2),
        (RMM, ONE + 2),
    ];
    for (rm, want) in tie_hi {
        assert_eq!(
            c.f("fadd.s", rm, &[ONE + 1, 0x3380_0000]),
            (want, NX),
            "tie rm {rm}"
        );
    }
    // Overflow: ∞ or the largest finite number depending on the mode and sign.
    let over = [
        (RNE, INF, NINF),
        (RTZ, MAX, MAX | NEG),
        (RDN, MAX, NINF),
        (RUP, INF, MAX | NEG),
        (RMM, INF, NINF),
    ];
    for (rm, pos, neg) in over {
        assert_eq!(
            c.f("fmul.s", rm, &[MAX, TWO]),
            (pos, OF | NX),
            "overflow rm {rm}"
        );
        assert_eq!(
            c.f("fmul.s", rm, &[MAX | NEG, TWO]),
            (neg, OF | NX),
            "overflow rm {rm}"
        );
    }
    let over_h = [
        (RNE, 0x7c00, 0xfc00),
        (RTZ, 0x7bff, 0xfbff),
        (RDN, 0x7bff, 0xfc00),
        (RUP, 0x7c00, 0xfbff),
        (RMM, 0x7c00, 0xfc00),
    ];
    for (rm, pos, neg) in over_h {
        assert_eq!(
            c.f("fadd.h", rm, &[h(0x7bff), h(0x7bff)]),
            (h(pos), OF | NX),
            "rm {rm}"
        );
        assert_eq!(
            c.f("fadd.h", rm, &[h(0xfbff), h(0xfbff)]),
            (h(neg), OF | NX),
            "rm {rm}"
        );
    }
    // MAX + half an ulp of MAX is a tie that rounds (to even) to 2^128: overflow in RNE.
    assert_eq!(c.f("fadd.s", RNE, &[MAX, 0x7300_0000]), (INF, OF | NX));
    // Less than half an ulp: MAX, inexact, no overflow.
    assert_eq!(c.f("fadd.s", RNE, &[MAX, 0x72ff_ffff]), (MAX, NX));
}

#[test]
fn reserved_rounding_modes_are_illegal() {
    let mut c = Cpu::new();
    let ill = |w: u32| {
        Next::Trap(emulator::isa::Exception {
            cause: cause::ILLEGAL_INSTRUCTION,
            tval: w,
        })
    };
    for name in [
        "fadd.s",
        "fdiv.s",
        "fsqrt.s",
        "fmadd.s",
        "fcvt.w.s",
        "fcvt.s.wu",
        "fmul.h",
        "fcvt.s.h",
        "fcvt.h.s",
        "fnmadd.h",
    ] {
        // A reserved static rounding mode is an illegal encoding (as LLVM decodes it too): it
        // does not decode, so fetching it raises illegal instruction with the word in mtval.
        for rm in [5, 6] {
            assert!(decode(encode(name, rm)).is_none(), "{name} rm {rm}");
        }
        for frm in [5, 6, 7] {
            c.h.frm = frm;
            assert_eq!(
                c.exec(name, DYN, &[ONE, ONE, ONE], 0),
                ill(encode(name, DYN)),
                "{name} frm {frm}"
            );
        }
        c.h.frm = RNE;
        assert_eq!(c.exec(name, DYN, &[ONE, ONE, ONE], 0), Next::Seq, "{name}");
    }
    // Instructions without a rounding mode ignore frm.
    c.h.frm = 5;
    assert_eq!(c.f("fsgnj.s", RNE, &[ONE, NEG]), (ONE | NEG, 0));
    assert_eq!(c.x("feq.s", RNE, &[ONE, ONE]), (1, 0));
}

#[test]
fn float_to_integer_saturation() {
    let mut c = Cpu::new();
    let w = |c: &mut Cpu, a: u32, rm| c.x("fcvt.w.s", rm, &[a]);
    let wu = |c: &mut Cpu, a: u32, rm| c.x("fcvt.wu.s", rm, &[a]);
    assert_eq!(w(&mut c, s(3e9), RNE), (0x7fff_ffff, NV));
    assert_eq!(w(&mut c, s(-3e9), RNE), (0x8000_0000, NV));
    assert_eq!(w(&mut c, s(-2147483648.0), RNE), (0x8000_0000, 0));
    assert_eq!(w(&mut c, s(2147483520.0), RNE), (2147483520, 0));
    assert_eq!(w(&mut c, INF, RTZ), (0x7fff_ffff, NV));
    assert_eq!(w(&mut c, NINF, RTZ), (0x8000_0000, NV));
    assert_eq!(w(&mut c, QNAN, RTZ), (0x7fff_ffff, NV));
    assert_eq!(w(&mut c, SNAN | NEG, RTZ), (0x7fff_ffff, NV));
    assert_eq!(wu(&mut c, QNAN | NEG, RTZ), (u32::MAX, NV));
    assert_eq!(wu(&mut c, NINF, RTZ), (0, NV));
    assert_eq!(wu(&mut c, s(-1.0), RTZ), (0, NV));
    assert_eq!(wu(&mut c, s(-0.5), RTZ), (0, NX));
    assert_eq!(wu(&mut c, s(-0.5), RDN), (0, NV));
    assert_eq!(wu(&mut c, NEG, RNE), (0, 0));
    assert_eq!(wu(&mut c, s(4294967296.0), RNE), (u32::MAX, NV));
    assert_eq!(wu(&mut c, s(4294967040.0), RNE), (4294967040, 0));
    // Rounding to an integer in every mode.
    let cases: [(f32, [i32; 5]); 6] = [
        (1.5, [2, 1, 1, 2, 2]),
        (2.5, [2, 2, 2, 3, 3]),
        (-2.5, [-2, -2, -3, -2, -3]),
        (-0.2, [0, 0, -1, 0, 0]),
        (0.7, [1, 0, 0, 1, 1]),
        (1e-40, [0, 0, 0, 1, 0]),
    ];
    for (v, want) in cases {
        for (rm, want) in [RNE, RTZ, RDN, RUP, RMM].into_iter().zip(want) {
            assert_eq!(
                w(&mut c, s(v), rm),
                (want as u32, NX),
                "fcvt.w.s {v} rm {rm}"
            );
        }
    }
    // Dynamic mode.
    c.h.frm = RUP;
    assert_eq!(w(&mut c, s(1.25), DYN), (2, NX));
    c.h.frm = RNE;
    // Halves.
    assert_eq!(c.x("fcvt.w.h", RNE, &[h(0x7bff)]), (65504, 0));
    assert_eq!(c.x("fcvt.w.h", RNE, &[h(0xfbff)]), ((-65504i32) as u32, 0));
    assert_eq!(c.x("fcvt.w.h", RNE, &[h(0x7c00)]), (0x7fff_ffff, NV));
    assert_eq!(c.x("fcvt.w.h", RNE, &[h(0x7e00)]), (0x7fff_ffff, NV));
    assert_eq!(c.x("fcvt.wu.h", RNE, &[h(0xfc00)]), (0, NV));
    assert_eq!(c.x("fcvt.wu.h", RMM, &[h(0x3800)]), (1, NX)); // 0.5
    assert_eq!(c.x("fcvt.wu.h", RNE, &[h(0x3800)]), (0, NX));
    // An unboxed half reads as NaN.
    assert_eq!(c.x("fcvt.w.h", RNE, &[0x0000_3c00]), (0x7fff_ffff, NV));
}

#[test]
fn integer_to_float() {
    let mut c = Cpu::new();
    assert_eq!(c.fx("fcvt.s.w", RNE, 0), (0, 0));
    assert_eq!(c.fx("fcvt.s.w", RNE, (-1i32) as u32), (s(-1.0), 0));
    assert_eq!(c.fx("fcvt.s.wu", RNE, u32::MAX), (s(4294967296.0), NX));
    assert_eq!(c.fx("fcvt.s.wu", RTZ, u32::MAX), (0x4f7f_ffff, NX));
    assert_eq!(c.fx("fcvt.s.w", RNE, 16_777_217), (s(16777216.0), NX)); // tie to even
    assert_eq!(c.fx("fcvt.s.w", RUP, 16_777_217), (s(16777218.0), NX));
    assert_eq!(c.fx("fcvt.s.w", RMM, 16_777_217), (s(16777218.0), NX));
    assert_eq!(c.fx("fcvt.s.w", RNE, 0x8000_0000), (s(-2147483648.0), 0));
    assert_eq!(
        c.fx("fcvt.s.w", RDN, (-16_777_217i32) as u32),
        (s(-16777218.0), NX)
    );
    // Halves: 65519 rounds down, 65520 is the midpoint to 65536 (overflow in RNE).
    assert_eq!(c.fx("fcvt.h.w", RNE, 65519), (h(0x7bff), NX));
    assert_eq!(c.fx("fcvt.h.w", RNE, 65520), (h(0x7c00), OF | NX));
    // RTZ rounds 65520 to 65504 even with an unbounded exponent: no overflow.
    assert_eq!(c.fx("fcvt.h.w", RTZ, 65520), (h(0x7bff), NX));
    assert_eq!(c.fx("fcvt.h.w", RTZ, 65536), (h(0x7bff), OF | NX));
    assert_eq!(c.fx("fcvt.h.wu", RNE, u32::MAX), (h(0x7c00), OF | NX));
    assert_eq!(c.fx("fcvt.h.w", RNE, (-2049i32) as u32), (h(0xe800), NX));
    assert_eq!(c.fx("fcvt.h.w", RNE, 2051), (h(0x6802), NX));
    assert_eq!(c.fx("fcvt.h.wu", RNE, 0), (h(0), 0));
}

#[test]
fn min_max_compare_and_classify() {
    let mut c = Cpu::new();
    assert_eq!(c.f("fmin.s", RNE, &[NEG, 0]), (NEG, 0));
    assert_eq!(c.f("fmin.s", RNE, &[0, NEG]), (NEG, 0));
    assert_eq!(c.f("fmax.s", RNE, &[NEG, 0]), (0, 0));
    assert_eq!(c.f("fmax.s", RNE, &[0, NEG]), (0, 0));
    assert_eq!(c.f("fmin.s", RNE, &[QNAN, s(-3.0)]), (s(-3.0), 0));
    assert_eq!(c.f("fmax.s", RNE, &[s(-3.0), 0xffc0_0001]), (s(-3.0), 0));
    assert_eq!(c.f("fmin.s", RNE, &[SNAN, ONE]), (ONE, NV));
    assert_eq!(c.f("fmax.s", RNE, &[ONE, SNAN]), (ONE, NV));
    assert_eq!(c.f("fmin.s", RNE, &[0x7fc0_0001, QNAN | NEG]), (QNAN, 0));
    assert_eq!(c.f("fmax.s", RNE, &[SNAN, QNAN]), (QNAN, NV));
    assert_eq!(c.f("fmin.s", RNE, &[NINF, MAX]), (NINF, 0));
    assert_eq!(c.f("fmax.s", RNE, &[s(-2.0), s(-1.0)]), (s(-1.0), 0));
    assert_eq!(
        c.f("fmin.s", RNE, &[MIN_SUB, MIN_SUB | NEG]),
        (MIN_SUB | NEG, 0)
    );
    assert_eq!(c.f("fmin.h", RNE, &[h(0x8000), h(0)]), (h(0x8000), 0));
    assert_eq!(c.f("fmax.h", RNE, &[h(0x7d00), h(0x3c00)]), (h(0x3c00), NV));
    // An unboxed operand is the canonical (quiet) NaN: the other operand, no flag.
    assert_eq!(
        c.f("fmin.h", RNE, &[0x0000_3c00, h(0x4000)]),
        (h(0x4000), 0)
    );
    assert_eq!(
        c.f("fmax.h", RNE, &[0x0000_3c00, 0x7fff_0000]),
        (h(0x7e00), 0)
    );

    assert_eq!(c.x("feq.s", RNE, &[NEG, 0]), (1, 0));
    assert_eq!(c.x("flt.s", RNE, &[NEG, 0]), (0, 0));
    assert_eq!(c.x("fle.s", RNE, &[0, NEG]), (1, 0));
    assert_eq!(c.x("flt.s", RNE, &[s(-2.0), s(-1.0)]), (1, 0));
    assert_eq!(c.x("fle.s", RNE, &[ONE, ONE]), (1, 0));
    assert_eq!(c.x("flt.s", RNE, &[ONE, ONE]), (0, 0));
    assert_eq!(c.x("feq.s", RNE, &[QNAN, QNAN]), (0, 0));
    assert_eq!(c.x("feq.s", RNE, &[SNAN, ONE]), (0, NV));
    assert_eq!(c.x("flt.s", RNE, &[QNAN, ONE]), (0, NV));
    assert_eq!(c.x("fle.s", RNE, &[ONE, QNAN]), (0, NV));
    assert_eq!(c.x("flt.s", RNE, &[NINF, INF]), (1, 0));
    assert_eq!(c.x("feq.h", RNE, &[h(0x8000), h(0)]), (1, 0));
    assert_eq!(c.x("flt.h", RNE, &[h(0xbc00), h(0x3c00)]), (1, 0));
    assert_eq!(c.x("fle.h", RNE, &[h(0x7e00), h(0x3c00)]), (0, NV));
    assert_eq!(c.x("feq.h", RNE, &[h(0x7c01), h(0x3c00)]), (0, NV));
    assert_eq!(c.x("feq.h", RNE, &[0x3c00, 0x3c00]), (0, 0)); // unboxed: quiet NaNs

    let class_s = [NINF, s(-1.0), 0x8000_0001, NEG, 0, 1, ONE, INF, SNAN, QNAN];
    for (bit, v) in class_s.into_iter().enumerate() {
        assert_eq!(c.x("fclass.s", RNE, &[v]), (1 << bit, 0), "fclass.s {v:#x}");
    }
    let class_h = [
        0xfc00, 0xbc00, 0x8001, 0x8000, 0, 1, 0x3c00, 0x7c00, 0x7c01, 0x7e00,
    ];
    for (bit, v) in class_h.into_iter().enumerate() {
        assert_eq!(
            c.x("fclass.h", RNE, &[h(v)]),
            (1 << bit, 0),
            "fclass.h {v:#x}"
        );
    }
    assert_eq!(c.x("fclass.h", RNE, &[0x0000_0001]), (1 << 9, 0)); // unboxed
}

#[test]
fn half_conversions() {
    let mut c = Cpu::new();
    // binary32 to binary16: 1 + 2^-11 is a tie between 1 and 1 + 2^-10.
    let tie = [
        (RNE, 0x3c00),
        (RTZ, 0x3c00),
        (RDN, 0x3c00),
        (RUP, 0x3c01),
        (RMM, 0x3c01),
    ];
    for (rm, want) in tie {
        assert_eq!(
            c.f("fcvt.h.s", rm, &[0x3f80_1000]),
            (h(want), NX),
            "rm {rm}"
        );
    }
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x3f80_1001]), (h(0x3c01), NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[s(65520.0)]), (h(0x7c00), OF | NX));
    assert_eq!(c.f("fcvt.h.s", RTZ, &[s(65520.0)]), (h(0x7bff), NX));
    assert_eq!(c.f("fcvt.h.s", RTZ, &[s(65536.0)]), (h(0x7bff), OF | NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[s(65519.0)]), (h(0x7bff), NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[s(-1e10)]), (h(0xfc00), OF | NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[INF]), (h(0x7c00), 0));
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x3380_0000]), (h(0x0001), 0)); // 2^-24 exact
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x3300_0000]), (h(0), UF | NX)); // 2^-25: tie to 0
    assert_eq!(c.f("fcvt.h.s", RUP, &[0x3300_0000]), (h(1), UF | NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x3300_0001]), (h(1), UF | NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[MIN_SUB]), (h(0), UF | NX));
    assert_eq!(c.f("fcvt.h.s", RDN, &[MIN_SUB | NEG]), (h(0x8001), UF | NX));
    // 2^-14 − 2^-26 rounds to the smallest normal; rounded to 11 bits with an unbounded exponent it
    // is 2^-14 as well (a tie, to even): not tiny. 2^-14 − 2^-25 is exact with 11 bits: tiny.
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x387f_f000]), (h(0x0400), NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[0x387f_e000]), (h(0x0400), UF | NX));
    assert_eq!(c.f("fcvt.h.s", RNE, &[SNAN]), (h(0x7e00), NV));
    assert_eq!(c.f("fcvt.h.s", RNE, &[QNAN | NEG | 5]), (h(0x7e00), 0));
    // binary16 to binary32 is exact.
    assert_eq!(c.f("fcvt.s.h", RNE, &[h(0x0001)]), (0x3380_0000, 0));
    assert_eq!(c.f("fcvt.s.h", RTZ, &[h(0x7bff)]), (s(65504.0), 0));
    assert_eq!(c.f("fcvt.s.h", RNE, &[h(0xfc00)]), (NINF, 0));
    assert_eq!(c.f("fcvt.s.h", RNE, &[h(0x7c01)]), (QNAN, NV));
    assert_eq!(c.f("fcvt.s.h", RNE, &[h(0xfe01)]), (QNAN, 0));
    assert_eq!(c.f("fcvt.s.h", RNE, &[0x7fff_3c00]), (QNAN, 0)); // unboxed
}

#[test]
fn half_arithmetic_rounds_once_in_half_precision() {
    let mut c = Cpu::new();
    let third = [
        (RNE, 0x3555),
        (RTZ, 0x3555),
        (RDN, 0x3555),
        (RUP, 0x3556),
        (RMM, 0x3555),
    ];
    for (rm, want) in third {
        assert_eq!(
            c.f("fdiv.h", rm, &[h(0x3c00), h(0x4200)]),
            (h(want), NX),
            "rm {rm}"
        );
    }
    let tie = [
        (RNE, 0x3c00),
        (RTZ, 0x3c00),
        (RDN, 0x3c00),
        (RUP, 0x3c01),
        (RMM, 0x3c01),
    ];
    for (rm, want) in tie {
        assert_eq!(
            c.f("fadd.h", rm, &[h(0x3c00), h(0x1000)]),
            (h(want), NX),
            "rm {rm}"
        );
    }
    assert_eq!(c.f("fsqrt.h", RNE, &[h(0x4000)]), (h(0x3da8), NX));
    assert_eq!(c.f("fsqrt.h", RNE, &[h(0x4400)]), (h(0x4000), 0));
    assert_eq!(c.f("fmul.h", RNE, &[h(0x3c01), h(0x3c01)]), (h(0x3c02), NX));
    // c − a×b = 1 + 2^-10 − (1.26171875)(2^-11 × 1.9794921875) is just below the tie between
    // 1 − 2^-11 and 1; a binary32 intermediate would round it onto the tie and then to 1 (even).
    assert_eq!(
        c.f("fnmsub.h", RNE, &[h(0x3d0c), h(0x13ed), h(0x3c01)]),
        (h(0x3bff), NX)
    );
}

#[test]
fn nan_boxing_and_transfers() {
    let mut c = Cpu::new();
    // Unboxed operands read as the canonical half NaN.
    assert_eq!(
        c.f("fadd.h", RNE, &[0x0000_3c00, h(0x3c00)]),
        (h(0x7e00), 0)
    );
    assert_eq!(
        c.f("fsgnj.h", RNE, &[0xfffe_3c00, h(0x8000)]),
        (h(0xfe00), 0)
    );
    assert_eq!(
        c.f("fsgnj.h", RNE, &[h(0x3c00), 0x7fff_8000]),
        (h(0x3c00), 0)
    ); // NaN's sign: +
    assert_eq!(
        c.f("fmadd.h", RNE, &[h(0x3c00), h(0x3c00), 0x3c00]),
        (h(0x7e00), 0)
    );
    // fmv.x.h moves the low 16 bits, sign-extended, boxed or not; fmv.h.x boxes.
    assert_eq!(c.x("fmv.x.h", RNE, &[h(0x8001)]), (0xffff_8001, 0));
    assert_eq!(c.x("fmv.x.h", RNE, &[0x1234_7001]), (0x0000_7001, 0));
    assert_eq!(c.fx("fmv.h.x", RNE, 0x1234_5678), (h(0x5678), 0));
    assert_eq!(c.x("fmv.x.w", RNE, &[SNAN]), (SNAN, 0));
    assert_eq!(c.fx("fmv.w.x", RNE, SNAN | NEG), (SNAN | NEG, 0));
    // flh boxes; fsh stores the low 16 bits; flw/fsw move 32 bits unchanged.
    let base = 0x1000_0000u32; // cluster L1 / TCDM in the GAP9 map
    c.h.x[11] = base;
    c.h.f[12] = 0x1234_abcd; // not a boxed half
                             // fsh fa2, 0(a1) and flh fa0, 0(a1)
    let fsh = decode((12 << 20) | (11 << 15) | (1 << 12) | 0x27).unwrap();
    if (fsh.exec)(&mut c.h, &fsh, &mut c.bus) == Next::Seq {
        assert_eq!(c.bus.load(base, 2).unwrap(), 0xabcd);
        let flh = decode((11 << 15) | (1 << 12) | (10 << 7) | 0x07).unwrap();
        assert_eq!((flh.exec)(&mut c.h, &flh, &mut c.bus), Next::Seq);
        assert_eq!(c.h.f[10], 0xffff_abcd);
    } else {
        panic!("no RAM at {base:#x} for the transfer test");
    }
}

#[test]
fn flags_accrue_and_mark_state_dirty() {
    let mut c = Cpu::new();
    c.h.fflags = 0;
    c.h.f[11] = ONE;
    c.h.f[12] = THREE;
    let div = decode(encode("fdiv.s", RNE)).unwrap();
    // FS = Off: the float state is not accessible, the instruction is illegal and writes nothing.
    c.h.mstatus &= !(3 << 13);
    let f10 = c.h.f[10];
    assert_eq!(
        (div.exec)(&mut c.h, &div, &mut c.bus),
        Next::illegal(div.raw)
    );
    assert_eq!((c.h.f[10], c.h.mstatus & (3 << 13)), (f10, 0));
    // FS = Clean: it runs and the state becomes Dirty.
    c.h.mstatus |= 2 << 13;
    assert_eq!((div.exec)(&mut c.h, &div, &mut c.bus), Next::Seq);
    c.h.f[12] = 0;
    assert_eq!((div.exec)(&mut c.h, &div, &mut c.bus), Next::Seq);
    assert_eq!(c.h.fflags, NX | DZ);
    assert_eq!(c.h.mstatus & (3 << 13), 3 << 13);
}
