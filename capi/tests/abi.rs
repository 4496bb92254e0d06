//! The C ABI gives the same bits as `kernels::driver`: three updates of a small scenario run
//! through the `extern "C"` functions as 8 cores would call them (in turn, on the host), for
//! every variant, both layouts and both draw splits, against `driver::run_step` on the same
//! inputs; and five updates with the robust observation model (its table built through the C
//! functions, split among the cores) and recovery on. And the boundary checks: null pointers,
//! bad ranges, bad lengths, bad layout.

use core::ptr::{null, null_mut};

use kernels::driver::{run_step, DrawSplit, StepInput, StepScratch};
use kernels::fp16::F16;
use kernels::map::{DistanceCell, DistanceMap};
use kernels::motion::{MotionNoise, OdomIncrement};
use kernels::observation::{to_grid_beams, GridBeam, ObservationModel};
use kernels::particles::{AosBuffers, DoubleBuffer, ParticleRead, Real};
use kernels::partition::block_count;
use kernels::pose::PoseSums;
use kernels::recovery::{Averages, Recovery};
use kernels::rng::Rng;
use kernels::robust::{
    cost_map_fill, fill, CostMap, Likelihood, RobustParams, TableModel, TableSpec,
};
use mclsim_kernels_capi::*;

mod common;
use common::*;

/// The per-variant C functions.
struct Abi<S, M> {
    motion: unsafe extern "C" fn(
        *const S,
        u32,
        u32,
        *const MclOdomIncrement,
        *const MclMotionNoise,
        MclRngKey,
    ) -> i32,
    observation: unsafe extern "C" fn(
        *const S,
        u32,
        u32,
        *const M,
        *const MclGridBeam,
        u32,
        *const MclObservationModel,
    ) -> i32,
    block_sums: unsafe extern "C" fn(*const S, u32, u32, *mut f32, u32) -> i32,
    by_destination:
        unsafe extern "C" fn(*const S, *const S, *const MclPlan, *const f32, u32, u32, u32) -> i32,
    by_source:
        unsafe extern "C" fn(*const S, *const S, *const MclPlan, *const f32, u32, u32, u32) -> i32,
    pose_sums: unsafe extern "C" fn(*const S, u32, u32, *mut MclPoseSums, u32) -> i32,
    observation_robust: unsafe extern "C" fn(
        *const S,
        u32,
        u32,
        *const M,
        *const MclGridBeam,
        u32,
        *const MclRobustCostMap,
    ) -> i32,
    cost_map_fill:
        unsafe extern "C" fn(*const MclRobustTableModel, *const M, u32, u32, *mut u8, u32) -> i32,
    table_spec: unsafe extern "C" fn(f32, f32, *const M, *mut MclRobustTableSpec) -> i32,
    table_fill: unsafe extern "C" fn(*const MclRobustTableSpec, u32, u32, *mut u8, u32) -> i32,
    table_len: u32,
    inject: unsafe extern "C" fn(*const S, u32, u32, f32, MclRngKey, *const M) -> i32,
}

/// The observation model of a run: Eq. 1 with recovery off, or the robust model's table (sigma
/// [`ROBUST_SIGMA`], the default mixture) with recovery [`ALPHAS`].
#[derive(Clone, Copy)]
enum Model {
    Gaussian(MclObservationModel),
    Robust,
}

const ROBUST_SIGMA: f32 = 0.35;
/// The odometry of update 4 of the robust runs: a jump the beams do not follow (a kidnapping),
/// so the mean weight falls and the recovery injects.
const KIDNAP: OdomIncrement = OdomIncrement {
    forward: 0.1,
    lateral: 0.5,
    rotation: 1.0,
};
/// alpha_fast large enough that the fall injects at once.
const ALPHAS: MclRecovery = MclRecovery {
    alpha_slow: 0.001,
    alpha_fast: 0.5,
};

