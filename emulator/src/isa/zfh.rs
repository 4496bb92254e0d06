//! Zfh: half-precision floating point (the ratified "Zfh and Zfhmin" chapter of the unprivileged
//! spec, version 1.0), with FLEN = 32 and no D: half values are NaN-boxed in the 32-bit float
//! registers, and an operand that is not properly boxed reads as the canonical half NaN ("NaN Boxing
//! of Narrower Values", section 12.2 of v20191213). The transfer
//! instructions (`flh`/`fsh`, `fmv.h.x`/`fmv.x.h`) box what they write and move the low 16 bits
//! unchecked. The semantics are the generic ones of the F extension instantiated for binary16.

use super::f::{
    fadd, fclass, fcmp, fcvt_format, fcvt_from_int, fcvt_to_int, fdiv, fmadd, fminmax, fmul, fsgnj,
    fsqrt, fsub, require_fs, M_F3, M_F3R2, M_LS, M_R4, M_RM, M_RM2, T_CMP, T_FROM_X, T_MV_F,
    T_MV_X, T_R4, T_RR, T_RRR, T_SGNJ, T_TO_X,
};
use super::fpu::{F16, F32};
use super::operands as o;
use super::rv32i::{load, store};
use super::{Class, Encoding, Inst, Next};
use crate::hart::Hart;
use crate::memory::Bus;

/// `flh`: load 16 bits and NaN-box them.
fn flh(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    require_fs!(h, i);
    match load(bus, h.x(i.rs1).wrapping_add(i.imm as u32), 2, false) {
        Ok(v) => {
            h.set_f16(i.rd, v as u16);
            Next::Seq
        }
        Err(t) => t,
    }
}

/// `fsh`: store the low 16 bits of the register, boxed or not.
fn fsh(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    require_fs!(h, i);
    store(
        bus,
        h.x(i.rs1).wrapping_add(i.imm as u32),
        2,
        h.f32(i.rs2) & 0xffff,
    )
}

/// `fmv.x.h`: the low 16 bits of the register, sign-extended.
fn fmv_x_h(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    require_fs!(h, i);
    h.set_x(i.rd, h.f32(i.rs1) as u16 as i16 as i32 as u32);
    Next::Seq
}

/// `fmv.h.x`: the low 16 bits of the integer register, NaN-boxed.
fn fmv_h_x(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    require_fs!(h, i);
    h.set_f16(i.rd, h.x(i.rs1) as u16);
    Next::Seq
}

/// `fcvt.s.h` is exact; LLVM omits its rounding mode when it is `rne` (its "legacy" `frm` operand).
const T_WIDEN: &str = " {fd}, {fs1}{rmlegacy}";

use Class::{FDivSqrtH, Fpu};
#[rustfmt::skip]
pub static ENCODINGS: &[Encoding] = &[
    Encoding::new("zfh", "flh", M_LS, 0x1007, o::i, " {fd}, {imm}({rs1})", Class::Load, flh),
    Encoding::new("zfh", "fsh", M_LS, 0x1027, o::s, " {fs2}, {imm}({rs1})", Class::Store, fsh),
    Encoding::new("zfh", "fmadd.h", M_R4, 0x0400_0043, o::r4, T_R4, Fpu, fmadd::<F16, false, false>),
    Encoding::new("zfh", "fmsub.h", M_R4, 0x0400_0047, o::r4, T_R4, Fpu, fmadd::<F16, false, true>),
    Encoding::new("zfh", "fnmsub.h", M_R4, 0x0400_004b, o::r4, T_R4, Fpu, fmadd::<F16, true, false>),
    Encoding::new("zfh", "fnmadd.h", M_R4, 0x0400_004f, o::r4, T_R4, Fpu, fmadd::<F16, true, true>),
    Encoding::new("zfh", "fadd.h", M_RM, 0x0400_0053, o::r_rm, T_RRR, Fpu, fadd::<F16>),
    Encoding::new("zfh", "fsub.h", M_RM, 0x0c00_0053, o::r_rm, T_RRR, Fpu, fsub::<F16>),
    Encoding::new("zfh", "fmul.h", M_RM, 0x1400_0053, o::r_rm, T_RRR, Fpu, fmul::<F16>),
    Encoding::new("zfh", "fdiv.h", M_RM, 0x1c00_0053, o::r_rm, T_RRR, FDivSqrtH, fdiv::<F16>),
    Encoding::new("zfh", "fsqrt.h", M_RM2, 0x5c00_0053, o::r_rm, T_RR, FDivSqrtH, fsqrt::<F16>),
    Encoding::new("zfh", "fsgnj.h", M_F3, 0x2400_0053, o::r, T_SGNJ, Fpu, fsgnj::<F16, 0>),
    Encoding::new("zfh", "fsgnjn.h", M_F3, 0x2400_1053, o::r, T_SGNJ, Fpu, fsgnj::<F16, 1>),
    Encoding::new("zfh", "fsgnjx.h", M_F3, 0x2400_2053, o::r, T_SGNJ, Fpu, fsgnj::<F16, 2>),
    Encoding::new("zfh", "fmin.h", M_F3, 0x2c00_0053, o::r, T_SGNJ, Fpu, fminmax::<F16, false>),
    Encoding::new("zfh", "fmax.h", M_F3, 0x2c00_1053, o::r, T_SGNJ, Fpu, fminmax::<F16, true>),
    Encoding::new("zfh", "fcvt.s.h", M_RM2, 0x4020_0053, o::r_rm, T_WIDEN, Fpu, fcvt_format::<F16, F32>),
    Encoding::new("zfh", "fcvt.h.s", M_RM2, 0x4400_0053, o::r_rm, T_RR, Fpu, fcvt_format::<F32, F16>),
    Encoding::new("zfh", "fcvt.w.h", M_RM2, 0xc400_0053, o::r_rm, T_TO_X, Fpu, fcvt_to_int::<F16, true>),
    Encoding::new("zfh", "fcvt.wu.h", M_RM2, 0xc410_0053, o::r_rm, T_TO_X, Fpu, fcvt_to_int::<F16, false>),
    Encoding::new("zfh", "fmv.x.h", M_F3R2, 0xe400_0053, o::r, T_MV_X, Fpu, fmv_x_h),
    Encoding::new("zfh", "feq.h", M_F3, 0xa400_2053, o::r, T_CMP, Fpu, fcmp::<F16, 0>),
    Encoding::new("zfh", "flt.h", M_F3, 0xa400_1053, o::r, T_CMP, Fpu, fcmp::<F16, 1>),
    Encoding::new("zfh", "fle.h", M_F3, 0xa400_0053, o::r, T_CMP, Fpu, fcmp::<F16, 2>),
    Encoding::new("zfh", "fclass.h", M_F3R2, 0xe400_1053, o::r, T_MV_X, Fpu, fclass::<F16>),
    Encoding::new("zfh", "fcvt.h.w", M_RM2, 0xd400_0053, o::r_rm, T_FROM_X, Fpu, fcvt_from_int::<F16, true>),
    Encoding::new("zfh", "fcvt.h.wu", M_RM2, 0xd410_0053, o::r_rm, T_FROM_X, Fpu, fcvt_from_int::<F16, false>),
    Encoding::new("zfh", "fmv.h.x", M_F3R2, 0xf400_0053, o::r, T_MV_F, Fpu, fmv_h_x),
];
