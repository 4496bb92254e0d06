//! What gdb sees of the cluster: the register set of a core (its target description, the XML
//! format of the GDB manual's appendix "Target Descriptions", with the standard RISC-V features
//! `org.gnu.gdb.riscv.cpu`, `.fpu` and `.csr`), register reads and writes on a [`Hart`], and
//! memory reads and writes on the [`Bus`] without device side effects.
//!
//! Register numbers (the `p`/`P` packets' numbering, the one gdb's own RISC-V descriptions
//! use): x0-x31 are 0-31, pc is 32, f0-f31 are 33-64 and a CSR is 65 + its CSR number (`fflags`
//! 66, `mstatus` 833). Under the gap9 ISA floats live in the integer registers (Zfinx): there is
//! no fpu feature, and `fflags`, `frm` and `fcsr` are in the csr feature, with the hardware-loop
//! CSRs.

use crate::csr;
use crate::hart::Hart;
use crate::isa::profile::Isa;
use crate::memory::Bus;

/// The pc's register number.
pub const PC: usize = 32;
/// The first float register's number.
pub const F0: usize = 33;
/// A CSR's register number is this plus its CSR number.
pub const CSR0: usize = 65;

const X_NAMES: [&str; 32] = [
    "zero", "ra", "sp", "gp", "tp", "t0", "t1", "t2", "fp", "s1", "a0", "a1", "a2", "a3", "a4",
    "a5", "a6", "a7", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "t3", "t4",
    "t5", "t6",
];

const F_NAMES: [&str; 32] = [
    "ft0", "ft1", "ft2", "ft3", "ft4", "ft5", "ft6", "ft7", "fs0", "fs1", "fa0", "fa1", "fa2",
    "fa3", "fa4", "fa5", "fa6", "fa7", "fs2", "fs3", "fs4", "fs5", "fs6", "fs7", "fs8", "fs9",
    "fs10", "fs11", "ft8", "ft9", "ft10", "ft11",
];

/// The machine CSRs the harts model, as the csr feature lists them.
const CSRS: [u32; 15] = [
    csr::MSTATUS,
    csr::MISA,
    csr::MIE,
    csr::MTVEC,
    csr::MCOUNTINHIBIT,
    csr::MSCRATCH,
    csr::MEPC,
    csr::MCAUSE,
    csr::MTVAL,
    csr::MIP,
    csr::MCYCLE,
    csr::MINSTRET,
    csr::MCYCLEH,
    csr::MINSTRETH,
    csr::MHARTID,
];

const FP_CSRS: [u32; 3] = [csr::FFLAGS, csr::FRM, csr::FCSR];
const HWLOOP_CSRS: [u32; 6] = [
    csr::LPSTART0,
    csr::LPEND0,
    csr::LPCOUNT0,
    csr::LPSTART1,
    csr::LPEND1,
    csr::LPCOUNT1,
];

fn reg(out: &mut String, name: &str, regnum: usize, ty: &str, group: Option<&str>) {
    out.push_str(&format!(
        "  <reg name=\"{name}\" bitsize=\"32\" type=\"{ty}\" regnum=\"{regnum}\""
    ));
    if let Some(g) = group {
        out.push_str(&format!(" group=\"{g}\""));
    }
    out.push_str("/>\n");
}

/// The target description (`target.xml`) of a core under `isa`.
pub fn target_xml(isa: Isa) -> String {
    let mut x = String::from(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE target SYSTEM \"gdb-target.dtd\">\n<target version=\"1.0\">\n\
         <architecture>riscv:rv32</architecture>\n<feature name=\"org.gnu.gdb.riscv.cpu\">\n",
    );
    for (k, n) in X_NAMES.iter().enumerate() {
        let ty = match k {
            1 => "code_ptr",
            2 | 8 => "data_ptr",
            _ => "int",
        };
        reg(&mut x, n, k, ty, None);
    }
    reg(&mut x, "pc", PC, "code_ptr", None);
    x.push_str("</feature>\n");
    let fpu = isa != Isa::Gap9;
    if fpu {
        x.push_str("<feature name=\"org.gnu.gdb.riscv.fpu\">\n");
        for (k, n) in F_NAMES.iter().enumerate() {
            reg(&mut x, n, F0 + k, "ieee_single", None);
        }
        for c in FP_CSRS {
            reg(&mut x, name(c), CSR0 + c as usize, "int", Some("float"));
        }
        x.push_str("</feature>\n");
    }
    x.push_str("<feature name=\"org.gnu.gdb.riscv.csr\">\n");
    let mut csrs: Vec<u32> = CSRS.to_vec();
    if !fpu {
        csrs.extend(FP_CSRS);
        csrs.extend(HWLOOP_CSRS);
    }
    csrs.sort_unstable();
    for c in csrs {
        reg(&mut x, name(c), CSR0 + c as usize, "int", Some("system"));
    }
    x.push_str("</feature>\n</target>\n");
    x
}