/// Three updates (five with the robust model) through the ABI and through the driver; every
/// particle and pose, the robust table, p_inject and the averages bit-equal.
#[allow(clippy::too_many_arguments)]
fn check<E: Real, C: DistanceCell, M>(
    abi: &Abi<<Store<E> as Sets<E>>::C, M>,
    cmap: &M,
    map: &DistanceMap<'_, C>,
    model: Model,
    layout: u32,
    split: DrawSplit,
) where
    Store<E>: Sets<E>,
{
    // The robust model's table: the kernels' whole fill, and the C fill split among the cores.
    let density = mcl_robust_rand_density(mcl_robust_params_default());
    assert_eq!(density, RobustParams::default().rand_density());
    let spec = TableSpec::new(ROBUST_SIGMA, density, map);
    let mut table = vec![0u8; C::TABLE_LEN];
    fill::<C>(&spec, 0, &mut table);
    let mut cspec = MclRobustTableSpec::default();
    let mut ctable = vec![0u8; abi.table_len as usize];
    unsafe {
        assert_eq!((abi.table_spec)(ROBUST_SIGMA, density, cmap, &mut cspec), 0);
        for k in 0..CORES {
            let t = mcl_core_share(abi.table_len, k, CORES);
            let st = (abi.table_fill)(&cspec, t.start, t.end, ctable.as_mut_ptr(), abi.table_len);
            assert_eq!(st, 0);
        }
    }
    assert_eq!(cspec, MclRobustTableSpec::from(spec));
    assert_eq!(ctable, table);
    let cmodel = MclRobustTableModel {
        table: ctable.as_ptr(),
        table_len: abi.table_len,
        lo: cspec.lo,
        nats_per_unit: cspec.nats_per_unit,
    };
    // Its cost map: the kernels' whole fill, and the C fill split among the cores.
    let n_cells = CostMap::storage_len(map.geometry());
    let mut costs = vec![0u8; n_cells];
    cost_map_fill(&TableModel::new(&table, &spec), map, 0, &mut costs);
    let mut ccosts = vec![0u8; n_cells];
    unsafe {
        for k in 0..CORES {
            let c = mcl_core_share(n_cells as u32, k, CORES);
            let st = (abi.cost_map_fill)(
                &cmodel,
                cmap,
                c.start,
                c.end,
                ccosts.as_mut_ptr(),
                n_cells as u32,
            );
            assert_eq!(st, 0);
        }
    }
    assert_eq!(ccosts, costs);
    let ccost_map = MclRobustCostMap {
        cells: ccosts.as_ptr(),
        cells_len: n_cells as u32,
        nats_per_unit: cspec.nats_per_unit,
    };
    let cost_map = CostMap::of(map, &costs, &spec).unwrap();
    let (crecovery, updates) = match model {
        Model::Gaussian(_) => (MclRecovery::default(), 3),
        Model::Robust => (ALPHAS, 5),
    };
    let recovery = Recovery {
        alpha_slow: crecovery.alpha_slow,
        alpha_fast: crecovery.alpha_fast,
    };
    let (mut averages, mut caverages) = (Averages::default(), MclAverages::default());
    let mut injecting = 0;
    let init = initial::<E>();
    let mut store = Store::new(&init);
    let (mut ra, mut rb) = (init.clone(), init.clone());
    let mut bufs = AosBuffers::new(&mut ra, &mut rb);
    let metres = beams();
    let mut grid_beams = vec![GridBeam::default(); metres.len()];
    to_grid_beams(&metres, map, &mut grid_beams);
    let mut cbeams = vec![MclGridBeam::default(); metres.len()];
    assert_eq!(
        unsafe {
            mcl_to_grid_beams(
                metres.as_ptr().cast(),
                metres.len() as u32,
                map.geometry().resolution,
                cbeams.as_mut_ptr(),
            )
        },
        MCL_OK
    );
    for (a, b) in cbeams.iter().zip(&grid_beams) {
        assert_eq!(
            (a.x.to_bits(), a.y.to_bits()),
            (b.x.to_bits(), b.y.to_bits())
        );
    }
    let nb = block_count(N);
    let mut front = 0usize;
    for step in 1..=updates {
        // The driver.
        let rng = Rng::new(SEED).step(step);
        let increment = if step == 4 { KIDNAP } else { INC };
        let input = StepInput {
            map,
            model: match model {
                Model::Gaussian(m) => ObservationModel {
                    sigma_obs: m.sigma_obs,
                    scale: m.scale,
                }
                .into(),
                Model::Robust => Likelihood::Robust(cost_map),
            },
            beams: &grid_beams,
            increment,
            noise: MotionNoise::default(),
            rng,
            recovery,
            averages,
        };
        let (mut prefix, mut pose) = (vec![0.0; nb + 1], vec![PoseSums::default(); nb]);
        let mut scratch = StepScratch {
            prefix: &mut prefix,
            pose: &mut pose,
        };
        let report = run_step(&mut bufs, &input, CORES as usize, split, &mut scratch);
        averages = report.averages;
        // The C ABI, core by core, phase by phase.
        let key = MclRngKey { seed: SEED, step };
        let inc = MclOdomIncrement {
            forward: increment.forward,
            lateral: increment.lateral,
            rotation: increment.rotation,
        };
        let noise = MclMotionNoise {
            sigma_forward: 0.1,
            sigma_lateral: 0.1,
            sigma_rotation: 0.1,
        };
        let f = store.view(front, layout);
        let b = store.view(1 - front, layout);
        let mut cprefix = vec![0.0f32; nb + 1];
        let mut csums = vec![MclPoseSums::default(); nb];
        let mut plan = MclPlan::default();
        unsafe {
            for k in 0..CORES {
                let r = mcl_core_particles(N as u32, k, CORES);
                assert_eq!((abi.motion)(&f, r.start, r.end, &inc, &noise, key), 0);
            }
            for k in 0..CORES {
                let r = mcl_core_particles(N as u32, k, CORES);
                let (bp, n_beams) = (cbeams.as_ptr(), cbeams.len() as u32);
                let st = match &model {
                    Model::Gaussian(m) => {
                        (abi.observation)(&f, r.start, r.end, cmap, bp, n_beams, m)
                    }
                    Model::Robust => {
                        (abi.observation_robust)(&f, r.start, r.end, cmap, bp, n_beams, &ccost_map)
                    }
                };
                assert_eq!(st, 0);
            }
            for k in 0..CORES {
                let bl = mcl_core_blocks(nb as u32, k, CORES);
                let st =
                    (abi.block_sums)(&f, bl.start, bl.end, cprefix.as_mut_ptr(), nb as u32 + 1);
                assert_eq!(st, 0);
                let st = (abi.pose_sums)(&f, bl.start, bl.end, csums.as_mut_ptr(), nb as u32);
                assert_eq!(st, 0);
            }
            let len = nb as u32 + 1;
            assert_eq!(
                mcl_resampling_plan(cprefix.as_mut_ptr(), len, N as u32, key, &mut plan),
                0
            );
            let mut pose = MclPose::default();
            let valid = mcl_pose_combine(csums.as_ptr(), nb as u32, &mut pose);
            let p = report.pose.unwrap();
            assert_eq!(valid, 1);
            assert_eq!(
                (pose.x.to_bits(), pose.y.to_bits(), pose.yaw.to_bits()),
                (p.x.to_bits(), p.y.to_bits(), p.yaw.to_bits()),
                "pose, step {step}"
            );
            assert_eq!(plan.total.to_bits(), report.plan.total.to_bits());
            assert_eq!(plan.u.to_bits(), report.plan.u.to_bits());
            let mut p_inject = -1.0f32;
            let w_avg = plan.total / N as f32;
            let st = mcl_recovery_update(&crecovery, &mut caverages, w_avg, &mut p_inject);
            assert_eq!(st, 0);
            assert_eq!(p_inject.to_bits(), report.p_inject.to_bits(), "step {step}");
            assert_eq!(caverages, MclAverages::from(averages));
            injecting += (p_inject > 0.0) as u32;
            for k in 0..CORES {
                let st = match split {
                    DrawSplit::ByDestination => {
                        let s = mcl_core_share(N as u32, k, CORES);
                        (abi.by_destination)(&f, &b, &plan, cprefix.as_ptr(), len, s.start, s.end)
                    }
                    DrawSplit::BySource => {
                        let bl = mcl_core_blocks(nb as u32, k, CORES);
                        (abi.by_source)(&f, &b, &plan, cprefix.as_ptr(), len, bl.start, bl.end)
                    }
                };
                assert_eq!(st, 0);
            }
            for k in 0..CORES {
                let s = mcl_core_share(N as u32, k, CORES);
                assert_eq!((abi.inject)(&b, s.start, s.end, p_inject, key, cmap), 0);
            }
        }
        front = 1 - front;
        let driver = bufs.front();
        for i in 0..N {
            let r = store.record(front, layout, i);
            let d = driver.get(i);
            let got = [r.x, r.y, r.yaw, r.w].map(|v| v.to_f32().to_bits());
            let want = [d.pose.x, d.pose.y, d.pose.yaw, d.w].map(f32::to_bits);
            assert_eq!(got, want, "particle {i}, step {step}");
        }
    }
    // With recovery on, the run injects (else the injection's equality would be vacuous).
    assert_eq!(injecting > 0, matches!(model, Model::Robust));
}

