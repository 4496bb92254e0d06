//! The host-native reference of a firmware run: the same updates with `kernels::driver` on the
//! host, with the same keys (`Rng::new(seed).step(first_step + s)`), the same beams in grid
//! units, the same cores and resampling split. The kernels are partition-invariant and
//! bit-exact across host and target, so an emulated run must give these particles and poses
//! bit for bit.

use kernels::driver::{run_step, StepInput, StepScratch};
use kernels::map::DistanceMap;
use kernels::observation::{to_grid_beams, GridBeam};
use kernels::particles::{
    AosBuffers, AosMut, DoubleBuffer, Particle, ParticleRead, ParticleWrite, Record, SoaBuffers,
    SoaMut,
};
use kernels::partition::block_count;
use kernels::pose::PoseSums;
use kernels::recovery::Averages;
use kernels::rng::Rng;
use kernels::robust::{likelihood, CostMap, MAX_TABLE_LEN};
use kernels::variant::{Fp16Qm, Fp32, Fp32Qm, Variant, VariantTypes};
use mailbox::ParticleLayout;

use super::inputs::{DistanceCells, Inputs, RunConfig, StepOutput};
use super::RunError;

/// What the reference computes.
#[derive(Clone, Debug, PartialEq)]
pub struct NativeRun {
    /// Per-update outputs.
    pub steps: Vec<StepOutput>,
    /// The final particles (the front set after the last update), as f32 values.
    pub particles: Vec<Particle>,
}

/// Run the updates of `inputs` with the kernels on the host.
pub fn run_native(config: &RunConfig, inputs: &Inputs) -> Result<NativeRun, RunError> {
    match (config.variant, &inputs.map.cells) {
        (Variant::Fp32, DistanceCells::F32(c)) => native::<Fp32>(config, inputs, c),
        (Variant::Fp32Qm, DistanceCells::U8(c)) => native::<Fp32Qm>(config, inputs, c),
        (Variant::Fp16Qm, DistanceCells::U8(c)) => native::<Fp16Qm>(config, inputs, c),
        _ => Err(RunError::Input(format!(
            "the map's cells are not those of {}",
            config.variant.name()
        ))),
    }
}

fn native<V: VariantTypes>(
    config: &RunConfig,
    inputs: &Inputs,
    cells: &[V::Cell],
) -> Result<NativeRun, RunError> {
    let n = inputs.particles.len();
    match config.layout {
        ParticleLayout::Soa => {
            let mut a: [Vec<V::State>; 4] = std::array::from_fn(|_| vec![V::State::default(); n]);
            let mut b: [Vec<V::State>; 4] = std::array::from_fn(|_| vec![V::State::default(); n]);
            {
                let [x, y, t, w] = &mut a;
                let mut init = SoaMut::new(x, y, t, w);
                for (i, p) in inputs.particles.iter().enumerate() {
                    init.set(i, *p);
                }
            }
            let [a0, a1, a2, a3] = &mut a;
            let [b0, b1, b2, b3] = &mut b;
            let mut bufs = SoaBuffers::new([a0, a1, a2, a3], [b0, b1, b2, b3]);
            steps::<V, _>(config, inputs, cells, &mut bufs)
        }
        ParticleLayout::Aos => {
            let mut a = vec![Record::<V::State>::default(); n];
            let mut b = a.clone();
            let mut init = AosMut(&mut a);
            for (i, p) in inputs.particles.iter().enumerate() {
                init.set(i, *p);
            }
            let mut bufs = AosBuffers::new(&mut a, &mut b);
            steps::<V, _>(config, inputs, cells, &mut bufs)
        }
    }
}

fn steps<V: VariantTypes, B: DoubleBuffer>(
    config: &RunConfig,
    inputs: &Inputs,
    cells: &[V::Cell],
    bufs: &mut B,
) -> Result<NativeRun, RunError> {
    let n = inputs.particles.len();
    let map = DistanceMap::from_cells(inputs.map.geometry, inputs.map.r_max, cells)
        .map_err(|e| RunError::Input(format!("bad map: {e:?}")))?;
    let rng = Rng::new(config.seed);
    let nb = block_count(n);
    let mut prefix = vec![0f32; nb + 1];
    let mut pose = vec![PoseSums::default(); nb];
    let mut steps = Vec::with_capacity(inputs.steps.len());
    let (mut table, mut table_sigma) = (vec![0u8; MAX_TABLE_LEN], f32::NAN);
    let mut costs = vec![0u8; CostMap::storage_len(map.geometry())];
    let mut averages = Averages::default();
    for (s, step) in inputs.steps.iter().enumerate() {
        let mut grid = vec![GridBeam::default(); step.beams.len()];
        to_grid_beams(&step.beams, &map, &mut grid);
        let key = config.first_step.wrapping_add(s as u32);
        let sigma = config.anneal.sigma(config.sigma_obs, key);
        let model = likelihood(
            &config.obs_model,
            sigma,
            &map,
            &mut table,
            &mut costs,
            &mut table_sigma,
        );
        let input = StepInput {
            map: &map,
            model,
            beams: &grid,
            increment: step.increment,
            noise: config.noise,
            rng: rng.step(key),
            recovery: config.recovery.at(&config.anneal, key),
            averages,
        };
        let mut scratch = StepScratch {
            prefix: &mut prefix,
            pose: &mut pose,
        };
        let r = run_step(
            bufs,
            &input,
            config.cores as usize,
            config.draw,
            &mut scratch,
        );
        averages = r.averages;
        steps.push(StepOutput {
            pose: r.pose,
            total_weight: r.plan.total,
            degenerate: r.plan.degenerate,
            p_inject: r.p_inject,
        });
    }
    let front = bufs.front();
    Ok(NativeRun {
        steps,
        particles: (0..n).map(|i| front.get(i)).collect(),
    })
}
