//! The FPU against independent oracles, on deterministic pseudo-random operands (see `fpgen`):
//!
//! - the host's x86 SSE/FMA/F16C unit, run with the rounding mode and exception flags of `MXCSR`
//!   inside one `asm!` block (binary32 `+ − × ÷ √`, fused multiply-add, float↔integer, and
//!   binary32↔binary16 conversions in RNE, RTZ, RDN, RUP). x86 detects tininess after rounding, as
//!   RISC-V does, so the UF flag is compared exactly;
//! - `rustc_apfloat` (LLVM's APFloat) for all five modes including RMM and for binary16 arithmetic.
//!   APFloat signals underflow for an inexact subnormal or zero result; that differs from tininess
//!   after rounding only when an inexact result rounds to the smallest normal magnitude, where the UF
//!   bit is then not compared.
//!
//! Both the dispatching functions (fast path for RNE) and the exact path are checked. NaN results
//! must be the canonical NaN; the oracles' NaN payloads are ignored.

mod fpgen;

use emulator::isa::fpu::{self, rm, soft, Fp, F16, F32};
use fpgen::{Fmt, Rng, H, S};
use rustc_apfloat::ieee::{Double, Half, Single};
use rustc_apfloat::{Float, FloatConvert, Round, Status};

const NV: u8 = 16;
const DZ: u8 = 8;
const OF: u8 = 4;
const UF: u8 = 2;
const NX: u8 = 1;
const MODES: [u8; 5] = [rm::RNE, rm::RTZ, rm::RDN, rm::RUP, rm::RMM];

fn is_nan(f: Fmt, b: u32) -> bool {
    b & (f.sign() - 1) > f.emax() << f.man
}

fn canonical_nan(f: Fmt) -> u32 {
    (f.emax() << f.man) | (1 << (f.man - 1))
}

/// Collects mismatches and reports the first ones.
struct Report {
    name: &'static str,
    count: usize,
    failures: Vec<String>,
}

impl Report {
    fn new(name: &'static str) -> Report {
        Report {
            name,
            count: 0,
            failures: Vec::new(),
        }
    }

    /// Compare `got` with the oracle's bits and flags. `skip_uf_at_min_normal` ignores the UF bit
    /// when the result is an inexact smallest normal (where APFloat's underflow rule differs), and
    /// the OF bit for an inexact largest finite result.
    fn check(&mut self, f: Fmt, what: &dyn Fn() -> String, got: Fp, want: Fp, skip_uf: bool) {
        let want_bits = if is_nan(f, want.bits) {
            canonical_nan(f)
        } else {
            want.bits
        };
        self.check_raw(
            f,
            what,
            got,
            Fp {
                bits: want_bits,
                flags: want.flags,
            },
            skip_uf,
        );
    }

    /// Compare bits exactly (integer results), otherwise as [`Report::check`].
    fn check_raw(&mut self, f: Fmt, what: &dyn Fn() -> String, got: Fp, want: Fp, skip_uf: bool) {
        self.count += 1;
        let want_bits = want.bits;
        let mut mask = 0x1f;
        let mag = got.bits & (f.sign() - 1);
        if skip_uf && mag == 1 << f.man && got.flags & NX != 0 {
            mask &= !UF;
        }
        // APFloat does not raise overflow when a directed mode rounds an overflow to the largest
        // finite number (IEEE 754 does; x86 checks these for binary32 and half conversions).
        if skip_uf && mag == (f.emax() << f.man) - 1 && got.flags & NX != 0 {
            mask &= !OF;
        }
        if got.bits != want_bits || got.flags & mask != want.flags & mask {
            if self.failures.len() < 30 {
                self.failures.push(format!(
                    "{}: got {:#x} flags {:#07b}, oracle {:#x} flags {:#07b}",
                    what(),
                    got.bits,
                    got.flags,
                    want_bits,
                    want.flags
                ));
            } else {
                self.failures.push(String::new());
            }
        }
    }

    fn finish(self) {
        assert!(self.count > 0);
        assert!(
            self.failures.is_empty(),
            "{}: {} of {} cases differ from the oracle:\n{}",
            self.name,
            self.failures.len(),
            self.count,
            self.failures.join("\n")
        );
    }
}

