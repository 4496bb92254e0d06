//! Control and status registers that a bare-metal machine-mode program uses (privileged spec v1.12,
//! chapter 3; unprivileged spec chapters 10 and 13 for the counters and `fcsr`). A CSR number that is
//! not listed here raises an illegal-instruction exception, as does a write to a read-only CSR, and
//! so does any access to `fflags`, `frm` or `fcsr` while `mstatus.FS` is Off.
//!
//! Writes are made by the CSR instructions, whose own retirement is counted after the write: a
//! value written to `minstret`/`minstreth` is stored one less, so that the instruction after the
//! write reads the value written: the write takes effect after the writing instruction has
//! otherwise completed, so that instruction does not count itself (privileged spec v1.12, the
//! machine counters; riscv-tests' `instret_overflow` checks it).

use crate::hart::{mstatus, Hart};

pub const FFLAGS: u32 = 0x001;
pub const FRM: u32 = 0x002;
pub const FCSR: u32 = 0x003;
pub const CYCLE: u32 = 0xc00;
pub const INSTRET: u32 = 0xc02;
pub const CYCLEH: u32 = 0xc80;
pub const INSTRETH: u32 = 0xc82;
pub const MSTATUS: u32 = 0x300;
pub const MISA: u32 = 0x301;
pub const MIE: u32 = 0x304;
pub const MTVEC: u32 = 0x305;
pub const MSTATUSH: u32 = 0x310;
pub const MCOUNTINHIBIT: u32 = 0x320;
pub const MSCRATCH: u32 = 0x340;
pub const MEPC: u32 = 0x341;
pub const MCAUSE: u32 = 0x342;
pub const MTVAL: u32 = 0x343;
pub const MIP: u32 = 0x344;
pub const MCYCLE: u32 = 0xb00;
pub const MINSTRET: u32 = 0xb02;
pub const MCYCLEH: u32 = 0xb80;
pub const MINSTRETH: u32 = 0xb82;
pub const MVENDORID: u32 = 0xf11;
pub const MARCHID: u32 = 0xf12;
pub const MIMPID: u32 = 0xf13;
pub const MHARTID: u32 = 0xf14;

/// `misa`: MXL = 1 (32-bit), extensions A, C, F, I, M and X (non-standard extensions present).
pub const MISA_VALUE: u32 =
    (1 << 30) | (1 << 0) | (1 << 2) | (1 << 5) | (1 << 8) | (1 << 12) | (1 << 23);

/// Writable bits of `mstatus` (MIE, MPIE, FS); MPP is fixed to machine mode, SD is derived.
const MSTATUS_WRITABLE: u32 = mstatus::MIE | mstatus::MPIE | mstatus::FS;

/// Names of the CSRs, as LLVM's assembler knows them.
const NAMES: &[(u32, &str)] = &[
    (FFLAGS, "fflags"),
    (FRM, "frm"),
    (FCSR, "fcsr"),
    (CYCLE, "cycle"),
    (INSTRET, "instret"),
    (CYCLEH, "cycleh"),
    (INSTRETH, "instreth"),
    (MSTATUS, "mstatus"),
    (MISA, "misa"),
    (MIE, "mie"),
    (MTVEC, "mtvec"),
    (MSTATUSH, "mstatush"),
    (MCOUNTINHIBIT, "mcountinhibit"),
    (MSCRATCH, "mscratch"),
    (MEPC, "mepc"),
    (MCAUSE, "mcause"),
    (MTVAL, "mtval"),
    (MIP, "mip"),
    (MCYCLE, "mcycle"),
    (MINSTRET, "minstret"),
    (MCYCLEH, "mcycleh"),
    (MINSTRETH, "minstreth"),
    (MVENDORID, "mvendorid"),
    (MARCHID, "marchid"),
    (MIMPID, "mimpid"),
    (MHARTID, "mhartid"),
];

