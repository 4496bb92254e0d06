//! A timeline of an emulated run, in the Chrome Trace Event Format (Google's "Trace Event
//! Format" document, JSON object form), which ui.perfetto.dev and chrome://tracing open.
//!
//! [`Timeline`] is an [`Observer`]: it turns what the run does into events of one process (the
//! cluster), one thread track per core, one for the event unit and one or more for the DMA:
//!
//! - on a core's track, the regions of its markers as complete slices named by region (the
//!   bundled firmware's region ids by their `mailbox::regions` names), nested as the markers
//!   nest; and the cycles it slept in the event unit as slices named by what it waited for, from
//!   the event-unit register its load read: "barrier wait" (a barrier trigger-and-wait),
//!   "DMA wait" / "barrier wait" / "event wait" (the wait registers, by the events that woke it),
//!   "dispatch wait" (a dispatch FIFO pop), "mutex wait", "sleep" (wfi and anything else);
//! - per core a counter track, "core N stalls", one sample per `sample` cycles holding the stall
//!   cycles of each cause ([`CAUSES`]) the core's instructions that started in those cycles
//!   counted (a sample at cycle t covers t..t+sample);
//! - on the DMA track, each transfer from the cycle it was queued to the cycle its last beat
//!   ended, with its bytes, direction, core and addresses (transfers that overlap in time go to
//!   further tracks, "DMA lane 1", ..., since slices on one track must nest);
//! - on the event-unit track, instants: dispatch pushes and pops, barrier releases.
//!
//! Every slice's sum is exact: per core and region, the slice cycles sum to the region profile's
//! (`Outcome::regions`); the sleep slices sum to the core's `sleep` counter and the samples of a
//! cause to its counter. Timestamps are cluster cycles converted to microseconds at the clock
//! (`ts`, `dur`); `displayTimeUnit` is ns and each slice and instant carries its cycles in `args`.
//!
//! A [`Window`] keeps only what overlaps it (slices clipped to it; samples counted from its
//! start). At most [`MAX_EVENTS`] events are kept (later ones are counted as dropped and the
//! output says so), so memory stays bounded on long runs.

mod json;

use emulator::counters::Counters;
use emulator::devices::dma::{DmaRecord, Transfer};
use emulator::devices::event_unit::{EuRecord, EVT_BARRIER, EVT_DMA};
use emulator::observe::{Marker, Observer, Retired, View};
use emulator::Outcome;

pub use json::estimate;

/// The most events a timeline keeps.
pub const MAX_EVENTS: usize = 1_000_000;

/// The stall causes sampled on the counter tracks: `emulator::counters::STALL_CAUSES` but
/// `sleep` (which the sleep slices show).
pub const CAUSES: [&str; 9] = [
    "load_stall",
    "jump_stall",
    "icache_stall",
    "tcdm_contention",
    "fpu_contention",
    "fpu_stall",
    "l2_wait",
    "muldiv_stall",
    "periph_stall",
];

/// The stall cycles of [`CAUSES`] in `k`: `Counters::stall_cycles` without `sleep` (index 7).
fn causes(k: &Counters) -> [u64; 9] {
    let a = k.stall_cycles();
    [a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[8], a[9]]
}

/// Cycles `start..end` (end exclusive) of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    pub start: u64,
    pub end: u64,
}

impl Window {
    /// The whole run.
    pub const ALL: Window = Window {
        start: 0,
        end: u64::MAX,
    };

    /// Parse `START:END` (cycles, START < END).
    pub fn parse(s: &str) -> Result<Window, String> {
        let rule = "a window is START:END in cycles with START < END (e.g. 0:100000)";
        let (a, b) = s.split_once(':').ok_or_else(|| rule.to_string())?;
        let num = |t: &str| {
            t.trim()
                .parse::<u64>()
                .map_err(|_| format!("`{t}` is not a cycle count: {rule}"))
        };
        let (start, end) = (num(a)?, num(b)?);
        if start >= end {
            return Err(format!("{start}:{end}: {rule}"));
        }
        Ok(Window { start, end })
    }

    /// `begin..end` clipped to the window (an empty interval is kept if it lies inside).
    fn clip(&self, begin: u64, end: u64) -> Option<(u64, u64)> {
        let (b, e) = (begin.max(self.start), end.min(self.end));
        (b < e || b == e && begin >= self.start && begin < self.end).then_some((b, e))
    }

