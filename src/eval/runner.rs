//! The localization runner: global localization of one sequence with the no_std kernels run
//! natively through [`kernels::driver::run_step`] (one core; the result is bit-identical for
//! any core count), for one (particle count, variant, sensors, seed) configuration.
//!
//! Initialization is uniform over the free cells of the map (a free cell drawn uniformly, then a
//! uniform point in it, and a uniform yaw), keyed by particle index with the kernels' RNG at step
//! 0. Each frame, the update gate (d_xy, d_theta) decides whether the odometry increment since
//! the last update and the frame's beams (front, and rear with 2 sensors) run one full filter
//! update at step k; the estimate is the weighted mean pose of the last update, held between
//! updates.

use crate::scenario::map_io::Map;
use crate::scenario::sequence::Sequence;
use crate::scenario::show;
use kernels::driver::{run_step, DrawSplit, StepInput, StepScratch};
use kernels::edt::{distance_transform, scratch_len};
use kernels::fp16::F16;
use kernels::gate::UpdateGate;
use kernels::map::{DistanceCell, DistanceMap, OccupancyGrid, FREE};
use kernels::motion::OdomIncrement;
use kernels::observation::{to_grid_beams, Beam, GridBeam};
use kernels::params::MclParams;
use kernels::particles::{DoubleBuffer, Particle, ParticleWrite, Pose, Real, SoaBuffers};
use kernels::partition::block_count;
use kernels::pose::PoseSums;
use kernels::rng::{Rng, STREAM_INIT};
use kernels::robust::{likelihood, CostMap, MAX_TABLE_LEN};
use kernels::tof::{tof_beams, TofConfig, ZoneSelection};
use kernels::variant::Variant;

/// sigma_obs used by default with the Gaussian model (Eq. 1), metres: the best of a sweep on the
/// standard sequences with 8 beams per sensor, annealed 3,10 (see the `localize` command doc and
/// the README).
pub const DEFAULT_SIGMA_OBS: f32 = 0.35;

/// sigma_obs used by default with the robust model, metres. Its uniform term caps what a beam no
/// pose explains costs, so a sharper hit term is affordable: measured on the fitted simulator at
/// 4,096 particles, both sensors, 108 runs per variant (`mclsim localize --particles 4096
/// --obs-model robust --seeds 1-18 --sigma-obs S`), 0.25 m gives an ATE RMSE of 0.076 m and
/// 97-99 % success without wrong targets, 0.078 m and 95-99 % with 2 % of them and a yaw drift of
/// 0.3 deg/s, where 0.35 m gives 0.101 and 0.103 m at 95-99 % (the README has the sweep).
pub const DEFAULT_SIGMA_OBS_ROBUST: f32 = 0.25;

/// The default sigma_obs of an observation model, metres.
pub fn default_sigma_obs(model: &kernels::params::ObsModel) -> f32 {
    match model {
        kernels::params::ObsModel::Gaussian => DEFAULT_SIGMA_OBS,
        kernels::params::ObsModel::Robust(_) => DEFAULT_SIGMA_OBS_ROBUST,
    }
}

/// A map prepared for localization: its distance maps in f32 and u8 and its free cells.
pub struct World {
    /// The occupancy map.
    pub map: Map,
    dist_f32: Vec<f32>,
    dist_u8: Vec<u8>,
    free: Vec<u32>,
    r_max: f32,
}

impl World {
    /// Prepare `map` with truncation distance `r_max`. Its cells must be at least
    /// [`MIN_RESOLUTION`] and at most `r_max` wide, and its corners within [`MAX_CORNER_CELLS`]
    /// cells of the origin of the coordinates.
    pub fn new(map: Map, r_max: f32) -> anyhow::Result<World> {
        let g = map.geometry;
        check_geometry(&g, r_max)?;
        let grid = OccupancyGrid::new(g, &map.cells).map_err(|e| anyhow::anyhow!("map: {e:?}"))?;
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut dist_f32 = vec![0f32; DistanceMap::<f32>::storage_len(&g)];
        distance_transform(&grid, r_max, &mut dist_f32, &mut scratch)
            .map_err(|e| anyhow::anyhow!("EDT: {e:?}"))?;
        let mut dist_u8 = vec![0u8; DistanceMap::<u8>::storage_len(&g)];
        distance_transform(&grid, r_max, &mut dist_u8, &mut scratch)
            .map_err(|e| anyhow::anyhow!("EDT: {e:?}"))?;
        let free: Vec<u32> = (0..g.cells() as u32)
            .filter(|&k| map.cells[k as usize] == FREE)
            .collect();
        if free.is_empty() {
            anyhow::bail!("map has no free cell to start particles in");
        }
        Ok(World {
            map,
            dist_f32,
            dist_u8,
            free,
            r_max,
        })
    }
}

/// Finest map cell accepted, m: the VL53L5CX reports whole millimetres, so finer cells resolve
/// nothing more (and they keep the cell size a normal f32).
pub const MIN_RESOLUTION: f32 = 1e-3;