/// The name of a CSR, if it is one the emulator implements (as LLVM prints it).
pub fn name(n: u32) -> Option<&'static str> {
    static HPM: std::sync::OnceLock<Vec<(u32, String)>> = std::sync::OnceLock::new();
    if let Some((_, v)) = NAMES.iter().find(|(k, _)| *k == n) {
        return Some(v);
    }
    let hpm = HPM.get_or_init(|| {
        let mut v = Vec::new();
        for i in 3..32 {
            v.push((0xb00 + i, format!("mhpmcounter{i}")));
            v.push((0xb80 + i, format!("mhpmcounter{i}h")));
            v.push((0xc00 + i, format!("hpmcounter{i}")));
            v.push((0xc80 + i, format!("hpmcounter{i}h")));
            v.push((0x320 + i, format!("mhpmevent{i}")));
        }
        v
    });
    hpm.iter().find(|(k, _)| *k == n).map(|(_, v)| v.as_str())
}

/// `mhpmcounter3..31`, their high halves, the `hpmcounter` user aliases and `mhpmevent3..31`.
/// The counters count fixed events (see `counters`), so writes are ignored and `mhpmevent` reads 0.
fn is_hpm(n: u32) -> bool {
    matches!(n, 0xb03..=0xb1f | 0xb83..=0xb9f | 0x323..=0x33f | 0xc03..=0xc1f | 0xc83..=0xc9f)
}

/// Is the CSR read-only (number bits 11:10 = 0b11, privileged spec section 2.1)?
pub fn read_only(n: u32) -> bool {
    n >> 10 == 3
}

/// Read a CSR; `None` if it does not exist.
pub fn read(h: &Hart, n: u32) -> Option<u32> {
    if matches!(n, FFLAGS | FRM | FCSR) && !h.fp_enabled() {
        return None;
    }
    Some(match n {
        FFLAGS => h.fflags as u32,
        FRM => h.frm as u32,
        FCSR => ((h.frm as u32) << 5) | h.fflags as u32,
        CYCLE | MCYCLE => h.cycle as u32,
        CYCLEH | MCYCLEH => (h.cycle >> 32) as u32,
        INSTRET | MINSTRET => h.instret as u32,
        INSTRETH | MINSTRETH => (h.instret >> 32) as u32,
        MSTATUS => {
            let sd = if h.mstatus & mstatus::FS == mstatus::FS_DIRTY {
                mstatus::SD
            } else {
                0
            };
            h.mstatus | sd
        }
        MISA => MISA_VALUE,
        MIE => h.mie,
        MTVEC => h.mtvec,
        MSTATUSH => 0,
        MCOUNTINHIBIT => h.mcountinhibit,
        MSCRATCH => h.mscratch,
        MEPC => h.mepc,
        MCAUSE => h.mcause,
        MTVAL => h.mtval,
        MIP => h.mip,
        MVENDORID | MARCHID | MIMPID => 0,
        MHARTID => h.hartid,
        0xb03..=0xb1f | 0xc03..=0xc1f => h.counters.hpm(n & 0x1f).unwrap_or(0) as u32,
        0xb83..=0xb9f | 0xc83..=0xc9f => (h.counters.hpm(n & 0x1f).unwrap_or(0) >> 32) as u32,
        n if is_hpm(n) => 0,
        _ => return None,
    })
}

