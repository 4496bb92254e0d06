//! The cluster DMA (mchan v7 class), through each core's own channel at 0x10204400
//! (pulp-cluster-map.md, "Cluster DMA"):
//!
//! | offset | access | meaning |
//! |---|---|---|
//! | 0x0 CMD | load | allocate a transfer id (0..15) and return it (0xffff_ffff if none is free) |
//! | 0x0 CMD | store | after an allocation: the command word, then the TCDM address, then the external address; for a 2D transfer also the row length and the external stride (without an allocation: an error, see below) |
//! | 0x4 STATUS | load | bits 15:0: transfers still in flight |
//! | 0x4 STATUS | store | `1 << id` frees that id |
//!
//! Command word: length in bytes in bits 16:0; bit 17 direction (1 = L2 to L1, 0 = L1 to L2);
//! bit 18 increment (always assumed); bit 19 2D on the external side; bit 20 raise event 8 on the
//! issuing core at completion; bit 21 interrupt (not modelled).
//!
//! Timing (gap9-timing.md): transfers are served in order by one engine; a transfer's first beat
//! comes `DMA_SETUP` cycles after its command (one L2 access latency), then a beat of up to
//! `DMA_BYTES_PER_CYCLE` = 8 bytes per cycle, never crossing a 2D row. Each beat needs the L2 port
//! and the TCDM banks of the words it touches, competing with the cores' accesses (the machine
//! asks the timing model for those grants), so a transfer alone takes `setup + bytes / 8` cycles
//! and longer while cores load from the same banks. Bursts of at most 256 B pipeline on the AXI
//! side, so they add no gap between beats in this model.
//!
//! Errors ([`DmaError`]): the emulator checks a transfer when its last command word is written,
//! and a transfer whose TCDM side is not inside L1, or whose external side (each row of a 2D
//! transfer) is not inside one mapped RAM (L1, L2, test RAM), is not queued: it stops the run
//! (`Exit::Dma`, with the transfer and the first range that is outside) after the store that
//! completed the command, in timing and functional mode alike. On the chip such a transfer ends
//! in a bus error or writes where it should not; the emulator neither hangs nor drops it silently.
//! A command word written to CMD without a transfer id allocated first (a load of CMD) stops the
//! run too. A transfer of 0 bytes moves nothing and is not checked.

use cost_models::registers::dma::{CMD, EVENT, STATUS, TO_L1, TWO_D};
use cost_models::{cluster as cl, memory_map as map};
use std::collections::VecDeque;

/// One transfer in flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Transfer {
    pub id: u32,
    pub core: u32,
    /// L2 to L1 (true) or L1 to L2.
    pub to_l1: bool,
    pub tcdm: u32,
    pub ext: u32,
    pub len: u32,
    /// 2D on the external side: (row length, stride).
    pub rows: Option<(u32, u32)>,
    pub event: bool,
    /// Bytes moved so far.
    pub done: u32,
    /// Cycle the first beat may start.
    pub start: u64,
}

/// One beat: copy `len` bytes between these addresses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Beat {
    pub at: u64,
    pub tcdm: u32,
    pub ext: u32,
    pub len: u32,
    pub to_l1: bool,
}

/// A finished transfer: the core to notify, when, and whether it asked for an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Completion {
    pub core: u32,
    pub id: u32,
    pub at: u64,
    pub event: bool,
}

/// What the DMA did, for observers of a run (`Dma::records`, `Observer::dma`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DmaRecord {
    /// `transfer` was queued at cycle `at` by the store that completed its command (its first
    /// beat may start at `transfer.start`).
    Queued { at: u64, transfer: Transfer },
    /// Transfer `id` of `core` completed: its last beat ended at cycle `at`.
    Done { at: u64, core: u32, id: u32 },
}

/// The side of a transfer that [`DmaError::Bus`] found outside memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The TCDM side, which must lie inside L1.
    Tcdm,
    /// The external side, which must lie inside one mapped RAM; `Some(r)`: row r of a 2D transfer.
    External(Option<u32>),
}

