//! SIMD bit manipulation, shuffle and pack (CV32E40P manual v2, "SIMD" > "SIMD Bit Manipulation
//! operations" and "SIMD Shuffle and Pack operations").
//!
//! * `cv.extract[u].{h,b} rd, rs1, imm`: lane `imm[0]` (`.h`) or `imm[1:0]` (`.b`) of `rs1`, sign-
//!   or zero-extended. `cv.insert.{h,b}` writes the low lane of `rs1` into that lane of `rd`, the
//!   other lanes keeping their old value. The 6-bit immediate is unsigned; the unused bits are
//!   ignored.
//! * `cv.shuffle.{h,b}`: lane `k` of `rd` is lane `sel[k]` of `rs1`, where `sel[k]` is bit 0 (`.h`)
//!   or bits 1:0 (`.b`) of lane `k` of `rs2`. `cv.shuffle.sci.h` takes `sel[k]` from immediate bit
//!   `k`; `cv.shuffleI{n}.sci.b` takes the selectors of bytes 0..2 from immediate bits 1:0, 3:2, 5:4
//!   and sets byte 3 to byte `n` of `rs1` (the selector byte is `n << 6 | imm6`).
//! * `cv.shuffle2.{h,b}`: as shuffle, but the next selector bit (bit 1 of a half, bit 2 of a byte)
//!   picks the source: 1 for `rs1`, 0 for the old `rd`.
//! * `cv.pack`: `rs1[15:0] : rs2[15:0]`; `cv.pack.h`: `rs1[31:16] : rs2[31:16]`; `cv.packhi.b` and
//!   `cv.packlo.b` write `rs1[7:0] : rs2[7:0]` into the upper or lower half of `rd`, the other half
//!   keeping its old value.

use super::*;
use crate::memory::Bus;

/// Number of lanes selectable by a selector: 2 halves or 4 bytes.
const fn lanes(w: u32) -> u32 {
    32 / w
}

/// `cv.extract.{h,b}` (`SIGNED`) and `cv.extractu.{h,b}`.
pub fn extract<const W: u32, const SIGNED: bool>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let v = lane(h.x(i.rs1), W, i.imm as u32 & (lanes(W) - 1));
    h.set_x(i.rd, if SIGNED { sx(v, W) as u32 } else { v });
    Next::Seq
}

/// `cv.insert.{h,b}`: reads the old `rd`.
pub fn insert<const W: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let shift = W * (i.imm as u32 & (lanes(W) - 1));
    let old = h.x(i.rd) & !(lane_mask(W) << shift);
    h.set_x(i.rd, old | (h.x(i.rs1) & lane_mask(W)) << shift);
    Next::Seq
}

/// `cv.shuffle.{h,b}`: selectors from the lanes of `rs2`.
pub fn shuffle<const W: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, sel) = (h.x(i.rs1), h.x(i.rs2));
    let r = from_lanes(W, |k| lane(a, W, lane(sel, W, k) & (lanes(W) - 1)));
    h.set_x(i.rd, r);
    Next::Seq
}

/// `cv.shuffle.sci.h` (`W` = 16, `TOP` = 0) and `cv.shuffleI{TOP}.sci.b` (`W` = 8): the selector of
/// lane `k` is field `k` of `TOP << 6 | imm6`, each field 1 (`.h`) or 2 (`.b`) bits wide.
pub fn shuffle_sci<const W: u32, const TOP: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, sel) = (h.x(i.rs1), TOP << 6 | i.imm as u32);
    let bits = lanes(W).trailing_zeros();
    let r = from_lanes(W, |k| lane(a, W, (sel >> (bits * k)) & (lanes(W) - 1)));
    h.set_x(i.rd, r);
    Next::Seq
}

