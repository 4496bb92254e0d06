//! Zicsr (CSR instructions), Zifencei (`fence.i`) and the machine-mode system instructions
//! `mret` and `wfi` (privileged spec v1.12, section 3.3).
//!
//! A CSR instruction on a CSR that does not exist, or that writes a read-only one, is an illegal
//! instruction. `csrrs`/`csrrc` with `rs1 = x0` (and the immediate forms with 0) do not write, so
//! they may read read-only CSRs.

use super::operands as o;
use super::{Class, Encoding, Inst, Next, Ops};
use crate::csr;
use crate::hart::Hart;
use crate::memory::Bus;

#[derive(Clone, Copy)]
enum Op {
    Write,
    Set,
    Clear,
}

#[inline(always)]
fn csr_op(h: &mut Hart, i: &Inst, op: Op, src: u32, writes: bool) -> Next {
    let n = i.imm as u32 & 0xfff;
    let Some(old) = csr::read(h, n) else {
        return Next::illegal(i.raw);
    };
    if writes {
        let new = match op {
            Op::Write => src,
            Op::Set => old | src,
            Op::Clear => old & !src,
        };
        if !csr::write(h, n, new) {
            return Next::illegal(i.raw);
        }
    }
    h.set_x(i.rd, old);
    Next::Seq
}

fn csrrw(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Write, h.x(i.rs1), true)
}
fn csrrs(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Set, h.x(i.rs1), i.rs1 != 0)
}
fn csrrc(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Clear, h.x(i.rs1), i.rs1 != 0)
}
fn csrrwi(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Write, i.rs1 as u32, true)
}
fn csrrsi(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Set, i.rs1 as u32, i.rs1 != 0)
}
fn csrrci(h: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    csr_op(h, i, Op::Clear, i.rs1 as u32, i.rs1 != 0)
}

/// `fence.i`: the predecoded cache is already invalidated by every store into cached code.
fn fence_i(_: &mut Hart, _: &Inst, _: &mut Bus) -> Next {
    Next::Seq
}

fn mret(h: &mut Hart, _: &Inst, _: &mut Bus) -> Next {
    Next::Jump(h.mret())
}

/// `wfi`: the core sleeps until an interrupt or event wakes it.
fn wfi(_: &mut Hart, _: &Inst, _: &mut Bus) -> Next {
    Next::Sleep
}

/// rd, CSR number (in `imm`, unsigned), rs1 (or the 5-bit immediate in its place).
fn csr_ops(w: u32) -> Option<Ops> {
    Some(Ops {
        rd: o::rd(w),
        rs1: o::rs1(w),
        imm: o::bits(w, 31, 20) as i32,
        ..Ops::default()
    })
}

const I: u32 = 0x707f;
const CSR: &str = " {rd}, {csr}, {rs1}";
const CSRI: &str = " {rd}, {csr}, {zimm}";
use Class::*;
pub static ENCODINGS: &[Encoding] = &[
    Encoding::new("zicsr", "csrrw", I, 0x1073, csr_ops, CSR, Csr, csrrw),
    Encoding::new("zicsr", "csrrs", I, 0x2073, csr_ops, CSR, Csr, csrrs),
    Encoding::new("zicsr", "csrrc", I, 0x3073, csr_ops, CSR, Csr, csrrc),
    Encoding::new("zicsr", "csrrwi", I, 0x5073, csr_ops, CSRI, Csr, csrrwi),
    Encoding::new("zicsr", "csrrsi", I, 0x6073, csr_ops, CSRI, Csr, csrrsi),
    Encoding::new("zicsr", "csrrci", I, 0x7073, csr_ops, CSRI, Csr, csrrci),
    Encoding::new(
        "zifencei",
        "fence.i",
        I,
        0x100f,
        o::none,
        "",
        System,
        fence_i,
    ),
    Encoding::new(
        "priv",
        "mret",
        0xffff_ffff,
        0x3020_0073,
        o::none,
        "",
        System,
        mret,
    ),
    Encoding::new(
        "priv",
        "wfi",
        0xffff_ffff,
        0x1050_0073,
        o::none,
        "",
        System,
        wfi,
    ),
];
