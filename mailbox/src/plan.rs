//! The memory plan of a run: which buffer goes where in the two arenas, and whether it fits.
//! One pure function, [`plan`], that the host calls before it writes anything and the firmware
//! calls again on what the host wrote; so both refuse the same configurations with the same
//! numbers ("16,384 fp32 particles in L1 need 524,288 + ... bytes, the L1 arena has ...").
//!
//! L2 arena (inputs and outputs, written and read by the host), in this order:
//!
//! | buffer | bytes | when |
//! |---|---|---|
//! | particle set A | `set_bytes` | always: the initial set; the final set for the L1 placement |
//! | particle set B | `set_bytes` | particles in L2 (plain or streamed) |
//! | distance map | (w h + 1) cell bytes | always (the L1 placement copies it in) |
//! | `steps_in` | 16 per update | always |
//! | `beams` | 8 `max_beams` per update | always |
//! | `steps_out` | 24 per update | always |
//! | cost map | w h + 1 bytes: the cost map of the fixed sigma | robust observation model, map in L2 and no room for it in L1 |
//!
//! L1 arena (working buffers of the firmware):
//!
//! | buffer | bytes | when |
//! |---|---|---|
//! | particle sets A and B | 2 `set_bytes` | particles in L1 |
//! | distance map | (w h + 1) cell bytes | map in L1 |
//! | DMA chunk buffers | 2 per worker, 4 rows of `chunk` values each | streamed placement |
//! | DMA draw buffers | 2 per worker, 4 rows of `chunk` values each | streamed placement |
//! | block weight sums / prefix | 4 (blocks + 1) | always |
//! | block pose sums | 20 blocks | always |
//! | grid beams | one copy per worker, `beam_stride` apart | always |
//! | likelihood table | 256 (u8 map) or 1,025 (f32 map) bytes | robust observation model |
//! | cost map | w h + 1 bytes: the cost map of the fixed sigma | robust observation model, map in L1, or in L2 with room for it here |
//!
//! The robust model's cost map (`kernels::robust::CostMap`, one byte per distance-map storage
//! cell) is the last buffer of its arena. The workers read it instead of the map, one byte per
//! beam, so it goes in L1 whenever it fits there: with the map in L1 (an L1 too small for the
//! map and its cost map places the map in L2: `mclsim memory`, `profile::measure`), and with the
//! map in L2 when the L1 arena has room for it after every other buffer (a quarter of an f32
//! map's bytes), else in L2. The workers build it once, through the table, for the sigma of the
//! updates after the annealing (the configuration's sigma_obs); an annealed update (its own
//! sigma) fills the table and weighs through it, reading the map, so the table stays in L1.
//!
//! Structure of arrays: `stride` = N x (4 or 2 bytes) rounded up to 4 (bytes from one array
//! to the next), `set_bytes` = 4 `stride`. Array of structures: `stride` = the record, 4 x (4 or
//! 2 bytes), `set_bytes` = N `stride`; the chunk buffers have the same size in both layouts.
//! Streamed, every step reads its particles through the worker's two chunk buffers (the next
//! chunk loads while one is processed); the resampling draw also writes its destination slots
//! through the two draw buffers (one fills while the other is stored), so it has one load and
//! one store in flight: at most two DMA transfers per worker, 16 for 8 workers, the DMA's ids.
//! Every buffer starts on an 8-byte boundary.
//! Each worker reads the update's beams from its own copy: all workers walk the beams in the
//! same order at about the same time, and one shared copy would put their loads on the same
//! TCDM bank (one grant per cycle). `beam_stride` = 8 `max_beams` rounded up to the 64-byte
//! bank period, plus 8: copy k starts 2 k banks further, so eight workers reading beam j (two
//! words) use sixteen different banks.
//! The checks run in a fixed order: configuration fields, map geometry, L2 arena, L1 arena.

use core::fmt;

use kernels::driver::DrawSplit;
use kernels::map::{GridGeometry, MapError};
use kernels::observation::GridBeam;
use kernels::partition::block_count;
use kernels::pose::PoseSums;
use kernels::rng::MAX_PARTICLES;
use kernels::robust::TableCell;
use kernels::variant::Variant;

use crate::layout::{
    draw_from_code, variant_from_code, Config, Header, MapPlacement, ParticleLayout,
    ParticlePlacement, MAX_BEAMS,
};
use crate::records::{BeamIn, StepIn, StepOut};
use crate::status::{self, map_error_code, Field};