/// `cv.shuffle2.{h,b}`: reads the old `rd` as the second source.
pub fn shuffle2<const W: u32>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let (a, sel, old) = (h.x(i.rs1), h.x(i.rs2), h.x(i.rd));
    let r = from_lanes(W, |k| {
        let s = lane(sel, W, k);
        let src = if s & lanes(W) != 0 { a } else { old };
        lane(src, W, s & (lanes(W) - 1))
    });
    h.set_x(i.rd, r);
    Next::Seq
}

/// `cv.pack`: `rs1[15:0]` high, `rs2[15:0]` low.
pub fn pack(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    h.set_x(i.rd, h.x(i.rs1) << 16 | h.x(i.rs2) & 0xffff);
    Next::Seq
}

/// `cv.pack.h`: `rs1[31:16]` high, `rs2[31:16]` low.
pub fn pack_h(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    h.set_x(i.rd, h.x(i.rs1) & 0xffff_0000 | h.x(i.rs2) >> 16);
    Next::Seq
}

/// `cv.packhi.b` (`HI`) and `cv.packlo.b`: `rs1[7:0] : rs2[7:0]` into one half of the old `rd`.
pub fn pack_b<const HI: bool>(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    let pair = (h.x(i.rs1) & 0xff) << 8 | h.x(i.rs2) & 0xff;
    let old = h.x(i.rd);
    let r = if HI {
        old & 0xffff | pair << 16
    } else {
        old & 0xffff_0000 | pair
    };
    h.set_x(i.rd, r);
    Next::Seq
}

use Class::Alu;
/// The extract/insert, shuffle and pack rows (F = 0, funct5 0b10111 and 0b11000..=0b11111).
#[rustfmt::skip]
pub const ROWS: &[Encoding] = &[
    //  name                  funct5   F  f1 funct3 imm          exec
    ri("cv.extract.h",        0b10111, 0,    0b000, Imm::U, Alu, extract::<16, true>),
    ri("cv.extract.b",        0b10111, 0,    0b001, Imm::U, Alu, extract::<8, true>),
    ri("cv.extractu.h",       0b10111, 0,    0b010, Imm::U, Alu, extract::<16, false>),
    ri("cv.extractu.b",       0b10111, 0,    0b011, Imm::U, Alu, extract::<8, false>),
    ri("cv.insert.h",         0b10111, 0,    0b100, Imm::U, Alu, insert::<16>),
    ri("cv.insert.b",         0b10111, 0,    0b101, Imm::U, Alu, insert::<8>),
    rr("cv.shuffle.h",        0b11000, 0, 0, 0b000,         Alu, shuffle::<16>),
    rr("cv.shuffle.b",        0b11000, 0, 0, 0b001,         Alu, shuffle::<8>),
    ri("cv.shuffle.sci.h",    0b11000, 0,    0b110, Imm::U, Alu, shuffle_sci::<16, 0>),
    ri("cv.shufflei0.sci.b",  0b11000, 0,    0b111, Imm::U, Alu, shuffle_sci::<8, 0>),
    ri("cv.shufflei1.sci.b",  0b11001, 0,    0b111, Imm::U, Alu, shuffle_sci::<8, 1>),
    ri("cv.shufflei2.sci.b",  0b11010, 0,    0b111, Imm::U, Alu, shuffle_sci::<8, 2>),
    ri("cv.shufflei3.sci.b",  0b11011, 0,    0b111, Imm::U, Alu, shuffle_sci::<8, 3>),
    rr("cv.shuffle2.h",       0b11100, 0, 0, 0b000,         Alu, shuffle2::<16>),
    rr("cv.shuffle2.b",       0b11100, 0, 0, 0b001,         Alu, shuffle2::<8>),
    rr("cv.pack",             0b11110, 0, 0, 0b000,         Alu, pack),
    rr("cv.pack.h",           0b11110, 0, 1, 0b000,         Alu, pack_h),
    rr("cv.packhi.b",         0b11111, 0, 1, 0b001,         Alu, pack_b::<true>),
    rr("cv.packlo.b",         0b11111, 0, 0, 0b001,         Alu, pack_b::<false>),
];
