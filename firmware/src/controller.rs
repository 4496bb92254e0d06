//! The cluster controller (core 8): reads the mailbox, checks the configuration and the memory
//! plan (`mailbox::plan`, the same function the host ran), places the map and the particles,
//! forks one task per update to the workers, writes the per-update outputs, and reports.
//!
//! Robust observation model (`crate::likelihood`): before the first update (region 6) the
//! controller forks the build of the fixed sigma's cost map to the workers, if any update uses
//! that sigma; each update then carries that cost map, or, annealed, the table of its own sigma
//! for the workers to fill.
//!
//! Per update s (region 5 on the controller): read `steps_in[s]`, scale its beams to grid units
//! into L1 (`observation::to_grid_beams`; one copy per worker, see `mailbox::plan`), build the [`StepTask`] with the random keys
//! `Rng::new(seed).step(first_step + s)` and front set s mod 2, fork it, write `steps_out[s]`.
//! Before the first update and after the last (region 6) it copies what the placement asks into
//! L1 and the final particles out to set A of the L2 arena, by DMA.

use core::ptr::{addr_of, addr_of_mut};
use core::slice::{from_raw_parts, from_raw_parts_mut};

use kernels::map::{DistanceMap, MapError};
use kernels::motion::MotionNoise;
use kernels::observation::{to_grid_beams, GridBeam, ObservationModel};
use kernels::params::Anneal;
use kernels::recovery::{Averages, Recovery};
use kernels::resampling::Plan;
use kernels::rng::Rng;
use kernels::robust::{CostMap, TableSpec};
use kernels::variant::{Fp16Qm, Fp32, Fp32Qm, Variant, VariantTypes};
use mailbox::plan::{plan, Capacity, Layout, PlanError, Shape};
use mailbox::records::{BeamIn, StepIn, StepOut};
use mailbox::status::{self, map_error_code};
use mailbox::{regions, Config, MapPlacement, ParticlePlacement, VERSION};

use crate::hw::{region_begin, region_end};
use crate::image::{self, L1_ARENA_SIZE, L2_ARENA_SIZE};
use crate::likelihood::{build_entry, BuildTask, Robust};
use crate::step::{step_entry, StepResults, StepTask};
use crate::{dma, hw, team};

/// An error status with its details.
struct Failure {
    status: u32,
    detail: u32,
    needed: u32,
    available: u32,
}

impl Failure {
    fn new(status: u32, detail: u32) -> Failure {
        Failure {
            status,
            detail,
            needed: 0,
            available: 0,
        }
    }
}

impl From<PlanError> for Failure {
    fn from(e: PlanError) -> Failure {
        let (status, detail, needed, available) = e.to_output();
        Failure {
            status,
            detail,
            needed,
            available,
        }
    }
}

impl From<MapError> for Failure {
    fn from(e: MapError) -> Failure {
        Failure::new(status::BAD_MAP, map_error_code(e))
    }
}

/// Run the configured filter and end the run with its status.
pub fn main() -> ! {
    image::set_output(|o| o.status = status::RUNNING);
    let code = match run(&image::config()) {
        Ok(()) => status::OK,
        Err(f) => {
            image::set_output(|o| {
                o.error_detail = f.detail;
                o.error_needed = f.needed;
                o.error_available = f.available;
            });
            f.status
        }
    };
    image::set_output(|o| o.status = code);
    hw::exit(code)
}

fn run(cfg: &Config) -> Result<(), Failure> {
    if cfg.host_version != VERSION {
        return Err(Failure::new(status::BAD_VERSION, cfg.host_version));
    }
    let shape = Shape::from_config(cfg)?;
    let cap = Capacity {
        l1: L1_ARENA_SIZE as u32,
        l2: L2_ARENA_SIZE as u32,
    };
    let layout = plan(&shape, &cap)?;
    match shape.variant {
        Variant::Fp32 => drive::<Fp32>(cfg, &shape, &layout),
        Variant::Fp32Qm => drive::<Fp32Qm>(cfg, &shape, &layout),
        Variant::Fp16Qm => drive::<Fp16Qm>(cfg, &shape, &layout),
    }
}

