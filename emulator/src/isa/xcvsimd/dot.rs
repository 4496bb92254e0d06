//! SIMD dot products (CV32E40P manual v2, "SIMD" > "SIMD Dot Product operations"):
//! `rd = [rd +] Σ rs1[k] * op2[k]` over the two halves or four bytes, wrapping at 32 bits.
//!
//! `dotup` treats both operands as unsigned, `dotusp` `rs1` as unsigned and `op2` as signed,
//! `dotsp` both as signed; the `sdot*` forms accumulate into the old value of `rd`. `.sci`
//! immediates are zero-extended for `(s)dotup`, sign-extended otherwise.

use super::*;

/// Signedness of the two operands and whether `rd` accumulates.
#[derive(Clone, Copy, Debug)]
pub struct Dot {
    pub rs1_signed: bool,
    pub op2_signed: bool,
    pub accumulate: bool,
}

/// The executor of every dot product.
#[inline(always)]
pub fn dot<const W: u32>(h: &mut Hart, i: &Inst, src: Src, d: Dot) -> Next {
    let (a, b) = (h.x(i.rs1), op2::<W>(h, i, src));
    let ext = |v: u32, signed: bool| if signed { sx(v, W) as u32 } else { v };
    let init = if d.accumulate { h.x(i.rd) } else { 0 };
    let sum = (0..32 / W).fold(init, |acc, k| {
        let p = ext(lane(a, W, k), d.rs1_signed).wrapping_mul(ext(lane(b, W, k), d.op2_signed));
        acc.wrapping_add(p)
    });
    h.set_x(i.rd, sum);
    Next::Seq
}

const fn kind(rs1_signed: bool, op2_signed: bool, accumulate: bool) -> Dot {
    Dot {
        rs1_signed,
        op2_signed,
        accumulate,
    }
}

forms!(dotup, dot, super::kind(false, false, false));
forms!(dotusp, dot, super::kind(false, true, false));
forms!(dotsp, dot, super::kind(true, true, false));
forms!(sdotup, dot, super::kind(false, false, true));
forms!(sdotusp, dot, super::kind(false, true, true));
forms!(sdotsp, dot, super::kind(true, true, true));

/// The dot-product rows (F = 0, funct5 0b10000..=0b10101), timed as multiplies.
pub const ROWS: &[Encoding] = table![
    rows6!(dotup, "dotup", 0b10000, 0, U, Mul),
    rows6!(dotusp, "dotusp", 0b10001, 0, S, Mul),
    rows6!(dotsp, "dotsp", 0b10010, 0, S, Mul),
    rows6!(sdotup, "sdotup", 0b10011, 0, U, Mul),
    rows6!(sdotusp, "sdotusp", 0b10100, 0, S, Mul),
    rows6!(sdotsp, "sdotsp", 0b10101, 0, S, Mul),
];