fn name(c: u32) -> &'static str {
    match c {
        csr::LPSTART0 => "lpstart0",
        csr::LPEND0 => "lpend0",
        csr::LPCOUNT0 => "lpcount0",
        csr::LPSTART1 => "lpstart1",
        csr::LPEND1 => "lpend1",
        csr::LPCOUNT1 => "lpcount1",
        _ => csr::name(c).unwrap_or("csr"),
    }
}

/// Is register `n` part of the description under `isa`?
pub fn described(isa: Isa, n: usize) -> bool {
    let fpu = isa != Isa::Gap9;
    match n {
        0..=32 => true,
        33..=64 => fpu,
        _ => n.checked_sub(CSR0).is_some_and(|c| {
            let c = c as u32;
            CSRS.contains(&c) || FP_CSRS.contains(&c) || (!fpu && HWLOOP_CSRS.contains(&c))
        }),
    }
}

/// Register `n` of `h` (`None`: not a register, or not readable now, as the float CSRs with
/// `mstatus.FS` Off).
pub fn read_reg(isa: Isa, h: &Hart, n: usize) -> Option<u32> {
    if !described(isa, n) {
        return None;
    }
    match n {
        0..=31 => Some(h.x[n]),
        PC => Some(h.pc),
        33..=64 => Some(h.f[n - F0]),
        _ => csr::read(h, (n - CSR0) as u32),
    }
}

/// Write register `n` of `h`; `false` if it is not a writable register.
pub fn write_reg(isa: Isa, h: &mut Hart, n: usize, v: u32) -> bool {
    if !described(isa, n) {
        return false;
    }
    match n {
        0 => true, // x0 stays 0
        1..=31 => {
            h.set_x(n as u8, v);
            true
        }
        PC => {
            h.pc = v;
            true
        }
        33..=64 => {
            h.f[n - F0] = v;
            true
        }
        _ => csr::write(h, (n - CSR0) as u32, v),
    }
}

/// The registers of the `g` packet: x0-x31 and pc (gdb reads the others with `p`).
pub const G_REGS: usize = 33;

/// A register value as the protocol writes it: 8 hex digits, target (little-endian) byte order.
pub fn hex_reg(v: u32) -> String {
    v.to_le_bytes().iter().map(|b| format!("{b:02x}")).collect()
}

/// Parse 8 hex digits in target byte order.
pub fn parse_reg(s: &[u8]) -> Option<u32> {
    if s.len() != 8 {
        return None;
    }
    let mut b = [0u8; 4];
    for (k, d) in b.iter_mut().enumerate() {
        *d = u8::from_str_radix(std::str::from_utf8(&s[2 * k..2 * k + 2]).ok()?, 16).ok()?;
    }
    Some(u32::from_le_bytes(b))
}

/// Read up to `len` bytes of memory at `addr` without side effects: the bytes up to the first
/// one that is not RAM (device registers are never read); `None` if the first is not.
pub fn read_memory(bus: &Bus, addr: u32, len: u32) -> Option<Vec<u8>> {
    match bus.read_bytes(addr, len) {
        Ok(v) => Some(v),
        Err(f) => {
            let n = f.addr.wrapping_sub(addr);
            (n > 0 && n < len)
                .then(|| bus.read_bytes(addr, n).ok())
                .flatten()
        }
    }
}