// ---------------------------------------------------------------- x86 oracle

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{rm, Fp, DZ, NV, NX, OF, UF};
    use std::arch::asm;

    /// MXCSR with all exceptions masked, flags clear, no DAZ/FTZ, and the rounding control.
    fn control(mode: u8) -> u32 {
        let rc = match mode {
            rm::RNE => 0,
            rm::RDN => 1,
            rm::RUP => 2,
            rm::RTZ => 3,
            _ => panic!("x86 has no RMM"),
        };
        0x1f80 | rc << 13
    }

    fn flags(csr: u32) -> u8 {
        [(1, NV), (4, DZ), (8, OF), (0x10, UF), (0x20, NX)]
            .iter()
            .filter(|(m, _)| csr & m != 0)
            .map(|(_, f)| f)
            .sum()
    }

    macro_rules! binop {
        ($name:ident, $insn:literal) => {
            pub fn $name(a: u32, b: u32, mode: u8) -> Fp {
                let mut csr = control(mode);
                let mut saved = 0u32;
                let mut x = f32::from_bits(a);
                // SAFETY: the block saves MXCSR, computes with its own MXCSR and restores it.
                unsafe {
                    asm!(
                        "stmxcsr dword ptr [{saved}]",
                        "ldmxcsr dword ptr [{csr}]",
                        concat!($insn, " {x}, {y}"),
                        "stmxcsr dword ptr [{csr}]",
                        "ldmxcsr dword ptr [{saved}]",
                        saved = in(reg) &mut saved as *mut u32,
                        csr = in(reg) &mut csr as *mut u32,
                        x = inout(xmm_reg) x,
                        y = in(xmm_reg) f32::from_bits(b),
                        options(nostack),
                    );
                }
                Fp { bits: x.to_bits(), flags: flags(csr) }
            }
        };
    }
    binop!(add, "addss");
    binop!(sub, "subss");
    binop!(mul, "mulss");
    binop!(div, "divss");
    binop!(sqrt, "sqrtss"); // x = √y

    /// `a × b + c`.
    pub fn fma(a: u32, b: u32, c: u32, mode: u8) -> Fp {
        let mut csr = control(mode);
        let mut saved = 0u32;
        let mut x = f32::from_bits(a);
        // SAFETY: as above; the caller checked the FMA feature.
        unsafe {
            asm!(
                "stmxcsr dword ptr [{saved}]",
                "ldmxcsr dword ptr [{csr}]",
                "vfmadd213ss {x}, {y}, {z}",
                "stmxcsr dword ptr [{csr}]",
                "ldmxcsr dword ptr [{saved}]",
                saved = in(reg) &mut saved as *mut u32,
                csr = in(reg) &mut csr as *mut u32,
                x = inout(xmm_reg) x,
                y = in(xmm_reg) f32::from_bits(b),
                z = in(xmm_reg) f32::from_bits(c),
                options(nostack),
            );
        }
        Fp {
            bits: x.to_bits(),
            flags: flags(csr),
        }
    }

    /// binary32 to a 64-bit integer (`cvtss2si`); `bits` holds the low 32 bits, the full value
    /// is returned separately.
    pub fn to_i64(a: u32, mode: u8) -> (i64, u8) {
        let mut csr = control(mode);
        let mut saved = 0u32;
        let r: i64;
        // SAFETY: as above.
        unsafe {
            asm!(
                "stmxcsr dword ptr [{saved}]",
                "ldmxcsr dword ptr [{csr}]",
                "cvtss2si {r}, {x}",
                "stmxcsr dword ptr [{csr}]",
                "ldmxcsr dword ptr [{saved}]",
                saved = in(reg) &mut saved as *mut u32,
                csr = in(reg) &mut csr as *mut u32,
                x = in(xmm_reg) f32::from_bits(a),
                r = out(reg) r,
                options(nostack),
            );
        }
        (r, flags(csr))
    }

    /// A 64-bit integer to binary32 (`cvtsi2ss`).
    pub fn from_i64(v: i64, mode: u8) -> Fp {
        let mut csr = control(mode);
        let mut saved = 0u32;
        let x: f32;
        // SAFETY: as above.
        unsafe {
            asm!(
                "stmxcsr dword ptr [{saved}]",
                "ldmxcsr dword ptr [{csr}]",
                "xorps {x}, {x}",
                "cvtsi2ss {x}, {v}",
                "stmxcsr dword ptr [{csr}]",
                "ldmxcsr dword ptr [{saved}]",
                saved = in(reg) &mut saved as *mut u32,
                csr = in(reg) &mut csr as *mut u32,
                v = in(reg) v,
                x = out(xmm_reg) x,
                options(nostack),
            );
        }
        Fp {
            bits: x.to_bits(),
            flags: flags(csr),
        }
    }

    /// binary32 to binary16 (`vcvtps2ph` with the MXCSR rounding mode).
    pub fn to_half(a: u32, mode: u8) -> Fp {
        let mut csr = control(mode);
        let mut saved = 0u32;
        let r: u32;
        // SAFETY: as above; the caller checked the F16C feature.
        unsafe {
            asm!(
                "stmxcsr dword ptr [{saved}]",
                "ldmxcsr dword ptr [{csr}]",
                "vcvtps2ph {t}, {x}, 4",
                "stmxcsr dword ptr [{csr}]",
                "ldmxcsr dword ptr [{saved}]",
                "vmovd {r:e}, {t}",
                saved = in(reg) &mut saved as *mut u32,
                csr = in(reg) &mut csr as *mut u32,
                x = in(xmm_reg) f32::from_bits(a),
                t = out(xmm_reg) _,
                r = out(reg) r,
                options(nostack),
            );
        }
        Fp {
            bits: r & 0xffff,
            flags: flags(csr),
        }
    }

    /// binary16 to binary32 (`vcvtph2ps`).
    pub fn from_half(a: u32) -> Fp {
        let mut csr = control(rm::RNE);
        let mut saved = 0u32;
        let x: f32;
        // SAFETY: as above.
        unsafe {
            asm!(
                "stmxcsr dword ptr [{saved}]",
                "ldmxcsr dword ptr [{csr}]",
                "vmovd {t}, {a:e}",
                "vcvtph2ps {x}, {t}",
                "stmxcsr dword ptr [{csr}]",
                "ldmxcsr dword ptr [{saved}]",
                saved = in(reg) &mut saved as *mut u32,
                csr = in(reg) &mut csr as *mut u32,
                a = in(reg) a,
                t = out(xmm_reg) _,
                x = out(xmm_reg) x,
                options(nostack),
            );
        }
        Fp {
            bits: x.to_bits(),
            flags: flags(csr),
        }
    }
}

