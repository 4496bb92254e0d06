//! The binary32 FPU and the binary32/binary16 conversions against the host's x86 SSE/FMA/F16C unit,
//! run with the rounding mode and exception flags of `MXCSR` inside one `asm!` block: `+ − × ÷ √`,
//! fused multiply-add, float↔integer, and binary32↔binary16 conversions, in RNE, RTZ, RDN and RUP
//! (x86 has no RMM), on deterministic pseudo-random operands (see `fpgen`). binary16 `+ − ×` and
//! FMA are checked too, by rounding their exact result to odd in binary32 and converting that with
//! `vcvtps2ph`. x86 detects tininess after rounding, as RISC-V does, so every flag is compared
//! exactly. Both the dispatching functions (fast path for RNE) and the exact path are checked. NaN
//! results must be the canonical NaN; the oracle's NaN payloads are ignored.

#![cfg(target_arch = "x86_64")]

mod fpgen;

use emulator::isa::fpu::{self, rm, soft, Fp, F16, F32};
use fpgen::{is_nan, pairs, Report, Rng, H, MODES, NV, NX, S};

mod x86 {
    use super::fpgen::{DZ, NV, NX, OF, UF};
    use super::{rm, Fp};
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

const X86_MODES: [u8; 4] = [rm::RNE, rm::RTZ, rm::RDN, rm::RUP];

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

/// The exact binary64 value `x` (a sum or product of binary16 values: finite, and zero or within
/// the binary32 normal range) rounded to binary32 by rounding to odd: truncate, and set the last
/// bit if anything was discarded. Rounding that to binary16 (11 bits, at most 22 = 24 − 2) in any
/// mode gives the same result, and the same inexact, overflow and tininess-after-rounding
/// verdicts, as rounding `x` itself.
fn round_to_odd_f32(x: f64) -> u32 {
    let b = x.to_bits();
    let sign = ((b >> 63) as u32) << 31;
    if x == 0.0 {
        return sign;
    }
    let e = ((b >> 52) & 0x7ff) as i32 - 1023;
    assert!(
        (-126..=127).contains(&e),
        "{x:e} outside the binary32 normal range"
    );
    let m = b & ((1 << 52) - 1);
    let sticky = (m & ((1 << 29) - 1) != 0) as u32;
    sign | (((e + 127) as u32) << 23) | (m >> 29) as u32 | sticky
}

/// binary16 `+ − ×` in four modes: the exact result (binary64 holds any sum or product of two
/// halves exactly), rounded to odd in binary32, then rounded to binary16 by `vcvtps2ph` with its
/// flags. Unlike the APFloat test this compares UF and OF exactly.
#[test]
fn binary16_arithmetic_matches_x86() {
    if !std::is_x86_feature_detected!("f16c") {
        eprintln!("host without F16C: skipped");
        return;
    }
    let host = <F16 as fpu::Format>::to_host;
    let mut reps = [
        Report::new("fadd.h"),
        Report::new("fsub.h"),
        Report::new("fmul.h"),
    ];
    for (a, b) in pairs(H, 9, 300_000) {
        let finite = |v: u32| v & 0x7c00 != 0x7c00;
        if !finite(a) || !finite(b) {
            continue;
        }
        let (x, y) = (host(a), host(b));
        type Op = fn(u32, u32, u8) -> Fp;
        // (exact result, addend for a sum, dispatching and exact implementations)
        let ops: [(f64, Option<f64>, Op, Op); 3] = [
            (x + y, Some(y), fpu::add::<F16>, soft::add::<F16>),
            (x - y, Some(-y), fpu::sub::<F16>, |a, b, m| {
                soft::add::<F16>(a, b ^ 0x8000, m)
            }),
            (x * y, None, fpu::mul::<F16>, soft::mul::<F16>),
        ];
        for (rep, (exact, addend, dispatch, soft_op)) in reps.iter_mut().zip(ops) {
            for m in X86_MODES {
                let mut want = x86::to_half(round_to_odd_f32(exact), m);
                if let Some(z) = addend.filter(|_| exact == 0.0) {
                    // An exact zero sum is +0, or −0 when rounding down, unless both operands
                    // are zeros of the same sign (the binary64 sum was computed in RNE).
                    let same_zeros =
                        x == 0.0 && z == 0.0 && x.is_sign_negative() == z.is_sign_negative();
                    if !same_zeros {
                        want.bits = if m == rm::RDN { 0x8000 } else { 0 };
                    }
                }
                let name = rep.name;
                let what = || format!("{name} {a:#06x} {b:#06x} rm {m}");
                rep.check(H, &what, dispatch(a, b, m), want, false);
                rep.check(
                    H,
                    &|| format!("exact {}", what()),
                    soft_op(a, b, m),
                    want,
                    false,
                );
            }
        }
    }
    for rep in reps {
        rep.finish();
    }
}

/// The exact value `s + e` (`s` the binary64 rounding, `e` its error as TwoSum gives it) rounded to
/// odd in binary32. When `e` is nonzero and `s` is on the binary32 grid, the exact value lies just
/// beyond or just short of `s`, between `s` and its neighbour; the odd one of the two is the result.
/// Otherwise `s` and the exact value are strictly inside the same binary32 interval.
fn round_to_odd_f32_pair(s: f64, e: f64) -> u32 {
    let t = round_to_odd_f32(s);
    if e == 0.0 || s.to_bits() & ((1 << 29) - 1) != 0 {
        return t;
    }
    if e.is_sign_negative() == s.is_sign_negative() {
        t | 1 // magnitude just above |s|
    } else {
        (t - 1) | 1 // just below
    }
}

/// binary16 fused multiply-add in four modes, the same way: the product of two halves is exact in
/// binary64, TwoSum gives the sum's exact error, and the exact fused result is rounded to odd in
/// binary32 and then to binary16 by `vcvtps2ph`. Every value involved is a multiple of 2^-48 below
/// 2^34, inside the binary32 normal range.
#[test]
fn binary16_fma_matches_x86() {
    if !std::is_x86_feature_detected!("f16c") {
        eprintln!("host without F16C: skipped");
        return;
    }
    let host = <F16 as fpu::Format>::to_host;
    let finite = |v: u32| v & 0x7c00 != 0x7c00;
    let mut r = Rng::new(10);
    let mut rep = Report::new("fmadd.h");
    for (a, b) in pairs(H, 11, 300_000) {
        let p = fpu::mul::<F16>(a, b, rm::RNE).bits;
        let c = match r.below(3) {
            0 => H.related(&mut r, p ^ 0x8000),
            1 => H.related(&mut r, p),
            _ => H.operand(&mut r),
        };
        if !finite(a) || !finite(b) || !finite(c) {
            continue;
        }
        let (x, y, z) = (host(a), host(b), host(c));
        let prod = x * y;
        let s = prod + z;
        let e = emulator::isa::fpu::fast::two_sum(prod, z, s);
        for m in X86_MODES {
            let mut want = x86::to_half(round_to_odd_f32_pair(s, e), m);
            if s == 0.0 {
                let same_zeros =
                    prod == 0.0 && z == 0.0 && prod.is_sign_negative() == z.is_sign_negative();
                if !same_zeros {
                    want.bits = if m == rm::RDN { 0x8000 } else { 0 };
                }
            }
            let what = || format!("fmadd.h {a:#06x} {b:#06x} {c:#06x} rm {m}");
            rep.check(H, &what, fpu::fma::<F16>(a, b, c, m), want, false);
            let exact = soft::fma::<F16>(a, b, c, m);
            rep.check(H, &|| format!("exact {}", what()), exact, want, false);
        }
    }
    rep.finish();
}

/// binary16 division in four modes: the binary64 quotient `q` with the sign of its error from the
/// exact residual `x − q·y` (one fused multiply-add), rounded to odd in binary32 and converted by
/// `vcvtps2ph`. Quotients of nonzero finite halves lie within 2^-40 .. 2^40.
#[test]
fn binary16_div_matches_x86() {
    if !std::is_x86_feature_detected!("f16c") {
        eprintln!("host without F16C: skipped");
        return;
    }
    let host = <F16 as fpu::Format>::to_host;
    let mut rep = Report::new("fdiv.h");
    for (a, b) in pairs(H, 12, 300_000) {
        let usable = |v: u32| v & 0x7c00 != 0x7c00 && v & 0x7fff != 0;
        if !usable(a) || !usable(b) {
            continue;
        }
        let (x, y) = (host(a), host(b));
        let q = x / y;
        let residual = (-q).mul_add(y, x); // exact: x − q·y
        let err = residual * y.signum(); // the sign of x/y − q
        for m in X86_MODES {
            let want = x86::to_half(round_to_odd_f32_pair(q, err), m);
            let what = || format!("fdiv.h {a:#06x} {b:#06x} rm {m}");
            rep.check(H, &what, fpu::div::<F16>(a, b, m), want, false);
            let exact = soft::div::<F16>(a, b, m);
            rep.check(H, &|| format!("exact {}", what()), exact, want, false);
        }
    }
    rep.finish();
}