/// Largest DMA transfer, bytes (17-bit length field).
pub const DMA_MAX_BYTES: u32 = (1 << 17) - 1;

/// A validated configuration: what the plan depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// Precision variant.
    pub variant: Variant,
    /// Number of particles.
    pub particles: u32,
    /// Worker cores.
    pub cores: u32,
    /// Where the particles live.
    pub particles_at: ParticlePlacement,
    /// Where the map lives.
    pub map_at: MapPlacement,
    /// How the particle sets are laid out.
    pub layout: ParticleLayout,
    /// How resampling is split.
    pub draw: DrawSplit,
    /// Particles per DMA chunk (streamed placement; 0 otherwise).
    pub chunk: u32,
    /// Updates.
    pub steps: u32,
    /// Beam slots per update.
    pub max_beams: u32,
    /// Map geometry.
    pub geometry: GridGeometry,
    /// Distance map truncation, metres.
    pub r_max: f32,
    /// The robust observation model (its table in L1); else Eq. 1.
    pub robust: bool,
    /// Augmented-MCL recovery is on.
    pub recovery: bool,
}

impl Shape {
    /// Validate the fields of a mailbox configuration.
    pub fn from_config(c: &Config) -> Result<Shape, PlanError> {
        let bad = |f| Err(PlanError::Config(f));
        if c.particles == 0 || c.particles as usize > MAX_PARTICLES {
            return bad(Field::Particles);
        }
        if !(1..=8).contains(&c.cores) {
            return bad(Field::Cores);
        }
        let Some(variant) = variant_from_code(c.variant) else {
            return bad(Field::Variant);
        };
        let Some(particles_at) = ParticlePlacement::from_code(c.particle_placement) else {
            return bad(Field::ParticlePlacement);
        };
        let Some(map_at) = MapPlacement::from_code(c.map_placement) else {
            return bad(Field::MapPlacement);
        };
        let Some(draw) = draw_from_code(c.draw) else {
            return bad(Field::Draw);
        };
        let Some(layout) = ParticleLayout::from_code(c.layout) else {
            return bad(Field::Layout);
        };
        let chunk = if particles_at == ParticlePlacement::L2Streamed {
            let bytes = 4 * c.chunk as u64 * variant.state_bytes() as u64;
            if c.chunk == 0 || bytes > DMA_MAX_BYTES as u64 {
                return bad(Field::Chunk);
            }
            c.chunk
        } else {
            0
        };
        if c.max_beams > MAX_BEAMS {
            return bad(Field::MaxBeams);
        }
        let sigma_ok = |s: f32| s >= 0.0 && s.is_finite();
        if !(sigma_ok(c.sigma_forward) && sigma_ok(c.sigma_lateral) && sigma_ok(c.sigma_rotation)) {
            return bad(Field::Noise);
        }
        if !(c.sigma_obs > 0.0 && c.sigma_obs.is_finite()) {
            return bad(Field::SigmaObs);
        }
        if !(c.anneal_factor >= 1.0 && c.anneal_factor.is_finite()) {
            return bad(Field::Anneal);
        }
        let robust = match c.obs_model {
            0 => false,
            1 if c.rand_density > 0.0 && c.rand_density.is_finite() => true,
            _ => return bad(Field::ObsModel),
        };
        let alpha_ok = |a: f32| (0.0..=1.0).contains(&a);
        if !(alpha_ok(c.recovery_slow) && alpha_ok(c.recovery_fast)) {
            return bad(Field::Recovery);
        }
        let recovery = c.recovery_slow > 0.0 || c.recovery_fast > 0.0;
        let geometry = GridGeometry::new(
            c.map_width,
            c.map_height,
            c.resolution,
            c.origin_x,
            c.origin_y,
        )
        .map_err(PlanError::Map)?;
        if !(c.r_max > 0.0 && c.r_max.is_finite()) {
            return Err(PlanError::Map(MapError::BadRMax));
        }
        Ok(Shape {
            variant,
            particles: c.particles,
            cores: c.cores,
            particles_at,
            map_at,
            layout,
            draw,
            chunk,
            steps: c.steps,
            max_beams: c.max_beams,
            geometry,
            r_max: c.r_max,
            robust,
            recovery,
        })
    }
}

/// The sizes of the two arenas, from the mailbox header.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capacity {
    /// L1 arena bytes.
    pub l1: u32,
    /// L2 arena bytes.
    pub l2: u32,
}

