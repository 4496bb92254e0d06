//! xcvsimd, the CORE-V packed-SIMD extension: lane-wise arithmetic, logic, shifts and comparisons
//! on two 16-bit halves (`.h`) or four bytes (`.b`) of a register, dot products, lane extraction,
//! insertion, shuffles and packing, and the complex-number instructions on `{Re, Im}` half pairs.
//!
//! Semantics follow the CV32E40P user manual v2, chapter "CORE-V Instruction Set Custom
//! Extensions", section "SIMD" (`instruction_set_extensions.rst`: SIMD ALU, bit manipulation, dot
//! product, shuffle and pack, comparison and complex-number operations). The instruction list and
//! encodings are those of LLVM's `RISCVInstrInfoXCV.td` (LLVM 22): opcode custom-3 (`0x7b`),
//! `funct5` in bits 31:27, the `F` bit 26, `funct1` bit 25 and `funct3` selecting `.h`, `.b`, `.sc`
//! or `.sci`. A 6-bit immediate is encoded as `Imm6[0]` in bit 25 and `Imm6[5:1]` in bits 24:20.
//!
//! The second operand comes in three modes ([`Src`]): a vector (`rs2`), a scalar replicated from the
//! low lane of `rs2` (`.sc`), or the immediate replicated to every lane (`.sci`), sign- or
//! zero-extended as the operation defines. Results wrap to the lane width; no flags are produced.
//!
//! The families live in submodules: [`arith`] (add ... and, abs), [`cmp`] (comparisons),
//! [`dot`] (dot products), [`shuffle`] (extract, insert, shuffle, pack) and [`cplx`] (complex
//! numbers).

pub mod arith;
pub mod cmp;
pub mod cplx;
pub mod dot;
pub mod shuffle;
#[cfg(test)]
mod tests;

use super::operands::{self as o};
use super::{Class, Encoding, ExecFn, Inst, Next, Ops};
use crate::hart::Hart;

/// The extension name of every row.
const EXT: &str = "xcvsimd";
/// Major opcode custom-3.
const OPCODE: u32 = 0x7b;
/// funct5, F, funct1, funct3 and opcode: register-register forms.
const MASK_RR: u32 = 0xfe00_707f;
/// funct5, F, funct3 and opcode: forms with a 6-bit immediate in bits 25:20.
const MASK_RI: u32 = 0xfc00_707f;
/// As [`MASK_RR`] with `rs2` = 0: one-source forms (abs, cplxconj).
const MASK_R: u32 = 0xfff0_707f;

/// Source of the second operand of a lane-wise operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Src {
    /// `rs2` as a vector.
    Vec,
    /// `.sc`: the low lane of `rs2`, replicated.
    Sc,
    /// `.sci`: the decoded immediate, replicated.
    Sci,
}

/// Extension of a 6-bit immediate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Imm {
    /// Sign-extended: -32..=31.
    S,
    /// Zero-extended: 0..=63.
    U,
}

/// All-ones mask of a `w`-bit lane (`w` is 8 or 16).
#[inline(always)]
pub const fn lane_mask(w: u32) -> u32 {
    (1 << w) - 1
}

/// Lane `k` of `v` for `w`-bit lanes, zero-extended.
#[inline(always)]
pub const fn lane(v: u32, w: u32, k: u32) -> u32 {
    (v >> (w * k)) & lane_mask(w)
}

/// The low `w` bits of `v`, sign-extended.
#[inline(always)]
pub const fn sx(v: u32, w: u32) -> i32 {
    o::sext(v, w)
}

/// The low `w`-bit lane of `v` replicated to every lane.
#[inline(always)]
pub const fn splat(v: u32, w: u32) -> u32 {
    (v & lane_mask(w)).wrapping_mul(if w == 16 { 0x0001_0001 } else { 0x0101_0101 })
}

