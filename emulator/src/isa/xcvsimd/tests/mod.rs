//! Semantics of the xcvsimd instructions, executed from decoded words on a hart. Operands are
//! always `a0` (rd, also its old value), `a1` (rs1) and `a2` (rs2); for an immediate form the
//! "rs2" value of a case is the raw 6-bit immediate field.

mod alu;
mod mul;
mod perm;

use super::{MASK_RI, MASK_RR};
use crate::hart::Hart;
use crate::isa::{decode, registry, Class, Next};
use crate::memory::Bus;

/// The word of `name a0, a1, a2` (or `name a0, a1, imm6` for an immediate form).
fn word(name: &str, imm6: u32) -> u32 {
    let e = registry()
        .rows
        .iter()
        .find(|e| e.name == name)
        .unwrap_or_else(|| panic!("no row {name}"));
    let op2 = match e.mask {
        MASK_RI => (imm6 & 1) << 25 | (imm6 >> 1 & 0x1f) << 20,
        MASK_RR => 12 << 20,
        _ => 0,
    };
    e.matches | 10 << 7 | 11 << 15 | op2
}

/// Execute `name` with a0 = `rd`, a1 = `a`, a2 = `b` (`b & 63` is also the immediate field);
/// return a0.
fn run(name: &str, rd: u32, a: u32, b: u32) -> u32 {
    let w = word(name, b & 63);
    let i = decode(w).unwrap();
    assert_eq!(i.encoding().unwrap().name, name, "{w:08x}");
    let mut h = Hart::new(0, 0);
    let mut bus = Bus::gap9(0);
    (h.x[10], h.x[11], h.x[12]) = (rd, a, b);
    assert_eq!((i.exec)(&mut h, &i, &mut bus), Next::Seq);
    assert_eq!((h.x[11], h.x[12]), (a, b), "{name} changed a source");
    h.x[10]
}

/// Check `(name, old rd, rs1, rs2 or imm6, expected rd)` cases.
fn check(cases: &[(&str, u32, u32, u32, u32)]) {
    let mut bad = Vec::new();
    for &(name, rd, a, b, want) in cases {
        let got = run(name, rd, a, b);
        if got != want {
            bad.push(format!(
                "{name} rd={rd:08x} a={a:08x} b={b:08x}: got {got:08x}, want {want:08x}"
            ));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// A raw 6-bit immediate field for a signed immediate.
const fn s6(v: i32) -> u32 {
    v as u32 & 63
}

#[test]
fn table_has_every_llvm_instruction_once() {
    let rows: Vec<_> = registry()
        .rows
        .iter()
        .filter(|e| e.ext == "xcvsimd")
        .collect();
    assert_eq!(rows.len(), 220);
    let mut names: Vec<_> = rows.iter().map(|e| e.name).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 220);
    for e in rows {
        let mul = e.name.contains("dot") || e.name.starts_with("cv.cplxmul");
        let want = if mul { Class::Mul } else { Class::Alu };
        assert_eq!(e.class, want, "{}", e.name);
    }
}

#[test]
fn sci_immediates_are_sign_or_zero_extended() {
    let imm = |name: &str, raw: u32| decode(word(name, raw)).unwrap().imm;
    assert_eq!(imm("cv.add.sci.h", 32), -32);
    assert_eq!(imm("cv.add.sci.b", 31), 31);
    assert_eq!(imm("cv.cmpgt.sci.h", 63), -1);
    assert_eq!(imm("cv.dotsp.sci.b", 33), -31);
    for name in [
        "cv.avgu.sci.h",
        "cv.minu.sci.b",
        "cv.cmpleu.sci.h",
        "cv.dotup.sci.b",
    ] {
        assert_eq!(imm(name, 63), 63, "{name}");
    }
    for name in [
        "cv.srl.sci.h",
        "cv.extract.b",
        "cv.insert.h",
        "cv.shufflei2.sci.b",
    ] {
        assert_eq!(imm(name, 32), 32, "{name}");
    }
}
