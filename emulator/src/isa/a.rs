//! A: atomic instructions (unprivileged spec, chapter 8): `lr.w`/`sc.w` with a reservation kept by
//! the bus (any store to the reserved word clears it), and the `amo*.w` read-modify-write
//! operations. The emulator's memory is sequentially consistent, so the aq/rl bits only affect the
//! disassembly. A misaligned address raises the misaligned exception (the A extension does not
//! allow misaligned atomics), an unmapped one the access fault.

use super::operands as o;
use super::rv32i::load;
use super::{cause, Class, Encoding, Exception, Inst, Next, Ops};
use crate::hart::Hart;
use crate::memory::Bus;

fn misaligned(c: u32, addr: u32) -> Next {
    Next::Trap(Exception {
        cause: c,
        tval: addr,
    })
}

fn store_fault(addr: u32) -> Next {
    Next::Trap(Exception {
        cause: cause::STORE_ACCESS,
        tval: addr,
    })
}

fn lr_w(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    let a = h.x(i.rs1);
    if a & 3 != 0 {
        return misaligned(cause::MISALIGNED_LOAD, a);
    }
    match load(bus, a, 4, false) {
        Ok(v) => {
            bus.reserve(h.hartid, a);
            h.set_x(i.rd, v);
            Next::Seq
        }
        Err(t) => t,
    }
}

fn sc_w(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
    let a = h.x(i.rs1);
    if a & 3 != 0 {
        return misaligned(cause::MISALIGNED_STORE, a);
    }
    if !bus.is_ram(a, 4) {
        return store_fault(a);
    }
    if bus.take_reservation(h.hartid, a) {
        if bus.store(a, 4, h.x(i.rs2)).is_err() {
            return store_fault(a);
        }
        h.set_x(i.rd, 0);
    } else {
        h.set_x(i.rd, 1);
    }
    Next::Seq
}

/// Read-modify-write: `rd` gets the old value, memory gets `f(old, rs2)`.
#[inline(always)]
fn amo(h: &mut Hart, i: &Inst, bus: &mut Bus, f: fn(u32, u32) -> u32) -> Next {
    let a = h.x(i.rs1);
    if a & 3 != 0 {
        return misaligned(cause::MISALIGNED_STORE, a);
    }
    let Ok(old) = bus.load(a, 4) else {
        return store_fault(a);
    };
    let new = f(old, h.x(i.rs2));
    if bus.store(a, 4, new).is_err() {
        return store_fault(a);
    }
    h.set_x(i.rd, old);
    Next::Seq
}

macro_rules! amo_op {
    ($name:ident, |$a:ident, $b:ident| $e:expr) => {
        fn $name(h: &mut Hart, i: &Inst, bus: &mut Bus) -> Next {
            amo(h, i, bus, |$a, $b| $e)
        }
    };
}
amo_op!(amoswap, |_a, b| b);
amo_op!(amoadd, |a, b| a.wrapping_add(b));
amo_op!(amoxor, |a, b| a ^ b);
amo_op!(amoand, |a, b| a & b);
amo_op!(amoor, |a, b| a | b);
amo_op!(amomin, |a, b| (a as i32).min(b as i32) as u32);
amo_op!(amomax, |a, b| (a as i32).max(b as i32) as u32);
amo_op!(amominu, |a, b| a.min(b));
amo_op!(amomaxu, |a, b| a.max(b));

/// rd, rs1, rs2 and the aq/rl bits (26:25) in `rm`.
fn amo_ops(w: u32) -> Option<Ops> {
    Some(Ops {
        rm: o::bits(w, 26, 25) as u8,
        ..o::r(w)?
    })
}

const AMO: u32 = 0xf800_707f;
const S: &str = "{aqrl} {rd}, {rs2}, ({rs1})";
use Class::Amo as C;
pub static ENCODINGS: &[Encoding] = &[
    Encoding::new(
        "a",
        "lr.w",
        0xf9f0_707f,
        0x1000_202f,
        amo_ops,
        "{aqrl} {rd}, ({rs1})",
        C,
        lr_w,
    ),
    Encoding::new("a", "sc.w", AMO, 0x1800_202f, amo_ops, S, C, sc_w),
    Encoding::new("a", "amoswap.w", AMO, 0x0800_202f, amo_ops, S, C, amoswap),
    Encoding::new("a", "amoadd.w", AMO, 0x0000_202f, amo_ops, S, C, amoadd),
    Encoding::new("a", "amoxor.w", AMO, 0x2000_202f, amo_ops, S, C, amoxor),
    Encoding::new("a", "amoand.w", AMO, 0x6000_202f, amo_ops, S, C, amoand),
    Encoding::new("a", "amoor.w", AMO, 0x4000_202f, amo_ops, S, C, amoor),
    Encoding::new("a", "amomin.w", AMO, 0x8000_202f, amo_ops, S, C, amomin),
    Encoding::new("a", "amomax.w", AMO, 0xa000_202f, amo_ops, S, C, amomax),
    Encoding::new("a", "amominu.w", AMO, 0xc000_202f, amo_ops, S, C, amominu),
    Encoding::new("a", "amomaxu.w", AMO, 0xe000_202f, amo_ops, S, C, amomaxu),
];
