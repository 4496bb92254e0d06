//! The built-in profiling scenario and the per-step measurements of `mclsim profile`: K MCL updates
//! of a synthetic maze on the emulated cluster, measured per step from the firmware's markers.
//!
//! Scenario: a 4 m x 4 m arena at 0.05 m per cell (80 x 80 cells) with outer walls, inner walls and
//! boxes; the particles start uniform over the arena; each update has an odometry increment (5 to
//! 15 cm forward, up to 0.15 rad of turn) and `beams` ToF beams split between the front and the
//! rear sensor, with ranges from 0.2 to 1.8 m. Every update therefore runs all four steps.
//!
//! Measurement: for each step, the cycles of its marked region (firmware region ids 1-4 on every
//! worker) averaged over the K updates, taking the slowest worker (the step ends at a barrier, so
//! the slowest worker is the step's wall time); the total is the whole update as the cluster
//! controller sees it (region 5: inputs, fork, the four steps, join).
//!
//! The firmware is the corev build unless [`measure_on`] names another ISA profile (`mclsim
//! profile --isa gap9`: the build with floats in the integer registers, `crate::firmware`).

use crate::mcl::{
    run_emulated_observed, Inputs, MapInput, RunConfig, RunError, RunOptions, StepData,
};
use crate::memory::{fit, Query};
use emulator::counters::Counters;
use emulator::isa::profile::Isa;
use emulator::Observer;
use kernels::init;
use kernels::map::{GridGeometry, OccupancyGrid, FREE, OCCUPIED};
use kernels::motion::OdomIncrement;
use kernels::observation::Beam;
use kernels::particles::{Particle, ParticleRead, SoaMut};
use kernels::rng::Rng;
use kernels::variant::Variant;
use mailbox::plan::Capacity;
use mailbox::{regions, MapPlacement, ParticleLayout, ParticlePlacement};

/// One configuration to profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    pub particles: u32,
    pub cores: u32,
    pub variant: Variant,
    pub placement: ParticlePlacement,
    pub layout: ParticleLayout,
    pub steps: u32,
    pub beams: u32,
    /// The per-beam likelihood (Eq. 1 or the robust mixture).
    pub obs_model: kernels::params::ObsModel,
}

/// Cycles per update of each step (observation, motion, resampling, pose) and of the whole update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    pub steps: [f64; 4],
    pub total: f64,
    /// Counters of each step on its slowest worker, summed over the updates (where the cycles go).
    pub counters: [Counters; 4],
    /// Emulated instructions of the run (all cores), for the host speed report.
    pub instructions: u64,
}

/// The arena: 80 x 80 cells of 5 cm with walls and boxes.
fn grid() -> (GridGeometry, Vec<u8>) {
    let n = 80usize;
    let g = GridGeometry::new(n as u32, n as u32, 0.05, 0.0, 0.0).expect("valid geometry");
    let mut c = vec![FREE; n * n];
    let mut wall = |x0: usize, y0: usize, x1: usize, y1: usize| {
        for y in y0..=y1 {
            for x in x0..=x1 {
                c[y * n + x] = OCCUPIED;
            }
        }
    };
    wall(0, 0, n - 1, 0);
    wall(0, n - 1, n - 1, n - 1);
    wall(0, 0, 0, n - 1);
    wall(n - 1, 0, n - 1, n - 1);
    wall(20, 0, 21, 45);
    wall(40, 30, 79, 31);
    wall(55, 55, 56, 79);
    wall(10, 60, 35, 61);
    wall(60, 10, 66, 16);
    wall(30, 15, 34, 19);
    (g, c)
}

/// Deterministic uniform numbers in [0, 1) for the scenario's inputs.
fn lcg(s: &mut u64) -> f32 {
    *s = s
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*s >> 40) as f32 / (1u64 << 24) as f32
}

/// The inputs of a case.
pub fn inputs(case: &Case) -> Result<Inputs, String> {
    let (g, cells) = grid();
    let grid = OccupancyGrid::new(g, &cells).map_err(|e| format!("{e:?}"))?;
    let map = MapInput::from_grid(&grid, R_MAX, case.variant).map_err(|e| format!("{e:?}"))?;
    let n = case.particles as usize;
    let mut x = vec![0f32; n];
    let (mut y, mut t, mut w) = (x.clone(), x.clone(), x.clone());
    let mut view = SoaMut::new(&mut x, &mut y, &mut t, &mut w);
    init::uniform(
        &mut view,
        0,
        &Rng::new(17).step(0),
        (0.05, 3.95),
        (0.05, 3.95),
    );
    let particles: Vec<Particle> = (0..n).map(|i| view.get(i)).collect();
    let mut s = 11u64;
    let steps = (0..case.steps)
        .map(|_| StepData {
            increment: OdomIncrement {
                forward: 0.05 + 0.1 * lcg(&mut s),
                lateral: 0.02 * (lcg(&mut s) - 0.5),
                rotation: 0.3 * (lcg(&mut s) - 0.5),
            },
            beams: (0..case.beams)
                .map(|j| {
                    // Alternate front and rear; spread over the middle row's 45 degrees.
                    let rear = j % 2 == 1;
                    let k = (j / 2) as f32 / (case.beams / 2).max(1) as f32;
                    let a = (k - 0.5) * std::f32::consts::FRAC_PI_4
                        + if rear { std::f32::consts::PI } else { 0.0 };
                    let offset = if rear { -0.03 } else { 0.03 };
                    Beam::from_polar(offset, 0.0, a, 0.2 + 1.6 * lcg(&mut s))
                })
                .collect(),
        })
        .collect();
    Ok(Inputs {
        map,
        particles,
        steps,
    })
}