/// Farthest a map corner may lie from (0, 0), in cells: the kernels compute positions in f32,
/// which resolves 1/8 of a cell up to 2^20 cells from 0.
pub const MAX_CORNER_CELLS: f64 = (1u64 << 20) as f64;

/// The geometry checks of [`World::new`] (callers may run them first, before other work).
pub fn check_geometry(g: &kernels::map::GridGeometry, r_max: f32) -> anyhow::Result<()> {
    let r = g.resolution;
    if !(MIN_RESOLUTION..=r_max).contains(&r) {
        anyhow::bail!(
            "map resolution {} m per cell: expected {MIN_RESOLUTION} to {r_max} m (r_max, the \
             truncation distance: with coarser cells every distance is truncated)",
            show(r)
        );
    }
    let (w, h) = (g.width as f64 * r as f64, g.height as f64 * r as f64);
    let (x, y) = (g.origin_x as f64, g.origin_y as f64);
    let far = [x, x + w, y, y + h]
        .iter()
        .fold(0f64, |m, v| m.max(v.abs()));
    if far / r as f64 > MAX_CORNER_CELLS {
        anyhow::bail!(
            "map origin ({}, {}) m: a corner lies {} m from (0, 0), more than {MAX_CORNER_CELLS} \
             cells of {r} m, where f32 positions no longer resolve a cell",
            show(g.origin_x),
            show(g.origin_y),
            show(far as f32)
        );
    }
    Ok(())
}

/// One configuration of a run.
#[derive(Clone, Copy, Debug)]
pub struct RunConfig {
    /// Particles.
    pub particles: usize,
    /// Precision variant.
    pub variant: Variant,
    /// 1 (front only) or 2 (front and rear).
    pub sensors: u8,
    /// Filter seed.
    pub seed: u32,
    /// Filter parameters (sigma_obs, r_max, gate, odometry noise).
    pub params: MclParams,
    /// Beams per sensor (zone selection, 8 = one middle row).
    pub beams_per_sensor: usize,
    /// Tracking instead of global localization: start around the first ground-truth pose
    /// (Gaussian, 0.1 m and 0.1 rad).
    pub tracking: bool,
}

/// Per-frame result of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// Frame times, s.
    pub t: Vec<f64>,
    /// Estimate per frame (None before the first update).
    pub estimate: Vec<Option<Pose>>,
    /// Filter updates run.
    pub updates: usize,
}

impl Trace {
    /// Position and absolute yaw error per frame against the sequence's ground truth.
    pub fn errors(&self, seq: &Sequence) -> Vec<Option<(f32, f32)>> {
        self.estimate
            .iter()
            .zip(&seq.frames)
            .map(|(e, f)| match (e, f.truth) {
                (Some(e), Some(g)) => Some((
                    (e.x - g.x).hypot(e.y - g.y),
                    kernels::math::wrap_angle(e.yaw - g.yaw).abs(),
                )),
                _ => None,
            })
            .collect()
    }
}

/// The initial particles of a run: uniform over the free cells of the map (or, tracking, around
/// the first ground-truth pose), keyed by particle index with the kernels' RNG at step 0.
pub fn initial_particles(world: &World, seq: &Sequence, cfg: &RunConfig) -> Vec<Particle> {
    let n = cfg.particles;
    let g = world.map.geometry;
    let rng = Rng::new(cfg.seed);
    let mut x = vec![0f32; n];
    let (mut y, mut t, mut wt) = (x.clone(), x.clone(), x.clone());
    let mut w = kernels::particles::SoaMut::new(&mut x, &mut y, &mut t, &mut wt);
    let start = seq.frames.first().and_then(|f| f.truth);
    if let (true, Some(start)) = (cfg.tracking, start) {
        kernels::init::gaussian(&mut w, 0, &rng.step(0), start, 0.1, 0.1);
    } else {
        let init = rng.step(0);
        for i in 0..n {
            let gi = i as u32;
            let k = ((init.uniform(gi, STREAM_INIT) * world.free.len() as f32) as usize)
                .min(world.free.len() - 1);
            let cell = world.free[k];
            let (cx, cy) = g.cell_centre(cell % g.width, cell / g.width);
            let pose = Pose {
                x: cx + (init.uniform(gi, STREAM_INIT + 1) - 0.5) * g.resolution,
                y: cy + (init.uniform(gi, STREAM_INIT + 2) - 0.5) * g.resolution,
                yaw: kernels::math::wrap_angle(
                    init.uniform(gi, STREAM_INIT + 3) * core::f32::consts::TAU
                        - core::f32::consts::PI,
                ),
            };
            w.set(i, Particle { pose, w: 1.0 });
        }
    }
    use kernels::particles::ParticleRead;
    (0..n).map(|i| w.get(i)).collect()
}

