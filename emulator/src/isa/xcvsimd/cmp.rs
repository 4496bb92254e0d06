//! SIMD comparisons (CV32E40P manual v2, "SIMD" > "SIMD Comparison operations"): each lane of the
//! result is all ones when the comparison of `rs1[k]` with `op2[k]` holds, zero otherwise.
//!
//! `.sci` immediates are sign-extended for the signed comparisons and zero-extended for the
//! unsigned ones. The manual only says "unsigned comparison" for the latter (its default being
//! sign extension); LLVM (`uimm6`) and the CV32E40P decoder (`IMMB_VU`) zero-extend, and so do we.

use super::*;

/// `rd[k] = cond(rs1[k], op2[k]) ? all ones : 0`.
#[inline(always)]
pub fn compare<const W: u32>(
    h: &mut Hart,
    i: &Inst,
    src: Src,
    cond: impl Fn(u32, u32, u32) -> bool,
) -> Next {
    lanewise::<W>(
        h,
        i,
        src,
        |a, b, w| if cond(a, b, w) { u32::MAX } else { 0 },
    )
}

forms!(cmpeq, compare, |a, b, _| a == b);
forms!(cmpne, compare, |a, b, _| a != b);
forms!(cmpgt, compare, |a, b, w| sx(a, w) > sx(b, w));
forms!(cmpge, compare, |a, b, w| sx(a, w) >= sx(b, w));
forms!(cmplt, compare, |a, b, w| sx(a, w) < sx(b, w));
forms!(cmple, compare, |a, b, w| sx(a, w) <= sx(b, w));
forms!(cmpgtu, compare, |a, b, _| a > b);
forms!(cmpgeu, compare, |a, b, _| a >= b);
forms!(cmpltu, compare, |a, b, _| a < b);
forms!(cmpleu, compare, |a, b, _| a <= b);

/// The comparison rows (F = 1, funct5 0b00000..=0b01001).
pub const ROWS: &[Encoding] = table![
    rows6!(cmpeq, "cmpeq", 0b00000, 1, S, Alu),
    rows6!(cmpne, "cmpne", 0b00001, 1, S, Alu),
    rows6!(cmpgt, "cmpgt", 0b00010, 1, S, Alu),
    rows6!(cmpge, "cmpge", 0b00011, 1, S, Alu),
    rows6!(cmplt, "cmplt", 0b00100, 1, S, Alu),
    rows6!(cmple, "cmple", 0b00101, 1, S, Alu),
    rows6!(cmpgtu, "cmpgtu", 0b00110, 1, U, Alu),
    rows6!(cmpgeu, "cmpgeu", 0b00111, 1, U, Alu),
    rows6!(cmpltu, "cmpltu", 0b01000, 1, U, Alu),
    rows6!(cmpleu, "cmpleu", 0b01001, 1, U, Alu),
];