#[test]
fn every_variant_layout_and_split_matches_the_driver() {
    let (f, q, g, cg) = maps();
    let fmap = DistanceMap::from_cells(g, 1.5, &f).unwrap();
    let qmap = DistanceMap::from_cells(g, 1.5, &q).unwrap();
    let (cf, cq) = c_maps(&f, &q, cg);
    let (mut mf, mut mq) = (
        MclObservationModel::default(),
        MclObservationModel::default(),
    );
    unsafe {
        assert_eq!(mcl_observation_model_fp32(2.0, &cf, &mut mf), 0);
        assert_eq!(mcl_observation_model_u8(2.0, &cq, &mut mq), 0);
    }
    assert_eq!(mf.scale, ObservationModel::new(2.0, &fmap).scale);
    assert_eq!(mq.scale, ObservationModel::new(2.0, &qmap).scale);
    let fp32 = Abi {
        motion: mcl_motion_fp32,
        observation: mcl_observation_fp32,
        block_sums: mcl_resampling_block_sums_fp32,
        by_destination: mcl_resampling_draw_by_destination_fp32,
        by_source: mcl_resampling_draw_by_source_fp32,
        pose_sums: mcl_pose_block_sums_fp32,
        observation_robust: mcl_observation_robust_fp32,
        cost_map_fill: mcl_robust_cost_map_fill_fp32,
        table_spec: mcl_robust_table_spec_fp32,
        table_fill: mcl_robust_table_fill_fp32,
        table_len: MCL_ROBUST_TABLE_LEN_F32,
        inject: mcl_recovery_inject_fp32,
    };
    let fp32qm = Abi {
        motion: mcl_motion_fp32qm,
        observation: mcl_observation_fp32qm,
        block_sums: mcl_resampling_block_sums_fp32qm,
        by_destination: mcl_resampling_draw_by_destination_fp32qm,
        by_source: mcl_resampling_draw_by_source_fp32qm,
        pose_sums: mcl_pose_block_sums_fp32qm,
        observation_robust: mcl_observation_robust_fp32qm,
        cost_map_fill: mcl_robust_cost_map_fill_u8,
        table_spec: mcl_robust_table_spec_u8,
        table_fill: mcl_robust_table_fill_u8,
        table_len: MCL_ROBUST_TABLE_LEN_U8,
        inject: mcl_recovery_inject_fp32qm,
    };
    let fp16qm = Abi {
        motion: mcl_motion_fp16qm,
        observation: mcl_observation_fp16qm,
        block_sums: mcl_resampling_block_sums_fp16qm,
        by_destination: mcl_resampling_draw_by_destination_fp16qm,
        by_source: mcl_resampling_draw_by_source_fp16qm,
        pose_sums: mcl_pose_block_sums_fp16qm,
        observation_robust: mcl_observation_robust_fp16qm,
        cost_map_fill: mcl_robust_cost_map_fill_u8,
        table_spec: mcl_robust_table_spec_u8,
        table_fill: mcl_robust_table_fill_u8,
        table_len: MCL_ROBUST_TABLE_LEN_U8,
        inject: mcl_recovery_inject_fp16qm,
    };
    for layout in [MCL_LAYOUT_AOS, MCL_LAYOUT_SOA] {
        for split in [DrawSplit::ByDestination, DrawSplit::BySource] {
            for (a, b) in [
                (Model::Gaussian(mf), Model::Gaussian(mq)),
                (Model::Robust, Model::Robust),
            ] {
                check::<f32, f32, _>(&fp32, &cf, &fmap, a, layout, split);
                check::<f32, u8, _>(&fp32qm, &cq, &qmap, b, layout, split);
                check::<F16, u8, _>(&fp16qm, &cq, &qmap, b, layout, split);
            }
        }
    }
}