/// Build a word from `32 / w` lanes: lane `k` is `f(k)`, truncated to `w` bits.
#[inline(always)]
pub fn from_lanes(w: u32, f: impl Fn(u32) -> u32) -> u32 {
    (0..32 / w).fold(0, |r, k| r | (f(k) & lane_mask(w)) << (w * k))
}

/// `f(a[k], b[k], w)` for every lane `k`, truncated to the lane width.
#[inline(always)]
pub fn map(a: u32, b: u32, w: u32, f: impl Fn(u32, u32, u32) -> u32) -> u32 {
    from_lanes(w, |k| f(lane(a, w, k), lane(b, w, k), w))
}

/// The second operand as a vector of `W`-bit lanes.
#[inline(always)]
pub fn op2<const W: u32>(h: &Hart, i: &Inst, src: Src) -> u32 {
    match src {
        Src::Vec => h.x(i.rs2),
        Src::Sc => splat(h.x(i.rs2), W),
        Src::Sci => splat(i.imm as u32, W),
    }
}

/// `rd[k] = f(rs1[k], op2[k], W)`: the executor of every lane-wise operation.
#[inline(always)]
pub fn lanewise<const W: u32>(
    h: &mut Hart,
    i: &Inst,
    src: Src,
    f: impl Fn(u32, u32, u32) -> u32,
) -> Next {
    let b = op2::<W>(h, i, src);
    h.set_x(i.rd, map(h.x(i.rs1), b, W, f));
    Next::Seq
}

/// Defines a module `$m` with the six forms of an operation as functions `h`, `b`, `sc_h`, `sc_b`,
/// `sci_h` and `sci_b`, each calling the executor `$run::<width>(hart, inst, source, $arg)`.
macro_rules! forms {
    ($m:ident, $run:ident, $arg:expr) => {
        pub mod $m {
            #[allow(unused_imports)]
            use super::*;
            use $crate::isa::xcvsimd::Src;
            use $crate::isa::{Inst, Next};
            use $crate::{hart::Hart, memory::Bus};
            pub fn h(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<16>(hart, i, Src::Vec, $arg)
            }
            pub fn b(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<8>(hart, i, Src::Vec, $arg)
            }
            pub fn sc_h(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<16>(hart, i, Src::Sc, $arg)
            }
            pub fn sc_b(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<8>(hart, i, Src::Sc, $arg)
            }
            pub fn sci_h(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<16>(hart, i, Src::Sci, $arg)
            }
            pub fn sci_b(hart: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
                $run::<8>(hart, i, Src::Sci, $arg)
            }
        }
    };
}
pub(crate) use forms;

/// The six encoding rows of a [`forms!`] module: `funct3` 000 `.h`, 001 `.b`, 100 `.sc.h`,
/// 101 `.sc.b` (register forms, `funct1` = 0) and 110 `.sci.h`, 111 `.sci.b` (immediate `$imm`).
#[rustfmt::skip]
macro_rules! rows6 {
    ($m:ident, $name:literal, $f5:expr, $f:expr, $imm:ident, $class:ident) => {{
        let (c, imm) = (Class::$class, Imm::$imm);
        [
            rr(concat!("cv.", $name, ".h"), $f5, $f, 0, 0b000, c, $m::h),
            rr(concat!("cv.", $name, ".b"), $f5, $f, 0, 0b001, c, $m::b),
            rr(concat!("cv.", $name, ".sc.h"), $f5, $f, 0, 0b100, c, $m::sc_h),
            rr(concat!("cv.", $name, ".sc.b"), $f5, $f, 0, 0b101, c, $m::sc_b),
            ri(concat!("cv.", $name, ".sci.h"), $f5, $f, 0b110, imm, c, $m::sci_h),
            ri(concat!("cv.", $name, ".sci.b"), $f5, $f, 0b111, imm, c, $m::sci_b),
        ]
    }};
}
pub(crate) use rows6;