#[cfg(target_arch = "x86_64")]
const X86_MODES: [u8; 4] = [rm::RNE, rm::RTZ, rm::RDN, rm::RUP];

/// Operand pairs: a mixture, with the second often related to the first.
fn pairs(f: Fmt, seed: u64, n: usize) -> Vec<(u32, u32)> {
    let mut r = Rng::new(seed);
    let mut v = Vec::with_capacity(n);
    let sp = f.specials();
    for &a in &sp {
        for &b in &sp {
            v.push((a, b));
        }
    }
    while v.len() < n {
        let a = f.operand(&mut r);
        let b = if r.bit() {
            f.related(&mut r, a)
        } else {
            f.operand(&mut r)
        };
        v.push((a, b));
    }
    v
}

#[cfg(target_arch = "x86_64")]
#[test]
fn binary32_arithmetic_matches_x86() {
    type Op = (
        &'static str,
        fn(u32, u32, u8) -> Fp,
        fn(u32, u32, u8) -> Fp,
        fn(u32, u32, u8) -> Fp,
    );
    let ops: [Op; 5] = [
        ("fadd.s", fpu::add::<F32>, soft::add::<F32>, x86::add),
        (
            "fsub.s",
            fpu::sub::<F32>,
            |a, b, m| soft::add::<F32>(a, b ^ 0x8000_0000, m),
            x86::sub,
        ),
        ("fmul.s", fpu::mul::<F32>, soft::mul::<F32>, x86::mul),
        ("fdiv.s", fpu::div::<F32>, soft::div::<F32>, x86::div),
        (
            "fsqrt.s",
            |a, _, m| fpu::sqrt::<F32>(a, m),
            |a, _, m| soft::sqrt::<F32>(a, m),
            |a, _, m| x86::sqrt(0, a, m),
        ),
    ];
    let cases = pairs(S, 1, 150_000);
    for (name, dispatch, exact, oracle) in ops {
        let mut rep = Report::new(name);
        for &(a, b) in &cases {
            for m in X86_MODES {
                let want = oracle(a, b, m);
                let what = || format!("{name} {a:#010x} {b:#010x} rm {m}");
                rep.check(S, &what, dispatch(a, b, m), want, false);
                rep.check(
                    S,
                    &|| format!("exact {}", what()),
                    exact(a, b, m),
                    want,
                    false,
                );
            }
        }
        rep.finish();
    }
}

