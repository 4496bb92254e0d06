//! Differential test of the FPU's fast path (host binary64, RNE) against its exact path: on many
//! deterministic pseudo-random operands with special values mixed in, every result the fast path
//! accepts must equal the exact path's bit for bit, flags included; and the dispatching functions
//! must equal the exact path in every rounding mode. The fast path must also accept the common case
//! (normal operands and results), or it would be useless.

mod fpgen;

use emulator::isa::fpu::{self, fast, rm, soft, Format, Fp, F16, F32};
use fpgen::{Fmt, Rng, H, S};

const MODES: [u8; 5] = [rm::RNE, rm::RTZ, rm::RDN, rm::RUP, rm::RMM];

struct Tally {
    name: &'static str,
    cases: usize,
    accepted: usize,
    failures: Vec<String>,
}

impl Tally {
    fn new(name: &'static str) -> Tally {
        Tally {
            name,
            cases: 0,
            accepted: 0,
            failures: Vec::new(),
        }
    }

    fn fast(&mut self, what: &dyn Fn() -> String, fast: Option<Fp>, exact: Fp) {
        self.cases += 1;
        if let Some(f) = fast {
            self.accepted += 1;
            if f != exact && self.failures.len() < 20 {
                self.failures
                    .push(format!("{}: fast {f:x?}, exact {exact:x?}", what()));
            }
        }
    }

    fn dispatch(&mut self, what: &dyn Fn() -> String, got: Fp, exact: Fp) {
        if got != exact && self.failures.len() < 20 {
            self.failures
                .push(format!("{}: dispatch {got:x?}, exact {exact:x?}", what()));
        }
    }

    /// Check and return the acceptance rate.
    fn finish(self) -> f64 {
        assert!(
            self.failures.is_empty(),
            "{}: fast path differs from the exact path:\n{}",
            self.name,
            self.failures.join("\n")
        );
        self.accepted as f64 / self.cases as f64
    }
}

/// Operands from the hard-case mixture (`mixed`) or normal values with exponents near 1 (`typical`).
fn operand(f: Fmt, r: &mut Rng, typical: bool) -> u32 {
    if typical {
        let bias = f.emax() >> 1;
        f.pack(r.bit(), bias - 6 + r.below(13) as u32, r.next() as u32)
    } else {
        f.operand(r)
    }
}

fn run<F: Format>(f: Fmt, seed: u64, n: usize, typical: bool) -> [f64; 7] {
    let mut r = Rng::new(seed);
    let mut t = [
        Tally::new("add"),
        Tally::new("mul"),
        Tally::new("div"),
        Tally::new("sqrt"),
        Tally::new("fma"),
        Tally::new("from_int"),
        Tally::new("sub"),
    ];
    for _ in 0..n {
        let a = operand(f, &mut r, typical);
        let b = if !typical && r.bit() {
            f.related(&mut r, a)
        } else {
            operand(f, &mut r, typical)
        };
        let c = match r.below(3) {
            0 if !typical => f.related(&mut r, fpu::mul::<F>(a, b, rm::RNE).bits ^ f.sign()),
            _ => operand(f, &mut r, typical),
        };
        let x = (r.next() as u32) >> r.below(32);
        let w2 = || format!("{a:#x} {b:#x}");
        let w3 = || format!("{a:#x} {b:#x} {c:#x}");
        let ne = rm::RNE;
        t[0].fast(&w2, fast::add::<F>(a, b), soft::add::<F>(a, b, ne));
        t[1].fast(&w2, fast::mul::<F>(a, b), soft::mul::<F>(a, b, ne));
        t[2].fast(&w2, fast::div::<F>(a, b), soft::div::<F>(a, b, ne));
        let sa = a & !f.sign();
        t[3].fast(&w2, fast::sqrt::<F>(sa), soft::sqrt::<F>(sa, ne));
        t[4].fast(&w3, fast::fma::<F>(a, b, c), soft::fma::<F>(a, b, c, ne));
        let wx = || format!("{x:#x}");
        t[5].fast(
            &wx,
            fast::from_int::<F>(x, true),
            soft::from_int::<F>(x, true, ne),
        );
        t[5].fast(
            &wx,
            fast::from_int::<F>(x, false),
            soft::from_int::<F>(x, false, ne),
        );
        let nb = b ^ f.sign();
        t[6].fast(&w2, fast::add::<F>(a, nb), soft::add::<F>(a, nb, ne));
        for m in MODES {
            let wm = || format!("{a:#x} {b:#x} {c:#x} rm {m}");
            t[0].dispatch(&wm, fpu::add::<F>(a, b, m), soft::add::<F>(a, b, m));
            t[1].dispatch(&wm, fpu::mul::<F>(a, b, m), soft::mul::<F>(a, b, m));
            t[2].dispatch(&wm, fpu::div::<F>(a, b, m), soft::div::<F>(a, b, m));
            t[3].dispatch(&wm, fpu::sqrt::<F>(a, m), soft::sqrt::<F>(a, m));
            t[4].dispatch(&wm, fpu::fma::<F>(a, b, c, m), soft::fma::<F>(a, b, c, m));
            let fi = fpu::from_int::<F>(x, true, m);
            t[5].dispatch(&wm, fi, soft::from_int::<F>(x, true, m));
            let sb = soft::add::<F>(a, b ^ f.sign(), m);
            t[6].dispatch(&wm, fpu::sub::<F>(a, b, m), sb);
        }
    }
    t.map(|t| t.finish())
}