/// A DMA command or transfer the emulator refuses; it stops the run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DmaError {
    /// `word` was written to the command register of `core`'s channel with no transfer id
    /// allocated (a load of the command register allocates one).
    NotAllocated { core: u32, word: u32 },
    /// `transfer` reaches outside memory: on `side`, bytes `start..end` (end exclusive, may pass
    /// 0xffffffff) are not inside L1 (TCDM side) or inside one RAM region (external side).
    Bus {
        transfer: Transfer,
        side: Side,
        start: u32,
        end: u64,
    },
}

impl std::fmt::Display for DmaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            DmaError::NotAllocated { core, word } => write!(
                f,
                "DMA command error on core {core}: word 0x{word:08x} written to the command \
                 register with no transfer id allocated (a load of the command register allocates one)"
            ),
            DmaError::Bus {
                transfer: t,
                side,
                start,
                end,
            } => {
                let dir = if t.to_l1 { "L2 to L1" } else { "L1 to L2" };
                write!(f, "DMA bus error: transfer {} of core {} ({dir}, {} bytes", t.id, t.core, t.len)?;
                if let Some((row, stride)) = t.rows {
                    write!(f, " in rows of {row} bytes every {stride} bytes")?;
                }
                write!(f, ", TCDM 0x{:08x}, external 0x{:08x}): ", t.tcdm, t.ext)?;
                match side {
                    Side::Tcdm => write!(
                        f,
                        "TCDM side 0x{start:08x}..0x{end:08x} is not inside L1 (0x{:08x}..0x{:08x})",
                        map::L1_BASE,
                        map::L1_BASE as u64 + map::L1_SIZE as u64
                    ),
                    Side::External(row) => {
                        match row {
                            Some(r) => write!(f, "external row {r} ")?,
                            None => write!(f, "external side ")?,
                        }
                        write!(f, "0x{start:08x}..0x{end:08x} is not in mapped RAM")
                    }
                }
            }
        }
    }
}

/// Check `t` before it is queued: its TCDM side inside L1, its external side (each row of a 2D
/// transfer) inside RAM as `ram(start, end)` says (end exclusive, as u64 so nothing wraps).
fn check(t: &Transfer, ram: impl Fn(u64, u64) -> bool) -> Result<(), DmaError> {
    let bus = |side, start: u64, end: u64| DmaError::Bus {
        transfer: *t,
        side,
        start: start as u32,
        end,
    };
    if t.len == 0 {
        return Ok(());
    }
    let (l1, l1_end) = (
        map::L1_BASE as u64,
        map::L1_BASE as u64 + map::L1_SIZE as u64,
    );
    let (s, e) = (t.tcdm as u64, t.tcdm as u64 + t.len as u64);
    if s < l1 || e > l1_end {
        return Err(bus(Side::Tcdm, s, e));
    }
    match t.rows {
        None => {
            let (s, e) = (t.ext as u64, t.ext as u64 + t.len as u64);
            if !ram(s, e) {
                return Err(bus(Side::External(None), s, e));
            }
        }
        Some((row, stride)) => {
            for r in 0..t.len.div_ceil(row) {
                let s = t.ext as u64 + r as u64 * stride as u64;
                let e = s + row.min(t.len - r * row) as u64;
                if s > u32::MAX as u64 || !ram(s, e) {
                    return Err(bus(Side::External(Some(r)), s, e));
                }
            }
        }
    }
    Ok(())
}

/// Command words being written on a core's channel after an allocation.
#[derive(Clone, Debug, Default)]
struct Staging {
    id: Option<u32>,
    words: Vec<u32>,
}

/// The DMA engine.
#[derive(Clone, Debug)]
pub struct Dma {
    allocated: u32,
    busy: u32,
    staging: Vec<Staging>,
    queue: VecDeque<Transfer>,
    /// Cycle the engine can start its next beat.
    free: u64,
    /// Cycle-stamped log of queued and finished transfers, when enabled (tests).
    pub log: Option<Vec<String>>,
    /// Queued and finished transfers for observers, when enabled (`None`, the default, costs one
    /// test per transfer; boxed for the bus's size, see `error`). The machine drains it.
    pub records: Option<Box<Vec<DmaRecord>>>,
    /// A command or transfer refused by the last store; the bus takes it and stops the run.
    /// (Boxed: the DMA sits inside the bus, and the larger bus changed the code generated for the
    /// fast timed loop, 235 to 242 host instructions per emulated instruction on 9 cores.)
    pub error: Option<Box<DmaError>>,
}

