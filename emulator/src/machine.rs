//! A machine: the harts of the cluster, the shared bus, the predecoded cache and the timing model,
//! and the run loop that executes a loaded program until it asks to stop, traps with no handler,
//! or runs out of its cycle budget.
//!
//! Start-up: every core starts at the ELF entry point with `mhartid = (cluster 0 << 5) | core`, as
//! PULP cluster cores all boot at the same address and tell themselves apart by `mhartid`; programs
//! that want one core to run park the others (for example in `wfi` or an event-unit wait). On
//! GAP9, core 8 is the cluster controller and cores 0-7 the workers.
//!
//! Scheduling (timing model): one deterministic scheduler always steps the awake core whose next
//! request to a shared resource comes first, so shared resources see requests in time order; among
//! cores at the same cycle the order rotates, which plays the round-robin arbiters. A core's time
//! is its clock, or later when it stopped before an instruction that waits for its operands or for
//! an instruction-cache refill before its request (`ClusterTiming::key`). A core runs on while its
//! requests come before every other core's time, and until an access needs the bus's attention
//! (an event-unit or DMA access, a marker): that may wake cores or queue DMA beats at earlier
//! cycles, so the scheduler picks again. An instruction with two accesses (misaligned across a
//! word, atomic) leaves the second for its core's next turn (`CoreTiming::finish_pending`). The
//! shared units count any request that still arrives out of order (`Outcome::late_requests`). A
//! sleeping core costs no host time and resumes at the cycle its event arrives.
//!
//! Functional mode (`Config::timing = false`) skips the timing model: one cycle per instruction,
//! cores take turns a quantum of instructions at a time, deterministic as well.
//!
//! A trap is delivered to `mtvec`; with `mtvec = 0` (its reset value) there is no handler and the
//! run ends with a report. A DMA command or transfer that the DMA refuses (outside memory, see
//! `devices::dma`) ends the run after the store that issued it, with [`Exit::Dma`]; so does a push
//! to a full dispatch FIFO (`devices::event_unit`), with [`Exit::DispatchOverflow`].
//!
//! Hardware loops (profiles with them only): see [`hwloop`]; a loop that breaks a constraint of
//! the core ends the run with [`Exit::HwLoop`].

use crate::counters::Profile;
use crate::decode_cache::{DecodeCache, SLOTS};
use crate::devices::event_unit::{Access, Wake, EVT_DMA};
use crate::hart::Hart;
use crate::isa::profile::Isa;
use crate::isa::{self, Class, Exception, Next};
use crate::loader::{LoadError, Program};
use crate::memory::{Bus, Stop};
use crate::observe::{Flow, Marker, Observer};
use crate::outcome::{CoreStats, Exit, Outcome};
use crate::scheduler;
use crate::timing::{ClusterTiming, Executed};

mod fast;
mod hwloop;
mod observed;
use fast::Cursor;

/// Instructions a core runs before the next core's turn when several cores run functionally.
const QUANTUM: u64 = 16;

/// Run configuration.
#[derive(Clone, Debug)]
pub struct Config {
    /// Cores in the cluster (1..=9).
    pub cores: u32,
    /// Stop the run once every awake core's clock exceeds this (at most [`MAX_CYCLES`]; a larger
    /// value acts as that one, which no run reaches).
    pub max_cycles: u64,
    /// Size of the RAM at 0x80000000 for RISC-V test programs (0 = none; at most
    /// `TEST_RAM_MAX`, 2 GiB, or [`Machine::new`] refuses it).
    pub test_ram: u32,
    /// Run the cycle-approximate timing model (false: functional only).
    pub timing: bool,
    /// The instruction set the program is decoded in.
    pub isa: Isa,
}

/// The largest cycle limit (2^61: about 700 years of emulated time at 100 million cycles per host
/// second). Cycle counts stay far from `u64::MAX`, so the scheduler's bounds need no saturating
/// arithmetic.
pub const MAX_CYCLES: u64 = 1 << 61;

impl Default for Config {
    fn default() -> Self {
        Config {
            cores: 1,
            max_cycles: 1_000_000_000,
            test_ram: cost_models::memory_map::TEST_RAM_SIZE,
            timing: true,
            isa: Isa::Corev,
        }
    }
}

