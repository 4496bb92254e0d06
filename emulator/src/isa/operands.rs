//! Instruction-word fields and the operand formats of the base ISA (unprivileged spec, chapter 2):
//! R, R4, I, S, B, U and J. Extension modules with their own formats build them from these fields.

use super::Ops;

/// Bits `hi..=lo` of `w`, right-aligned.
#[inline]
pub const fn bits(w: u32, hi: u32, lo: u32) -> u32 {
    (w >> lo) & ((1u32 << (hi - lo + 1)) - 1)
}

/// Bit `b` of `w`.
#[inline]
pub const fn bit(w: u32, b: u32) -> u32 {
    (w >> b) & 1
}

/// Sign-extend the low `n` bits of `v`.
#[inline]
pub const fn sext(v: u32, n: u32) -> i32 {
    ((v << (32 - n)) as i32) >> (32 - n)
}

#[inline]
pub const fn rd(w: u32) -> u8 {
    bits(w, 11, 7) as u8
}
#[inline]
pub const fn rs1(w: u32) -> u8 {
    bits(w, 19, 15) as u8
}
#[inline]
pub const fn rs2(w: u32) -> u8 {
    bits(w, 24, 20) as u8
}
#[inline]
pub const fn rs3(w: u32) -> u8 {
    bits(w, 31, 27) as u8
}
#[inline]
pub const fn funct3(w: u32) -> u8 {
    bits(w, 14, 12) as u8
}

/// I-type immediate: `inst[31:20]`, sign-extended.
#[inline]
pub const fn imm_i(w: u32) -> i32 {
    (w as i32) >> 20
}
/// S-type immediate: `inst[31:25] | inst[11:7]`, sign-extended.
#[inline]
pub const fn imm_s(w: u32) -> i32 {
    sext((bits(w, 31, 25) << 5) | bits(w, 11, 7), 12)
}
/// B-type immediate (a multiple of 2).
#[inline]
pub const fn imm_b(w: u32) -> i32 {
    sext(
        (bit(w, 31) << 12) | (bit(w, 7) << 11) | (bits(w, 30, 25) << 5) | (bits(w, 11, 8) << 1),
        13,
    )
}
/// U-type immediate: `inst[31:12] << 12`.
#[inline]
pub const fn imm_u(w: u32) -> i32 {
    (w & 0xffff_f000) as i32
}
/// J-type immediate (a multiple of 2).
#[inline]
pub const fn imm_j(w: u32) -> i32 {
    sext(
        (bit(w, 31) << 20) | (bits(w, 19, 12) << 12) | (bit(w, 20) << 11) | (bits(w, 30, 21) << 1),
        21,
    )
}

/// rd, rs1, rs2.
pub fn r(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: rd(w),
        rs1: rs1(w),
        rs2: rs2(w),
        ..Ops::default()
    })
}

/// The reserved static rounding modes 5 and 6 make an F/Zfh encoding illegal (unprivileged spec,
/// table 13.1: "Reserved for future use"), as LLVM's decoder also treats them.
fn valid_rm(w: u32) -> bool {
    !matches!(funct3(w), 5 | 6)
}

/// rd, rs1, rs2, rs3 and the rounding mode (fused multiply-add); `None` for a reserved rm.
pub fn r4(w: u32) -> Option<Ops> {
    if !valid_rm(w) {
        return None;
    }
    Some(Ops {
        rd: rd(w),
        rs1: rs1(w),
        rs2: rs2(w),
        rs3: rs3(w),
        rm: funct3(w),
        ..Ops::default()
    })
}

/// rd, rs1, rs2 and the rounding mode; `None` for a reserved rm.
pub fn r_rm(w: u32) -> Option<Ops> {
    if !valid_rm(w) {
        return None;
    }
    Some(Ops {
        rd: rd(w),
        rs1: rs1(w),
        rs2: rs2(w),
        rm: funct3(w),
        ..Ops::default()
    })
}

/// rd, rs1, I immediate.
pub fn i(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: rd(w),
        rs1: rs1(w),
        imm: imm_i(w),
        ..Ops::default()
    })
}

/// rd, rs1, 5-bit shift amount in `imm`.
pub fn shamt(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: rd(w),
        rs1: rs1(w),
        imm: bits(w, 24, 20) as i32,
        ..Ops::default()
    })
}

/// rs1, rs2, S immediate.
pub fn s(w: u32) -> Option<Ops> {
    Some(Ops {
        rs1: rs1(w),
        rs2: rs2(w),
        imm: imm_s(w),
        ..Ops::default()
    })
}

/// rs1, rs2, B offset.
pub fn b(w: u32) -> Option<Ops> {
    Some(Ops {
        rs1: rs1(w),
        rs2: rs2(w),
        imm: imm_b(w),
        ..Ops::default()
    })
}

/// rd, U immediate (already shifted left by 12).
pub fn u(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: rd(w),
        imm: imm_u(w),
        ..Ops::default()
    })
}

/// rd, J offset.
pub fn j(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: rd(w),
        imm: imm_j(w),
        ..Ops::default()
    })
}

/// No operands.
pub fn none(_: u32) -> Option<Ops> {
    Some(Ops::default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn immediates() {
        // beq x0, x0, -4 = 0xfe000ee3
        assert_eq!(imm_b(0xfe00_0ee3), -4);
        // jal x0, -8 = 0xff9ff06f
        assert_eq!(imm_j(0xff9f_f06f), -8);
        // sw a0, -4(sp) = 0xfea12e23
        assert_eq!(imm_s(0xfea1_2e23), -4);
        // addi a0, a0, -1 = 0xfff50513
        assert_eq!(imm_i(0xfff5_0513), -1);
        assert_eq!(sext(0b111, 3), -1);
        assert_eq!(sext(0b011, 3), 3);
    }
}
