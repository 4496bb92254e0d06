//! What a filter run takes and gives, wherever it runs (emulated firmware or host kernels): the
//! configuration, the map, the initial particles, the per-update odometry and beams, and the
//! per-update outputs.

use emulator::isa::profile::Isa;
use kernels::driver::DrawSplit;
use kernels::edt::{distance_transform, scratch_len};
use kernels::map::{DistanceMap, GridGeometry, MapError, OccupancyGrid};
use kernels::motion::{MotionNoise, OdomIncrement};
use kernels::observation::Beam;
use kernels::particles::{Particle, Pose};
use kernels::robust::ObsModel;
use kernels::variant::Variant;
use mailbox::layout::{draw_code, obs_model_code, variant_code};
use mailbox::plan::{plan, Capacity, Layout, PlanError, Shape};
use mailbox::{MapPlacement, ParticleLayout, ParticlePlacement, VERSION};

/// Particles per DMA chunk unless configured otherwise.
pub const DEFAULT_CHUNK: u32 = 64;

/// How to run the filter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunConfig {
    /// The instruction set: which build of the firmware runs, decoded in which profile
    /// ([`crate::firmware::elf`]; the native path ignores it).
    pub isa: Isa,
    /// Precision variant.
    pub variant: Variant,
    /// Worker cores (1..=8).
    pub cores: u32,
    /// Where the particles live.
    pub particles_at: ParticlePlacement,
    /// Where the map lives.
    pub map_at: MapPlacement,
    /// How the particle sets are laid out (SoA or AoS).
    pub layout: ParticleLayout,
    /// How resampling is split among the workers.
    pub draw: DrawSplit,
    /// Particles per DMA chunk (streamed placement).
    pub chunk: u32,
    /// Seed of the random numbers.
    pub seed: u32,
    /// Random key of the first update.
    pub first_step: u32,
    /// Odometry noise.
    pub noise: MotionNoise,
    /// Observation sigma, metres.
    pub sigma_obs: f32,
    /// sigma_obs schedule of the first updates.
    pub anneal: kernels::params::Anneal,
    /// The per-beam likelihood (Eq. 1 or the robust mixture).
    pub obs_model: ObsModel,
    /// Augmented-MCL recovery (off during annealing: `kernels::recovery`).
    pub recovery: kernels::recovery::Recovery,
}

impl RunConfig {
    /// A configuration with the paper's parameters, everything in L1, the default particle
    /// layout, resampling split by destination, the corev firmware.
    pub fn new(variant: Variant, cores: u32) -> Self {
        let p = kernels::params::MclParams::default();
        RunConfig {
            isa: Isa::Corev,
            variant,
            cores,
            particles_at: ParticlePlacement::L1,
            map_at: MapPlacement::L1,
            layout: ParticleLayout::default(),
            draw: DrawSplit::ByDestination,
            chunk: DEFAULT_CHUNK,
            seed: 1,
            first_step: 0,
            noise: p.sigma_odom,
            sigma_obs: p.sigma_obs,
            anneal: p.anneal,
            obs_model: p.obs_model,
            recovery: p.recovery,
        }
    }

    /// The mailbox configuration of this run on `inputs`.
    pub fn mailbox_config(&self, inputs: &Inputs) -> mailbox::Config {
        self.mailbox_config_for(
            inputs.particles.len() as u32,
            inputs.steps.len() as u32,
            inputs.max_beams(),
            &inputs.map.geometry,
            inputs.map.r_max,
        )
    }

    /// The mailbox configuration of this run for `particles` particles, `steps` updates of at
    /// most `max_beams` beams and a map of geometry `g` truncated at `r_max`: what the host
    /// writes, from the sizes alone (the memory planner's query).
    pub fn mailbox_config_for(
        &self,
        particles: u32,
        steps: u32,
        max_beams: u32,
        g: &GridGeometry,
        r_max: f32,
    ) -> mailbox::Config {
        mailbox::Config {
            host_version: VERSION,
            particles,
            cores: self.cores,
            variant: variant_code(self.variant),
            particle_placement: self.particles_at.code(),
            map_placement: self.map_at.code(),
            draw: draw_code(self.draw),
            chunk: self.chunk,
            steps,
            first_step: self.first_step,
            seed: self.seed,
            max_beams,
            sigma_forward: self.noise.sigma_forward,
            sigma_lateral: self.noise.sigma_lateral,
            sigma_rotation: self.noise.sigma_rotation,
            sigma_obs: self.sigma_obs,
            r_max,
            map_width: g.width,
            map_height: g.height,
            resolution: g.resolution,
            origin_x: g.origin_x,
            origin_y: g.origin_y,
            layout: self.layout.code(),
            anneal_factor: self.anneal.factor,
            anneal_updates: self.anneal.updates,
            obs_model: obs_model_code(matches!(self.obs_model, ObsModel::Robust(_))),
            rand_density: match self.obs_model {
                ObsModel::Gaussian => 0.0,
                ObsModel::Robust(p) => p.rand_density(),
            },
            recovery_slow: self.recovery.alpha_slow,
            recovery_fast: self.recovery.alpha_fast,
        }
    }