/// The run configuration of a case: the paper's parameters, the map in L1 when it fits.
pub fn config(case: &Case) -> RunConfig {
    RunConfig {
        particles_at: case.placement,
        layout: case.layout,
        map_at: MapPlacement::L1,
        obs_model: case.obs_model,
        ..RunConfig::new(case.variant, case.cores)
    }
}

/// The name of a particle placement as the command line writes it.
pub fn placement_name(p: ParticlePlacement) -> &'static str {
    match p {
        ParticlePlacement::L1 => "l1",
        ParticlePlacement::L2 => "l2",
        ParticlePlacement::L2Streamed => "dma",
    }
}

/// Distance map truncation of the scenario, metres.
pub const R_MAX: f32 = 1.5;

/// The scenario's map geometry (80 x 80 cells of 5 cm).
pub fn geometry() -> GridGeometry {
    grid().0
}

/// The memory planner's query of a case.
pub fn query(case: &Case) -> Query {
    Query {
        variant: case.variant,
        particles: case.particles,
        cores: case.cores,
        placement: case.placement,
        layout: case.layout,
        steps: case.steps,
        max_beams: case.beams,
        geometry: geometry(),
        r_max: R_MAX,
        obs_model: case.obs_model,
    }
}

/// Whether `case` fits the firmware's memory of capacity `cap`, by the memory planner
/// ([`crate::memory::fit`]: the firmware's own plan, the map in L1 if it fits there too, else in
/// L2, as [`measure`] places it). `mclsim profile`, `gate` and `placement` refuse with this
/// message; `mclsim memory --check` answers from the same function.
pub fn check(case: &Case, cap: &Capacity) -> Result<(), String> {
    fit(&query(case), cap).map(|_| ()).map_err(|e| {
        format!(
            "{} {} particles in {}: {e}",
            case.variant.name(),
            case.particles,
            placement_name(case.placement)
        )
    })
}

/// Run a case on the emulated cluster (the corev firmware) and measure its steps.
pub fn measure(case: &Case) -> Result<Measured, RunError> {
    measure_on(case, Isa::Corev)
}

/// Run a case on the emulated cluster with the firmware built for `isa`, decoded in that
/// profile, and measure its steps.
pub fn measure_on(case: &Case, isa: Isa) -> Result<Measured, RunError> {
    measure_observed(case, isa, None)
}

/// [`measure_on`] with an observer watching the firmware run (`emulator::observe`); the figures
/// are those of the run without it. A case whose map does not fit L1 runs twice (the first run
/// stops at the firmware's plan, before any update); the observer sees both.
pub fn measure_observed(
    case: &Case,
    isa: Isa,
    mut observer: Option<&mut dyn Observer>,
) -> Result<Measured, RunError> {
    let inp = inputs(case).map_err(RunError::Input)?;
    let cfg = RunConfig {
        isa,
        ..config(case)
    };
    let options = RunOptions::default();
    let first = run_emulated_observed(
        &cfg,
        &inp,
        &options,
        observer.as_mut().map(|o| &mut **o as &mut dyn Observer),
    );
    let run = match first {
        // A map that does not fit L1 next to the particles goes to L2.
        Err(RunError::Plan(_)) => run_emulated_observed(
            &RunConfig {
                map_at: MapPlacement::L2,
                ..cfg
            },
            &inp,
            &options,
            observer,
        )?,
        r => r?,
    };
    let regions = &run.outcome.regions;
    let per_update = |id: u32| -> f64 {
        regions
            .iter()
            .filter(|r| r.id == id && r.count > 0)
            .map(|r| r.counters.cycles as f64 / r.count as f64)
            .fold(0.0, f64::max)
    };
    let ids = [
        regions::OBSERVATION,
        regions::MOTION,
        regions::RESAMPLING,
        regions::POSE,
    ];
    let slowest = |id: u32| -> Counters {
        regions
            .iter()
            .filter(|r| r.id == id)
            .max_by_key(|r| r.counters.cycles)
            .map(|r| r.counters)
            .unwrap_or_default()
    };
    Ok(Measured {
        steps: ids.map(per_update),
        total: per_update(regions::STEP),
        counters: ids.map(slowest),
        instructions: run.outcome.instructions(),
    })
}