#[cfg(target_arch = "x86_64")]
#[test]
fn binary32_fma_matches_x86() {
    if !std::is_x86_feature_detected!("fma") {
        eprintln!("host without FMA: skipped");
        return;
    }
    let mut r = Rng::new(2);
    let mut rep = Report::new("fmadd.s");
    let sp = S.specials();
    let mut triples = Vec::new();
    for &a in &sp {
        for &b in &sp {
            for &c in &sp {
                triples.push((a, b, c));
            }
        }
    }
    while triples.len() < 250_000 {
        let a = S.operand(&mut r);
        let b = if r.bit() {
            S.related(&mut r, a)
        } else {
            S.operand(&mut r)
        };
        // An addend near −a×b cancels; one near a×b's rounding makes ties and near-ties.
        let p = fpu::mul::<F32>(a, b, rm::RNE).bits;
        let c = match r.below(3) {
            0 => S.related(&mut r, p ^ 0x8000_0000),
            1 => S.related(&mut r, p),
            _ => S.operand(&mut r),
        };
        triples.push((a, b, c));
    }
    for &(a, b, c) in &triples {
        // x86 does not raise invalid for ∞ × 0 + qNaN; RISC-V does (tested in fp_corner).
        let inf_zero = |x: u32, y: u32| x & 0x7fff_ffff == 0x7f80_0000 && y & 0x7fff_ffff == 0;
        let quiet_c = is_nan(S, c) && c & 0x0040_0000 != 0;
        if quiet_c && (inf_zero(a, b) || inf_zero(b, a)) {
            continue;
        }
        for m in X86_MODES {
            let want = x86::fma(a, b, c, m);
            let what = || format!("fma {a:#010x} {b:#010x} {c:#010x} rm {m}");
            rep.check(S, &what, fpu::fma::<F32>(a, b, c, m), want, false);
            let exact = soft::fma::<F32>(a, b, c, m);
            rep.check(S, &|| format!("exact {}", what()), exact, want, false);
        }
    }
    rep.finish();
}

#[cfg(target_arch = "x86_64")]
#[test]
fn binary32_integer_conversions_match_x86() {
    let mut r = Rng::new(3);
    let mut floats = S.specials();
    // Around the integer range limits, and the general mixture.
    for e in [126u32, 127, 128, 150, 156, 157, 158, 159, 160] {
        for m in [
            0, 1, 2, 0x3f_ffff, 0x40_0000, 0x40_0001, 0x7f_fffe, 0x7f_ffff,
        ] {
            floats.push(S.pack(false, e, m));
            floats.push(S.pack(true, e, m));
        }
    }
    while floats.len() < 200_000 {
        let mut a = S.operand(&mut r);
        if r.bit() {
            a = S.pack(r.bit(), 120 + r.below(40) as u32, a); // magnitudes 2^-7 .. 2^32
        }
        floats.push(a);
    }
    let mut rep = Report::new("fcvt.w[u].s");
    for &a in &floats {
        for m in X86_MODES {
            let (v, fl) = x86::to_i64(a, m);
            for signed in [true, false] {
                let (lo, hi) = if signed {
                    (-(1i64 << 31), (1i64 << 31) - 1)
                } else {
                    (0, u32::MAX as i64)
                };
                let sat = |neg: bool| Fp {
                    bits: if neg { lo as u32 } else { hi as u32 },
                    flags: NV,
                };
                let want = if is_nan(S, a) {
                    sat(false)
                } else if fl & NV != 0 || v < lo || v > hi {
                    sat(a & 0x8000_0000 != 0)
                } else {
                    Fp {
                        bits: v as u32,
                        flags: fl & NX,
                    }
                };
                let what = || format!("fcvt {a:#010x} signed {signed} rm {m}");
                rep.check_raw(S, &what, fpu::to_int::<F32>(a, signed, m), want, false);
            }
        }
    }
    rep.finish();

    let mut rep = Report::new("fcvt.s.w[u]");
    let mut ints: Vec<u32> = vec![
        0,
        1,
        u32::MAX,
        0x8000_0000,
        0x7fff_ffff,
        0x0100_0001,
        0x0100_0003,
    ];
    while ints.len() < 100_000 {
        let k = r.below(32) as u32;
        ints.push((r.next() as u32) >> k);
    }
    for &x in &ints {
        for m in X86_MODES {
            for signed in [true, false] {
                let v = if signed { x as i32 as i64 } else { x as i64 };
                let want = x86::from_i64(v, m);
                let what = || format!("fcvt.s.w {x:#x} signed {signed} rm {m}");
                rep.check(S, &what, fpu::from_int::<F32>(x, signed, m), want, false);
                let exact = soft::from_int::<F32>(x, signed, m);
                rep.check(S, &|| format!("exact {}", what()), exact, want, false);
            }
        }
    }
    rep.finish();
}

