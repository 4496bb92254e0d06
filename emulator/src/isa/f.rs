//! F: single-precision floating point (unprivileged spec, chapter 11). (Loads and stores so far;
//! the arithmetic arrives with the FPU module.)

use super::operands as o;
use super::rv32i::{load, store};
use super::{Class, Encoding, Inst, Next};
use crate::hart::Hart;
use crate::memory::Bus;

/// `flw` (also `c.flw`, `c.flwsp`).
pub fn flw(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    match load(bus, h.x(i.rs1).wrapping_add(i.imm as u32), 4, false) {
        Ok(v) => {
            h.set_f32(i.rd, v);
            Next::Seq
        }
        Err(t) => t,
    }
}

/// `fsw` (also `c.fsw`, `c.fswsp`).
pub fn fsw(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    store(bus, h.x(i.rs1).wrapping_add(i.imm as u32), 4, h.f32(i.rs2))
}

const I: u32 = 0x707f;
pub static ENCODINGS: &[Encoding] = &[
    Encoding::new(
        "f",
        "flw",
        I,
        0x2007,
        o::i,
        " {fd}, {imm}({rs1})",
        Class::Load,
        flw,
    ),
    Encoding::new(
        "f",
        "fsw",
        I,
        0x2027,
        o::s,
        " {fs2}, {imm}({rs1})",
        Class::Store,
        fsw,
    ),
];