/// The filter updates of a run: the gated odometry increments and each update's beams (front,
/// and rear with 2 sensors), in metres in the drone frame.
pub fn updates(seq: &Sequence, cfg: &RunConfig) -> Vec<(OdomIncrement, Vec<Beam>)> {
    let tof = TofConfig {
        zones: ZoneSelection::middle(cfg.beams_per_sensor).expect("beam count"),
        ..TofConfig::default()
    };
    let mut beams = vec![Beam::default(); 128];
    let Some(first) = seq.frames.first() else {
        return Vec::new();
    };
    let mut gate = UpdateGate::from_params(first.odom, &cfg.params);
    let mut out = Vec::new();
    for f in seq.frames.iter().skip(1) {
        if let Some(inc) = gate.check(f.odom) {
            let rear = if cfg.sensors >= 2 {
                f.rear.as_ref()
            } else {
                None
            };
            let nb = tof_beams(f.front.as_ref(), rear, &tof, &mut beams);
            out.push((inc, beams[..nb].to_vec()));
        }
    }
    out
}

/// Run global localization of `seq` in `world`.
pub fn run(world: &World, seq: &Sequence, cfg: &RunConfig) -> Trace {
    let g = world.map.geometry;
    match cfg.variant {
        Variant::Fp32 => {
            let m = DistanceMap::from_cells(g, world.r_max, &world.dist_f32[..]).expect("map");
            run_typed::<f32, f32>(world, &m, seq, cfg)
        }
        Variant::Fp32Qm => {
            let m = DistanceMap::from_cells(g, world.r_max, &world.dist_u8[..]).expect("map");
            run_typed::<f32, u8>(world, &m, seq, cfg)
        }
        Variant::Fp16Qm => {
            let m = DistanceMap::from_cells(g, world.r_max, &world.dist_u8[..]).expect("map");
            run_typed::<F16, u8>(world, &m, seq, cfg)
        }
    }
}

fn run_typed<E: Real, C: DistanceCell>(
    world: &World,
    map: &DistanceMap<'_, C>,
    seq: &Sequence,
    cfg: &RunConfig,
) -> Trace {
    let n = cfg.particles;
    let mut a: Vec<Vec<E>> = (0..4).map(|_| vec![E::default(); n]).collect();
    let mut b: Vec<Vec<E>> = (0..4).map(|_| vec![E::default(); n]).collect();
    let [a0, a1, a2, a3] = &mut a[..] else {
        unreachable!()
    };
    let [b0, b1, b2, b3] = &mut b[..] else {
        unreachable!()
    };
    let mut bufs = SoaBuffers::new([a0, a1, a2, a3], [b0, b1, b2, b3]);
    let rng = Rng::new(cfg.seed);
    {
        let mut w = bufs.front_window(0, n);
        for (i, p) in initial_particles(world, seq, cfg).into_iter().enumerate() {
            w.set(i, p);
        }
    }
    let tof = TofConfig {
        zones: ZoneSelection::middle(cfg.beams_per_sensor).expect("beam count"),
        ..TofConfig::default()
    };
    let nb = block_count(n);
    let mut prefix = vec![0f32; nb + 1];
    let mut pose_sums = vec![PoseSums::default(); nb];
    let mut beams = vec![Beam::default(); 128];
    let mut grid_beams = vec![GridBeam::default(); 128];
    let (mut table, mut table_sigma) = (vec![0u8; MAX_TABLE_LEN], f32::NAN);
    let mut costs = vec![0u8; CostMap::storage_len(map.geometry())];
    let mut averages = kernels::recovery::Averages::default();
    let mut trace = Trace {
        t: vec![],
        estimate: vec![],
        updates: 0,
    };
    let Some(first) = seq.frames.first() else {
        return trace;
    };
    let mut gate = UpdateGate::from_params(first.odom, &cfg.params);
    let mut estimate = None;
    for (k, f) in seq.frames.iter().enumerate() {
        let inc: Option<OdomIncrement> = if k == 0 { None } else { gate.check(f.odom) };
        if let Some(inc) = inc {
            let rear = if cfg.sensors >= 2 {
                f.rear.as_ref()
            } else {
                None
            };
            let nbeams = tof_beams(f.front.as_ref(), rear, &tof, &mut beams);
            let ng = to_grid_beams(&beams[..nbeams], map, &mut grid_beams);
            trace.updates += 1;
            let key = trace.updates as u32;
            let sigma = cfg.params.anneal.sigma(cfg.params.sigma_obs, key);
            let obs = &cfg.params.obs_model;
            let model = likelihood(obs, sigma, map, &mut table, &mut costs, &mut table_sigma);
            let input = StepInput {
                map,
                model,
                beams: &grid_beams[..ng],
                increment: inc,
                noise: cfg.params.sigma_odom,
                rng: rng.step(key),
                recovery: cfg.params.recovery.at(&cfg.params.anneal, key),
                averages,
            };
            let mut scratch = StepScratch {
                prefix: &mut prefix,
                pose: &mut pose_sums,
            };
            let report = run_step(&mut bufs, &input, 1, DrawSplit::BySource, &mut scratch);
            averages = report.averages;
            if report.pose.is_some() {
                estimate = report.pose;
            }
        }
        trace.t.push(f.t);
        trace.estimate.push(estimate);
    }
    trace
}
