//! `mclsim localize --engine emu`: the same localization run on the emulated GAP9 cluster (the
//! MCL firmware on 8 workers), checked bit for bit against the native run that `localize`
//! reports: every update's pose, total weight and recovery injection probability, and the final
//! particles against the host kernels. Values compare by their bits, except that any NaN equals
//! any NaN: the RISC-V cluster returns the canonical NaN (0x7fc00000) where the host's x86 FPU
//! returns its default NaN (0xffc00000), so their bits differ for the same computation.

use super::runner::{initial_particles, run, updates, RunConfig, World};
use crate::mcl::{run_emulated, run_native, Inputs, MapInput, RunConfig as McRun, StepData};
use crate::scenario::sequence::Sequence;
use anyhow::{anyhow, bail, Result};
use kernels::map::OccupancyGrid;
use kernels::particles::Pose;
use mailbox::{MapPlacement, ParticlePlacement};

/// The bits of `x` for comparison, every NaN mapped to the canonical NaN (see the module doc).
pub fn same_bits(x: f32) -> u32 {
    if x.is_nan() {
        f32::NAN.to_bits()
    } else {
        x.to_bits()
    }
}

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
    if seq.frames.len() < 2 {
        bail!(
            "{}: {} frame(s): no odometry increment, so no filter update to run",
            seq.name,
            seq.frames.len()
        );
    }
    if steps.is_empty() {
        bail!(
            "{}: no filter update in {} frames ({:.1} s): the odometry never moves more than {} m or turns more than {} rad from its first pose (the update gate)",
            seq.name,
            seq.frames.len(),
            seq.duration(),
            cfg.params.d_xy,
            cfg.params.d_theta
        );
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
        obs_model: cfg.params.obs_model,
        recovery: cfg.params.recovery,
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
    let bits = |p: &Pose| [p.x, p.y, p.yaw].map(same_bits);
    let hex = |p: &Option<Pose>| p.map(|p| [p.x, p.y, p.yaw].map(f32::to_bits));
    for (k, (e, n)) in emu.steps.iter().zip(&native.steps).enumerate() {
        if e.pose.map(|p| bits(&p)) != n.pose.map(|p| bits(&p)) {
            bail!(
                "update {k}: emulated pose {:?} (bits {:x?}) differs from native {:?} (bits {:x?})",
                e.pose,
                hex(&e.pose),
                n.pose,
                hex(&n.pose)
            );
        }
        let scalars = |o: &crate::mcl::StepOutput| [o.total_weight, o.p_inject].map(same_bits);
        if scalars(e) != scalars(n) {
            bail!(
                "update {k}: emulated total weight {} and p_inject {} differ from native {} and {}",
                e.total_weight,
                e.p_inject,
                n.total_weight,
                n.p_inject
            );
        }
    }
    for (i, (e, n)) in emu.particles.iter().zip(&native.particles).enumerate() {
        let b = |p: &kernels::particles::Particle| (bits(&p.pose), same_bits(p.w));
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
