//! The cluster DMA (mchan v7 class), through each core's own channel at 0x10204400
//! (pulp-cluster-map.md, "Cluster DMA"):
//!
//! | offset | access | meaning |
//! |---|---|---|
//! | 0x0 CMD | load | allocate a transfer id (0..15) and return it (0xffff_ffff if none is free) |
//! | 0x0 CMD | store | after an allocation: the command word, then the TCDM address, then the external address; for a 2D transfer also the row length and the external stride |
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

use cost_models::cluster as cl;
use std::collections::VecDeque;

/// One transfer in flight.
#[derive(Clone, Debug, PartialEq, Eq)]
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
    /// Malformed command sequences seen (reported by the machine as errors would be too harsh:
    /// they are counted and the transfer dropped).
    pub rejected: u32,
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
            rejected: 0,
        }
    }

    /// A load by `core` at offset `off` of its channel.
    pub fn load(&mut self, core: usize, off: u32) -> Option<u32> {
        match off {
            0x0 => {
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
            0x4 => Some(self.busy),
            _ => None,
        }
    }

    /// A store by `core` at offset `off` of its channel at cycle `now`.
    pub fn store(&mut self, core: usize, off: u32, v: u32, now: u64) -> Option<()> {
        match off {
            0x0 => {
                let st = &mut self.staging[core];
                let Some(id) = st.id else {
                    self.rejected += 1;
                    return Some(());
                };
                st.words.push(v);
                let cmd = st.words[0];
                let need = if cmd & (1 << 19) != 0 { 5 } else { 3 };
                if st.words.len() == need {
                    let w = std::mem::take(&mut st.words);
                    st.id = None;
                    self.busy |= 1 << id;
                    if let Some(log) = &mut self.log {
                        log.push(format!(
                            "[{now}] core {core} dma queue id {id} len {}",
                            cmd & 0x1_ffff
                        ));
                    }
                    self.queue.push_back(Transfer {
                        id,
                        core: core as u32,
                        to_l1: cmd & (1 << 17) != 0,
                        tcdm: w[1],
                        ext: w[2],
                        len: cmd & 0x1_ffff,
                        rows: (need == 5).then(|| (w[3].max(1), w[4])),
                        event: cmd & (1 << 20) != 0,
                        done: 0,
                        start: now + cl::DMA_SETUP,
                    });
                }
                Some(())
            }
            0x4 => {
                self.allocated &= !v;
                Some(())
            }
            _ => None,
        }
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
            None => (t.ext + t.done, t.len - t.done),
            Some((row, stride)) => {
                let r = t.done / row;
                let k = t.done % row;
                (t.ext + r * stride + k, row - k)
            }
        };
        let len = (t.len - t.done).min(row_left).min(cl::DMA_BYTES_PER_CYCLE);
        Some(Beat {
            at,
            tcdm: t.tcdm + t.done,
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

    fn push(d: &mut Dma, core: usize, cmd: u32, tcdm: u32, ext: u32, now: u64) -> u32 {
        let id = d.load(core, 0).unwrap();
        d.store(core, 0, cmd, now);
        d.store(core, 0, tcdm, now);
        d.store(core, 0, ext, now);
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
        d.store(0, 4, 1 << id, 0);
        assert_eq!(d.load(2, 0), Some(0));
    }

    #[test]
    fn two_d_rows_do_not_merge() {
        let mut d = Dma::new(9);
        let id = d.load(0, 0).unwrap();
        for v in [(1 << 17) | (1 << 19) | 12, 0x1000_0000, 0x1c01_0000, 6, 100] {
            d.store(0, 0, v, 0);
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
}