#[cfg(target_arch = "x86_64")]
#[test]
fn half_conversions_match_x86() {
    if !std::is_x86_feature_detected!("f16c") {
        eprintln!("host without F16C: skipped");
        return;
    }
    // binary16 to binary32: exhaustive.
    let mut rep = Report::new("fcvt.s.h");
    for h in 0..=0xffffu32 {
        let want = x86::from_half(h);
        for m in MODES {
            let what = || format!("fcvt.s.h {h:#06x} rm {m}");
            rep.check(S, &what, fpu::convert::<F16, F32>(h, m), want, false);
        }
    }
    rep.finish();
    // binary32 to binary16: every exponent that matters, many fractions, four modes.
    let mut rep = Report::new("fcvt.h.s");
    let mut r = Rng::new(4);
    let mut floats = S.specials();
    while floats.len() < 300_000 {
        let e = if r.below(4) == 0 {
            r.below(256) as u32
        } else {
            95 + r.below(50) as u32
        };
        let m = match r.below(3) {
            0 => r.next() as u32,
            // around the binary16 rounding position (13 bits below the binary32 fraction's top)
            1 => {
                (r.next() as u32 & !0x1fff)
                    | [0, 0x1000, 0x0fff, 0x1001, 0x1fff][r.below(5) as usize]
            }
            _ => (r.next() as u32) & !0x7ff,
        };
        floats.push(S.pack(r.bit(), e.min(255), m));
    }
    for &a in &floats {
        for m in X86_MODES {
            let want = x86::to_half(a, m);
            let what = || format!("fcvt.h.s {a:#010x} rm {m}");
            rep.check(H, &what, fpu::convert::<F32, F16>(a, m), want, false);
            let exact = soft::convert::<F32, F16>(a, m);
            rep.check(H, &|| format!("exact {}", what()), exact, want, false);
        }
    }
    rep.finish();
}

// ---------------------------------------------------------------- APFloat oracle

fn round(m: u8) -> Round {
    match m {
        rm::RNE => Round::NearestTiesToEven,
        rm::RTZ => Round::TowardZero,
        rm::RDN => Round::TowardNegative,
        rm::RUP => Round::TowardPositive,
        _ => Round::NearestTiesToAway,
    }
}

fn status_flags(s: Status) -> u8 {
    let mut f = 0;
    for (st, fl) in [
        (Status::INVALID_OP, NV),
        (Status::DIV_BY_ZERO, DZ),
        (Status::OVERFLOW, OF),
        (Status::UNDERFLOW, UF),
        (Status::INEXACT, NX),
    ] {
        if s.intersects(st) {
            f |= fl;
        }
    }
    f
}

fn ap<T: Float>(r: rustc_apfloat::StatusAnd<T>) -> Fp {
    Fp {
        bits: r.value.to_bits() as u32,
        flags: status_flags(r.status),
    }
}