/// Write `bytes` at `addr`, RAM only (`false`, and nothing written, if any byte is not RAM). The
/// bytes go through the bus's stores so that predecoded code they overwrite is decoded again.
pub fn write_memory(bus: &mut Bus, addr: u32, bytes: &[u8]) -> bool {
    if u32::try_from(bytes.len()).map_or(true, |n| !bus.is_ram(addr, n)) {
        return false;
    }
    let saved = bus.last_access;
    for (k, &b) in bytes.iter().enumerate() {
        if bus.store(addr.wrapping_add(k as u32), 1, b as u32).is_err() {
            bus.last_access = saved;
            return false;
        }
    }
    bus.last_access = saved;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registers_round_trip_through_their_numbers() {
        let mut h = Hart::new(0x8000_0000, 3);
        assert!(write_reg(Isa::Corev, &mut h, 10, 0x1234));
        assert_eq!(h.x[10], 0x1234);
        assert!(write_reg(Isa::Corev, &mut h, 0, 7));
        assert_eq!(read_reg(Isa::Corev, &h, 0), Some(0));
        assert!(write_reg(Isa::Corev, &mut h, PC, 0x8000_0010));
        assert_eq!(read_reg(Isa::Corev, &h, PC), Some(0x8000_0010));
        assert!(write_reg(Isa::Corev, &mut h, F0 + 2, 0x3f80_0000));
        assert_eq!(h.f[2], 0x3f80_0000);
        assert_eq!(
            read_reg(Isa::Corev, &h, CSR0 + csr::MHARTID as usize),
            Some(3)
        );
        assert!(write_reg(
            Isa::Corev,
            &mut h,
            CSR0 + csr::MSCRATCH as usize,
            9
        ));
        assert_eq!(h.mscratch, 9);
        // No float registers under gap9, and numbers outside the description are refused.
        assert_eq!(read_reg(Isa::Gap9, &h, F0), None);
        assert!(!write_reg(Isa::Gap9, &mut h, F0, 1));
        assert_eq!(read_reg(Isa::Corev, &h, CSR0 + 0x7c0), None);
        assert_eq!(read_reg(Isa::Corev, &h, 5000), None);
        // mhartid is read-only.
        assert!(!write_reg(
            Isa::Corev,
            &mut h,
            CSR0 + csr::MHARTID as usize,
            1
        ));
    }

    #[test]
    fn register_hex_is_little_endian() {
        assert_eq!(hex_reg(0x8000_0010), "10000080");
        assert_eq!(parse_reg(b"10000080"), Some(0x8000_0010));
        assert_eq!(parse_reg(b"1000008"), None);
        assert_eq!(parse_reg(b"1000008g"), None);
    }

    #[test]
    fn the_description_has_the_fpu_feature_only_with_float_registers() {
        let corev = target_xml(Isa::Corev);
        assert!(corev.contains("org.gnu.gdb.riscv.fpu"));
        assert!(corev.contains("<reg name=\"fflags\" bitsize=\"32\" type=\"int\" regnum=\"66\""));
        assert!(corev.contains("<reg name=\"mstatus\" bitsize=\"32\" type=\"int\" regnum=\"833\""));
        assert!(corev.contains("<reg name=\"pc\" bitsize=\"32\" type=\"code_ptr\" regnum=\"32\""));
        let gap9 = target_xml(Isa::Gap9);
        assert!(!gap9.contains("org.gnu.gdb.riscv.fpu"));
        assert!(gap9.contains("name=\"fcsr\""));
        assert!(gap9.contains("name=\"lpcount1\""));
    }

    #[test]
    fn memory_reads_stop_at_devices_and_writes_are_ram_only() {
        let mut bus = Bus::gap9(4096);
        assert!(write_memory(&mut bus, 0x8000_0000, &[1, 2, 3]));
        assert_eq!(read_memory(&bus, 0x8000_0000, 3), Some(vec![1, 2, 3]));
        // The test RAM ends at 0x80001000: a read across it is cut short, past it fails.
        assert_eq!(read_memory(&bus, 0x8000_0ffe, 4).map(|v| v.len()), Some(2));
        assert_eq!(read_memory(&bus, 0x8000_1000, 4), None);
        let periph = cost_models::memory_map::PERIPH_BASE;
        assert_eq!(read_memory(&bus, periph, 4), None);
        assert!(!write_memory(&mut bus, periph, &[1]));
        assert!(!write_memory(&mut bus, 0x8000_0fff, &[1, 2]));
    }
}
