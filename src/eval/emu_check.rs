//! `mclsim localize --engine emu`: the same localization run on the emulated GAP9 cluster (the
//! MCL firmware on 8 workers), checked bit for bit against the native run that `localize`
//! reports: every update's pose, and the final particles against the host kernels.

use super::runner::{initial_particles, run, updates, RunConfig, World};
use crate::mcl::{run_emulated, run_native, Inputs, MapInput, RunConfig as McRun, StepData};
use crate::scenario::sequence::Sequence;
use anyhow::{anyhow, bail, Result};
use kernels::map::OccupancyGrid;
use mailbox::{MapPlacement, ParticlePlacement};

/// What the check compared.
#[derive(Clone, Debug, PartialEq)]
pub struct EmuCheck {
    pub updates: usize,
    pub particles: usize,
    /// Emulated cycles of the whole run (the cluster's clock).
    pub cycles: u64,
}

/// Run `seq` with `cfg` natively and on the emulator (8 workers); fail on the first difference.
pub fn check(world: &World, seq: &Sequence, cfg: &RunConfig) -> Result<EmuCheck> {
    let grid = OccupancyGrid::new(world.map.geometry, &world.map.cells)
        .map_err(|e| anyhow!("map: {e:?}"))?;
    let map = MapInput::from_grid(&grid, cfg.params.r_max, cfg.variant)
        .map_err(|e| anyhow!("map: {e:?}"))?;
    let steps: Vec<StepData> = updates(seq, cfg)
        .into_iter()
        .map(|(increment, beams)| StepData { increment, beams })
        .collect();
    if steps.is_empty() {
        bail!("the sequence has no filter update (the drone never moved past the gate)");
    }
    let inputs = Inputs {
        map,
        particles: initial_particles(world, seq, cfg),
        steps,
    };
    // The native runner keys update k (from 1) with Rng::new(seed).step(k).
    let mut mc = McRun {
        seed: cfg.seed,
        first_step: 1,
        noise: cfg.params.sigma_odom,
        sigma_obs: cfg.params.sigma_obs,
        anneal: cfg.params.anneal,
        particles_at: if cfg.particles <= 1024 {
            ParticlePlacement::L1
        } else {
            ParticlePlacement::L2
        },
        map_at: MapPlacement::L2,
        ..McRun::new(cfg.variant, 8)
    };
    let emu = match run_emulated(&mc, &inputs) {
        Err(crate::mcl::RunError::Plan(_)) if mc.particles_at == ParticlePlacement::L1 => {
            mc.particles_at = ParticlePlacement::L2;
            run_emulated(&mc, &inputs)
        }
        r => r,
    }
    .map_err(|e| anyhow!("emulated run: {e}"))?;
    let native = run_native(&mc, &inputs).map_err(|e| anyhow!("native run: {e}"))?;
    let bits = |p: &kernels::particles::Pose| [p.x, p.y, p.yaw].map(f32::to_bits);
    for (k, (e, n)) in emu.steps.iter().zip(&native.steps).enumerate() {
        if e.pose.map(|p| bits(&p)) != n.pose.map(|p| bits(&p)) {
            bail!(
                "update {k}: emulated pose {:?} differs from native {:?}",
                e.pose,
                n.pose
            );
        }
    }
    for (i, (e, n)) in emu.particles.iter().zip(&native.particles).enumerate() {
        let b = |p: &kernels::particles::Particle| (bits(&p.pose), p.w.to_bits());
        if b(e) != b(n) {
            bail!("particle {i} differs after the run: emulated {e:?}, native {n:?}");
        }
    }
    // The localization runner (what `localize` reports) ends on the same estimate.
    let trace = run(world, seq, cfg);
    let last_native = trace.estimate.iter().rev().flatten().next().map(bits);
    let last_emu = emu
        .steps
        .iter()
        .rev()
        .find_map(|s| s.pose)
        .map(|p| bits(&p));
    if last_native != last_emu {
        bail!("the localization runner's last estimate differs from the emulated run's");
    }
    Ok(EmuCheck {
        updates: emu.steps.len(),
        particles: cfg.particles,
        cycles: emu.outcome.cycles(),
    })
}
