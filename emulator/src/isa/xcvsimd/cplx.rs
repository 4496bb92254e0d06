//! SIMD complex-number operations (CV32E40P manual v2, "SIMD" > "SIMD Complex-number operations").
//! A complex number is a register holding the real part in bits 15:0 and the imaginary part in
//! bits 31:16, both signed 16-bit.
//!
//! * `cv.cplxmul.r[.divN]`: `rd[0] = (rs1[0]*rs2[0] - rs1[1]*rs2[1]) >>> (15 + log2 N)`, `rd[1]`
//!   keeps its old value; `cv.cplxmul.i[.divN]`: `rd[1] = (rs1[0]*rs2[1] + rs1[1]*rs2[0]) >>> ...`,
//!   `rd[0]` kept. The sum is formed at 32 bits (wrapping, as the CV32E40P dot-product datapath
//!   does, which matters only for `-32768 * -32768` twice), shifted arithmetically and truncated.
//! * `cv.cplxconj`: `{-rs1[1], rs1[0]}`, wrapping.
//! * `cv.subrotmj[.divN]`: `(rs1 - rs2) * -j`: `rd[1] = rs2[0] - rs1[0]`, `rd[0] = rs1[1] - rs2[1]`.
//! * `cv.add.divN`, `cv.sub.divN`: lane-wise sum or difference.
//!
//! In the last three, each 16-bit result wraps first and is then shifted right arithmetically by
//! 0 (no suffix), 1 (`.div2`), 2 (`.div4`) or 3 (`.div8`), as the manual's `(x & 0xFFFF) >> n` with
//! "arithmetic shift right" reads and the CV32E40P ALU computes.

use super::*;
use crate::memory::Bus;

/// A wrapped 16-bit lane shifted right arithmetically by `s`.
#[inline(always)]
fn div(x: u32, s: u32) -> u32 {
    (sx(x, 16) >> s) as u32 & 0xffff
}

/// Halves of a register, sign-extended: (real, imaginary).
#[inline(always)]
fn parts(v: u32) -> (i32, i32) {
    (sx(v, 16), sx(v >> 16, 16))
}

/// `cv.cplxmul.r` (`IMAG` false) and `cv.cplxmul.i`, shifted by `15 + S`.
pub fn cplxmul<const IMAG: bool, const S: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let ((ar, ai), (br, bi)) = (parts(h.x(i.rs1)), parts(h.x(i.rs2)));
    let old = h.x(i.rd);
    let r = if IMAG {
        let im = ar.wrapping_mul(bi).wrapping_add(ai.wrapping_mul(br));
        old & 0xffff | ((im >> (15 + S)) as u32) << 16
    } else {
        let re = ar.wrapping_mul(br).wrapping_sub(ai.wrapping_mul(bi));
        old & 0xffff_0000 | (re >> (15 + S)) as u32 & 0xffff
    };
    h.set_x(i.rd, r);
    Next::Seq
}

/// `cv.cplxconj`: negate the imaginary part.
pub fn cplxconj(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let a = h.x(i.rs1);
    h.set_x(i.rd, (a >> 16).wrapping_neg() << 16 | a & 0xffff);
    Next::Seq
}

/// `cv.subrotmj[.divN]`: `(rs1 - rs2) * -j`, each half then shifted by `S`.
pub fn subrotmj<const S: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, b) = (h.x(i.rs1), h.x(i.rs2));
    let re = div(lane(a, 16, 1).wrapping_sub(lane(b, 16, 1)), S);
    let im = div(lane(b, 16, 0).wrapping_sub(lane(a, 16, 0)), S);
    h.set_x(i.rd, im << 16 | re);
    Next::Seq
}

/// `cv.add.divN`: lane-wise sum shifted by `S`.
pub fn add_div<const S: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, b) = (h.x(i.rs1), h.x(i.rs2));
    h.set_x(i.rd, map(a, b, 16, |a, b, _| div(a.wrapping_add(b), S)));
    Next::Seq
}

/// `cv.sub.divN`: lane-wise difference shifted by `S`.
pub fn sub_div<const S: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, b) = (h.x(i.rs1), h.x(i.rs2));
    h.set_x(i.rd, map(a, b, 16, |a, b, _| div(a.wrapping_sub(b), S)));
    Next::Seq
}

use Class::{Alu, Mul};
/// The complex-number rows (F = 1, funct5 0b01010..=0b01110; funct3 000/010/100/110 = shift 0..3).
#[rustfmt::skip]
pub const ROWS: &[Encoding] = &[
    //  name                 funct5   F  f1 funct3 class exec
    rr("cv.cplxmul.r",       0b01010, 1, 0, 0b000, Mul, cplxmul::<false, 0>),
    rr("cv.cplxmul.i",       0b01010, 1, 1, 0b000, Mul, cplxmul::<true, 0>),
    rr("cv.cplxmul.r.div2",  0b01010, 1, 0, 0b010, Mul, cplxmul::<false, 1>),
    rr("cv.cplxmul.i.div2",  0b01010, 1, 1, 0b010, Mul, cplxmul::<true, 1>),
    rr("cv.cplxmul.r.div4",  0b01010, 1, 0, 0b100, Mul, cplxmul::<false, 2>),
    rr("cv.cplxmul.i.div4",  0b01010, 1, 1, 0b100, Mul, cplxmul::<true, 2>),
    rr("cv.cplxmul.r.div8",  0b01010, 1, 0, 0b110, Mul, cplxmul::<false, 3>),
    rr("cv.cplxmul.i.div8",  0b01010, 1, 1, 0b110, Mul, cplxmul::<true, 3>),
    r1("cv.cplxconj",        0b01011, 1,    0b000,      cplxconj),
    rr("cv.subrotmj",        0b01100, 1, 0, 0b000, Alu, subrotmj::<0>),
    rr("cv.subrotmj.div2",   0b01100, 1, 0, 0b010, Alu, subrotmj::<1>),
    rr("cv.subrotmj.div4",   0b01100, 1, 0, 0b100, Alu, subrotmj::<2>),
    rr("cv.subrotmj.div8",   0b01100, 1, 0, 0b110, Alu, subrotmj::<3>),
    rr("cv.add.div2",        0b01101, 1, 0, 0b010, Alu, add_div::<1>),
    rr("cv.add.div4",        0b01101, 1, 0, 0b100, Alu, add_div::<2>),
    rr("cv.add.div8",        0b01101, 1, 0, 0b110, Alu, add_div::<3>),
    rr("cv.sub.div2",        0b01110, 1, 0, 0b010, Alu, sub_div::<1>),
    rr("cv.sub.div4",        0b01110, 1, 0, 0b100, Alu, sub_div::<2>),
    rr("cv.sub.div8",        0b01110, 1, 0, 0b110, Alu, sub_div::<3>),
];
