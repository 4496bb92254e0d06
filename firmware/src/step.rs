//! One filter update on the workers: the task the controller forks ([`StepTask`]) and what
//! every worker k of n runs ([`step_entry`]), phase by phase with a team barrier between phases,
//! as `kernels::driver` documents the schedule:
//!
//! | region | phase | who |
//! |---|---|---|
//! | 2 motion | `motion::predict` on the worker's particles (`core_particles`) | every worker |
//! | 1 observation | Eq. 1, or the robust model: its cost map (fixed sigma), or in an annealed update the table of its sigma (`likelihood`: each worker fills a share, a barrier), on the same particles | every worker |
//! | 3 resampling | `resampling::block_sums` of the worker's blocks (`core_blocks`) | every worker |
//! | | `Plan::new`: exclusive prefix, total, offset | worker 0 |
//! | | `draw_by_destination` on `core_share`, or `draw_by_source` on the worker's blocks, into the back set | every worker |
//! | | recovery, p_inject > 0: `recovery::inject` on `core_share` of the back set, then a barrier | every worker |
//! | 4 pose | `pose::block_pose_sums` of the worker's blocks of the front set | every worker |
//! | | `pose::combine` | worker 0 |
//!
//! The pose is computed from the weighted front set after the draw, which only wrote the back
//! set: the same particles the host driver estimates from before its draw, so the same bits.
//! The controller swaps the sets between updates.
//!
//! Where the phases find the particles: in the L1 and L2 placements every phase reads and writes
//! the sets where they are, with the calls of the table. In the streamed placement every phase
//! that touches particles goes through the worker's L1 chunk buffers ([`crate::stream`]):
//!
//! | phase | streamed |
//! |---|---|
//! | motion, observation | chunks of the worker's particles loaded, processed in place, stored back (motion's last chunk stays in L1 for observation) |
//! | `block_sums` | the weights of the worker's particles loaded chunk by chunk, folded by `chunked::BlockFold::add_weights` |
//! | draw | `chunked::DrawWalk` (`by_source` or `by_destination`, the same slots): its source range loaded chunk by chunk, its slots filled in the two draw buffers and stored |
//! | `block_pose_sums` | chunks of the worker's particles loaded, folded by `chunked::BlockFold::add_poses` |
//!
//! with the same bits as the whole-set kernels (`kernels::chunked`). Each worker has two chunk
//! buffers and two draw buffers in L1 (`mailbox::plan`). A worker's share of the last three of
//! at most a quarter chunk is read in L2 directly, as in the plain L2 placement
//! (`stream::worth`).

use core::marker::PhantomData;
use core::ops::Range;
use core::ptr::{addr_of, addr_of_mut};
use core::slice::{from_raw_parts, from_raw_parts_mut};

use kernels::chunked::DrawWalk;
use kernels::driver::DrawSplit;
use kernels::map::{DistanceCell, DistanceMap, GridGeometry};
use kernels::motion::{self, MotionNoise, OdomIncrement};
use kernels::observation::{self, GridBeam, ObservationModel};
use kernels::particles::{
    Aos, AosMut, ParticleRead, ParticleWrite, Pose, Real, Record, Soa, SoaMut,
};
use kernels::partition::{block_count, core_blocks, core_particles, core_share};
use kernels::pose::{self, PoseSums};
use kernels::recovery::{self, Averages, Recovery};
use kernels::resampling::{self, Plan};
use kernels::rng::StepRng;
use kernels::robust::{self, TableModel};
use kernels::variant::VariantTypes;
use mailbox::{regions, ParticleLayout};

use crate::hw::{region_begin, region_end};
use crate::likelihood::{self, Robust};
use crate::stream;
use crate::team::team_barrier;