/// The four basic operations and FMA in one format against APFloat, all five modes; operands with
/// NaNs are left to the x86 and corner tests (APFloat's NaN flag rules are not RISC-V's for FMA).
fn arith_vs_apfloat<T: Float, F: fpu::Format>(f: Fmt, seed: u64, n: usize) {
    let cases = pairs(f, seed, n);
    let mut r = Rng::new(seed + 100);
    let t = |b: u32| T::from_bits(b as u128);
    let sign = f.sign();
    let mut reps = [
        Report::new("add"),
        Report::new("sub"),
        Report::new("mul"),
        Report::new("div"),
        Report::new("fma"),
    ];
    for &(a, b) in &cases {
        if is_nan(f, a) || is_nan(f, b) {
            continue;
        }
        let p = fpu::mul::<F>(a, b, rm::RNE).bits;
        let c = match r.below(3) {
            0 => f.related(&mut r, p ^ sign),
            1 => f.related(&mut r, p),
            _ => f.operand(&mut r),
        };
        for m in MODES {
            let rd = round(m);
            let what = |op: &str| format!("{op} {a:#x} {b:#x} rm {m}");
            let w = ap(t(a).add_r(t(b), rd));
            reps[0].check(f, &|| what("add"), fpu::add::<F>(a, b, m), w, true);
            reps[0].check(f, &|| what("exact add"), soft::add::<F>(a, b, m), w, true);
            let w = ap(t(a).sub_r(t(b), rd));
            reps[1].check(f, &|| what("sub"), fpu::sub::<F>(a, b, m), w, true);
            let w = ap(t(a).mul_r(t(b), rd));
            reps[2].check(f, &|| what("mul"), fpu::mul::<F>(a, b, m), w, true);
            reps[2].check(f, &|| what("exact mul"), soft::mul::<F>(a, b, m), w, true);
            let w = ap(t(a).div_r(t(b), rd));
            reps[3].check(f, &|| what("div"), fpu::div::<F>(a, b, m), w, true);
            reps[3].check(f, &|| what("exact div"), soft::div::<F>(a, b, m), w, true);
            if !is_nan(f, c) {
                let w = ap(t(a).mul_add_r(t(b), t(c), rd));
                let what = || format!("fma {a:#x} {b:#x} {c:#x} rm {m}");
                reps[4].check(f, &what, fpu::fma::<F>(a, b, c, m), w, true);
                let exact = soft::fma::<F>(a, b, c, m);
                reps[4].check(f, &|| format!("exact {}", what()), exact, w, true);
            }
        }
    }
    for rep in reps {
        rep.finish();
    }
}

#[test]
fn binary32_arithmetic_matches_apfloat() {
    arith_vs_apfloat::<Single, F32>(S, 5, 40_000);
}

#[test]
fn binary16_arithmetic_matches_apfloat() {
    arith_vs_apfloat::<Half, F16>(H, 6, 80_000);
}

/// Square root of every binary16 value in every mode. Oracle: the binary64 square root rounded to
/// binary16 by APFloat. That double rounding is exact here: the root of an 11-bit number is never
/// within 2^-53 (relative) of a 12-bit number unless it equals it, so the binary64 root lies on the
/// same side of every binary16 number and midpoint as the exact root; exactness is checked by
/// squaring.
#[test]
fn binary16_sqrt_exhaustive() {
    let mut rep = Report::new("fsqrt.h");
    for a in 0..=0xffffu32 {
        for m in MODES {
            let x = <F16 as fpu::Format>::to_host(a);
            let want = if is_nan(H, a) {
                Fp {
                    bits: 0x7e00,
                    flags: if a & 0x200 == 0 { NV } else { 0 },
                }
            } else if x < 0.0 {
                Fp {
                    bits: 0x7e00,
                    flags: NV,
                }
            } else if x == 0.0 || x.is_infinite() {
                Fp::exact(a)
            } else {
                let s = x.sqrt();
                let mut lost = false;
                let r: Half = Double::from_bits(s.to_bits() as u128)
                    .convert_r(round(m), &mut lost)
                    .value;
                let rb = r.to_bits() as u32;
                let rx = <F16 as fpu::Format>::to_host(rb);
                Fp {
                    bits: rb,
                    flags: if rx * rx != x { NX } else { 0 },
                }
            };
            let what = || format!("fsqrt.h {a:#06x} rm {m}");
            rep.check(H, &what, fpu::sqrt::<F16>(a, m), want, false);
            rep.check(
                H,
                &|| format!("exact {}", what()),
                soft::sqrt::<F16>(a, m),
                want,
                false,
            );
        }
    }
    rep.finish();
}

