//! Performance counters of a core and per-region profiles (markers).
//!
//! The timing model updates one [`Counters`] per core; the same numbers are what the firmware reads
//! through the `mhpmcounter` CSRs (as on PULP/CV32E40P, whose event set this follows: cycles,
//! instructions, load stalls, jump stalls, instruction-cache misses, ...) and what the emulator
//! reports per core and per marked region. A program that writes the CSRs or inhibits them
//! (`mcountinhibit`) changes what it reads, not these numbers (see `csr`). Mapping of
//! `mhpmcounterN` (and `hpmcounterN`, read-only user aliases) to events:
//!
//! | N | event |
//! |---|---|
//! | 3 | load-use stall cycles |
//! | 4 | jump and taken-branch stall cycles |
//! | 5 | instruction-cache miss stall cycles |
//! | 6 | loads |
//! | 7 | stores |
//! | 8 | branches (conditional) |
//! | 9 | taken branches |
//! | 10 | instruction-cache misses |
//! | 11 | TCDM contention stall cycles |
//! | 12 | FPU contention stall cycles (shared FPU instances and the divide/sqrt unit) |
//! | 13 | FPU dependency stall cycles |
//! | 14 | L2 wait cycles |
//! | 15 | sleep cycles (event-unit waits) |
//! | 16 | multiply/divide stall cycles |
//! | 17 | peripheral access stall cycles |
//!
//! Markers: the firmware stores a region id to the marker-begin register and later to the
//! marker-end register (see `memory`); the emulator adds the counter deltas between the two to that
//! region's row for that core.

/// Events counted per core.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counters {
    pub cycles: u64,
    pub instructions: u64,
    pub load_stall: u64,
    pub jump_stall: u64,
    pub icache_stall: u64,
    pub loads: u64,
    pub stores: u64,
    pub branches: u64,
    pub taken_branches: u64,
    pub icache_misses: u64,
    pub tcdm_contention: u64,
    pub fpu_contention: u64,
    pub fpu_stall: u64,
    pub l2_wait: u64,
    pub sleep: u64,
    pub muldiv_stall: u64,
    pub periph_stall: u64,
}

/// The counters that count stall cycles (the others count events), in [`NAMES`] order, as
/// [`Counters::stall_cycles`] reads them.
pub const STALL_CAUSES: [&str; 10] = [
    "load_stall",
    "jump_stall",
    "icache_stall",
    "tcdm_contention",
    "fpu_contention",
    "fpu_stall",
    "l2_wait",
    "sleep",
    "muldiv_stall",
    "periph_stall",
];

/// Counter names in `mhpmcounter` order starting at 3, as reports print them.
pub const NAMES: [&str; 15] = [
    "load_stall",
    "jump_stall",
    "icache_stall",
    "loads",
    "stores",
    "branches",
    "taken_branches",
    "icache_misses",
    "tcdm_contention",
    "fpu_contention",
    "fpu_stall",
    "l2_wait",
    "sleep",
    "muldiv_stall",
    "periph_stall",
];

impl Counters {
    /// The event counted by `mhpmcounter{n}`, if any.
    pub fn hpm(&self, n: u32) -> Option<u64> {
        self.events().get(n.checked_sub(3)? as usize).copied()
    }

    /// The stall cycles by cause, as [`STALL_CAUSES`] lists them.
    pub fn stall_cycles(&self) -> [u64; 10] {
        [
            self.load_stall,
            self.jump_stall,
            self.icache_stall,
            self.tcdm_contention,
            self.fpu_contention,
            self.fpu_stall,
            self.l2_wait,
            self.sleep,
            self.muldiv_stall,
            self.periph_stall,
        ]
    }

    /// The events in `mhpmcounter` order (3, 4, ...), as [`NAMES`] lists them.
    pub fn events(&self) -> [u64; 15] {
        [
            self.load_stall,
            self.jump_stall,
            self.icache_stall,
            self.loads,
            self.stores,
            self.branches,
            self.taken_branches,
            self.icache_misses,
            self.tcdm_contention,
            self.fpu_contention,
            self.fpu_stall,
            self.l2_wait,
            self.sleep,
            self.muldiv_stall,
            self.periph_stall,
        ]
    }