    /// The memory plan of this run on `inputs` in arenas of `cap` (the footprint check).
    pub fn plan(&self, inputs: &Inputs, cap: &Capacity) -> Result<Layout, PlanError> {
        plan(&Shape::from_config(&self.mailbox_config(inputs))?, cap)
    }
}

/// Distance-map cells in the variant's cell type.
#[derive(Clone, Debug, PartialEq)]
pub enum DistanceCells {
    /// f32 metres (fp32).
    F32(Vec<f32>),
    /// u8 quantized over [0, r_max] (fp32qm, fp16qm).
    U8(Vec<u8>),
}

/// The map as the firmware consumes it: geometry, truncation and the distance cells (grid then
/// the r_max sentinel).
#[derive(Clone, Debug, PartialEq)]
pub struct MapInput {
    /// Geometry.
    pub geometry: GridGeometry,
    /// Truncation distance, metres.
    pub r_max: f32,
    /// Cells.
    pub cells: DistanceCells,
}

impl MapInput {
    /// The distance map of an occupancy grid in the cell type of `variant`.
    pub fn from_grid(grid: &OccupancyGrid, r_max: f32, variant: Variant) -> Result<Self, MapError> {
        let g = *grid.geometry();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let len = DistanceMap::<f32>::storage_len(&g);
        let cells = match variant {
            Variant::Fp32 => {
                let mut c = vec![0f32; len];
                distance_transform(grid, r_max, &mut c, &mut scratch)?;
                DistanceCells::F32(c)
            }
            Variant::Fp32Qm | Variant::Fp16Qm => {
                let mut c = vec![0u8; len];
                distance_transform(grid, r_max, &mut c, &mut scratch)?;
                DistanceCells::U8(c)
            }
        };
        Ok(MapInput {
            geometry: g,
            r_max,
            cells,
        })
    }

    /// The cells as little-endian bytes.
    pub fn cell_bytes(&self) -> Vec<u8> {
        match &self.cells {
            DistanceCells::F32(c) => c.iter().flat_map(|v| v.to_le_bytes()).collect(),
            DistanceCells::U8(c) => c.clone(),
        }
    }

    /// True if the cells have the type of `variant`.
    pub fn suits(&self, variant: Variant) -> bool {
        matches!(
            (variant, &self.cells),
            (Variant::Fp32, DistanceCells::F32(_))
                | (Variant::Fp32Qm | Variant::Fp16Qm, DistanceCells::U8(_))
        )
    }
}

/// One update's inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct StepData {
    /// Odometry increment since the last update.
    pub increment: OdomIncrement,
    /// Valid beam end points in the drone frame.
    pub beams: Vec<Beam>,
}

/// Everything a run reads.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    /// The map.
    pub map: MapInput,
    /// The initial particles (rounded to the variant's storage type when stored).
    pub particles: Vec<Particle>,
    /// The updates.
    pub steps: Vec<StepData>,
}

impl Inputs {
    /// Beam slots per update: the largest beam count of any update.
    pub fn max_beams(&self) -> u32 {
        self.steps.iter().map(|s| s.beams.len()).max().unwrap_or(0) as u32
    }
}

/// One update's outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutput {
    /// The weighted mean pose before resampling (None if all weights were zero).
    pub pose: Option<Pose>,
    /// Total weight before resampling.
    pub total_weight: f32,
    /// The resampling plan was degenerate (identity copy).
    pub degenerate: bool,
    /// The recovery's injection probability (0: none injected; recovery off: always 0).
    pub p_inject: f32,
}