/// binary32 square root in all five modes, the same way (the root of a 24-bit number is never within
/// 2^-53 of a 25-bit number unless equal to it).
#[test]
fn binary32_sqrt_all_modes() {
    let mut r = Rng::new(7);
    let mut rep = Report::new("fsqrt.s");
    let mut cases = S.specials();
    for e in 0..255u32 {
        for _ in 0..200 {
            cases.push(S.pack(false, e, r.next() as u32));
        }
        cases.push(S.pack(false, e, 0));
    }
    for &a in &cases {
        let x = f32::from_bits(a) as f64;
        if x.is_nan() || x <= 0.0 || x.is_infinite() {
            continue;
        }
        let s = x.sqrt();
        for m in MODES {
            let mut lost = false;
            let rs: Single = Double::from_bits(s.to_bits() as u128)
                .convert_r(round(m), &mut lost)
                .value;
            let rb = rs.to_bits() as u32;
            let rx = f32::from_bits(rb) as f64;
            let want = Fp {
                bits: rb,
                flags: if rx * rx != x { NX } else { 0 },
            };
            let what = || format!("fsqrt.s {a:#010x} rm {m}");
            rep.check(S, &what, fpu::sqrt::<F32>(a, m), want, false);
            rep.check(
                S,
                &|| format!("exact {}", what()),
                soft::sqrt::<F32>(a, m),
                want,
                false,
            );
        }
    }
    rep.finish();
}

/// Conversions in all five modes (RMM is not available on x86): binary32 to binary16, binary16 to
/// integers (exhaustive), integers to binary16.
#[test]
fn conversions_match_apfloat() {
    let mut rep = Report::new("fcvt.h.s");
    let mut r = Rng::new(8);
    for i in 0..200_000 {
        let a = if i < 36 {
            S.specials()[i]
        } else {
            S.pack(r.bit(), 96 + r.below(48) as u32, r.next() as u32)
        };
        for m in MODES {
            let mut lost = false;
            let w: rustc_apfloat::StatusAnd<Half> =
                Single::from_bits(a as u128).convert_r(round(m), &mut lost);
            let want = ap(w);
            let what = || format!("fcvt.h.s {a:#010x} rm {m}");
            rep.check(H, &what, fpu::convert::<F32, F16>(a, m), want, true);
        }
    }
    rep.finish();

    let mut rep = Report::new("fcvt.w[u].h");
    for a in 0..=0xffffu32 {
        for m in MODES {
            for signed in [true, false] {
                let mut exact = false;
                let h = Half::from_bits(a as u128);
                let want = if is_nan(H, a) {
                    Fp {
                        bits: if signed { 0x7fff_ffff } else { u32::MAX },
                        flags: NV,
                    }
                } else if signed {
                    let v = h.to_i128_r(32, round(m), &mut exact);
                    Fp {
                        bits: v.value as u32,
                        flags: status_flags(v.status),
                    }
                } else {
                    let v = h.to_u128_r(32, round(m), &mut exact);
                    Fp {
                        bits: v.value as u32,
                        flags: status_flags(v.status),
                    }
                };
                let what = || format!("fcvt.w.h {a:#06x} signed {signed} rm {m}");
                rep.check_raw(S, &what, fpu::to_int::<F16>(a, signed, m), want, false);
            }
        }
    }
    rep.finish();

    let mut rep = Report::new("fcvt.h.w[u]");
    for i in 0..100_000u32 {
        let x = if i < 70_000 {
            (i as i32 - 35_000) as u32
        } else {
            (r.next() as u32) >> r.below(32)
        };
        for m in MODES {
            for signed in [true, false] {
                let want = ap(if signed {
                    Half::from_i128_r(x as i32 as i128, round(m))
                } else {
                    Half::from_u128_r(x as u128, round(m))
                });
                let what = || format!("fcvt.h.w {x:#x} signed {signed} rm {m}");
                rep.check(H, &what, fpu::from_int::<F16>(x, signed, m), want, true);
            }
        }
    }
    rep.finish();
}