/// Everything an update needs, built by the controller on its stack (in L1) for each fork.
pub struct StepTask {
    /// Particles.
    pub n: u32,
    /// Workers.
    pub cores: u32,
    /// Base addresses of particle sets A and B.
    pub sets: [u32; 2],
    /// SoA: bytes between the arrays of a set; AoS: bytes per record.
    pub stride: u32,
    /// Layout of the sets.
    pub layout: ParticleLayout,
    /// Index of the front set (0 or 1).
    pub front: u32,
    /// Motion and observation stream the sets through L1 chunks.
    pub streamed: bool,
    /// Particles per chunk.
    pub chunk: u32,
    /// First chunk buffer (worker k's two buffers follow at `2 k chunk_bytes`).
    pub chunk_area: u32,
    /// Bytes of one chunk buffer.
    pub chunk_bytes: u32,
    /// First draw buffer (worker k's two buffers follow at `2 k chunk_bytes`).
    pub draw_area: u32,
    /// Address of the distance cells (grid, then the sentinel).
    pub map: u32,
    /// Map geometry.
    pub geometry: GridGeometry,
    /// Map truncation, metres.
    pub r_max: f32,
    /// Observation model constants (Eq. 1).
    pub model: ObservationModel,
    /// The robust model of this update ([`Robust`]: Eq. 1, the fixed sigma's cost map in the
    /// arena of the map, or the table of an annealed update; the workers read it through this
    /// task, so no view is copied onto their small stacks).
    pub robust: Robust,
    /// Address of this update's beams in grid units (worker k's copy at `k beam_stride`).
    pub beams: u32,
    /// Bytes between the workers' copies of the beams.
    pub beam_stride: u32,
    /// Number of beams.
    pub n_beams: u32,
    /// Odometry increment.
    pub increment: OdomIncrement,
    /// Odometry noise.
    pub noise: MotionNoise,
    /// Random keys of this update.
    pub rng: StepRng,
    /// Block weight sums / prefix (blocks + 1 f32).
    pub prefix: u32,
    /// Block pose sums.
    pub pose_sums: u32,
    /// Resampling split.
    pub draw: DrawSplit,
    /// Augmented-MCL recovery of this update (off: nothing runs).
    pub recovery: Recovery,
    /// The recovery's averages after the previous update.
    pub averages: Averages,
    /// Where worker 0 puts the plan and the pose ([`StepResults`]).
    pub results: u32,
}

/// What worker 0 computes for everyone (plan) and for the controller (plan and pose).
#[derive(Clone, Copy)]
pub struct StepResults {
    /// The resampling plan.
    pub plan: Plan,
    /// The pose estimate.
    pub pose: Option<Pose>,
    /// The recovery's averages after this update.
    pub averages: Averages,
    /// The recovery's injection probability of this update (0: none).
    pub p_inject: f32,
}

/// A particle set at `base`: in SoA four arrays of `n` values at `base + k stride`, in AoS `n`
/// records of `stride` bytes.
#[derive(Clone, Copy)]
pub struct SetPtr<E> {
    base: u32,
    stride: u32,
    n: usize,
    _e: PhantomData<E>,
}

impl<E: Real> SetPtr<E> {
    /// The set at `base`.
    pub fn new(base: u32, stride: u32, n: usize) -> Self {
        SetPtr {
            base,
            stride,
            n,
            _e: PhantomData,
        }
    }
    /// Address of the set.
    pub fn base(&self) -> u32 {
        self.base
    }
    /// SoA: bytes between arrays; AoS: bytes per record.
    pub fn stride(&self) -> u32 {
        self.stride
    }
}

/// How the workers see a set in one layout (the kernels are generic over the views).
pub trait SetLayout<E: Real> {
    /// Array of structures (else structure of arrays).
    const AOS: bool;
    /// Read view of a whole set.
    type Read<'a>: ParticleRead
    where
        E: 'a;
    /// Writable view of some particles.
    type Write<'a>: ParticleWrite
    where
        E: 'a;
    /// The whole set, read-only.
    ///
    /// # Safety
    /// No core writes the set while the view lives.
    unsafe fn read<'a>(set: &SetPtr<E>) -> Self::Read<'a>;
    /// The particles `r`, writable.
    ///
    /// # Safety
    /// No other view covers `r` while this one lives.
    unsafe fn window<'a>(set: &SetPtr<E>, r: Range<usize>) -> Self::Write<'a>;
    /// `m` particles packed at `buf` (a streamed chunk: SoA arrays of `m` values, array j at
    /// `j m E::BYTES`; AoS `m` records).
    ///
    /// # Safety
    /// The buffer holds `4 m` values and nothing else accesses it while the view lives.
    unsafe fn chunk<'a>(buf: u32, m: usize) -> Self::Write<'a>;
}

