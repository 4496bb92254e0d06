//! The cluster event unit (PULP class), as each core sees it through its own view at
//! 0x10204000 (pulp-cluster-map.md, "Event unit"). Register offsets in that view:
//!
//! | offset | register |
//! |---|---|
//! | 0x00 | event mask (read/write) |
//! | 0x04 | event mask AND-NOT: a write clears those mask bits |
//! | 0x08 | event mask OR: a write sets those mask bits |
//! | 0x0C / 0x10 / 0x14 | interrupt mask, the same three forms (stored; no interrupts are raised) |
//! | 0x1C | event buffer: the events that have arrived (read) |
//! | 0x28 | event buffer clear: a write clears those bits |
//! | 0x38 | wait: a load sleeps the core until `buffer & mask != 0`, returns `buffer & mask` |
//! | 0x3C | wait and clear: the same, then clears the returned bits |
//! | 0x80 | dispatch FIFO: a store pushes a value to every core of the team (8 values at most wait per core, see below); a load pops this core's next value, sleeping while there is none |
//! | 0x84 | dispatch team configuration (core mask) |
//! | 0xC0 + 4 n | hardware mutex n (0..7): a load takes it (sleeping while taken) and returns 0, a store releases it |
//! | 0x100 + 4 e | trigger software event e (0..7): a store of a core mask sends event e to those cores |
//! | 0x200 + 0x20 n | barrier n (0..7): +0x00 participants mask, +0x04 status (arrived cores), +0x0C target mask, +0x10 trigger (store), +0x18 trigger and wait (load), +0x1C trigger, wait and clear (load) |
//!
//! Events: 8 DMA, 16 barrier, 17 mutex, 18 dispatch; 0-7 software events.
//!
//! Timing (gap9-timing.md): every event carries the cycle it arrives at a core. A wait whose event
//! has already arrived returns at once; otherwise the core sleeps and resumes `EU_WAKEUP` cycles
//! after the event arrives, and not before `EU_SLEEP_REQUEST` cycles after its wait began. When the
//! last participant reaches a barrier at cycle t, event 16 arrives at the target cores at
//! `t + BARRIER - EU_WAKEUP`, so every participant runs again at `t + BARRIER` whatever the team
//! size. Dispatch values, software events and mutex hand-overs arrive one peripheral access
//! (`PERIPH_LATENCY`) after the store that causes them.
//!
//! Dispatch FIFO depth: each core's FIFO holds `DISPATCH_FIFO_DEPTH` = 8 values (the PULP RTL's
//! `DISP_FIFO_DEPTH`). The RTL has no overflow management, so on the chip a push into a full FIFO
//! overwrites a value not yet popped and a worker later runs with the wrong entry or argument.
//! Here a push while a core of the team (among the cores that exist) already holds 8 values is
//! not made: it stops the run ([`DispatchOverflow`], `Exit::DispatchOverflow`) after the store.
//! Values for cores that do not exist (a team mask wider than `--cores`) are not kept: nothing
//! could pop them.
//!
//! The device does not own the cores' clocks: it answers each access from the accessing core's
//! local time, and reports the cores to wake (with the cycle and the loaded value) to the machine.

use cost_models::cluster as cl;
use cost_models::registers::eu::*;

/// Event numbers (pulp-cluster-map.md; `cost_models::registers::eu`).
pub use cost_models::registers::eu::{EVT_BARRIER, EVT_DISPATCH, EVT_DMA, EVT_MUTEX};

/// The end of the mutex registers.
const MUTEX_END: u32 = MUTEX + 4 * cost_models::registers::eu::MUTEXES;
/// The end of the software-event registers.
const SW_EVENT_END: u32 = SW_EVENT + 4 * SW_EVENTS;
/// The end of the barrier registers.
const BARRIER_END: u32 = BARRIER + BARRIER_STRIDE * cost_models::registers::eu::BARRIERS;

const BARRIERS: usize = cost_models::registers::eu::BARRIERS as usize;
const MUTEXES: usize = cost_models::registers::eu::MUTEXES as usize;
const NEVER: u64 = u64::MAX;

/// A push to the dispatch FIFO that found a team core's FIFO full: `core` pushed `value` while
/// core `full` held `DISPATCH_FIFO_DEPTH` values it had not popped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DispatchOverflow {
    pub core: u32,
    pub value: u32,
    pub full: u32,
}