#[test]
fn the_boundary_refuses_bad_arguments() {
    let mut recs = vec![
        MclRecordF32 {
            w: 1.0,
            ..Default::default()
        };
        32
    ];
    let mut set = MclParticlesF32 {
        layout: MCL_LAYOUT_AOS,
        n: 32,
        records: recs.as_mut_ptr(),
        x: null_mut(),
        y: null_mut(),
        yaw: null_mut(),
        w: null_mut(),
    };
    let inc = MclOdomIncrement::default();
    let noise = MclMotionNoise::default();
    let key = MclRngKey::default();
    unsafe {
        assert_eq!(mcl_motion_fp32(&set, 0, 32, &inc, &noise, key), MCL_OK);
        assert_eq!(
            mcl_motion_fp32(null(), 0, 32, &inc, &noise, key),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_motion_fp32(&set, 0, 32, null(), &noise, key),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_motion_fp32(&set, 0, 33, &inc, &noise, key),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            mcl_motion_fp32(&set, 9, 8, &inc, &noise, key),
            MCL_ERR_LENGTH
        );
        let mut prefix = [0.0f32; 3];
        assert_eq!(
            mcl_resampling_block_sums_fp32(&set, 0, 2, prefix.as_mut_ptr(), 3),
            MCL_OK
        );
        assert_eq!(
            mcl_resampling_block_sums_fp32(&set, 0, 2, prefix.as_mut_ptr(), 2),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            mcl_resampling_block_sums_fp32(&set, 0, 3, prefix.as_mut_ptr(), 3),
            MCL_ERR_LENGTH
        );
        let mut plan = MclPlan::default();
        assert_eq!(
            mcl_resampling_plan(prefix.as_mut_ptr(), 3, 32, key, &mut plan),
            MCL_OK
        );
        assert_eq!(plan.n, 32);
        assert_eq!(plan.total, 32.0);
        assert_eq!(
            mcl_resampling_plan(prefix.as_mut_ptr(), 3, 40, key, &mut plan),
            MCL_ERR_LENGTH
        );
        let mut other = plan;
        other.n = 16;
        let back = set;
        assert_eq!(
            mcl_resampling_draw_by_destination_fp32(&set, &back, &other, prefix.as_ptr(), 3, 0, 32),
            MCL_ERR_PLAN
        );
        set.layout = 7;
        assert_eq!(
            mcl_motion_fp32(&set, 0, 32, &inc, &noise, key),
            MCL_ERR_LAYOUT
        );
        set.layout = MCL_LAYOUT_SOA;
        assert_eq!(
            mcl_motion_fp32(&set, 0, 32, &inc, &noise, key),
            MCL_ERR_NULL
        );
        let bad = MclMapF32 {
            geometry: MclGridGeometry {
                width: 2,
                height: 2,
                resolution: 0.05,
                origin_x: 0.0,
                origin_y: 0.0,
            },
            r_max: 1.5,
            cells: [0.0f32; 5].as_ptr(), // the sentinel is not r_max
            n_cells: 5,
        };
        let mut model = MclObservationModel::default();
        assert_eq!(
            mcl_observation_model_fp32(2.0, &bad, &mut model),
            MCL_ERR_MAP
        );
        let mut pose = MclPose::default();
        assert_eq!(mcl_pose_combine(null(), 0, &mut pose), 0);
        assert_eq!(mcl_pose_combine(null(), 1, &mut pose), MCL_ERR_NULL);
    }
    assert_eq!(mcl_core_particles(100, 8, 8), MclRange::default());
    assert_eq!(
        mcl_core_particles(100, 7, 8),
        MclRange {
            start: 96,
            end: 100
        }
    );
    assert_eq!(
        mcl_core_share(100, 7, 8),
        MclRange {
            start: 87,
            end: 100
        }
    );
    assert_eq!(mcl_block_count(100), 7);
}