impl Capacity {
    /// The arena sizes of a mailbox header.
    pub fn of(h: &Header) -> Capacity {
        Capacity {
            l1: h.l1_arena_size,
            l2: h.l2_arena_size,
        }
    }
}

/// The memory a buffer does not fit in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Memory {
    /// The L1 arena.
    L1,
    /// The L2 arena.
    L2,
}

/// Why a configuration is refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlanError {
    /// A field is out of range.
    Config(Field),
    /// The map geometry or r_max is invalid.
    Map(MapError),
    /// The buffers need more bytes than the arena has (needed saturates at u32::MAX).
    NoFit {
        /// Which arena.
        memory: Memory,
        /// Bytes the plan needs in it.
        needed: u32,
        /// Bytes it has.
        available: u32,
    },
}

impl PlanError {
    /// The mailbox outputs (status, error_detail, error_needed, error_available) that report it.
    pub fn to_output(&self) -> (u32, u32, u32, u32) {
        match *self {
            PlanError::Config(f) => (status::BAD_CONFIG, f.code(), 0, 0),
            PlanError::Map(e) => (status::BAD_MAP, map_error_code(e), 0, 0),
            PlanError::NoFit {
                memory,
                needed,
                available,
            } => (
                match memory {
                    Memory::L1 => status::NO_FIT_L1,
                    Memory::L2 => status::NO_FIT_L2,
                },
                0,
                needed,
                available,
            ),
        }
    }
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::Config(field) => {
                write!(f, "configuration field `{}` is out of range", field.name())
            }
            PlanError::Map(e) => write!(f, "bad map: {e:?}"),
            PlanError::NoFit {
                memory,
                needed,
                available,
            } => write!(
                f,
                "the placement needs {needed} bytes of the {} arena, which has {available}",
                match memory {
                    Memory::L1 => "L1",
                    Memory::L2 => "L2",
                }
            ),
        }
    }
}

/// A buffer in an arena: offset from the arena's start and length, bytes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Span {
    /// Offset from the arena's start.
    pub offset: u32,
    /// Length in bytes (0 = absent).
    pub len: u32,
}

/// Where every buffer of a run goes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Layout {
    /// SoA: bytes from one array of a particle set to the next (x, y, yaw, w); AoS: bytes of
    /// one particle record.
    pub stride: u32,
    /// Bytes of one particle set.
    pub set_bytes: u32,
    /// L2: particle sets A (initial, and final for the L1 placement) and B (L2 placements).
    pub l2_particles: [Span; 2],
    /// L2: the distance map.
    pub l2_map: Span,
    /// L2: one [`StepIn`] per update.
    pub steps_in: Span,
    /// L2: `max_beams` [`BeamIn`] per update.
    pub beams: Span,
    /// L2: one [`StepOut`] per update.
    pub steps_out: Span,
    /// L2: the robust model's cost map (robust model, map in L2).
    pub l2_cost_map: Span,
    /// Bytes of the L2 arena used.
    pub l2_total: u32,
    /// L1: particle sets A and B (particles in L1).
    pub l1_particles: [Span; 2],
    /// L1: the distance map (map in L1).
    pub l1_map: Span,
    /// L1: DMA chunk buffers, two per worker of `chunk_bytes` each (streamed placement).
    pub chunks: Span,
    /// L1: DMA draw buffers, two per worker of `chunk_bytes` each (streamed placement).
    pub draw_chunks: Span,
    /// Bytes of one chunk buffer (and of one draw buffer).
    pub chunk_bytes: u32,
    /// L1: block weight sums, then their prefix (blocks + 1 f32).
    pub prefix: Span,
    /// L1: block pose sums.
    pub pose_sums: Span,
    /// L1: the update's beams in grid units, one copy per worker.
    pub grid_beams: Span,
    /// Bytes from one worker's copy of the beams to the next.
    pub beam_stride: u32,
    /// L1: the robust model's likelihood table (robust model only).
    pub table: Span,
    /// L1: the robust model's cost map (robust model, map in L1).
    pub l1_cost_map: Span,
    /// Bytes of the L1 arena used.
    pub l1_total: u32,
}

/// Bump allocation in u64, 8-byte aligned.
struct Bump(u64);

impl Bump {
    fn take(&mut self, len: u64) -> (u64, u64) {
        let off = self.0.div_ceil(8) * 8;
        self.0 = off + len;
        (off, len)
    }
}