impl std::fmt::Display for DispatchOverflow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "dispatch FIFO overflow: core {} pushed 0x{:08x} while core {} still had {d} values \
             not popped (the FIFO holds {d}; the hardware would overwrite one)",
            self.core,
            self.value,
            self.full,
            d = cl::DISPATCH_FIFO_DEPTH
        )
    }
}

/// What the event unit did, for observers of a run (`EventUnit::records`,
/// `Observer::event_unit`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EuRecord {
    /// Core `core` pushed `value` to the dispatch FIFOs of the cores of `team` (a mask); it
    /// arrives there at cycle `at`.
    DispatchPush {
        at: u64,
        core: u32,
        value: u32,
        team: u32,
    },
    /// Core `core` popped `value` from its dispatch FIFO; its load returns at cycle `at` (when it
    /// slept for the value: the cycle it wakes).
    DispatchPop { at: u64, core: u32, value: u32 },
    /// Barrier `barrier` completed when its last participant, core `core`, arrived at cycle `at`;
    /// the cores of `target` (a mask) run again at `at + BARRIER`.
    BarrierRelease {
        at: u64,
        core: u32,
        barrier: u32,
        target: u32,
    },
}

/// A core to wake: at cycle `at`, with `value` as the result of the load that slept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Wake {
    pub core: u32,
    pub at: u64,
    pub value: u32,
}

/// What a sleeping core waits for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Waiting {
    /// `buffer & mask != 0` (wait registers, barriers, `wfi`); `clear` clears the returned bits.
    Event {
        clear: bool,
        since: u64,
    },
    Dispatch {
        since: u64,
    },
    Mutex {
        id: usize,
        since: u64,
    },
}

#[derive(Clone, Debug)]
struct CoreState {
    mask: u32,
    irq_mask: u32,
    /// Arrival cycle of each pending event bit (NEVER = not pending).
    arrival: [u64; 32],
    fifo: std::collections::VecDeque<(u32, u64)>,
    waiting: Option<Waiting>,
}

#[derive(Clone, Copy, Debug, Default)]
struct Barrier {
    participants: u32,
    status: u32,
    target: u32,
}

/// Result of an access.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// The load completes with this value (stores: 0).
    Done(u32),
    /// The core sleeps; it is woken later through [`EventUnit::take_wakes`].
    Sleep,
    /// No register at this offset.
    Fault,
}

/// The event unit of a cluster.
#[derive(Clone, Debug)]
pub struct EventUnit {
    cores: Vec<CoreState>,
    team: u32,
    barriers: [Barrier; BARRIERS],
    mutex_owner: [Option<u32>; MUTEXES],
    mutex_waiters: [Vec<u32>; MUTEXES],
    wakes: Vec<Wake>,
    /// Cores that exist (the others receive no dispatch values).
    present: usize,
    /// A push refused by the last store; the bus takes it and stops the run.
    pub overflow: Option<DispatchOverflow>,
    /// Cycle-stamped log of what happened, when enabled (tests).
    pub log: Option<Vec<String>>,
    /// Dispatches and barrier releases for observers, when enabled (`None`, the default, costs
    /// one test per dispatch or release). The machine drains it.
    pub records: Option<Box<Vec<EuRecord>>>,
}

impl EventUnit {
    pub fn new(cores: usize) -> EventUnit {
        EventUnit {
            cores: (0..cores)
                .map(|_| CoreState {
                    mask: 0,
                    irq_mask: 0,
                    arrival: [NEVER; 32],
                    fifo: Default::default(),
                    waiting: None,
                })
                .collect(),
            team: 0,
            barriers: [Barrier::default(); BARRIERS],
            mutex_owner: [None; MUTEXES],
            mutex_waiters: Default::default(),
            wakes: Vec::new(),
            present: cores,
            overflow: None,
            log: None,
            records: None,
        }
    }

    /// Only the first `n` cores exist (the machine runs fewer than the unit has views for).
    pub fn set_present(&mut self, n: usize) {
        self.present = n.min(self.cores.len());
    }

    fn note(&mut self, t: u64, core: u32, what: impl FnOnce() -> String) {
        if let Some(log) = &mut self.log {
            log.push(format!("[{t}] core {core} {}", what()));
        }
    }

    fn record(&mut self, r: EuRecord) {
        if let Some(v) = &mut self.records {
            v.push(r);
        }
    }

    /// Cores to wake since the last call.
    pub fn take_wakes(&mut self) -> Vec<Wake> {
        std::mem::take(&mut self.wakes)
    }