/// Concatenate row groups into one table (a constant expression).
macro_rules! table {
    ($($part:expr),* $(,)?) => {{
        const PARTS: &[&[Encoding]] = &[$(&$part),*];
        &$crate::isa::xcvsimd::concat::<{ $crate::isa::xcvsimd::total(PARTS) }>(PARTS)
    }};
}
pub(crate) use table;

/// Number of rows in `parts`.
pub const fn total(parts: &[&[Encoding]]) -> usize {
    let (mut n, mut p) = (0, 0);
    while p < parts.len() {
        n += parts[p].len();
        p += 1;
    }
    n
}

/// The rows of `parts` in order, as one array of `N` = [`total`] rows.
pub const fn concat<const N: usize>(parts: &[&[Encoding]]) -> [Encoding; N] {
    let mut out = [parts[0][0]; N];
    let (mut n, mut p) = (0, 0);
    while p < parts.len() {
        let mut j = 0;
        while j < parts[p].len() {
            out[n] = parts[p][j];
            n += 1;
            j += 1;
        }
        p += 1;
    }
    assert!(n == N, "row count mismatch");
    out
}

/// The match value of a SIMD row.
const fn matches(f5: u32, f: u32, funct1: u32, funct3: u32) -> u32 {
    f5 << 27 | f << 26 | funct1 << 25 | funct3 << 12 | OPCODE
}

/// A register-register row: `name rd, rs1, rs2`.
pub const fn rr(
    name: &'static str,
    f5: u32,
    f: u32,
    funct1: u32,
    funct3: u32,
    class: Class,
    exec: ExecFn,
) -> Encoding {
    let m = matches(f5, f, funct1, funct3);
    Encoding::new(
        EXT,
        name,
        MASK_RR,
        m,
        o::r,
        " {rd}, {rs1}, {rs2}",
        class,
        exec,
    )
}

/// A one-source row (`rs2` field zero): `name rd, rs1`.
pub const fn r1(name: &'static str, f5: u32, f: u32, funct3: u32, exec: ExecFn) -> Encoding {
    let m = matches(f5, f, 0, funct3);
    Encoding::new(
        EXT,
        name,
        MASK_R,
        m,
        rd_rs1,
        " {rd}, {rs1}",
        Class::Alu,
        exec,
    )
}

/// A row with a 6-bit immediate: `name rd, rs1, imm`.
pub const fn ri(
    name: &'static str,
    f5: u32,
    f: u32,
    funct3: u32,
    imm: Imm,
    class: Class,
    exec: ExecFn,
) -> Encoding {
    let ops = match imm {
        Imm::S => simm6 as super::OperandFn,
        Imm::U => uimm6,
    };
    let m = matches(f5, f, 0, funct3);
    Encoding::new(
        EXT,
        name,
        MASK_RI,
        m,
        ops,
        " {rd}, {rs1}, {imm}",
        class,
        exec,
    )
}

/// The raw 6-bit immediate: `Imm6[0]` in bit 25, `Imm6[5:1]` in bits 24:20.
pub const fn imm6(w: u32) -> u32 {
    o::bits(w, 24, 20) << 1 | o::bit(w, 25)
}

/// rd, rs1.
fn rd_rs1(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: o::rd(w),
        rs1: o::rs1(w),
        ..Ops::default()
    })
}

/// rd, rs1 and the 6-bit immediate sign-extended.
fn simm6(w: u32) -> Option<Ops> {
    Some(Ops {
        imm: o::sext(imm6(w), 6),
        ..rd_rs1(w)?
    })
}

/// rd, rs1 and the 6-bit immediate zero-extended.
fn uimm6(w: u32) -> Option<Ops> {
    Some(Ops {
        imm: imm6(w) as i32,
        ..rd_rs1(w)?
    })
}

/// Every xcvsimd row.
pub static ENCODINGS: &[Encoding] =
    table![arith::ROWS, dot::ROWS, shuffle::ROWS, cmp::ROWS, cplx::ROWS];