    fn contains(&self, at: u64) -> bool {
        (self.start..self.end).contains(&at)
    }
}

/// How a timeline is made.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// The cluster clock, Hz (cycles to microseconds).
    pub clock_hz: f64,
    /// Cycles per counter sample (at least 1).
    pub sample: u64,
    pub window: Window,
    /// Name the regions by the bundled firmware's ids (`mailbox::regions`); else "region N".
    pub firmware_regions: bool,
}

/// What a core slept for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Wait {
    Barrier(u32),
    /// A wait register; the events that woke it go in the destination register `dst`.
    Event(u8),
    Dispatch,
    Mutex(u32),
    Other,
}

/// What an event shows.
#[derive(Clone, Copy, Debug)]
enum What {
    Region(u32),
    /// A sleep: what for, and the events that woke it (wait registers).
    Sleep(Wait, Option<u32>),
    Dma {
        transfer: Transfer,
        queued: u64,
        done: Option<u64>,
    },
    Eu(EuRecord),
}

/// One event of the trace.
#[derive(Clone, Copy, Debug)]
enum Event {
    Slice {
        tid: u32,
        begin: u64,
        end: u64,
        what: What,
    },
    Instant {
        tid: u32,
        at: u64,
        what: What,
    },
    Counter {
        core: u32,
        at: u64,
        values: [u64; 9],
    },
}

impl Event {
    fn key(&self) -> (u64, u32, std::cmp::Reverse<u64>) {
        match *self {
            Event::Slice {
                tid, begin, end, ..
            } => (begin, tid, std::cmp::Reverse(end - begin)),
            Event::Instant { tid, at, .. } => (at, tid, std::cmp::Reverse(0)),
            Event::Counter { core, at, .. } => (at, core, std::cmp::Reverse(0)),
        }
    }
}

/// Thread ids: cores are 0..9; then the event unit and the DMA lanes.
const EU_TID: u32 = 20;
const DMA_TID: u32 = 30;

/// What the timeline follows of one core.
#[derive(Clone, Debug, Default)]
struct Core {
    /// Its cycle and counters after the last instruction seen.
    cycle: u64,
    counters: Counters,
    /// Regions open: (id, cycle of the begin marker).
    open: Vec<(u32, u64)>,
    /// Its last instruction put it to sleep, waiting for this.
    slept: Option<Wait>,
    /// The counter sample being summed: its index from the window's start, the stall cycles,
    /// and whether the last sample written was non-zero.
    bucket: u64,
    acc: [u64; 9],
    shown: bool,
}

/// What a core was at its last instruction seen.
#[derive(Clone, Copy)]
struct Last {
    cycle: u64,
    counters: Counters,
    slept: Option<Wait>,
}

impl Core {
    fn last(&self) -> Last {
        Last {
            cycle: self.cycle,
            counters: self.counters,
            slept: self.slept,
        }
    }
}

/// The timeline observer (see the module docs).
pub struct Timeline {
    opts: Options,
    cores: Vec<Core>,
    /// Transfers queued, not yet complete: (queued at, transfer).
    dma: Vec<(u64, Transfer)>,
    /// Per DMA lane, the cycle its last slice ends.
    lanes: Vec<u64>,
    events: Vec<Event>,
    dropped: u64,
    /// The run's last cycle (from `finish`).
    cycles: u64,
}

impl Timeline {
    pub fn new(mut opts: Options) -> Timeline {
        opts.sample = opts.sample.max(1);
        Timeline {
            opts,
            cores: Vec::new(),
            dma: Vec::new(),
            lanes: Vec::new(),
            events: Vec::new(),
            dropped: 0,
            cycles: 0,
        }
    }

    /// Events kept, and events dropped past [`MAX_EVENTS`].
    pub fn len(&self) -> (usize, u64) {
        (self.events.len(), self.dropped)
    }

    fn push(&mut self, e: Event) {
        if self.events.len() < MAX_EVENTS {
            self.events.push(e);
        } else {
            self.dropped += 1;
        }
    }

    fn slice(&mut self, tid: u32, begin: u64, end: u64, what: What) {
        if let Some((begin, end)) = self.opts.window.clip(begin, end) {
            self.push(Event::Slice {
                tid,
                begin,
                end,
                what,
            });
        }
    }