fn span((offset, len): (u64, u64)) -> Span {
    Span {
        offset: offset as u32,
        len: len as u32,
    }
}

fn round4(x: u64) -> u64 {
    x.div_ceil(4) * 4
}

/// The plan of `shape` in arenas of `cap`, or why it does not fit.
pub fn plan(shape: &Shape, cap: &Capacity) -> Result<Layout, PlanError> {
    let n = shape.particles as u64;
    let eb = shape.variant.state_bytes() as u64;
    let (stride, set) = match shape.layout {
        ParticleLayout::Soa => (round4(n * eb), 4 * round4(n * eb)),
        ParticleLayout::Aos => (4 * eb, 4 * eb * n),
    };
    let map = (shape.geometry.cells() as u64 + 1) * shape.variant.distance_cell_bytes() as u64;
    let steps = shape.steps as u64;
    let in_l1 = shape.particles_at == ParticlePlacement::L1;

    let mut l2 = Bump(0);
    let l2a = l2.take(set);
    let l2b = l2.take(if in_l1 { 0 } else { set });
    let l2_map = l2.take(map);
    let steps_in = l2.take(steps * StepIn::BYTES as u64);
    let beams = l2.take(steps * shape.max_beams as u64 * BeamIn::BYTES as u64);
    let steps_out = l2.take(steps * StepOut::BYTES as u64);
    let costs = if shape.robust {
        shape.geometry.cells() as u64 + 1
    } else {
        0
    };
    let no_fit = |memory, needed: u64, available: u32| PlanError::NoFit {
        memory,
        needed: needed.min(u32::MAX as u64) as u32,
        available,
    };

    let mut l1 = Bump(0);
    let l1a = l1.take(if in_l1 { set } else { 0 });
    let l1b = l1.take(if in_l1 { set } else { 0 });
    let l1_map = l1.take(if shape.map_at == MapPlacement::L1 {
        map
    } else {
        0
    });
    let chunk_bytes = 4 * round4(shape.chunk as u64 * eb);
    let streamed = shape.particles_at == ParticlePlacement::L2Streamed;
    let per_worker = 2 * shape.cores as u64 * chunk_bytes;
    let chunks = l1.take(if streamed { per_worker } else { 0 });
    let draw_chunks = l1.take(if streamed { per_worker } else { 0 });
    let blocks = block_count(shape.particles as usize) as u64;
    let prefix = l1.take(4 * (blocks + 1));
    let pose_sums = l1.take(core::mem::size_of::<PoseSums>() as u64 * blocks);
    let beam_stride =
        (core::mem::size_of::<GridBeam>() as u64 * shape.max_beams as u64).div_ceil(64) * 64 + 8;
    let grid_beams = l1.take(beam_stride * shape.cores as u64);
    let table_len = match shape.variant {
        Variant::Fp32 => <f32 as TableCell>::TABLE_LEN,
        Variant::Fp32Qm | Variant::Fp16Qm => <u8 as TableCell>::TABLE_LEN,
    };
    let table = l1.take(if shape.robust { table_len as u64 } else { 0 });
    // The cost map, the last buffer of both arenas: in L1 with the map, and with the map in L2
    // in L1 too if it fits there (the workers read it instead of the map), else in L2.
    let costs_in_l1 = match shape.map_at {
        MapPlacement::L1 => true,
        MapPlacement::L2 => l1.0.div_ceil(8) * 8 + costs <= cap.l1 as u64,
    };
    let (costs_l1, costs_l2) = if costs_in_l1 { (costs, 0) } else { (0, costs) };
    let l2_cost_map = l2.take(costs_l2);
    if l2.0 > cap.l2 as u64 {
        return Err(no_fit(Memory::L2, l2.0, cap.l2));
    }
    let l1_cost_map = l1.take(costs_l1);
    if l1.0 > cap.l1 as u64 {
        return Err(no_fit(Memory::L1, l1.0, cap.l1));
    }
    Ok(Layout {
        stride: stride as u32,
        set_bytes: set as u32,
        l2_particles: [span(l2a), span(l2b)],
        l2_map: span(l2_map),
        steps_in: span(steps_in),
        beams: span(beams),
        steps_out: span(steps_out),
        l2_cost_map: span(l2_cost_map),
        l2_total: l2.0 as u32,
        l1_particles: [span(l1a), span(l1b)],
        l1_map: span(l1_map),
        chunks: span(chunks),
        draw_chunks: span(draw_chunks),
        chunk_bytes: chunk_bytes as u32,
        prefix: span(prefix),
        pose_sums: span(pose_sums),
        grid_beams: span(grid_beams),
        beam_stride: beam_stride as u32,
        table: span(table),
        l1_cost_map: span(l1_cost_map),
        l1_total: l1.0 as u32,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::variant_code;

    fn config(n: u32, v: Variant, p: ParticlePlacement, m: MapPlacement) -> Config {
        Config {
            host_version: crate::VERSION,
            particles: n,
            cores: 8,
            variant: variant_code(v),
            particle_placement: p.code(),
            map_placement: m.code(),
            draw: 0,
            chunk: 64,
            steps: 10,
            first_step: 0,
            seed: 1,
            max_beams: 16,
            sigma_forward: 0.1,
            sigma_lateral: 0.1,
            sigma_rotation: 0.1,
            sigma_obs: 2.0,
            r_max: 1.5,
            map_width: 100,
            map_height: 50,
            resolution: 0.05,
            origin_x: 0.0,
            origin_y: 0.0,
            layout: 0,
            anneal_factor: 1.0,
            anneal_updates: 0,
            obs_model: 0,
            rand_density: 0.0,
            recovery_slow: 0.0,
            recovery_fast: 0.0,
        }
    }

    #[test]
    fn the_robust_model_adds_its_table_and_cost_map() {
        let mut c = config(
            256,
            Variant::Fp32Qm,
            ParticlePlacement::L1,
            MapPlacement::L2,
        );
        let plain = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap();
        assert_eq!(plain.table.len, 0);
        c.obs_model = 1;
        assert_eq!(
            Shape::from_config(&c),
            Err(PlanError::Config(Field::ObsModel))
        );
        c.rand_density = 0.0125;
        let robust = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap();
        assert_eq!(robust.table.len, 256);
        assert_eq!(robust.table.offset, plain.l1_total.div_ceil(8) * 8);
        assert_eq!(robust.grid_beams, plain.grid_beams);
        // Map in L2, room in L1: the cost map (100 x 50 + 1 bytes) after the table in L1.
        assert_eq!(robust.l2_cost_map.len, 0);
        assert_eq!(robust.l2_total, plain.l2_total);
        assert_eq!(robust.l1_cost_map.offset, robust.table.offset + 256);
        assert_eq!(robust.l1_total, robust.l1_cost_map.offset + 5001);
        // No room in L1 (one byte short): after the outputs in L2.
        let tight = Capacity {
            l1: robust.l1_total - 1,
            ..CAP
        };
        let l2 = plan(&Shape::from_config(&c).unwrap(), &tight).unwrap();
        assert_eq!(l2.l1_cost_map.len, 0);
        assert_eq!(l2.l1_total, robust.table.offset + 256);
        assert_eq!(l2.l2_cost_map.len, 5001);
        assert_eq!(l2.l2_cost_map.offset, plain.l2_total.div_ceil(8) * 8);
        assert_eq!(l2.l2_total, l2.l2_cost_map.offset + 5001);
        // An L2 too small for it then refuses the configuration.
        let small = Capacity {
            l2: l2.l2_total - 1,
            ..tight
        };
        assert!(matches!(
            plan(&Shape::from_config(&c).unwrap(), &small),
            Err(PlanError::NoFit {
                memory: Memory::L2,
                ..
            })
        ));
        // Map in L1: the cost map after the table in L1.
        c.map_placement = MapPlacement::L1.code();
        let l1 = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap();
        assert_eq!(l1.l2_cost_map.len, 0);
        assert_eq!(l1.l1_cost_map.offset, l1.table.offset + 256);
        assert_eq!(l1.l1_total, l1.l1_cost_map.offset + 5001);
        c.map_placement = MapPlacement::L2.code();
        c.variant = variant_code(Variant::Fp32);
        let f32map = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap();
        assert_eq!(f32map.table.len, 1025);
        assert_eq!(f32map.l1_cost_map.len, 5001);
        c.obs_model = 2;
        assert!(Shape::from_config(&c).is_err());
        c.obs_model = 0;
        c.recovery_fast = 1.5;
        assert_eq!(
            Shape::from_config(&c),
            Err(PlanError::Config(Field::Recovery))
        );
        c.recovery_fast = 0.1;
        c.recovery_slow = 0.001;
        assert!(Shape::from_config(&c).unwrap().recovery);
    }

    const CAP: Capacity = Capacity {
        l1: 120 * 1024,
        l2: 1280 * 1024,
    };

    #[test]
    fn sizes_follow_the_tables() {
        let c = config(
            1000,
            Variant::Fp16Qm,
            ParticlePlacement::L1,
            MapPlacement::L1,
        );
        let l = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap();
        assert_eq!(l.stride, 2000);
        assert_eq!(l.l1_particles[1].offset, 8000);
        assert_eq!(l.l1_map.len, 5001);
        assert_eq!(l.l2_particles[1].len, 0);
        assert_eq!(l.prefix.len, 4 * 64);
        assert_eq!(l.pose_sums.len, 20 * 63);
        assert_eq!(l.steps_out.len, 240);
        assert_eq!(l.beam_stride, 136);
        assert_eq!(l.l1_total, l.grid_beams.offset + 8 * 136);
        let aos = Config { layout: 1, ..c };
        let la = plan(&Shape::from_config(&aos).unwrap(), &CAP).unwrap();
        assert_eq!((la.stride, la.set_bytes), (8, 8000));
        assert_eq!(la.l1_particles[1].offset, 8000);
        assert_eq!(la.l1_total, l.l1_total);
        assert_eq!(
            Shape::from_config(&Config { layout: 2, ..c }),
            Err(PlanError::Config(Field::Layout))
        );
        let s = config(
            1000,
            Variant::Fp32,
            ParticlePlacement::L2Streamed,
            MapPlacement::L2,
        );
        let l = plan(&Shape::from_config(&s).unwrap(), &CAP).unwrap();
        assert_eq!((l.chunk_bytes, l.chunks.len), (1024, 16 * 1024));
        assert_eq!(l.draw_chunks.offset, l.chunks.offset + 16 * 1024);
        assert_eq!(l.draw_chunks.len, 16 * 1024);
        assert_eq!(l.prefix.offset, l.draw_chunks.offset + 16 * 1024);
        assert_eq!(l.l2_particles[1].offset, 16000);
        assert_eq!(l.l1_particles[0].len, 0);
        assert_eq!(l.l2_map.len, 20004);
        // Every span is 8-byte aligned and within its total.
        for sp in [l.l2_map, l.steps_in, l.beams, l.steps_out] {
            assert_eq!(sp.offset % 8, 0);
            assert!(sp.offset + sp.len <= l.l2_total);
        }
    }

    #[test]
    fn refusals_report_the_numbers() {
        let c = config(
            16384,
            Variant::Fp32,
            ParticlePlacement::L1,
            MapPlacement::L2,
        );
        let e = plan(&Shape::from_config(&c).unwrap(), &CAP).unwrap_err();
        let PlanError::NoFit {
            memory: Memory::L1,
            needed,
            available,
        } = e
        else {
            panic!("{e:?}");
        };
        assert!(needed > 512 * 1024 && available == CAP.l1);
        assert_eq!(e.to_output().0, status::NO_FIT_L1);
        let mut big = config(64, Variant::Fp32, ParticlePlacement::L2, MapPlacement::L2);
        big.map_width = 1000;
        big.map_height = 1000;
        let e = plan(&Shape::from_config(&big).unwrap(), &CAP).unwrap_err();
        assert!(
            matches!(
                e,
                PlanError::NoFit {
                    memory: Memory::L2,
                    ..
                }
            ),
            "{e:?}"
        );
        let mut bad = c;
        bad.cores = 9;
        assert_eq!(
            Shape::from_config(&bad),
            Err(PlanError::Config(Field::Cores))
        );
        bad = c;
        bad.particle_placement = 2;
        bad.chunk = 0;
        assert_eq!(
            Shape::from_config(&bad),
            Err(PlanError::Config(Field::Chunk))
        );
        for f in [0.5, f32::NAN, f32::INFINITY] {
            bad = c;
            bad.anneal_factor = f;
            assert_eq!(
                Shape::from_config(&bad),
                Err(PlanError::Config(Field::Anneal))
            );
        }
        bad = c;
        bad.resolution = 0.0;
        assert_eq!(
            Shape::from_config(&bad),
            Err(PlanError::Map(MapError::BadResolution))
        );
        bad = c;
        bad.steps = u32::MAX;
        let e = plan(&Shape::from_config(&bad).unwrap(), &CAP).unwrap_err();
        assert_eq!(e.to_output(), (status::NO_FIT_L2, 0, u32::MAX, CAP.l2));
    }
}