fn drive<V: VariantTypes>(cfg: &Config, shape: &Shape, layout: &Layout) -> Result<(), Failure> {
    let (l1, l2) = (image::l1_arena(), image::l2_arena());
    let set_bytes = layout.set_bytes;

    region_begin(regions::TRANSFER);
    let map_addr = match shape.map_at {
        MapPlacement::L1 => {
            let to = l1 + layout.l1_map.offset;
            dma::copy(true, to, l2 + layout.l2_map.offset, layout.l2_map.len);
            to
        }
        MapPlacement::L2 => l2 + layout.l2_map.offset,
    };
    let sets = match shape.particles_at {
        ParticlePlacement::L1 => {
            let a = l1 + layout.l1_particles[0].offset;
            dma::copy(true, a, l2 + layout.l2_particles[0].offset, set_bytes);
            [a, l1 + layout.l1_particles[1].offset]
        }
        _ => [
            l2 + layout.l2_particles[0].offset,
            l2 + layout.l2_particles[1].offset,
        ],
    };
    region_end(regions::TRANSFER);

    // SAFETY: the plan sized these buffers in the arenas; nothing else uses them.
    let cells = unsafe { from_raw_parts(map_addr as *const V::Cell, shape.geometry.cells() + 1) };
    let map = DistanceMap::from_cells(shape.geometry, shape.r_max, cells)?;
    let anneal = Anneal {
        factor: cfg.anneal_factor,
        updates: cfg.anneal_updates,
    };
    let noise = MotionNoise {
        sigma_forward: cfg.sigma_forward,
        sigma_lateral: cfg.sigma_lateral,
        sigma_rotation: cfg.sigma_rotation,
    };
    let rng = Rng::new(cfg.seed);
    let grid = l1 + layout.grid_beams.offset;
    let mut results = StepResults {
        plan: Plan {
            n: 0,
            total: 0.0,
            spacing: 0.0,
            u: 0.0,
            degenerate: true,
        },
        pose: None,
        averages: Averages::default(),
        p_inject: 0.0,
    };
    let recovery = Recovery {
        alpha_slow: cfg.recovery_slow,
        alpha_fast: cfg.recovery_fast,
    };
    let mut averages = Averages::default();
    team::configure(shape.cores);
    // The robust model: the fixed sigma's cost map, built by the workers before the first
    // update if an update uses it (annealing decreases sigma to sigma_obs: the last one does).
    let sigma_of = |s: u32| anneal.sigma(cfg.sigma_obs, cfg.first_step.wrapping_add(s));
    let fixed = cfg.sigma_obs;
    let table_at = l1 + layout.table.offset;
    let cost_at = if layout.l1_cost_map.len > 0 {
        l1 + layout.l1_cost_map.offset
    } else {
        l2 + layout.l2_cost_map.offset
    };
    let has_costs =
        shape.robust && shape.steps > 0 && sigma_of(shape.steps - 1).to_bits() == fixed.to_bits();
    if has_costs {
        region_begin(regions::TRANSFER);
        let task = BuildTask {
            map: map_addr,
            geometry: shape.geometry,
            r_max: shape.r_max,
            table: table_at,
            spec: TableSpec::new(fixed, cfg.rand_density, &map),
            costs: cost_at,
            cores: shape.cores,
        };
        team::start(build_entry::<V>, addr_of!(task) as u32);
        team::join();
        region_end(regions::TRANSFER);
    }

    for s in 0..shape.steps {
        region_begin(regions::STEP);
        let input_at = l2 + layout.steps_in.offset + s * StepIn::BYTES as u32;
        // SAFETY: the host wrote `steps` records there (the plan sized the buffer).
        let input = unsafe { (input_at as *const StepIn).read() };
        if input.beams > shape.max_beams {
            region_end(regions::STEP);
            return Err(Failure::new(status::BAD_STEP, s));
        }
        let nb = input.beams as usize;
        let beams_at = l2 + layout.beams.offset + s * shape.max_beams * BeamIn::BYTES as u32;
        // SAFETY: `max_beams` slots per update in L2, `cores` copies of `max_beams` grid beams
        // in L1.
        let beams = unsafe { from_raw_parts(beams_at as *const BeamIn, nb) };
        let out = unsafe { from_raw_parts_mut(grid as *mut GridBeam, nb) };
        for (b, o) in beams.iter().zip(out.iter_mut()) {
            to_grid_beams(&[b.beam()], &map, core::slice::from_mut(o));
        }
        for k in 1..shape.cores {
            let copy = grid + k * layout.beam_stride;
            // SAFETY: as above; copy k does not overlap copy 0.
            unsafe { from_raw_parts_mut(copy as *mut GridBeam, nb) }.copy_from_slice(out);
        }
        let sigma = sigma_of(s);
        let robust = if !shape.robust {
            Robust::Off
        } else {
            let spec = TableSpec::new(sigma, cfg.rand_density, &map);
            let n = CostMap::storage_len(map.geometry());
            // SAFETY: the plan sized the cost map w h + 1 bytes at `cost_at`; the build wrote
            // it before the first update and nothing writes it after.
            let cells = unsafe { from_raw_parts(cost_at as *const u8, n) };
            match CostMap::of(&map, cells, &spec) {
                Ok(c) if has_costs && sigma.to_bits() == fixed.to_bits() => Robust::Costs(c),
                _ => Robust::Table { at: table_at, spec },
            }
        };
        let task = StepTask {
            n: shape.particles,
            cores: shape.cores,
            sets,
            stride: layout.stride,
            layout: shape.layout,
            front: s % 2,
            streamed: shape.particles_at == ParticlePlacement::L2Streamed,
            chunk: shape.chunk,
            chunk_area: l1 + layout.chunks.offset,
            chunk_bytes: layout.chunk_bytes,
            draw_area: l1 + layout.draw_chunks.offset,
            map: map_addr,
            geometry: shape.geometry,
            r_max: shape.r_max,
            model: ObservationModel::new(sigma, &map),
            robust,
            beams: grid,
            beam_stride: layout.beam_stride,
            n_beams: input.beams,
            increment: input.increment(),
            noise,
            rng: rng.step(cfg.first_step.wrapping_add(s)),
            prefix: l1 + layout.prefix.offset,
            pose_sums: l1 + layout.pose_sums.offset,
            draw: shape.draw,
            recovery: recovery.at(&anneal, cfg.first_step.wrapping_add(s)),
            averages,
            results: addr_of_mut!(results) as u32,
        };
        team::start(step_entry::<V>, addr_of!(task) as u32);
        team::join();
        // SAFETY: worker 0 wrote the results before the join.
        let r = unsafe { addr_of!(results).read_volatile() };
        averages = r.averages;
        let out = StepOut::new(r.pose, r.plan.total, r.plan.degenerate, r.p_inject);
        let out_at = l2 + layout.steps_out.offset + s * StepOut::BYTES as u32;
        // SAFETY: the plan sized `steps_out` for every update.
        unsafe { (out_at as *mut StepOut).write(out) };
        image::set_output(|o| o.steps_done = s + 1);
        region_end(regions::STEP);
    }

    let front = sets[(shape.steps % 2) as usize];
    let final_at = match shape.particles_at {
        ParticlePlacement::L1 => {
            region_begin(regions::TRANSFER);
            let a = l2 + layout.l2_particles[0].offset;
            dma::copy(false, front, a, set_bytes);
            region_end(regions::TRANSFER);
            a
        }
        _ => front,
    };
    image::set_output(|o| {
        o.final_particles = final_at;
        o.final_stride = layout.stride;
    });
    Ok(())
}