    /// Are there cores to wake?
    pub fn has_wakes(&self) -> bool {
        !self.wakes.is_empty()
    }

    /// Events that have arrived at `core` by cycle `now`.
    fn buffer(&self, core: usize, now: u64) -> u32 {
        let a = &self.cores[core].arrival;
        (0..32).filter(|&b| a[b] <= now).fold(0, |m, b| m | 1 << b)
    }

    /// Send event `e` to the cores of `cores` (mask), arriving at cycle `at`.
    pub fn post(&mut self, cores: u32, e: u32, at: u64) {
        for c in 0..self.cores.len() {
            if cores & (1 << c) == 0 {
                continue;
            }
            let slot = &mut self.cores[c].arrival[e as usize];
            *slot = (*slot).min(at);
            self.note(at, c as u32, || format!("event {e}"));
            self.check_event_wait(c);
        }
    }

    /// If core `c` sleeps on an event that has now been posted, schedule its wake.
    fn check_event_wait(&mut self, c: usize) {
        let Some(Waiting::Event { clear, since }) = self.cores[c].waiting else {
            return;
        };
        let mask = self.cores[c].mask;
        let first = (0..32)
            .filter(|&b| mask & (1 << b) != 0)
            .map(|b| self.cores[c].arrival[b])
            .min()
            .unwrap_or(NEVER);
        if first == NEVER {
            return;
        }
        let at = first.max(since + cl::EU_SLEEP_REQUEST) + cl::EU_WAKEUP;
        let value = self.buffer(c, first) & mask;
        if clear {
            self.clear(c, value);
        }
        self.cores[c].waiting = None;
        self.note(at, c as u32, || format!("wakes, value {value:#x}"));
        self.wakes.push(Wake {
            core: c as u32,
            at,
            value,
        });
    }

    fn clear(&mut self, c: usize, bits: u32) {
        for b in 0..32 {
            if bits & (1 << b) != 0 {
                self.cores[c].arrival[b] = NEVER;
            }
        }
    }

    /// A wait by core `c` at cycle `now` on `buffer & mask`.
    fn wait(&mut self, c: usize, now: u64, clear: bool) -> Access {
        let ready = self.buffer(c, now) & self.cores[c].mask;
        if ready != 0 {
            if clear {
                self.clear(c, ready);
            }
            return Access::Done(ready);
        }
        self.note(now, c as u32, || "sleeps".into());
        self.cores[c].waiting = Some(Waiting::Event { clear, since: now });
        self.check_event_wait(c);
        if self.wakes.iter().any(|w| w.core == c as u32) {
            // The event is on its way: the core sleeps until it arrives.
            return Access::Sleep;
        }
        Access::Sleep
    }

    /// `wfi` on core `c`: sleep until an event of the mask arrives (nothing is cleared).
    pub fn wfi(&mut self, c: usize, now: u64) -> Access {
        match self.wait(c, now, false) {
            Access::Done(_) => Access::Done(0),
            a => a,
        }
    }

    /// A load by core `c` at cycle `now` from offset `off` of its view.
    pub fn load(&mut self, c: usize, off: u32, now: u64) -> Access {
        let core = &self.cores[c];
        match off {
            MASK => Access::Done(core.mask),
            IRQ_MASK => Access::Done(core.irq_mask),
            BUFFER => Access::Done(self.buffer(c, now)),
            WAIT => self.wait(c, now, false),
            WAIT_CLEAR => self.wait(c, now, true),
            DISPATCH => self.pop_dispatch(c, now),
            TEAM => Access::Done(self.team),
            MUTEX..MUTEX_END => self.lock(c, ((off - MUTEX) / 4) as usize, now),
            BARRIER..BARRIER_END => {
                let (n, reg) = (
                    ((off - BARRIER) / BARRIER_STRIDE) as usize,
                    (off - BARRIER) % BARRIER_STRIDE,
                );
                let b = self.barriers[n];
                match reg {
                    BARRIER_PARTICIPANTS => Access::Done(b.participants),
                    BARRIER_STATUS => Access::Done(b.status),
                    BARRIER_TARGET => Access::Done(b.target),
                    BARRIER_TRIGGER_WAIT | BARRIER_TRIGGER_WAIT_CLEAR => {
                        self.arrive(c, n, now);
                        self.wait_barrier(c, now, reg == BARRIER_TRIGGER_WAIT_CLEAR)
                    }
                    _ => Access::Fault,
                }
            }
            _ => Access::Fault,
        }
    }

