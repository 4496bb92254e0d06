//! The robust observation model and the augmented-MCL recovery on the emulated cluster against
//! the host kernels: bit-identical particles, poses and total weights on the host (1 core, the
//! other resampling split), on 1 and 8 emulated workers, in L1 and streamed from L2, for every
//! variant, and with the gap9 build, with a fixed sigma (the firmware's cost map) and annealed
//! (its per-update tables); and both features change the result (the tests are not vacuous).
//! The recovery's injection probability of every update is compared too. The inputs are the profile scenario's with a collapse of the likelihood, as after a
//! kidnapping: in the first 4 updates every beam reads 5 cm (short beams that end near the
//! particles, where the distance map is small: mean likelihood near 50), from update 4 on the
//! scenario's beams, which almost no particle explains (mean likelihood near 1e-7).

use emulator::isa::profile::Isa;
use kernels::driver::DrawSplit;
use kernels::observation::Beam;
use kernels::params::{Anneal, ObsModel, Recovery};
use kernels::particles::Particle;
use kernels::variant::Variant;
use mailbox::{MapPlacement, ParticleLayout, ParticlePlacement};
use mclsim::mcl::{run_emulated, run_native, Inputs, RunConfig};
use mclsim::profile::{inputs, Case};

const STEPS: u32 = 8;

fn bits(p: &Particle) -> [u32; 4] {
    [p.pose.x, p.pose.y, p.pose.yaw, p.w].map(f32::to_bits)
}

/// The scenario with the collapse at update 4.
fn scenario(variant: Variant, n: u32) -> Inputs {
    let mut inp = inputs(&Case {
        particles: n,
        cores: 8,
        variant,
        placement: ParticlePlacement::L1,
        layout: ParticleLayout::Aos,
        steps: STEPS,
        beams: 16,
        obs_model: ObsModel::Gaussian,
    })
    .unwrap();
    for s in &mut inp.steps[..4] {
        for (j, b) in s.beams.iter_mut().enumerate() {
            *b = Beam::from_polar(0.0, 0.0, j as f32 * 0.4, 0.05);
        }
    }
    inp
}

fn config(variant: Variant, cores: u32, obs: ObsModel, recovery: Recovery) -> RunConfig {
    RunConfig {
        sigma_obs: 0.15,
        obs_model: obs,
        recovery,
        ..RunConfig::new(variant, cores)
    }
}

/// The first 3 updates annealed (the table form on the firmware), the rest at sigma_obs (the
/// cost map built before the first update).
const SOME_ANNEALED: Anneal = Anneal {
    factor: 3.0,
    updates: 3,
};

/// Every update annealed: the firmware builds no cost map.
const ALL_ANNEALED: Anneal = Anneal {
    factor: 3.0,
    updates: 2 * STEPS,
};

const FAST: Recovery = Recovery {
    alpha_slow: 0.01,
    alpha_fast: 0.5,
};

/// Emulated (this configuration) and native (1 core, the other split) agree bit for bit;
/// returns the final particles.
fn check(cfg: &RunConfig, inp: &Inputs) -> Vec<[u32; 4]> {
    let what = format!(
        "{} x{} {} {} {:?} recovery {:?} {:?}",
        cfg.variant.name(),
        cfg.cores,
        cfg.particles_at.name(),
        cfg.obs_model.name(),
        cfg.isa,
        cfg.recovery,
        cfg.anneal
    );
    let emu = run_emulated(cfg, inp).unwrap_or_else(|e| panic!("{what}: {e}"));
    // Every core's stack is 1 KiB (`mailbox::STACK_BYTES`) with no guard, so the deepest use
    // must keep a margin: 928 bytes leaves 96. Measured: 900 on fp16qm's workers in the annealed
    // (table) updates (904 in the gap9 build), 896 with the cost map streamed, 892 with Eq. 1
    // streamed.
    assert!(
        emu.stack_used.iter().all(|&s| s <= 928),
        "{what}: stack use near the 1 KiB limit: {:?}",
        emu.stack_used
    );
    let one = RunConfig {
        cores: 1,
        draw: match cfg.draw {
            DrawSplit::BySource => DrawSplit::ByDestination,
            DrawSplit::ByDestination => DrawSplit::BySource,
        },
        ..*cfg
    };
    let host = run_native(&one, inp).unwrap();
    assert_eq!(emu.steps.len(), host.steps.len(), "{what}");
    for (s, (a, b)) in emu.steps.iter().zip(&host.steps).enumerate() {
        let pose =
            |o: &mclsim::mcl::StepOutput| o.pose.map(|p| [p.x, p.y, p.yaw].map(f32::to_bits));
        assert_eq!(pose(a), pose(b), "{what}: update {s}");
        assert_eq!(
            a.total_weight.to_bits(),
            b.total_weight.to_bits(),
            "{what}: update {s}"
        );
        assert_eq!(
            a.p_inject.to_bits(),
            b.p_inject.to_bits(),
            "{what}: update {s}"
        );
    }
    let e: Vec<_> = emu.particles.iter().map(bits).collect();
    let h: Vec<_> = host.particles.iter().map(bits).collect();
    assert!(e == h, "{what}: final particles differ");
    if std::env::var("DEBUG_ROBUST").is_ok() {
        let t: Vec<f32> = host.steps.iter().map(|s| s.total_weight).collect();
        eprintln!("{what}: totals {t:?}");
    }
    e
}