    fn instant(&mut self, tid: u32, at: u64, what: What) {
        if self.opts.window.contains(at) {
            self.push(Event::Instant { tid, at, what });
        }
    }

    fn grow(&mut self, n: usize) {
        if self.cores.len() < n {
            self.cores.resize(n, Core::default());
        }
    }

    /// Add core `c`'s stall cycles `d` of an instruction that started at cycle `at` to its
    /// samples.
    fn stalls(&mut self, c: usize, at: u64, d: [u64; 9]) {
        let w = self.opts.window;
        if !w.contains(at) || d.iter().all(|&x| x == 0) {
            return;
        }
        let k = (at - w.start) / self.opts.sample;
        self.advance(c, k);
        for (a, x) in self.cores[c].acc.iter_mut().zip(d) {
            *a += x;
        }
    }

    /// Write core `c`'s sample if the next stall falls in sample `k` (a zero sample ends a run
    /// of non-zero ones, so the counter drops back).
    fn advance(&mut self, c: usize, k: u64) {
        let (start, n, end) = (
            self.opts.window.start,
            self.opts.sample,
            self.opts.window.end,
        );
        let core = &mut self.cores[c];
        if k <= core.bucket {
            return;
        }
        let (bucket, acc) = (core.bucket, std::mem::take(&mut core.acc));
        let was = core.shown;
        core.shown = acc.iter().any(|&x| x > 0);
        let gap = core.shown && k > bucket + 1;
        core.bucket = k;
        let at = start + bucket * n;
        if (core.shown || was) && at < end {
            self.push(Event::Counter {
                core: c as u32,
                at,
                values: acc,
            });
        }
        if gap && at + n < end {
            self.cores[c].shown = false;
            self.push(Event::Counter {
                core: c as u32,
                at: start + (bucket + 1) * n,
                values: [0; 9],
            });
        }
    }

    /// Core `c` slept `d` cycles from `begin`, for `wait`, woken by `events`.
    fn sleep(&mut self, c: usize, begin: u64, d: u64, wait: Wait, events: Option<u32>) {
        self.slice(c as u32, begin, begin + d, What::Sleep(wait, events));
    }

    /// Write the trace to `out` (see [`json`]).
    pub fn write(&mut self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        self.events.sort_by_key(Event::key);
        json::write(self, out)
    }
}

/// What core `r.core` waits for, if its instruction slept in the event unit.
fn wait_of(r: &Retired<'_>) -> Wait {
    use cost_models::registers::eu::*;
    let Some((addr, _)) = r.access else {
        return Wait::Other;
    };
    let off = addr.wrapping_sub(cost_models::registers::EU);
    match off {
        WAIT | WAIT_CLEAR => Wait::Event(r.inst.map_or(0, |i| i.regs.dst[0])),
        DISPATCH => Wait::Dispatch,
        o if (MUTEX..MUTEX + 4 * MUTEXES).contains(&o) => Wait::Mutex((o - MUTEX) / 4),
        o if (BARRIER..BARRIER + BARRIER_STRIDE * BARRIERS).contains(&o) => {
            Wait::Barrier((o - BARRIER) / BARRIER_STRIDE)
        }
        _ => Wait::Other,
    }
}

/// The events a wait register returned, from the register it loads into.
fn woke_by(wait: Wait, h: &emulator::hart::Hart) -> Option<u32> {
    match wait {
        Wait::Event(r @ 1..=31) => Some(h.x(r)),
        _ => None,
    }
}

impl Wait {
    /// The slice's name (a wait register's by the events that ended it).
    fn name(self, events: Option<u32>) -> &'static str {
        match (self, events) {
            (Wait::Barrier(_), _) => "barrier wait",
            (Wait::Event(_), Some(e)) if e & (1 << EVT_DMA) != 0 => "DMA wait",
            (Wait::Event(_), Some(e)) if e & (1 << EVT_BARRIER) != 0 => "barrier wait",
            (Wait::Event(_), _) => "event wait",
            (Wait::Dispatch, _) => "dispatch wait",
            (Wait::Mutex(_), _) => "mutex wait",
            (Wait::Other, _) => "sleep",
        }
    }
}