    /// Barrier waits wait for event 16 whatever the core's mask (as PMSIS sets the mask for it).
    fn wait_barrier(&mut self, c: usize, now: u64, clear: bool) -> Access {
        let saved = self.cores[c].mask;
        self.cores[c].mask |= 1 << EVT_BARRIER;
        let r = self.wait(c, now, clear);
        if matches!(r, Access::Done(_)) {
            self.cores[c].mask = saved;
        }
        r
    }

    /// A store by core `c` at cycle `now` to offset `off` of its view.
    pub fn store(&mut self, c: usize, off: u32, v: u32, now: u64) -> Access {
        let later = now + cl::PERIPH_LATENCY;
        match off {
            MASK => self.cores[c].mask = v,
            MASK_AND => self.cores[c].mask &= !v,
            MASK_OR => self.cores[c].mask |= v,
            IRQ_MASK => self.cores[c].irq_mask = v,
            IRQ_MASK_AND => self.cores[c].irq_mask &= !v,
            IRQ_MASK_OR => self.cores[c].irq_mask |= v,
            BUFFER_CLEAR => self.clear(c, v),
            DISPATCH => self.push_dispatch(c, v, later),
            TEAM => self.team = v,
            MUTEX..MUTEX_END => self.unlock(c, ((off - MUTEX) / 4) as usize, later),
            SW_EVENT..SW_EVENT_END => self.post(v, (off - SW_EVENT) / 4, later),
            BARRIER..BARRIER_END => {
                let (n, reg) = (
                    ((off - BARRIER) / BARRIER_STRIDE) as usize,
                    (off - BARRIER) % BARRIER_STRIDE,
                );
                match reg {
                    BARRIER_PARTICIPANTS => self.barriers[n].participants = v,
                    BARRIER_TARGET => self.barriers[n].target = v,
                    BARRIER_TRIGGER => self.arrive(c, n, now),
                    _ => return Access::Fault,
                }
            }
            _ => return Access::Fault,
        }
        Access::Done(0)
    }

    /// Core `c` reaches barrier `n` at cycle `now`.
    fn arrive(&mut self, c: usize, n: usize, now: u64) {
        self.note(now, c as u32, || format!("arrives at barrier {n}"));
        let b = &mut self.barriers[n];
        b.status |= 1 << c;
        if b.participants != 0 && b.status & b.participants == b.participants {
            b.status = 0;
            let target = b.target;
            self.note(now, c as u32, || format!("completes barrier {n}"));
            self.record(EuRecord::BarrierRelease {
                at: now,
                core: c as u32,
                barrier: n as u32,
                target,
            });
            self.post(target, EVT_BARRIER, now + cl::BARRIER - cl::EU_WAKEUP);
        }
    }

    /// Core `pusher` pushes `v`, arriving at `at`, to every core of the team (a full FIFO: the
    /// push is refused, see the module docs).
    fn push_dispatch(&mut self, pusher: usize, v: u32, at: u64) {
        let team = self.team;
        let full = (0..self.present).find(|&c| {
            team & (1 << c) != 0 && self.cores[c].fifo.len() >= cl::DISPATCH_FIFO_DEPTH as usize
        });
        if let Some(full) = full {
            self.overflow = Some(DispatchOverflow {
                core: pusher as u32,
                value: v,
                full: full as u32,
            });
            return;
        }
        self.record(EuRecord::DispatchPush {
            at,
            core: pusher as u32,
            value: v,
            team,
        });
        for c in 0..self.present {
            if self.team & (1 << c) == 0 {
                continue;
            }
            self.cores[c].fifo.push_back((v, at));
            if let Some(Waiting::Dispatch { since }) = self.cores[c].waiting {
                let (value, arrive) = self.cores[c].fifo.pop_front().expect("just pushed");
                self.cores[c].waiting = None;
                let at = arrive.max(since + cl::EU_SLEEP_REQUEST) + cl::EU_WAKEUP;
                self.note(at, c as u32, || format!("wakes with dispatch {value:#x}"));
                self.record(EuRecord::DispatchPop {
                    at,
                    core: c as u32,
                    value,
                });
                self.wakes.push(Wake {
                    core: c as u32,
                    at,
                    value,
                });
            }
        }
    }

