//! XCVelw: the CORE-V event load `cv.elw rd, imm(rs1)` (CV32E40P v2 user manual, "CORE-V
//! Instruction Set Custom Extensions", section "Event Load Instruction"; encoding as LLVM's
//! `RISCVInstrInfoXCV.td`: I-type, opcode custom-0, funct3 011).
//!
//! Functionally it is a word load, `rd = Mem32(rs1 + sext(imm))`. On a PULP cluster the address
//! is an event-unit register and the load puts the core to sleep until an event arrives (manual
//! section "PULP Cluster Extension"); that behaviour belongs to the cluster model, which recognizes
//! the instruction by its [`Class::EventLoad`]. Here a fault traps like `lw`.

use super::operands as o;
use super::rv32i::load;
use super::{Class, Encoding, Inst, Next};
use crate::hart::Hart;
use crate::memory::Bus;

/// `cv.elw`: a word load at `rs1 + imm`.
pub fn elw(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    match load(bus, h.x(i.rs1).wrapping_add(i.imm as u32), 4, false) {
        Ok(v) => {
            h.set_x(i.rd, v);
            Next::Seq
        }
        Err(t) => t,
    }
}

/// The one encoding of XCVelw.
pub static ENCODINGS: &[Encoding] = &[Encoding::new(
    "xcvelw",
    "cv.elw",
    0x707f,
    0x300b,
    o::i,
    " {rd}, {imm}({rs1})",
    Class::EventLoad,
    elw,
)];

#[cfg(test)]
mod tests {
    use crate::hart::Hart;
    use crate::isa::{cause, decode, Class, Next};
    use crate::memory::Bus;

    /// `cv.elw rd, imm(rs1)`.
    fn elw(rd: u32, rs1: u32, imm: i32) -> u32 {
        ((imm as u32) << 20) | rs1 << 15 | 0b011 << 12 | rd << 7 | 0x0b
    }

    #[test]
    fn loads_a_word() {
        let mut h = Hart::new(0, 0);
        let mut bus = Bus::gap9(0);
        bus.store(0x1000_0ff8, 4, 0xdead_beef).unwrap();
        h.x[11] = 0x1000_1000;
        let i = decode(elw(10, 11, -8)).unwrap();
        assert_eq!(i.disasm(), "cv.elw a0, -8(a1)");
        assert_eq!(i.encoding().unwrap().class, Class::EventLoad);
        assert_eq!((i.exec)(&mut h, &i, &mut bus), Next::Seq);
        assert_eq!(h.x[10], 0xdead_beef);
        assert_eq!(h.x[11], 0x1000_1000, "no write-back");
    }

    #[test]
    fn fault_traps() {
        let mut h = Hart::new(0, 0);
        let mut bus = Bus::gap9(0);
        h.x[11] = 0x40;
        let i = decode(elw(10, 11, 4)).unwrap();
        let next = (i.exec)(&mut h, &i, &mut bus);
        assert!(matches!(next, Next::Trap(e) if e.cause == cause::LOAD_ACCESS && e.tval == 0x44));
        assert_eq!(h.x[10], 0);
    }
}