#[test]
fn binary32_fast_path_agrees_with_exact_path() {
    let rates = run::<F32>(S, 11, 400_000, false);
    eprintln!("binary32 mixed acceptance: {rates:.3?}");
    let rates = run::<F32>(S, 12, 200_000, true);
    eprintln!("binary32 typical acceptance: {rates:.3?}");
    // add, mul, div, sqrt, fma, from_int, sub: nearly always accepted on typical operands
    // (only exact midpoints of fused results fall back).
    for (i, r) in rates.iter().enumerate() {
        assert!(
            *r > 0.99,
            "op {i}: fast path accepts only {r:.3} of typical cases"
        );
    }
}

#[test]
fn binary16_fast_path_agrees_with_exact_path() {
    let rates = run::<F16>(H, 13, 400_000, false);
    eprintln!("binary16 mixed acceptance: {rates:.3?}");
    let rates = run::<F16>(H, 14, 200_000, true);
    eprintln!("binary16 typical acceptance: {rates:.3?}");
    // Random 32-bit integers mostly overflow binary16, which the fast path leaves to the exact one.
    let bars = [0.99, 0.99, 0.99, 0.99, 0.99, 0.0, 0.99];
    for (i, (r, bar)) in rates.iter().zip(bars).enumerate() {
        assert!(
            *r >= bar,
            "op {i}: fast path accepts only {r:.3} of typical cases"
        );
    }
}

#[test]
fn conversions_fast_path_agrees_with_exact_path() {
    let mut t = Tally::new("fcvt.h.s");
    let mut r = Rng::new(15);
    for i in 0..400_000 {
        let a = if i % 2 == 0 {
            S.operand(&mut r)
        } else {
            S.pack(r.bit(), 100 + r.below(45) as u32, r.next() as u32)
        };
        let w = || format!("{a:#x}");
        t.fast(
            &w,
            fast::convert::<F32, F16>(a),
            soft::convert::<F32, F16>(a, rm::RNE),
        );
        for m in MODES {
            let got = fpu::convert::<F32, F16>(a, m);
            t.dispatch(&w, got, soft::convert::<F32, F16>(a, m));
        }
    }
    let rate = t.finish();
    assert!(rate > 0.3, "fcvt.h.s acceptance {rate}");
    let mut t = Tally::new("fcvt.s.h");
    for h in 0..=0xffffu32 {
        let w = || format!("{h:#x}");
        t.fast(
            &w,
            fast::convert::<F16, F32>(h),
            soft::convert::<F16, F32>(h, rm::RNE),
        );
        for m in MODES {
            t.dispatch(
                &w,
                fpu::convert::<F16, F32>(h, m),
                soft::convert::<F16, F32>(h, m),
            );
        }
    }
    let rate = t.finish();
    assert!(rate > 0.9, "fcvt.s.h acceptance {rate}");
}
