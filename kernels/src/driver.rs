//! A host-side step driver: one full filter update run as `cores` cores would run it, by calling
//! each core's range kernels in turn and the single-core combine phases in between.
//!
//! This is the reference schedule for the firmware, whose cores run the same per-core calls in
//! parallel with a barrier between phases:
//!
//! | phase | who | call |
//! |---|---|---|
//! | motion | every core, its particles | [`motion::predict`] on `front_window(core_particles)` |
//! | observation | every core, its particles | [`robust::weigh_with`] (Eq. 1 or the robust cost map) on the same window |
//! | weight sums | every core, its blocks | [`resampling::block_sums`] into `prefix[core_blocks]` |
//! | pose sums | every core, its blocks | [`pose::block_pose_sums`] into `pose[core_blocks]` |
//! | plan + pose | one core | [`resampling::Plan::new`], [`pose::combine`], recovery's [`Averages::update`] |
//! | draw | every core | [`resampling::draw_by_source`] or [`resampling::draw_by_destination`] into the back buffer |
//! | inject | every core, p_inject > 0 | [`recovery::inject`] on its `core_share` of the back buffer |
//! | swap | one core | [`DoubleBuffer::swap`] |
//!
//! The pose is estimated from the weighted particles, before resampling. The scenario simulator
//! can use [`run_step`] natively with `cores = 1`; the invariance tests run it with 1, 2, 4 and 8.

use crate::map::{DistanceCell, DistanceMap};
use crate::motion::{self, MotionNoise, OdomIncrement};
use crate::observation::GridBeam;
use crate::particles::{DoubleBuffer, Pose};
use crate::partition::{block_count, blocks_particles, core_blocks, core_particles, core_share};
use crate::pose::{self, PoseSums};
use crate::recovery::{self, Averages, Recovery};
use crate::resampling::{self, Plan};
use crate::rng::StepRng;
use crate::robust::{self, Likelihood};

/// How the resampling draw is split among cores.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawSplit {
    /// Each core copies the particles of its own source blocks (the paper's wheel figure).
    BySource,
    /// Each core fills an even share of the destination slots.
    ByDestination,
}

/// Caller-owned work space of a step (no allocator): `prefix` needs `block_count(n) + 1` entries,
/// `pose` needs `block_count(n)`.
#[derive(Debug)]
pub struct StepScratch<'a> {
    /// Block weight sums, then their exclusive prefix (resampling).
    pub prefix: &'a mut [f32],
    /// Block pose sums.
    pub pose: &'a mut [PoseSums],
}

/// What one update needs besides the particles.
#[derive(Clone, Copy, Debug)]
pub struct StepInput<'a, 'm, C> {
    /// The distance map.
    pub map: &'a DistanceMap<'m, C>,
    /// The observation model for that map: Eq. 1's constants or the robust model's cost map
    /// (`ObservationModel::new(..).into()` for the Gaussian model).
    pub model: Likelihood<'a>,
    /// The valid beams of this update, in grid units.
    pub beams: &'a [GridBeam],
    /// The odometry increment since the last update.
    pub increment: OdomIncrement,
    /// The odometry noise.
    pub noise: MotionNoise,
    /// The random keys of this step.
    pub rng: StepRng,
    /// Augmented-MCL recovery ([`Recovery::OFF`]: none, nothing runs).
    pub recovery: Recovery,
    /// The recovery's averages after the previous update.
    pub averages: Averages,
}

/// The outcome of one update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    /// The weighted mean pose before resampling (None if all weights were zero).
    pub pose: Option<Pose>,
    /// The resampling plan (total weight, spacing, offset, degenerate flag).
    pub plan: Plan,
    /// The recovery's averages after this update (for the next one).
    pub averages: Averages,
    /// The share of slots replaced by random poses this update, in probability (0: none).
    pub p_inject: f32,
}

/// Run one full update (motion, observation, resampling with pose estimate) as `cores` cores.
pub fn run_step<B: DoubleBuffer, C: DistanceCell>(
    bufs: &mut B,
    input: &StepInput<'_, '_, C>,
    cores: usize,
    split: DrawSplit,
    scratch: &mut StepScratch<'_>,
) -> StepReport {
    let n = bufs.len();
    let nb = block_count(n);
    assert!(
        scratch.prefix.len() == nb + 1 && scratch.pose.len() == nb,
        "scratch sizes"
    );
    // Motion and observation, per core on its own window.
    for k in 0..cores {
        let r = core_particles(n, k, cores);
        let mut win = bufs.front_window(r.start, r.end);
        motion::predict(
            &mut win,
            r.start,
            &input.increment,
            &input.noise,
            &input.rng,
        );
    }
    for k in 0..cores {
        let r = core_particles(n, k, cores);
        let mut win = bufs.front_window(r.start, r.end);
        robust::weigh_with(&mut win, input.map, input.beams, &input.model);
    }
    // Per-block partial sums.
    {
        let front = bufs.front();
        for k in 0..cores {
            let b = core_blocks(nb, k, cores);
            resampling::block_sums(&front, b.clone(), &mut scratch.prefix[b.clone()]);
            pose::block_pose_sums(&front, b.clone(), &mut scratch.pose[b]);
        }
    }
    // Combine (one core).
    let estimate = pose::combine(scratch.pose);
    let plan = Plan::new(scratch.prefix, n, &input.rng);
    let mut averages = input.averages;
    let p_inject = averages.update(&input.recovery, plan.total / n as f32);
    // Draw into the back buffer, per core.
    for k in 0..cores {
        let slots = match split {
            DrawSplit::BySource => {
                plan.slots_for_blocks(scratch.prefix, &core_blocks(nb, k, cores))
            }
            DrawSplit::ByDestination => core_share(n, k, cores),
        };
        let (front, mut back) = bufs.front_and_back_window(slots.start, slots.end);
        match split {
            DrawSplit::BySource => {
                let blocks = core_blocks(nb, k, cores);
                debug_assert!(blocks_particles(&blocks, n).len() <= n);
                resampling::draw_by_source(&front, &plan, scratch.prefix, blocks, &mut back);
            }
            DrawSplit::ByDestination => {
                resampling::draw_by_destination(&front, &plan, scratch.prefix, slots, &mut back);
            }
        }
    }
    // Recovery: random free-space poses into the drawn slots, per core on its share.
    if p_inject > 0.0 {
        for k in 0..cores {
            let slots = core_share(n, k, cores);
            let (_, mut back) = bufs.front_and_back_window(slots.start, slots.end);
            recovery::inject(&mut back, slots.start, p_inject, &input.rng, input.map);
        }
    }
    bufs.swap();
    StepReport {
        pose: estimate,
        plan,
        averages,
        p_inject,
    }
}