    fn pop_dispatch(&mut self, c: usize, now: u64) -> Access {
        match self.cores[c].fifo.front() {
            Some(&(v, at)) if at <= now => {
                self.cores[c].fifo.pop_front();
                self.record(EuRecord::DispatchPop {
                    at: now,
                    core: c as u32,
                    value: v,
                });
                Access::Done(v)
            }
            Some(&(v, at)) => {
                self.cores[c].fifo.pop_front();
                let wake = at.max(now + cl::EU_SLEEP_REQUEST) + cl::EU_WAKEUP;
                self.record(EuRecord::DispatchPop {
                    at: wake,
                    core: c as u32,
                    value: v,
                });
                self.wakes.push(Wake {
                    core: c as u32,
                    at: wake,
                    value: v,
                });
                Access::Sleep
            }
            None => {
                self.note(now, c as u32, || "waits for dispatch".into());
                self.cores[c].waiting = Some(Waiting::Dispatch { since: now });
                Access::Sleep
            }
        }
    }

    fn lock(&mut self, c: usize, id: usize, now: u64) -> Access {
        match self.mutex_owner[id] {
            None => {
                self.mutex_owner[id] = Some(c as u32);
                Access::Done(0)
            }
            Some(_) => {
                self.mutex_waiters[id].push(c as u32);
                self.cores[c].waiting = Some(Waiting::Mutex { id, since: now });
                Access::Sleep
            }
        }
    }

    fn unlock(&mut self, _c: usize, id: usize, at: u64) {
        if self.mutex_waiters[id].is_empty() {
            self.mutex_owner[id] = None;
            return;
        }
        let next = self.mutex_waiters[id].remove(0);
        self.mutex_owner[id] = Some(next);
        if let Some(Waiting::Mutex { since, .. }) = self.cores[next as usize].waiting {
            self.cores[next as usize].waiting = None;
            let wake = at.max(since + cl::EU_SLEEP_REQUEST) + cl::EU_WAKEUP;
            self.wakes.push(Wake {
                core: next,
                at: wake,
                value: 0,
            });
        }
    }

    /// Is any core waiting for something that nothing can deliver any more? (For deadlock
    /// reports: the machine asks when every core sleeps.)
    pub fn waiting(&self, c: usize) -> bool {
        self.cores[c].waiting.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEPTH: u32 = cl::DISPATCH_FIFO_DEPTH;

    /// The dispatch FIFO holds DEPTH values per core; one more push is refused and reported, not
    /// kept (the FIFO used to grow without bound).
    #[test]
    fn dispatch_fifo_has_a_fixed_depth() {
        let mut eu = EventUnit::new(9);
        eu.store(8, 0x84, 0b11, 0);
        for v in 0..DEPTH {
            assert_eq!(eu.store(8, 0x80, v, 10), Access::Done(0));
            assert_eq!(eu.overflow, None);
        }
        // Core 1 pops one value: core 0's FIFO is still full.
        assert_eq!(eu.load(1, 0x80, 100), Access::Done(0));
        eu.store(8, 0x80, 99, 100);
        let o = eu.overflow.take().unwrap();
        assert_eq!(
            o,
            DispatchOverflow {
                core: 8,
                value: 99,
                full: 0
            }
        );
        assert_eq!(
            o.to_string(),
            "dispatch FIFO overflow: core 8 pushed 0x00000063 while core 0 still had 8 values not \
             popped (the FIFO holds 8; the hardware would overwrite one)"
        );
        // The refused value reached nobody: core 1 still has the other DEPTH - 1 values.
        for v in 1..DEPTH {
            assert_eq!(eu.load(1, 0x80, 200), Access::Done(v));
        }
        assert_eq!(eu.load(1, 0x80, 200), Access::Sleep);
        // Once core 0 has popped, the FIFO takes values again.
        assert_eq!(eu.load(0, 0x80, 200), Access::Done(0));
        eu.store(8, 0x80, 7, 300);
        assert_eq!(eu.overflow, None);
    }

    /// Cores that do not exist receive no values (nothing could pop them), so a team mask wider
    /// than the machine does not fill their FIFOs.
    #[test]
    fn absent_cores_receive_no_dispatch_values() {
        let mut eu = EventUnit::new(9);
        eu.set_present(1);
        eu.store(0, 0x84, 0x1ff, 0);
        for round in 0..3 * DEPTH {
            eu.store(0, 0x80, round, 10);
            assert_eq!(eu.overflow, None);
            assert_eq!(eu.load(0, 0x80, 20), Access::Done(round));
        }
        assert!(eu.cores[1..].iter().all(|c| c.fifo.is_empty()));
    }
}
