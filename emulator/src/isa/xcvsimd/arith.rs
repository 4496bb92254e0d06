//! SIMD ALU operations (CV32E40P manual v2, "SIMD" > "SIMD ALU operations"): add, sub, avg, avgu,
//! min, minu, max, maxu, srl, sra, sll, or, xor, and in their six forms, and abs.
//!
//! Sums wrap to the lane width. `avg`/`avgu` shift the wrapped sum right by one, arithmetically or
//! logically. Shifts use only the low 4 (`.h`) or 3 (`.b`) bits of each lane's shift amount, as the
//! manual states (LLVM accepts `.sci` amounts 0..15 and 0..7 and decodes any 6-bit value).
//! `.sci` immediates are sign-extended except for avgu, minu, maxu and the shifts.

use super::*;
use crate::memory::Bus;

forms!(add, lanewise, |a, b, _| a.wrapping_add(b));
forms!(sub, lanewise, |a, b, _| a.wrapping_sub(b));
forms!(avg, lanewise, |a, b, w| (sx(a + b, w) >> 1) as u32);
forms!(avgu, lanewise, |a, b, w| ((a + b) & lane_mask(w)) >> 1);
forms!(min, lanewise, |a, b, w| if sx(a, w) < sx(b, w) {
    a
} else {
    b
});
forms!(minu, lanewise, |a: u32, b, _| a.min(b));
forms!(max, lanewise, |a, b, w| if sx(a, w) > sx(b, w) {
    a
} else {
    b
});
forms!(maxu, lanewise, |a: u32, b, _| a.max(b));
forms!(srl, lanewise, |a, b, w| a >> (b & (w - 1)));
forms!(sra, lanewise, |a, b, w| (sx(a, w) >> (b & (w - 1))) as u32);
forms!(sll, lanewise, |a, b, w| a << (b & (w - 1)));
forms!(or, lanewise, |a, b, _| a | b);
forms!(xor, lanewise, |a, b, _| a ^ b);
forms!(and, lanewise, |a, b, _| a & b);

/// `cv.abs.h`: `|rs1[k]|`, wrapping (the most negative value stays itself).
pub fn abs_h(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let a = h.x(i.rs1);
    h.set_x(i.rd, map(a, 0, 16, |a, _, w| sx(a, w).unsigned_abs()));
    Next::Seq
}

/// `cv.abs.b`: `|rs1[k]|` per byte.
pub fn abs_b(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let a = h.x(i.rs1);
    h.set_x(i.rd, map(a, 0, 8, |a, _, w| sx(a, w).unsigned_abs()));
    Next::Seq
}

/// The SIMD ALU rows (F = 0, funct5 0b00000..=0b01110).
pub const ROWS: &[Encoding] = table![
    rows6!(add, "add", 0b00000, 0, S, Alu),
    rows6!(sub, "sub", 0b00001, 0, S, Alu),
    rows6!(avg, "avg", 0b00010, 0, S, Alu),
    rows6!(avgu, "avgu", 0b00011, 0, U, Alu),
    rows6!(min, "min", 0b00100, 0, S, Alu),
    rows6!(minu, "minu", 0b00101, 0, U, Alu),
    rows6!(max, "max", 0b00110, 0, S, Alu),
    rows6!(maxu, "maxu", 0b00111, 0, U, Alu),
    rows6!(srl, "srl", 0b01000, 0, U, Alu),
    rows6!(sra, "sra", 0b01001, 0, U, Alu),
    rows6!(sll, "sll", 0b01010, 0, U, Alu),
    rows6!(or, "or", 0b01011, 0, S, Alu),
    rows6!(xor, "xor", 0b01100, 0, S, Alu),
    rows6!(and, "and", 0b01101, 0, S, Alu),
    [
        r1("cv.abs.h", 0b01110, 0, 0b000, abs_h),
        r1("cv.abs.b", 0b01110, 0, 0b001, abs_b),
    ],
];