/// Structure of arrays.
pub struct SoaLayout;

impl<E: Real> SetLayout<E> for SoaLayout {
    const AOS: bool = false;
    type Read<'a>
        = Soa<'a, E>
    where
        E: 'a;
    type Write<'a>
        = SoaMut<'a, E>
    where
        E: 'a;
    unsafe fn read<'a>(set: &SetPtr<E>) -> Soa<'a, E> {
        let a = |k: u32| from_raw_parts((set.base + k * set.stride) as *const E, set.n);
        Soa::new(a(0), a(1), a(2), a(3))
    }
    unsafe fn window<'a>(set: &SetPtr<E>, r: Range<usize>) -> SoaMut<'a, E> {
        let at = |k: u32| set.base + k * set.stride + (r.start * E::BYTES) as u32;
        let a = |k| from_raw_parts_mut(at(k) as *mut E, r.len());
        SoaMut::new(a(0), a(1), a(2), a(3))
    }
    unsafe fn chunk<'a>(buf: u32, m: usize) -> SoaMut<'a, E> {
        let a = |j: usize| from_raw_parts_mut((buf as usize + j * m * E::BYTES) as *mut E, m);
        SoaMut::new(a(0), a(1), a(2), a(3))
    }
}

/// Array of structures.
pub struct AosLayout;

impl<E: Real> SetLayout<E> for AosLayout {
    const AOS: bool = true;
    type Read<'a>
        = Aos<'a, E>
    where
        E: 'a;
    type Write<'a>
        = AosMut<'a, E>
    where
        E: 'a;
    unsafe fn read<'a>(set: &SetPtr<E>) -> Aos<'a, E> {
        Aos(from_raw_parts(set.base as *const Record<E>, set.n))
    }
    unsafe fn window<'a>(set: &SetPtr<E>, r: Range<usize>) -> AosMut<'a, E> {
        let at = set.base as usize + r.start * core::mem::size_of::<Record<E>>();
        AosMut(from_raw_parts_mut(at as *mut Record<E>, r.len()))
    }
    unsafe fn chunk<'a>(buf: u32, m: usize) -> AosMut<'a, E> {
        AosMut(from_raw_parts_mut(buf as *mut Record<E>, m))
    }
}

/// The observation phase of the worker's particles `mine` (out of line, like [`inject`]: the
/// two models' loops keep their frame off the stack of the other phases).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn observe<E: Real, C: DistanceCell, L: SetLayout<E>>(
    t: &StepTask,
    k: usize,
    front: &SetPtr<E>,
    mine: Range<usize>,
    bufs: [u32; 2],
    resident: Option<stream::Resident>,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
) {
    // Each model's kernel called directly, the cost map read through the task (worker 0's
    // stack is near its limit: no `Likelihood` or cost-map view copied into this frame).
    match &t.robust {
        Robust::Off => {
            let m = &t.model;
            if t.streamed {
                let weigh = |w: &mut L::Write<'_>| observation::weigh(w, map, beams, m);
                stream::observe::<E, L>(t, front, mine, bufs, resident, weigh);
            } else {
                // SAFETY: each worker writes its own particles only.
                let mut w = unsafe { L::window(front, mine) };
                observation::weigh(&mut w, map, beams, m);
            }
        }
        Robust::Costs(costs) => {
            if t.streamed {
                let weigh = |w: &mut L::Write<'_>| robust::weigh(w, costs, beams);
                stream::observe::<E, L>(t, front, mine, bufs, resident, weigh);
            } else {
                // SAFETY: as above.
                let mut w = unsafe { L::window(front, mine) };
                robust::weigh(&mut w, costs, beams);
            }
        }
        Robust::Table { at, spec } => {
            likelihood::fill_table_share::<C>(spec, *at, k, t.cores);
            // SAFETY: the table is whole after the barrier, and read-only until the next fork.
            let table = unsafe { from_raw_parts(*at as *const u8, C::TABLE_LEN) };
            let m = TableModel::new(table, spec);
            if t.streamed {
                let weigh = |w: &mut L::Write<'_>| robust::weigh_table(w, map, beams, &m);
                stream::observe::<E, L>(t, front, mine, bufs, resident, weigh);
            } else {
                // SAFETY: as above.
                let mut w = unsafe { L::window(front, mine) };
                robust::weigh_table(&mut w, map, beams, &m);
            }
        }
    }
}