/// Write a CSR; `false` if it does not exist or is read-only (an illegal instruction).
pub fn write(h: &mut Hart, n: u32, v: u32) -> bool {
    if read_only(n) || (matches!(n, FFLAGS | FRM | FCSR) && !h.fp_enabled()) {
        return false;
    }
    match n {
        FFLAGS => {
            h.fflags = (v & 0x1f) as u8;
            h.mstatus |= mstatus::FS_DIRTY;
        }
        FRM => {
            h.frm = (v & 7) as u8;
            h.mstatus |= mstatus::FS_DIRTY;
        }
        FCSR => {
            h.fflags = (v & 0x1f) as u8;
            h.frm = ((v >> 5) & 7) as u8;
            h.mstatus |= mstatus::FS_DIRTY;
        }
        MCYCLE => h.cycle = (h.cycle & !0xffff_ffff) | v as u64,
        MCYCLEH => h.cycle = (h.cycle & 0xffff_ffff) | (v as u64) << 32,
        MINSTRET => h.instret = ((h.instret & !0xffff_ffff) | v as u64).wrapping_sub(1),
        MINSTRETH => h.instret = ((h.instret & 0xffff_ffff) | (v as u64) << 32).wrapping_sub(1),
        MSTATUS => h.mstatus = (v & MSTATUS_WRITABLE) | mstatus::MPP,
        MISA | MSTATUSH => {} // WARL: fixed
        MIE => h.mie = v & 0xffff_0888,
        MTVEC => h.mtvec = v & !2, // modes 0 (direct) and 1 (vectored)
        MCOUNTINHIBIT => h.mcountinhibit = v & 0xffff_fffd,
        MSCRATCH => h.mscratch = v,
        MEPC => h.mepc = v & !1,
        MCAUSE => h.mcause = v,
        MTVAL => h.mtval = v,
        MIP => h.mip = v & 0xffff_0888,
        n if is_hpm(n) => {}
        _ => return false,
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fcsr_aliases_fflags_and_frm() {
        let mut h = Hart::new(0, 0);
        assert!(write(&mut h, FCSR, 0xff));
        assert_eq!(read(&h, FFLAGS), Some(0x1f));
        assert_eq!(read(&h, FRM), Some(7));
        assert!(write(&mut h, FRM, 2));
        assert_eq!(read(&h, FCSR), Some(0x5f));
    }

    #[test]
    fn unknown_and_read_only() {
        let mut h = Hart::new(0, 0x25);
        assert_eq!(read(&h, 0x7c0), None);
        assert!(!write(&mut h, MHARTID, 1));
        assert_eq!(read(&h, MHARTID), Some(0x25));
        assert!(!write(&mut h, CYCLE, 1));
    }

    #[test]
    fn float_csrs_need_fs() {
        let mut h = Hart::new(0, 0);
        assert!(write(&mut h, MSTATUS, 0));
        for n in [FFLAGS, FRM, FCSR] {
            assert_eq!(read(&h, n), None);
            assert!(!write(&mut h, n, 1));
        }
        assert!(write(&mut h, MSTATUS, mstatus::FS_INITIAL));
        assert_eq!(read(&h, FCSR), Some(0));
    }

    /// The instruction after a `minstret` write reads the value written: the writing
    /// instruction's own retirement (counted after the write) lands on it.
    #[test]
    fn minstret_write_is_what_the_next_instruction_reads() {
        let mut h = Hart::new(0, 0);
        h.instret = 100;
        assert!(write(&mut h, MINSTRET, 7));
        h.instret += 1; // the csrw retires
        assert_eq!(read(&h, MINSTRET), Some(7));
        assert!(write(&mut h, MINSTRET, u32::MAX));
        h.instret += 1;
        assert!(write(&mut h, MINSTRETH, u32::MAX));
        h.instret += 1;
        assert_eq!(h.instret, u64::MAX);
        assert!(write(&mut h, MINSTRET, 0));
        h.instret += 1;
        assert_eq!(
            (read(&h, MINSTRET), read(&h, MINSTRETH)),
            (Some(0), Some(u32::MAX))
        );
    }

    #[test]
    fn mstatus_sd_follows_fs() {
        let mut h = Hart::new(0, 0);
        assert_eq!(read(&h, MSTATUS).unwrap() & mstatus::SD, 0);
        h.set_f32(1, 0);
        assert_ne!(read(&h, MSTATUS).unwrap() & mstatus::SD, 0);
    }
}