impl Dma {
    pub fn new(cores: usize) -> Dma {
        Dma {
            allocated: 0,
            busy: 0,
            staging: vec![Staging::default(); cores],
            queue: VecDeque::new(),
            free: 0,
            log: None,
            records: None,
            error: None,
        }
    }

    /// A load by `core` at offset `off` of its channel.
    pub fn load(&mut self, core: usize, off: u32) -> Option<u32> {
        match off {
            CMD => {
                let free = (0..cl::DMA_IDS).find(|i| self.allocated & (1 << i) == 0);
                let Some(id) = free else {
                    return Some(u32::MAX);
                };
                self.allocated |= 1 << id;
                self.staging[core] = Staging {
                    id: Some(id),
                    words: Vec::new(),
                };
                Some(id)
            }
            STATUS => Some(self.busy),
            _ => None,
        }
    }

    /// A store by `core` at offset `off` of its channel at cycle `now`. The transfer a command
    /// completes is checked first (`ram(start, end)`: is that range inside one RAM region?); a
    /// refused command or transfer is left in [`Dma::error`] and not queued.
    pub fn store(
        &mut self,
        core: usize,
        off: u32,
        v: u32,
        now: u64,
        ram: impl Fn(u64, u64) -> bool,
    ) -> Option<()> {
        match off {
            CMD => {
                let st = &mut self.staging[core];
                let Some(id) = st.id else {
                    self.error = Some(Box::new(DmaError::NotAllocated {
                        core: core as u32,
                        word: v,
                    }));
                    return Some(());
                };
                st.words.push(v);
                let cmd = st.words[0];
                let need = if cmd & TWO_D != 0 { 5 } else { 3 };
                if st.words.len() == need {
                    let w = std::mem::take(&mut st.words);
                    st.id = None;
                    let t = Transfer {
                        id,
                        core: core as u32,
                        to_l1: cmd & TO_L1 != 0,
                        tcdm: w[1],
                        ext: w[2],
                        len: cmd & 0x1_ffff,
                        rows: (need == 5).then(|| (w[3].max(1), w[4])),
                        event: cmd & EVENT != 0,
                        done: 0,
                        start: now + cl::DMA_SETUP,
                    };
                    if let Err(e) = check(&t, ram) {
                        self.error = Some(Box::new(e));
                        return Some(());
                    }
                    self.busy |= 1 << id;
                    if let Some(log) = &mut self.log {
                        log.push(format!(
                            "[{now}] core {core} dma queue id {id} len {}",
                            t.len
                        ));
                    }
                    if let Some(r) = &mut self.records {
                        r.push(DmaRecord::Queued {
                            at: now,
                            transfer: t,
                        });
                    }
                    self.queue.push_back(t);
                }
                Some(())
            }
            STATUS => {
                self.allocated &= !v;
                Some(())
            }
            _ => None,
        }
    }

    /// The error of a beat of the current transfer whose copy failed at `addr` (the transfer was
    /// checked when it was queued, so this does not happen while the memory map stays the same).
    pub fn beat_fault(&self, b: &Beat, addr: u32) -> Option<DmaError> {
        let t = *self.queue.front()?;
        let side = if addr.wrapping_sub(b.tcdm) < b.len {
            Side::Tcdm
        } else {
            Side::External(None)
        };
        Some(DmaError::Bus {
            transfer: t,
            side,
            start: addr,
            end: addr as u64 + 1,
        })
    }

    /// Cycle of the next beat, if a transfer is in flight.
    pub fn next_beat(&self) -> Option<u64> {
        self.queue.front().map(|t| t.start.max(self.free))
    }

    /// The next beat to perform (does not advance).
    pub fn beat(&self) -> Option<Beat> {
        let t = self.queue.front()?;
        let at = t.start.max(self.free);
        let (ext, row_left) = match t.rows {
            None => (t.ext.wrapping_add(t.done), t.len - t.done),
            Some((row, stride)) => {
                let r = t.done / row;
                let k = t.done % row;
                (
                    t.ext.wrapping_add(r.wrapping_mul(stride)).wrapping_add(k),
                    row - k,
                )
            }
        };
        let len = (t.len - t.done).min(row_left).min(cl::DMA_BYTES_PER_CYCLE);
        Some(Beat {
            at,
            tcdm: t.tcdm.wrapping_add(t.done),
            ext,
            len,
            to_l1: t.to_l1,
        })
    }