/// The emulated cluster.
pub struct Machine {
    pub harts: Vec<Hart>,
    pub bus: Bus,
    cache: DecodeCache,
    isa: Isa,
    asleep: Vec<bool>,
    timing: Option<ClusterTiming>,
    profile: Profile,
    max_cycles: u64,
    /// Round-robin position among cores at equal time.
    rr: usize,
    /// Whose turn it is when the DMA and a core want the same cycle.
    dma_turn: bool,
    /// The bus needed attention (cores may have woken, DMA work may have been queued): the
    /// scheduler must pick again before the running core goes on.
    rescan: bool,
    /// Register (scoreboard numbering, 0 = none) that receives the value of the load a core
    /// sleeps in, when it wakes.
    pending: Vec<u8>,
    /// Per core, where the fast timed loop left it: pc, decode-cache page and slot packed by
    /// [`Cursor`], so a core switch needs no decode-cache lookup.
    cursor: Vec<Cursor>,
    /// An observer watches the run: markers are kept in `marker_log` for it.
    observed: bool,
    marker_log: Vec<Marker>,
    /// The step in progress is accounted after it executes (`step_timed`): `attend` leaves the
    /// markers it stored for after that, so that their counters include the instruction whole,
    /// as in the fast loop (which attends after accounting).
    markers_later: bool,
}

/// What one instruction step ended with.
enum Step {
    Ran,
    Slept,
    Stopped(Exit),
}

impl Machine {
    /// A machine with `program` loaded.
    pub fn new(program: &Program, config: &Config) -> Result<Machine, LoadError> {
        if config.test_ram > cost_models::memory_map::TEST_RAM_MAX {
            return Err(LoadError::TestRamTooLarge(config.test_ram));
        }
        let mut bus = Bus::gap9(config.test_ram);
        program.load_into(&mut bus)?;
        let cores = config
            .cores
            .clamp(1, cost_models::memory_map::CLUSTER_CORES);
        bus.eu.set_present(cores as usize);
        let profile = config.isa.profile();
        let mut cache = DecodeCache::new(profile);
        cache.track_loops(cores as usize);
        let hart = |c| {
            let mut h = Hart::new(program.entry, c);
            h.hwloop.enabled = profile.hardware_loops;
            h
        };
        Ok(Machine {
            harts: (0..cores).map(hart).collect(),
            bus,
            cache,
            isa: config.isa,
            asleep: vec![false; cores as usize],
            timing: config.timing.then(|| ClusterTiming::new(cores as usize)),
            profile: Profile::default(),
            max_cycles: config.max_cycles.min(MAX_CYCLES),
            rr: 0,
            dma_turn: false,
            rescan: false,
            pending: vec![0; cores as usize],
            cursor: vec![Cursor::NONE; cores as usize],
            observed: false,
            marker_log: Vec::new(),
            markers_later: false,
        })
    }

    /// Run to the end. With an observer (`observe`; the instruction trace is one), the run takes
    /// the general path and tells it every instruction; the cycles and counters are those of the
    /// same run without it.
    pub fn run(&mut self, mut obs: Option<&mut dyn Observer>) -> Outcome {
        self.observed = obs.is_some();
        if self.observed {
            // The devices report to the observer (drained with the markers).
            self.bus.dma.records = Some(Box::default());
            self.bus.eu.records = Some(Box::default());
        }
        if let Some(t) = self.timing.as_mut() {
            t.trace = obs.is_some();
        }
        let exit = if self.timing.is_some() {
            let exit = self.run_timed(&mut obs);
            self.finish_pending();
            exit
        } else {
            loop {
                if let Some(e) = self.run_round(&mut obs) {
                    break e;
                }
            }
        };
        let outcome = Outcome {
            exit,
            cores: self
                .harts
                .iter()
                .map(|h| {
                    let mut counters = h.counters;
                    counters.instructions = h.instret;
                    counters.cycles = h.cycle;
                    CoreStats {
                        core: h.core_id(),
                        instructions: h.instret,
                        cycles: h.cycle,
                        counters,
                    }
                })
                .collect(),
            regions: self.profile.rows(),
            console: std::mem::take(&mut self.bus.console),
            timed: self.timing.is_some(),
            late_requests: self.timing.as_ref().map_or(0, |t| t.units.late_requests()),
        };
        if let Some(o) = obs {
            self.flush_markers(o);
            let clock = self.clocks();
            let mut view = self.view(&clock);
            o.finish(&mut view, &outcome);
        }
        outcome
    }