#[test]
fn robust_model_and_recovery_are_bit_exact_on_1_and_8_cores_in_l1_and_streamed() {
    for variant in Variant::ALL {
        let inp = scenario(variant, 256);
        for placement in [ParticlePlacement::L1, ParticlePlacement::L2Streamed] {
            for cores in [1, 8] {
                let mut finals = Vec::new();
                for (obs, rec, anneal) in [
                    (ObsModel::Gaussian, Recovery::OFF, Anneal::OFF),
                    (ObsModel::ROBUST, Recovery::OFF, Anneal::OFF),
                    (ObsModel::ROBUST, FAST, Anneal::OFF),
                    (ObsModel::Gaussian, FAST, Anneal::OFF),
                    (ObsModel::ROBUST, FAST, SOME_ANNEALED),
                    (ObsModel::ROBUST, Recovery::OFF, ALL_ANNEALED),
                ] {
                    let cfg = RunConfig {
                        particles_at: placement,
                        chunk: 24,
                        anneal,
                        ..config(variant, cores, obs, rec)
                    };
                    finals.push(check(&cfg, &inp));
                }
                // Each feature changes the particles: the robust model weighs otherwise, and
                // the kidnap makes the recovery inject.
                let v = variant.name();
                assert!(finals[0] != finals[1], "{v}: robust = gaussian");
                assert!(finals[1] != finals[2], "{v}: no injection (robust)");
                assert!(finals[0] != finals[3], "{v}: no injection (gaussian)");
                // Annealing changes the particles: its updates weigh through their own tables.
                assert!(finals[2] != finals[4], "{v}: annealing = fixed sigma");
                assert!(finals[1] != finals[5], "{v}: annealing = fixed sigma");
            }
        }
    }
}

#[test]
fn the_gap9_build_runs_the_robust_model_and_recovery_with_the_same_bits() {
    for variant in Variant::ALL {
        let inp = scenario(variant, 128);
        let corev = RunConfig {
            anneal: SOME_ANNEALED,
            ..config(variant, 8, ObsModel::ROBUST, FAST)
        };
        let a = check(&corev, &inp);
        let b = check(
            &RunConfig {
                isa: Isa::Gap9,
                ..corev
            },
            &inp,
        );
        assert_eq!(a, b, "{}: gap9 vs corev", variant.name());
    }
}

/// With the map in L2 the cost map goes in L1 when it fits there, else in L2 (`mailbox::plan`):
/// both placements give the host's bits, annealed and not.
#[test]
fn the_cost_map_in_l1_or_l2_with_the_map_in_l2_gives_the_same_bits() {
    let cap = mclsim::mcl::capacity().unwrap();
    let layout = |cfg: &RunConfig, n: u32| {
        let m = cfg.mailbox_config_for(n, STEPS, 16, &mclsim::profile::geometry(), 1.5);
        mailbox::plan::plan(&mailbox::plan::Shape::from_config(&m).unwrap(), &cap)
    };
    let base = RunConfig {
        map_at: MapPlacement::L2,
        anneal: SOME_ANNEALED,
        ..config(Variant::Fp32, 8, ObsModel::ROBUST, FAST)
    };
    // The fewest particles (in L1) that leave no room for the cost map in L1.
    let crowded = (128..=8192)
        .step_by(16)
        .find(|&n| layout(&base, n).is_ok_and(|l| l.l2_cost_map.len > 0))
        .unwrap();
    let roomy = layout(&base, 256).unwrap();
    assert!(roomy.l1_cost_map.len > 0 && roomy.l2_cost_map.len == 0);
    for n in [256, crowded] {
        check(&base, &scenario(Variant::Fp32, n));
    }
}

/// Recovery off is the filter without it, bit for bit (the default configuration).
#[test]
fn recovery_off_and_the_gaussian_model_are_todays_defaults() {
    let c = RunConfig::new(Variant::Fp32, 8);
    assert_eq!(c.obs_model, ObsModel::Gaussian);
    assert_eq!(c.recovery, Recovery::OFF);
    let m = c.mailbox_config_for(64, 1, 16, &mclsim::profile::geometry(), 1.5);
    assert_eq!(
        (m.obs_model, m.recovery_slow, m.recovery_fast),
        (0, 0.0, 0.0)
    );
}
