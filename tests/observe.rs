//! An observed run (`emulator::observe`) is the same run: the firmware on 8 workers and the
//! cluster controller (DMA streaming, barriers, markers) ends with the same exit, cycles, counters
//! and region profile with an observer as without, and the observer sees every retired
//! instruction, every marker, and per-core counter deltas that sum to the cores' totals.

use emulator::counters::Counters;
use emulator::isa::profile::Isa;
use emulator::observe::{Marker, Observer, Retired, View};
use emulator::Outcome;
use kernels::variant::Variant;
use mailbox::{MapPlacement, ParticleLayout, ParticlePlacement};
use mclsim::mcl::{run_emulated, run_emulated_observed, RunConfig, RunOptions};
use mclsim::profile::{inputs, Case};

/// Sums what it sees per core.
#[derive(Default)]
struct Tally {
    retired: u64,
    markers: u64,
    last: Vec<(u64, Counters)>,
    cycles: Vec<u64>,
    l2_wait: Vec<u64>,
    finished: Option<Outcome>,
}

impl Tally {
    fn delta(&mut self, view: &View<'_>, c: usize) {
        if self.last.len() < view.harts.len() {
            self.last.resize(view.harts.len(), (0, Counters::default()));
            self.cycles.resize(view.harts.len(), 0);
            self.l2_wait.resize(view.harts.len(), 0);
        }
        let h = &view.harts[c];
        let (cy, before) = self.last[c];
        self.cycles[c] += h.cycle - cy;
        self.l2_wait[c] += h.counters.l2_wait - before.l2_wait;
        self.last[c] = (h.cycle, h.counters);
    }
}

impl Observer for Tally {
    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        self.retired += 1;
        assert_eq!(r.before.instret + 1, view.harts[r.core].instret);
        self.delta(view, r.core);
    }
    fn marker(&mut self, _m: &Marker) {
        self.markers += 1;
    }
    fn finish(&mut self, view: &mut View<'_>, outcome: &Outcome) {
        for c in 0..view.harts.len() {
            self.delta(view, c);
        }
        self.finished = Some(outcome.clone());
    }
}

/// The firmware run of `cfg` with and without an observer: the same exit, counters, regions and
/// particles, and the observer's sums equal to the observed run's totals. Returns the outcome.
fn same_run(name: &str, case: &Case, cfg: &RunConfig) -> Outcome {
    let inp = inputs(case).unwrap();
    let plain = run_emulated(cfg, &inp).unwrap();
    let mut tally = Tally::default();
    let seen = run_emulated_observed(cfg, &inp, &RunOptions::default(), Some(&mut tally)).unwrap();
    let (a, b) = (&plain.outcome, &seen.outcome);
    assert!(a.exit.success(), "{name}: {}", a.exit);
    assert_eq!(a.exit, b.exit, "{name}");
    assert_eq!(a.cycles(), b.cycles(), "{name}: cycles");
    assert_eq!(a.cores, b.cores, "{name}: per-core counters");
    assert_eq!(a.regions, b.regions, "{name}: region profile");
    assert_eq!(plain.particles, seen.particles, "{name}");
    assert_eq!(
        tally.retired,
        b.instructions(),
        "{name}: every instruction seen once"
    );
    let regions: u64 = b.regions.iter().map(|r| r.count).sum();
    assert_eq!(
        tally.markers,
        2 * regions,
        "{name}: a begin and an end per region pass"
    );
    for (c, s) in b.cores.iter().enumerate() {
        assert_eq!(
            tally.cycles[c], s.cycles,
            "{name}: core {c}: cycle deltas sum to its cycles"
        );
        assert_eq!(
            tally.l2_wait[c], s.counters.l2_wait,
            "{name}: core {c}: l2 wait"
        );
    }
    assert_eq!(
        tally.finished.as_ref().map(|o| o.cycles()),
        Some(b.cycles()),
        "{name}"
    );
    plain.outcome
}

/// 256 particles on 8 workers and the cluster controller, 2 updates. Cores that go to sleep in
/// the event unit while others tie at the same cycle (the workers after a dispatch) are where a
/// turn of the general path once ended early and changed the order of the tie.
#[test]
fn an_observed_firmware_run_is_the_same_run() {
    let case = |placement| Case {
        particles: 256,
        cores: 8,
        variant: Variant::Fp32,
        placement,
        layout: ParticleLayout::Aos,
        steps: 2,
        beams: 16,
        obs_model: kernels::params::ObsModel::Gaussian,
    };
    // Particles streamed by DMA from L2, the map in L2.
    let dma = case(ParticlePlacement::L2Streamed);
    let cfg = RunConfig {
        map_at: MapPlacement::L2,
        ..mclsim::profile::config(&dma)
    };
    let o = same_run("dma, map in L2", &dma, &cfg);
    assert!(
        o.cores.iter().any(|s| s.counters.l2_wait > 0),
        "the run waits on L2"
    );
    // The same on the gap9 profile (hardware loops, Zfinx).
    let gap9 = RunConfig {
        isa: Isa::Gap9,
        ..cfg
    };
    same_run("gap9, dma, map in L2", &dma, &gap9);
    // Particles and map in L1: no DMA; the cores meet at the TCDM banks.
    let l1 = case(ParticlePlacement::L1);
    let cfg = RunConfig {
        map_at: MapPlacement::L1,
        ..mclsim::profile::config(&l1)
    };
    let o = same_run("particles and map in L1", &l1, &cfg);
    assert!(
        o.cores.iter().any(|s| s.counters.tcdm_contention > 0),
        "the cores contend at the banks"
    );
}