    /// At the end of a timed run: the accesses cores left for later are made (in core order;
    /// nothing else runs after them), so each core's counters and cycles include its last
    /// instruction whole.
    fn finish_pending(&mut self) {
        let Some(t) = self.timing.as_mut() else {
            return;
        };
        for (c, h) in self.harts.iter_mut().enumerate() {
            if t.cores[c].has_pending() {
                t.cores[c].finish_pending(&mut t.units, &mut t.clock[c], &mut h.counters);
                h.cycle = t.clock[c];
            }
        }
    }

    /// Functional mode: give every awake core one turn; `Some` when the run is over.
    fn run_round(&mut self, obs: &mut Option<&mut dyn Observer>) -> Option<Exit> {
        let single = self.harts.len() == 1;
        let mut any_awake = false;
        for c in 0..self.harts.len() {
            if self.asleep[c] {
                continue;
            }
            any_awake = true;
            self.bus.core = c as u32;
            let quantum = if single { 4096 } else { QUANTUM };
            let step = match obs {
                Some(o) => {
                    let mut last = Step::Ran;
                    for _ in 0..quantum {
                        if self.observe_before(&mut **o, c) == Flow::Stop {
                            return Some(Exit::Stopped);
                        }
                        let h = &mut self.harts[c];
                        h.cycle += 1;
                        self.bus.now += 1;
                        let before = self.harts[c].clone();
                        last = self.step(c, None);
                        self.observe_retired(&mut **o, c, &before, None);
                        if !matches!(last, Step::Ran) {
                            break;
                        }
                    }
                    last
                }
                None if self.isa.profile().hardware_loops => self.run_quantum::<true>(c, quantum),
                None => self.run_quantum::<false>(c, quantum),
            };
            match step {
                Step::Ran => {}
                Step::Slept => self.asleep[c] = true,
                Step::Stopped(e) => return Some(e),
            }
            if self.harts[c].cycle >= self.max_cycles {
                return Some(Exit::MaxCycles(self.max_cycles));
            }
        }
        if !any_awake {
            return Some(self.deadlock());
        }
        None
    }