impl Observer for Timeline {
    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        let c = r.core;
        self.grow(view.harts.len());
        let h = &view.harts[c];
        let prev = self.cores[c].last();
        let slept = h.counters.sleep - prev.counters.sleep;
        if slept > 0 {
            match prev.slept {
                // It slept after its last instruction, woken before this one.
                Some(w) => self.sleep(c, prev.cycle, slept, w, woke_by(w, r.before)),
                // It slept in this instruction (woken at once: the event was on its way).
                None => {
                    let w = wait_of(r);
                    self.sleep(c, h.cycle.saturating_sub(slept), slept, w, woke_by(w, h));
                }
            }
        }
        let d = causes(&h.counters);
        let p = causes(&prev.counters);
        self.stalls(c, r.before.cycle, std::array::from_fn(|i| d[i] - p[i]));
        let core = &mut self.cores[c];
        core.slept = view.asleep[c].then(|| wait_of(r));
        core.cycle = h.cycle;
        core.counters = h.counters;
    }

    fn marker(&mut self, m: &Marker) {
        let c = m.core as usize;
        self.grow(c + 1);
        let at = m.counters.cycles;
        let open = &mut self.cores[c].open;
        // As the region profile (`counters::Profile`): a begin restarts an open region.
        if m.begin {
            open.retain(|&(id, _)| id != m.id);
            open.push((m.id, at));
        } else if let Some(k) = open.iter().position(|&(id, _)| id == m.id) {
            let (_, begin) = open.remove(k);
            self.slice(m.core, begin, at, What::Region(m.id));
        }
    }

    fn dma(&mut self, r: &DmaRecord) {
        match *r {
            DmaRecord::Queued { at, transfer } => self.dma.push((at, transfer)),
            DmaRecord::Done { at, id, .. } => {
                if let Some(k) = self.dma.iter().position(|(_, t)| t.id == id) {
                    let (queued, transfer) = self.dma.remove(k);
                    self.dma_slice(queued, at, transfer, Some(at));
                }
            }
        }
    }

    fn event_unit(&mut self, r: &EuRecord) {
        let at = match *r {
            EuRecord::DispatchPush { at, .. }
            | EuRecord::DispatchPop { at, .. }
            | EuRecord::BarrierRelease { at, .. } => at,
        };
        self.instant(EU_TID, at, What::Eu(*r));
    }

    fn finish(&mut self, _view: &mut View<'_>, outcome: &Outcome) {
        self.grow(outcome.cores.len());
        self.cycles = outcome.cycles();
        for (c, s) in outcome.cores.iter().enumerate() {
            let prev = self.cores[c].last();
            // What the core did after its last instruction (accesses made at the end, a sleep
            // the run ended in).
            let slept = s.counters.sleep - prev.counters.sleep;
            if slept > 0 {
                let w = prev.slept.unwrap_or(Wait::Other);
                self.sleep(c, prev.cycle, slept, w, None);
            }
            let d = causes(&s.counters);
            let p = causes(&prev.counters);
            self.stalls(c, prev.cycle, std::array::from_fn(|i| d[i] - p[i]));
            let next = self.cores[c].bucket + 1;
            self.advance(c, next);
            self.advance(c, next + 1);
        }
        // Transfers the run ended before they completed: up to the end, marked.
        for (queued, transfer) in std::mem::take(&mut self.dma) {
            self.dma_slice(queued, self.cycles.max(queued), transfer, None);
        }
    }
}

impl Timeline {
    /// A DMA transfer's slice, on the first lane free at its start.
    fn dma_slice(&mut self, queued: u64, end: u64, transfer: Transfer, done: Option<u64>) {
        let Some((b, e)) = self.opts.window.clip(queued, end) else {
            return;
        };
        let lane = match self.lanes.iter().position(|&free| free <= b) {
            Some(l) => l,
            None => {
                self.lanes.push(0);
                self.lanes.len() - 1
            }
        };
        self.lanes[lane] = e;
        self.slice(
            DMA_TID + lane as u32,
            b,
            e,
            What::Dma {
                transfer,
                queued,
                done,
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn causes_are_the_stall_causes_but_sleep() {
        let all = emulator::counters::STALL_CAUSES;
        let want: Vec<&str> = all.iter().copied().filter(|&c| c != "sleep").collect();
        assert_eq!(CAUSES.to_vec(), want);
        let k = Counters {
            sleep: 7,
            l2_wait: 3,
            muldiv_stall: 5,
            ..Counters::default()
        };
        assert_eq!(causes(&k), [0, 0, 0, 0, 0, 0, 3, 5, 0]);
    }
}