    /// The current beat was granted and ends at cycle `end` (the engine's next beat can start
    /// then); returns the completion if that was the transfer's last beat.
    pub fn finish_beat(&mut self, len: u32, end: u64) -> Option<Completion> {
        self.free = end;
        let t = self.queue.front_mut()?;
        t.done += len;
        if t.done < t.len {
            return None;
        }
        let t = self.queue.pop_front().expect("front exists");
        self.busy &= !(1 << t.id);
        if let Some(log) = &mut self.log {
            log.push(format!("[{end}] dma done id {}", t.id));
        }
        if let Some(r) = &mut self.records {
            r.push(DmaRecord::Done {
                at: end,
                core: t.core,
                id: t.id,
            });
        }
        Some(Completion {
            core: t.core,
            id: t.id,
            at: end,
            event: t.event,
        })
    }

    /// The next beat cannot start before cycle `until` (it waits for the L2 port).
    pub fn defer(&mut self, until: u64) {
        self.free = self.free.max(until);
    }

    /// Are transfers in flight?
    pub fn active(&self) -> bool {
        !self.queue.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RAM as the tests see it: L2 only.
    fn l2(s: u64, e: u64) -> bool {
        s >= map::L2_BASE as u64 && e <= map::L2_BASE as u64 + map::L2_SIZE as u64
    }

    fn push(d: &mut Dma, core: usize, cmd: u32, tcdm: u32, ext: u32, now: u64) -> u32 {
        let id = d.load(core, 0).unwrap();
        d.store(core, 0, cmd, now, l2);
        d.store(core, 0, tcdm, now, l2);
        d.store(core, 0, ext, now, l2);
        id
    }

    #[test]
    fn beats_of_a_1d_transfer() {
        let mut d = Dma::new(9);
        let id = push(
            &mut d,
            0,
            (1 << 17) | (1 << 20) | 20,
            0x1000_0000,
            0x1c01_0000,
            100,
        );
        assert_eq!(d.load(0, 4), Some(1 << id));
        let mut t = d.next_beat().unwrap();
        assert_eq!(t, 100 + cl::DMA_SETUP);
        let mut lens = Vec::new();
        let done = loop {
            let b = d.beat().unwrap();
            lens.push(b.len);
            t = b.at + 1;
            if let Some(c) = d.finish_beat(b.len, t) {
                break c;
            }
        };
        assert_eq!(lens, vec![8, 8, 4]);
        assert_eq!(done.at, 100 + cl::DMA_SETUP + 3);
        assert!(done.event);
        assert_eq!(d.load(0, 4), Some(0));
        // The id stays allocated until freed.
        assert_eq!(d.load(1, 0), Some(1));
        d.store(0, 4, 1 << id, 0, l2);
        assert_eq!(d.load(2, 0), Some(0));
    }

    #[test]
    fn two_d_rows_do_not_merge() {
        let mut d = Dma::new(9);
        let id = d.load(0, 0).unwrap();
        for v in [(1 << 17) | (1 << 19) | 12, 0x1000_0000, 0x1c01_0000, 6, 100] {
            d.store(0, 0, v, 0, l2);
        }
        assert_eq!(d.load(0, 4), Some(1 << id));
        let mut got = Vec::new();
        loop {
            let b = d.beat().unwrap();
            got.push((b.tcdm, b.ext, b.len));
            if d.finish_beat(b.len, b.at + 1).is_some() {
                break;
            }
        }
        assert_eq!(
            got,
            vec![(0x1000_0000, 0x1c01_0000, 6), (0x1000_0006, 0x1c01_0064, 6)]
        );
    }

    /// The TCDM range of a transfer may not wrap past 0xffffffff or leave L1, the external range
    /// may not leave RAM; such a transfer is refused, not queued (it used to hang the timed beat
    /// loop or be dropped silently).
    #[test]
    fn transfers_outside_memory_are_refused() {
        let to_l1 = 1 << 17;
        let cases = [
            (
                to_l1 | 2,
                0xffff_fffd,
                0x1c01_0000,
                Side::Tcdm,
                0xffff_fffd,
                0xffff_ffff,
            ),
            (
                to_l1 | 2,
                0x1001_ffff,
                0x1c01_0000,
                Side::Tcdm,
                0x1001_ffff,
                0x1002_0001,
            ),
            (
                to_l1 | 8,
                0x1c01_0000,
                0x1c01_0000,
                Side::Tcdm,
                0x1c01_0000,
                0x1c01_0008,
            ),
            (
                64,
                0x1000_0000,
                0x3000_0000,
                Side::External(None),
                0x3000_0000,
                0x3000_0040,
            ),
            (
                16,
                0x1000_0000,
                0xffff_fff8,
                Side::External(None),
                0xffff_fff8,
                0x1_0000_0008,
            ),
        ];
        for (cmd, tcdm, ext, side, start, end) in cases {
            let mut d = Dma::new(9);
            let id = push(&mut d, 1, cmd, tcdm, ext, 0);
            let e = *d.error.take().expect("refused");
            let DmaError::Bus {
                transfer: t,
                side: s,
                start: a,
                end: b,
            } = e
            else {
                panic!("{e:?}");
            };
            assert_eq!((t.id, t.core, t.tcdm, t.ext), (id, 1, tcdm, ext));
            assert_eq!((s, a, b), (side, start, end), "{e}");
            assert!(!d.active(), "a refused transfer is not queued");
            assert_eq!(d.load(1, 4), Some(0));
        }
        let mut d = Dma::new(9);
        push(&mut d, 0, to_l1 | 2, 0xffff_fffd, 0x1c01_0000, 0);
        assert_eq!(
            d.error.unwrap().to_string(),
            "DMA bus error: transfer 0 of core 0 (L2 to L1, 2 bytes, TCDM 0xfffffffd, external \
             0x1c010000): TCDM side 0xfffffffd..0xffffffff is not inside L1 (0x10000000..0x10020000)"
        );
    }

    #[test]
    fn two_d_rows_outside_memory_are_refused() {
        let mut d = Dma::new(9);
        d.load(0, 0).unwrap();
        let words = [
            (1 << 17) | (1 << 19) | 64,
            0x1000_0000,
            0x1c01_0000,
            8,
            0x4000_0000,
        ];
        for v in words {
            d.store(0, 0, v, 0, l2);
        }
        let e = *d.error.take().unwrap();
        assert!(matches!(
            e,
            DmaError::Bus {
                side: Side::External(Some(1)),
                start: 0x5c01_0000,
                end: 0x5c01_0008,
                ..
            }
        ));
        assert!(
            e.to_string().contains(
                "(L2 to L1, 64 bytes in rows of 8 bytes every 1073741824 bytes, TCDM 0x10000000, \
                 external 0x1c010000): external row 1 0x5c010000..0x5c010008 is not in mapped RAM"
            ),
            "{e}"
        );
        assert!(!d.active());
        // Rows past the end of the address space: row 4 would start at 0x1_1c01_0000.
        let mut d = Dma::new(9);
        d.load(0, 0).unwrap();
        let words = [(1 << 19) | 64, 0x1000_0000, 0x1c01_0000, 8, 0x4000_0000];
        for v in words {
            d.store(0, 0, v, 0, |_, _| true);
        }
        assert!(matches!(
            d.error.as_deref(),
            Some(DmaError::Bus {
                side: Side::External(Some(4)),
                end: 0x1_1c01_0008,
                ..
            })
        ));
    }

    #[test]
    fn command_without_allocation_is_refused() {
        let mut d = Dma::new(9);
        d.store(2, 0, (1 << 17) | 64, 5, l2);
        assert_eq!(
            d.error.as_deref(),
            Some(&DmaError::NotAllocated {
                core: 2,
                word: (1 << 17) | 64
            })
        );
        assert!(!d.active());
    }

    #[test]
    fn empty_transfer_completes() {
        let mut d = Dma::new(9);
        push(&mut d, 0, 1 << 17, 0xffff_fff0, 0, 0);
        assert_eq!(d.error, None);
        let b = d.beat().unwrap();
        assert_eq!(b.len, 0);
        assert!(d.finish_beat(0, b.at + 1).is_some());
        assert!(!d.active());
    }
}