    /// Functional mode, no trace: up to `n` instructions on core `c` in a tight loop over split
    /// borrows of the hart, the bus and the cache; anything but straight execution and jumps
    /// (system instructions, divides, traps, bus attention) leaves it for the general path, as
    /// does, with `HW` (a profile with hardware loops), an instruction flagged for the loops.
    #[inline(never)]
    fn run_quantum<const HW: bool>(&mut self, c: usize, n: u64) -> Step {
        /// Why the tight loop stopped.
        enum Exit {
            Done,
            Slow,
            Trap(Exception),
            Attend(u8),
        }
        let mut k = 0;
        loop {
            let exit = {
                let h = &mut self.harts[c];
                let bus = &mut self.bus;
                let cache = &mut self.cache;
                // The loop walks the decode-cache page of h.pc: after a sequential instruction
                // or a jump within the page the next one is a slot of the same page, no lookup
                // needed.
                'page: loop {
                    if k >= n {
                        break Exit::Done;
                    }
                    let Ok((p, mut s)) = cache.position(h.pc, bus) else {
                        break Exit::Slow;
                    };
                    let page = cache.page(p);
                    loop {
                        if k >= n {
                            break 'page Exit::Done;
                        }
                        let inst = &page[s];
                        if inst.len == 0 {
                            // Not decoded yet (or invalidated): look it up again.
                            continue 'page;
                        }
                        let pc = h.pc;
                        if matches!(inst.class, Class::System | Class::Div) || HW && inst.hwloop {
                            break 'page Exit::Slow;
                        }
                        k += 1;
                        h.cycle += 1;
                        bus.now += 1;
                        let here = match (inst.exec)(h, inst, bus) {
                            Next::Seq | Next::Sleep => {
                                h.pc = pc.wrapping_add(inst.len as u32);
                                s += inst.len as usize / 2;
                                s < SLOTS
                            }
                            Next::Jump(t) => {
                                h.pc = t;
                                s = ((t >> 1) as usize) & (SLOTS - 1);
                                DecodeCache::same_page(pc, p, t).is_some()
                            }
                            Next::Trap(e) => break 'page Exit::Trap(e),
                        };
                        h.instret += 1;
                        if bus.attention() {
                            break 'page Exit::Attend(inst.regs.dst[0]);
                        }
                        if !here {
                            continue 'page;
                        }
                    }
                }
            };
            let step = match exit {
                Exit::Done => return Step::Ran,
                Exit::Slow => {
                    k += 1;
                    self.harts[c].cycle += 1;
                    self.bus.now += 1;
                    self.step(c, None)
                }
                Exit::Trap(e) => self.trap(c, e),
                Exit::Attend(dst) => match self.attend(c, dst) {
                    Step::Ran if self.asleep[c] => Step::Slept,
                    s => s,
                },
            };
            if !matches!(step, Step::Ran) {
                return step;
            }
        }
    }

    fn deadlock(&self) -> Exit {
        Exit::Deadlock {
            pc: self.harts.iter().map(|h| h.pc).collect(),
        }
    }

    /// Timing mode: step the lowest-clock awake core until its clock passes the next one's.
    fn run_timed(&mut self, obs: &mut Option<&mut dyn Observer>) -> Exit {
        let n = self.harts.len();
        loop {
            // Pick the awake core with the earliest time (ties: rotating order), and the earliest
            // time among the others.
            let t = self.timing.as_ref().expect("timing mode");
            let choice = scheduler::pick(&t.clock[..n], &t.key[..n], &self.asleep[..n], self.rr);
            let mut second = choice.map_or(u64::MAX, |ch| ch.second);
            let best = choice.map(|ch| (ch.clock, 0usize, ch.core));
            if let Some(tb) = self.bus.dma.next_beat() {
                // On a tie the DMA and the cores take turns (round-robin at the banks).
                let dma_first = match best {
                    None => true,
                    Some((bt, _, _)) if tb == bt => {
                        self.dma_turn = !self.dma_turn;
                        self.dma_turn
                    }
                    Some((bt, _, _)) => tb < bt,
                };
                if dma_first {
                    if let Some(e) = self.dma_beat() {
                        return e;
                    }
                    continue;
                }
                second = second.min(tb);
            }
            let Some((earliest, _, c)) = best else {
                return self.deadlock();
            };
            if earliest > self.max_cycles {
                // Every awake core is past the limit (a plain run and a traced one stop at the
                // same point: the fast loop does not switch to a core past it either).
                return Exit::MaxCycles(self.max_cycles);
            }
            self.rr = if c + 1 == n { 0 } else { c + 1 };
            let limit = second.min(self.max_cycles.saturating_add(1));
            if obs.is_none() {
                if self.finish_access(c, limit) {
                    continue;
                }
                // The fast loop may switch cores itself; whatever it returns, pick again.
                let (c, step) = if self.isa.profile().hardware_loops {
                    self.run_timed_until::<true>(c, limit)
                } else {
                    self.run_timed_until::<false>(c, limit)
                };
                match step {
                    Step::Ran => {}
                    Step::Slept => self.asleep[c] = true,
                    Step::Stopped(e) => return e,
                }
                self.rescan = false;
                continue;
            }
            // The same turn as the fast loop's, so that a timing trace makes the same picks, and
            // the rotation that breaks ties (it follows the picks) the same order: an instruction
            // whose first shared request comes at or after `limit` waits, except one at the cycle
            // the core won the pick; the others run on for a bounded stretch; an access left for
            // later is made first and waits for its turn; after a system instruction the core
            // yields once it has reached `limit`. A rescan asked for by the last turn was this pick
            // (the fast loop's caller clears it too, whatever the turn ended with: a core that
            // went to sleep leaves it set).
            self.rescan = false;
            let won = {
                let t = self.timing.as_ref().expect("timing mode");
                t.clock[c].max(t.key[c]) + 1
            };
            let lim_ahead = (limit + fast::RUN_AHEAD).max(won);
            loop {
                if self.finish_access(c, limit)
                    || self.core_time(c) >= lim_ahead
                    || self.gate(c, limit.max(won))
                {
                    break;
                }
                let system = self
                    .cache
                    .get(self.harts[c].pc, &mut self.bus)
                    .is_ok_and(|i| i.class == Class::System);
                let step = self.step_timed(c, obs);
                match step {
                    Step::Ran => {}
                    Step::Slept => {
                        self.asleep[c] = true;
                        break;
                    }
                    Step::Stopped(e) => return e,
                }
                let t = self.core_time(c);
                // Cores woken (or DMA work queued) by this core may run before its next
                // instruction: the limit `second` is stale then. An access left for later waits
                // for the core's turn at its cycle.
                let pending = self
                    .timing
                    .as_ref()
                    .is_some_and(|t| t.cores[c].has_pending());
                if std::mem::take(&mut self.rescan) || pending || system && t >= limit {
                    break;
                }
            }
        }
    }

    /// Perform the DMA's next beat (timing mode): bank and port grants, the copy, completion.
    /// A copy that fails ends the run (transfers are checked when queued, so it does not).
    fn dma_beat(&mut self) -> Option<Exit> {
        let b = self.bus.dma.beat()?;
        let timing = self.timing.as_mut().expect("timing mode");
        let port = timing.dma_port(b.at);
        if port > b.at {
            // The port is taken: the beat comes back when it is free, so that its TCDM requests
            // reach the banks in time order with the cores'.
            self.bus.dma.defer(port);
            return None;
        }
        let end = timing.dma_beat(b.at, b.tcdm, b.len);
        if let Err(f) = self.bus.dma_copy(b.tcdm, b.ext, b.len, b.to_l1) {
            return self.bus.dma.beat_fault(&b, f.addr).map(Exit::Dma);
        }
        if let Some(done) = self.bus.dma.finish_beat(b.len, end) {
            if done.event {
                self.bus.eu.post(1 << done.core, EVT_DMA, done.at);
            }
        }
        for w in self.bus.eu.take_wakes() {
            self.wake(w);
        }
        None
    }

    /// Functional mode: complete every queued DMA transfer at once. A copy that fails asks the
    /// run to stop (transfers are checked when queued, so it does not).
    fn dma_drain(&mut self) {
        while let Some(b) = self.bus.dma.beat() {
            if let Err(f) = self.bus.dma_copy(b.tcdm, b.ext, b.len, b.to_l1) {
                if let Some(e) = self.bus.dma.beat_fault(&b, f.addr) {
                    self.bus.request_stop(Stop::Dma(e));
                }
                return;
            }
            if let Some(done) = self.bus.dma.finish_beat(b.len, b.at) {
                if done.event {
                    self.bus.eu.post(1 << done.core, EVT_DMA, done.at);
                }
            }
        }
    }

    /// Wake a core that slept in the event unit: deliver the value of its load, move its clock.
    fn wake(&mut self, w: Wake) {
        let c = w.core as usize;
        if c >= self.harts.len() {
            return;
        }
        let r = std::mem::take(&mut self.pending[c]);
        let h = &mut self.harts[c];
        match r {
            0 => {}
            1..=31 => h.set_x(r, w.value),
            _ => h.set_f32(r - 32, w.value),
        }
        if let Some(t) = self.timing.as_mut() {
            t.sleep_until(c, w.at, &mut h.counters);
            h.cycle = t.clock[c];
        }
        self.asleep[c] = false;
    }

    #[inline(always)]
    fn core_time(&self, c: usize) -> u64 {
        self.timing.as_ref().map_or(0, |t| t.clock[c])
    }

    /// Apply [`CoreTiming::issue`] to core `c`'s next instruction with limit `lim`: true if the
    /// core stops there (its scheduler key is set). An instruction that does not decode goes on
    /// (its step traps).
    fn gate(&mut self, c: usize, lim: u64) -> bool {
        let h = &mut self.harts[c];
        let t = self.timing.as_mut().expect("timing mode");
        // Accesses the last instruction left for later are made first (the core won its turn at
        // their cycle).
        if t.cores[c].has_pending() {
            t.cores[c].finish_pending(&mut t.units, &mut t.clock[c], &mut h.counters);
            t.key[c] = 0;
        }
        let Ok(inst) = self.cache.get(h.pc, &mut self.bus) else {
            return false;
        };
        let t = self.timing.as_mut().expect("timing mode");
        let before = t.clock[c];
        let issue = t.cores[c].issue(
            &mut t.units,
            &mut t.clock[c],
            h.pc,
            inst,
            lim,
            &mut h.counters,
        );
        // An instruction-cache refill done here is part of the next instruction's wait.
        t.early[c] += t.clock[c] - before;
        h.cycle = t.clock[c];
        match issue {
            Ok(_) => false,
            Err(k) => {
                t.key[c] = k;
                true
            }
        }
    }

    /// Core `c` won its turn with `limit` the other cores' earliest time: make the accesses its
    /// last instruction left for later ([`CoreTiming::finish_pending`]), if any. True if the
    /// core's next request then comes at or after `limit`, so that the others go first (the turn
    /// was won for the access just made).
    fn finish_access(&mut self, c: usize, limit: u64) -> bool {
        let t = self.timing.as_mut().expect("timing mode");
        if !t.cores[c].has_pending() {
            return false;
        }
        let h = &mut self.harts[c];
        t.cores[c].finish_pending(&mut t.units, &mut t.clock[c], &mut h.counters);
        t.key[c] = 0;
        h.cycle = t.clock[c];
        t.clock[c] >= limit
    }

    /// One instruction on core `c` with the timing model (none while the core has an access
    /// left for later: it waits for its turn).
    #[inline(always)]
    fn step_timed(&mut self, c: usize, obs: &mut Option<&mut dyn Observer>) -> Step {
        let timing = self.timing.as_mut().expect("timing mode");
        if timing.cores[c].has_pending() {
            return Step::Ran;
        }
        if let Some(o) = obs.as_mut() {
            if self.observe_before(&mut **o, c) == Flow::Stop {
                return Step::Stopped(Exit::Stopped);
            }
        }
        let timing = self.timing.as_mut().expect("timing mode");
        // The core runs on: it is no longer stopped before a request.
        timing.key[c] = 0;
        let early = std::mem::take(&mut timing.early[c]);
        let now = timing.clock[c];
        let h = &mut self.harts[c];
        h.cycle = now;
        self.bus.core = c as u32;
        self.bus.now = now;
        let before = obs.as_ref().map(|_| h.clone());
        let sleep = h.counters.sleep;
        let mut ex = Executed {
            pc: h.pc,
            ..Executed::default()
        };
        self.markers_later = true;
        let step = self.step(c, Some(&mut ex));
        self.markers_later = false;
        let timing = self.timing.as_mut().expect("timing mode");
        let h = &mut self.harts[c];
        // The core's own wake-up, if its step already set it (the last arrival at a barrier it
        // waits on): it comes after the instruction, which is accounted from where it issued, as
        // in the fast loop.
        let woke = timing.clock[c];
        if woke != now {
            timing.clock[c] = now;
            h.counters.sleep = sleep;
        }
        let issued = match self.cache.get(ex.pc, &mut self.bus) {
            Ok(inst) if ex.retired => {
                if ex.taken {
                    ex.misaligned_target =
                        h.pc & 2 != 0 && self.bus.fetch(h.pc).is_ok_and(|w| w & 3 == 3);
                }
                timing.account(c, inst, &ex, &mut h.counters);
                true
            }
            _ => {
                timing.trap(c);
                false
            }
        };
        if woke != now {
            timing.sleep_until(c, woke, &mut h.counters);
        }
        h.cycle = timing.clock[c];
        let last = timing.last;
        if !self.bus.markers.is_empty() {
            self.take_markers();
        }
        if let (Some(o), Some(b)) = (obs.as_mut(), before) {
            let mut last = last;
            if early > 0 {
                last.stall += early;
                last.cause = "icache";
            }
            let issue = issued.then_some(last);
            self.observe_retired(&mut **o, c, &b, issue);
        }
        step
    }

    /// Execute one instruction on core `c`; with `ex`, record what timing needs.
    #[inline(always)]
    fn step(&mut self, c: usize, ex: Option<&mut Executed>) -> Step {
        let h = &mut self.harts[c];
        let inst = match self.cache.get(h.pc, &mut self.bus) {
            Ok(i) => i,
            Err(e) => return self.trap(c, e),
        };
        let divisor = if inst.class == Class::Div {
            h.x(inst.rs2)
        } else {
            0
        };
        let (pc, looped) = (h.pc, inst.hwloop);
        let slept = match (inst.exec)(h, inst, &mut self.bus) {
            Next::Seq => {
                h.pc = h.pc.wrapping_add(inst.len as u32);
                false
            }
            Next::Jump(t) => {
                h.pc = t;
                if let Some(ex) = ex {
                    ex.retired = true;
                    ex.taken = true;
                    ex.access = Some(self.bus.last_access);
                    ex.divisor = divisor;
                }
                h.instret += 1;
                let dst = inst.regs.dst[0];
                if looped {
                    if let Some(s) = self.hwloop_retired(c, pc) {
                        return s;
                    }
                }
                return self.after_instruction(c, false, dst);
            }
            Next::Sleep => {
                h.pc = h.pc.wrapping_add(inst.len as u32);
                true
            }
            Next::Trap(e) => return self.trap(c, e),
        };
        if let Some(ex) = ex {
            ex.retired = true;
            ex.access = Some(self.bus.last_access);
            ex.divisor = divisor;
        }
        h.instret += 1;
        let dst = inst.regs.dst[0];
        if looped {
            if let Some(s) = self.hwloop_retired(c, pc) {
                return s;
            }
        }
        if slept {
            // wfi: sleep until an event of the core's mask arrives.
            let now = self.bus.now;
            if let Access::Done(_) = self.bus.eu.wfi(c, now) {
                return self.after_instruction(c, false, 0);
            }
            self.asleep[c] = true;
        }
        self.after_instruction(c, slept, dst)
    }

    #[inline(always)]
    fn after_instruction(&mut self, c: usize, slept: bool, dst: u8) -> Step {
        let step = if self.bus.attention() {
            self.attend(c, dst)
        } else {
            Step::Ran
        };
        match step {
            Step::Ran if slept || self.asleep[c] => Step::Slept,
            s => s,
        }
    }

    /// Handle what the bus flagged: an event-unit sleep, wake-ups, DMA work, stores into cached
    /// code, markers, an icache flush, a request to stop.
    #[cold]
    fn attend(&mut self, c: usize, dst: u8) -> Step {
        self.rescan = true;
        if std::mem::take(&mut self.bus.sleep_request) {
            self.asleep[c] = true;
            self.pending[c] = dst;
        }
        if self.timing.is_none() && self.bus.dma.active() {
            self.dma_drain();
        }
        for w in self.bus.eu.take_wakes() {
            self.wake(w);
        }
        if std::mem::take(&mut self.bus.icache_flush) {
            if let Some(t) = self.timing.as_mut() {
                t.units.icache.flush();
            }
        }
        while let Some(a) = self.bus.pop_dirty_code() {
            self.cache.invalidate(a);
        }
        if !self.markers_later {
            self.take_markers();
        }
        self.bus.clear_attention();
        match self.bus.stop {
            None => Step::Ran,
            Some(s) => Step::Stopped(match s {
                Stop::Tohost(1) => Exit::Pass,
                Stop::Tohost(v) if v & 1 == 1 => Exit::Fail(v >> 1),
                Stop::Tohost(v) => Exit::HtifCommand(v),
                Stop::Eoc(v) => Exit::Code(v),
                Stop::Dma(e) => Exit::Dma(e),
                Stop::DispatchOverflow(o) => Exit::DispatchOverflow(o),
            }),
        }
    }

    /// Record the markers stored since the last call in the region profile (and for an
    /// observer) with their cores' counters now.
    #[cold]
    fn take_markers(&mut self) {
        for (core, id, begin) in std::mem::take(&mut self.bus.markers) {
            let h = &self.harts[core as usize];
            let mut now = h.counters;
            now.instructions = h.instret;
            now.cycles = self.bus.now;
            if self.observed {
                self.marker_log.push(Marker {
                    core,
                    id,
                    begin,
                    counters: now,
                });
            }
            if begin {
                self.profile.begin(core, id, &now);
            } else {
                self.profile.end(core, id, &now);
            }
        }
    }

    #[cold]
    fn trap(&mut self, c: usize, e: Exception) -> Step {
        let h = &mut self.harts[c];
        if h.mtvec == 0 {
            let inst = match self.bus.fetch(h.pc) {
                Ok(w) => isa::disasm_word_in(self.isa, w),
                Err(_) => "<no instruction: address not mapped>".to_string(),
            };
            return Step::Stopped(Exit::Trap {
                core: h.core_id(),
                pc: h.pc,
                cause: e.cause,
                tval: e.tval,
                inst,
            });
        }
        h.take_trap(e);
        Step::Ran
    }
}