/// The recovery's injection into the worker's `share` of the back set (out of line: it keeps
/// its frame off the stack of the phases).
#[inline(never)]
fn inject<E: Real, C: DistanceCell, L: SetLayout<E>>(
    t: &StepTask,
    back: &SetPtr<E>,
    share: Range<usize>,
    p: f32,
    map: &DistanceMap<'_, C>,
) {
    // SAFETY: the draw is complete; each worker writes its own share of the back set.
    let mut dst = unsafe { L::window(back, share.clone()) };
    recovery::inject(&mut dst, share.start, p, &t.rng, map);
}

/// A fork entry: run the update `arg` (a `*const StepTask`) as worker `core`.
pub extern "C" fn step_entry<V: VariantTypes>(arg: u32, core: u32) {
    // SAFETY: the controller forks with the address of a live task and keeps it until the join.
    let t = unsafe { &*(arg as *const StepTask) };
    match t.layout {
        ParticleLayout::Soa => run::<V::State, V::Cell, SoaLayout>(t, core as usize),
        ParticleLayout::Aos => run::<V::State, V::Cell, AosLayout>(t, core as usize),
    }
}

fn run<E: Real, C: DistanceCell, L: SetLayout<E>>(t: &StepTask, k: usize) {
    let n = t.n as usize;
    let cores = t.cores as usize;
    let nb = block_count(n);
    let mine = core_particles(n, k, cores);
    let blocks = core_blocks(nb, k, cores);
    let front = SetPtr::<E>::new(t.sets[t.front as usize], t.stride, n);
    let back = SetPtr::<E>::new(t.sets[1 - t.front as usize], t.stride, n);
    // SAFETY: the controller checked the cells with `DistanceMap::from_cells` and nobody writes
    // them during the run; the beams are written before the fork.
    let cells = unsafe { from_raw_parts(t.map as *const C, t.geometry.cells() + 1) };
    let Ok(map) = DistanceMap::from_cells(t.geometry, t.r_max, cells) else {
        panic!()
    };
    let beams_at = t.beams + k as u32 * t.beam_stride;
    let beams = unsafe { from_raw_parts(beams_at as *const GridBeam, t.n_beams as usize) };
    let prefix = t.prefix as *mut f32;
    let pose_sums = t.pose_sums as *mut PoseSums;
    let results = t.results as *mut StepResults;
    let bufs = [
        t.chunk_area + 2 * k as u32 * t.chunk_bytes,
        t.chunk_area + (2 * k as u32 + 1) * t.chunk_bytes,
    ];

    region_begin(regions::MOTION);
    let mut resident = None;
    if t.streamed {
        resident = stream::motion::<E, L>(t, &front, mine.clone(), bufs);
    } else {
        // SAFETY: each worker writes its own particles only.
        let mut w = unsafe { L::window(&front, mine.clone()) };
        motion::predict(&mut w, mine.start, &t.increment, &t.noise, &t.rng);
    }
    team_barrier(t.cores);
    region_end(regions::MOTION);

    region_begin(regions::OBSERVATION);
    observe::<E, C, L>(t, k, &front, mine.clone(), bufs, resident, &map, beams);
    team_barrier(t.cores);
    region_end(regions::OBSERVATION);

    region_begin(regions::RESAMPLING);
    // The slots a worker fills by destination, or the particles it reads by source.
    let draw_len = || match t.draw {
        DrawSplit::BySource => mine.len(),
        DrawSplit::ByDestination => core_share(n, k, cores).len(),
    };
    if t.streamed && stream::worth(t, mine.len()) {
        // SAFETY: each worker writes its own blocks' sums.
        let out = unsafe { from_raw_parts_mut(prefix.add(blocks.start), blocks.len()) };
        stream::block_sums::<E, L>(t, &front, &blocks, bufs, out);
    } else {
        // SAFETY: nobody writes the front set in this phase; each worker writes its own blocks'
        // sums.
        let (f, out) = unsafe {
            (
                L::read(&front),
                from_raw_parts_mut(prefix.add(blocks.start), blocks.len()),
            )
        };
        resampling::block_sums(&f, blocks.clone(), out);
    }
    team_barrier(t.cores);
    if k == 0 {
        // SAFETY: worker 0 alone touches the prefix and the results between these barriers.
        unsafe {
            let plan = Plan::new(from_raw_parts_mut(prefix, nb + 1), n, &t.rng);
            addr_of_mut!((*results).plan).write_volatile(plan);
            let mut averages = t.averages;
            let p = averages.update(&t.recovery, plan.total / n as f32);
            addr_of_mut!((*results).averages).write_volatile(averages);
            addr_of_mut!((*results).p_inject).write_volatile(p);
        }
    }
    team_barrier(t.cores);
    if t.streamed && stream::worth(t, draw_len()) {
        // SAFETY: the prefix and the plan are read-only now.
        let (plan, prefix) = unsafe {
            (
                addr_of!((*results).plan).read_volatile(),
                from_raw_parts(prefix as *const f32, nb + 1),
            )
        };
        let mut walk = match t.draw {
            DrawSplit::BySource => DrawWalk::by_source(&plan, prefix, &blocks),
            DrawSplit::ByDestination => {
                DrawWalk::by_destination(&plan, prefix, core_share(n, k, cores))
            }
        };
        let outs = [
            t.draw_area + 2 * k as u32 * t.chunk_bytes,
            t.draw_area + (2 * k as u32 + 1) * t.chunk_bytes,
        ];
        stream::draw::<E, L>(t, [&front, &back], &plan, prefix, &mut walk, bufs, outs);
    } else {
        // SAFETY: the prefix and the plan are read-only now; the front set is read-only and each
        // worker writes its own destination slots of the back set.
        let (plan, prefix, f) = unsafe {
            (
                addr_of!((*results).plan).read_volatile(),
                from_raw_parts(prefix as *const f32, nb + 1),
                L::read(&front),
            )
        };
        match t.draw {
            DrawSplit::BySource => {
                let slots = plan.slots_for_blocks(prefix, &blocks);
                let mut dst = unsafe { L::window(&back, slots) };
                resampling::draw_by_source(&f, &plan, prefix, blocks.clone(), &mut dst);
            }
            DrawSplit::ByDestination => {
                let slots = core_share(n, k, cores);
                let mut dst = unsafe { L::window(&back, slots.clone()) };
                resampling::draw_by_destination(&f, &plan, prefix, slots, &mut dst);
            }
        }
    }
    team_barrier(t.cores);
    // SAFETY: worker 0 wrote it before the barrier after the plan.
    let p_inject = unsafe { addr_of!((*results).p_inject).read_volatile() };
    if p_inject > 0.0 {
        inject::<E, C, L>(t, &back, core_share(n, k, cores), p_inject, &map);
        team_barrier(t.cores);
    }
    region_end(regions::RESAMPLING);

    region_begin(regions::POSE);
    if t.streamed && stream::worth(t, mine.len()) {
        // SAFETY: each worker writes its own blocks' sums.
        let out = unsafe { from_raw_parts_mut(pose_sums.add(blocks.start), blocks.len()) };
        stream::pose_sums::<E, L>(t, &front, &blocks, bufs, out);
    } else {
        // SAFETY: the front set is read-only; each worker writes its own blocks' sums.
        let (f, out) = unsafe {
            (
                L::read(&front),
                from_raw_parts_mut(pose_sums.add(blocks.start), blocks.len()),
            )
        };
        pose::block_pose_sums(&f, blocks, out);
    }
    team_barrier(t.cores);
    if k == 0 {
        // SAFETY: the sums are complete and read-only; worker 0 alone writes the pose.
        unsafe {
            let p = pose::combine(from_raw_parts(pose_sums as *const PoseSums, nb));
            addr_of_mut!((*results).pose).write_volatile(p);
        }
    }
    team_barrier(t.cores);
    region_end(regions::POSE);
}