    /// Field-wise `self - earlier`.
    pub fn since(&self, earlier: &Counters) -> Counters {
        let mut d = *self;
        d.cycles -= earlier.cycles;
        d.instructions -= earlier.instructions;
        d.for_each_event(earlier, |a, b| *a -= b);
        d
    }

    /// Field-wise `self += other`.
    pub fn add(&mut self, other: &Counters) {
        self.cycles += other.cycles;
        self.instructions += other.instructions;
        self.for_each_event(other, |a, b| *a += b);
    }

    fn for_each_event(&mut self, o: &Counters, f: impl Fn(&mut u64, u64)) {
        f(&mut self.load_stall, o.load_stall);
        f(&mut self.jump_stall, o.jump_stall);
        f(&mut self.icache_stall, o.icache_stall);
        f(&mut self.loads, o.loads);
        f(&mut self.stores, o.stores);
        f(&mut self.branches, o.branches);
        f(&mut self.taken_branches, o.taken_branches);
        f(&mut self.icache_misses, o.icache_misses);
        f(&mut self.tcdm_contention, o.tcdm_contention);
        f(&mut self.fpu_contention, o.fpu_contention);
        f(&mut self.fpu_stall, o.fpu_stall);
        f(&mut self.l2_wait, o.l2_wait);
        f(&mut self.sleep, o.sleep);
        f(&mut self.muldiv_stall, o.muldiv_stall);
        f(&mut self.periph_stall, o.periph_stall);
    }
}

/// One row of the per-region profile: a marker id on one core.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionProfile {
    pub id: u32,
    pub core: u32,
    /// How many begin/end pairs were seen.
    pub count: u64,
    pub counters: Counters,
}

/// Open regions and accumulated rows of the per-region profile.
#[derive(Clone, Debug, Default)]
pub struct Profile {
    open: Vec<(u32, u32, Counters)>,
    rows: Vec<RegionProfile>,
    /// End markers without a matching begin, as (core, id).
    pub unmatched: Vec<(u32, u32)>,
}

impl Profile {
    /// Region `id` begins on `core` with its counters at `now`.
    pub fn begin(&mut self, core: u32, id: u32, now: &Counters) {
        self.open.retain(|&(c, i, _)| (c, i) != (core, id));
        self.open.push((core, id, *now));
    }

    /// Region `id` ends on `core`: add the deltas since its begin.
    pub fn end(&mut self, core: u32, id: u32, now: &Counters) {
        let Some(k) = self.open.iter().position(|&(c, i, _)| (c, i) == (core, id)) else {
            self.unmatched.push((core, id));
            return;
        };
        let (_, _, start) = self.open.remove(k);
        let delta = now.since(&start);
        match self.rows.iter_mut().find(|r| (r.core, r.id) == (core, id)) {
            Some(r) => {
                r.count += 1;
                r.counters.add(&delta);
            }
            None => self.rows.push(RegionProfile {
                id,
                core,
                count: 1,
                counters: delta,
            }),
        }
    }

    /// The rows, sorted by region id then core.
    pub fn rows(&self) -> Vec<RegionProfile> {
        let mut r = self.rows.clone();
        r.sort_by_key(|r| (r.id, r.core));
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_accumulate_deltas() {
        let mut p = Profile::default();
        let mut c = Counters {
            cycles: 10,
            ..Counters::default()
        };
        p.begin(0, 7, &c);
        c.cycles = 25;
        c.loads = 3;
        p.end(0, 7, &c);
        p.begin(0, 7, &c);
        c.cycles = 30;
        p.end(0, 7, &c);
        p.end(1, 7, &c);
        let rows = p.rows();
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0].count, 2);
        assert_eq!(rows[0].counters.cycles, 20);
        assert_eq!(rows[0].counters.loads, 3);
        assert_eq!(p.unmatched, vec![(1, 7)]);
    }

    #[test]
    fn hpm_mapping() {
        let c = Counters {
            load_stall: 1,
            sleep: 13,
            periph_stall: 15,
            ..Counters::default()
        };
        assert_eq!(c.hpm(3), Some(1));
        assert_eq!(c.hpm(15), Some(13));
        assert_eq!(c.hpm(17), Some(15));
        assert_eq!(c.hpm(18), None);
        assert_eq!(c.hpm(2), None);
    }
}
