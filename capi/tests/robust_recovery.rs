//! The robust observation model and the recovery through the C ABI give the kernels' bits:
//! table specs and fills (split among 1 to 4 cores, and unevenly) against
//! `kernels::robust::{TableSpec::new, fill}`, the robust observation of every variant and
//! layout (3 cores) against `kernels::robust::weigh`, the averages against
//! `kernels::recovery::Averages::update` over a collapse, the injection (1 to 4 cores) against
//! `kernels::recovery::inject`. And what the boundary refuses: short tables, tables and specs of
//! the other map kind, out-of-range ranges, sigmas, densities and recovery factors.

use core::ptr::{null, null_mut};

use kernels::fp16::F16;
use kernels::map::{DistanceCell, DistanceMap};
use kernels::observation::{to_grid_beams, GridBeam};
use kernels::particles::{AosMut, Real, Record};
use kernels::recovery::{inject, Averages, Recovery};
use kernels::rng::Rng;
use kernels::robust::{
    cost_map_fill, fill, weigh, weigh_table, CostMap, RobustParams, TableModel, TableSpec,
};
use mclsim_kernels_capi::*;

mod common;
use common::*;

type SpecFn<M> = unsafe extern "C" fn(f32, f32, *const M, *mut MclRobustTableSpec) -> i32;
type FillFn = unsafe extern "C" fn(*const MclRobustTableSpec, u32, u32, *mut u8, u32) -> i32;
type ObsFn<S, M> = unsafe extern "C" fn(
    *const S,
    u32,
    u32,
    *const M,
    *const MclGridBeam,
    u32,
    *const MclRobustCostMap,
) -> i32;
type CostFillFn<M> =
    unsafe extern "C" fn(*const MclRobustTableModel, *const M, u32, u32, *mut u8, u32) -> i32;
type InjectFn<S, M> = unsafe extern "C" fn(*const S, u32, u32, f32, MclRngKey, *const M) -> i32;

fn density() -> f32 {
    RobustParams::default().rand_density()
}

/// The C spec of `sigma` equals the kernels' field by field, bit for bit.
fn c_spec<C: DistanceCell, M>(
    spec_fn: SpecFn<M>,
    cmap: &M,
    map: &DistanceMap<'_, C>,
    sigma: f32,
) -> MclRobustTableSpec {
    let mut c = MclRobustTableSpec::default();
    assert_eq!(unsafe { spec_fn(sigma, density(), cmap, &mut c) }, MCL_OK);
    let k = TableSpec::new(sigma, density(), map);
    let bits = |s: &MclRobustTableSpec| {
        [
            s.sigma.to_bits(),
            s.ratio.to_bits(),
            s.r_max.to_bits(),
            s.lo,
            s.inv_two_sigma2.to_bits(),
            s.peak.to_bits(),
            s.unit.to_bits(),
            s.nats_per_unit.to_bits(),
        ]
    };
    assert_eq!(
        bits(&c),
        bits(&MclRobustTableSpec::from(k)),
        "sigma {sigma}"
    );
    c
}

/// The table of `spec` filled through `fill_fn` over the ranges between `cuts`.
fn c_fill(fill_fn: FillFn, spec: &MclRobustTableSpec, len: u32, cuts: &[u32]) -> Vec<u8> {
    let mut t = vec![0xaau8; len as usize];
    for c in cuts.windows(2) {
        assert_eq!(
            unsafe { fill_fn(spec, c[0], c[1], t.as_mut_ptr(), len) },
            MCL_OK
        );
    }
    t
}

fn check_fills<C: DistanceCell, M>(
    spec_fn: SpecFn<M>,
    fill_fn: FillFn,
    len: u32,
    cmap: &M,
    map: &DistanceMap<'_, C>,
) {
    assert_eq!(len as usize, C::TABLE_LEN);
    for sigma in [0.1f32, 0.35, 1.2] {
        let spec = c_spec(spec_fn, cmap, map, sigma);
        let mut whole = vec![0u8; C::TABLE_LEN];
        fill::<C>(&TableSpec::new(sigma, density(), map), 0, &mut whole);
        // A perfect beam costs nothing, the cost rises with the distance (not a constant table).
        assert_eq!(whole[0], 0, "sigma {sigma}");
        assert!(whole.windows(2).all(|w| w[0] <= w[1]) && whole[C::TABLE_LEN - 1] > 100);
        for cores in 1..=4u32 {
            let mut cuts = vec![0];
            cuts.extend((0..cores).map(|k| mcl_core_share(len, k, cores).end));
            assert_eq!(c_fill(fill_fn, &spec, len, &cuts), whole, "{cores} cores");
        }
        let uneven = [0, 1, len / 3, len / 3, len - 1, len];
        assert_eq!(c_fill(fill_fn, &spec, len, &uneven), whole);
    }
}

#[test]
fn split_fills_equal_the_kernels_whole_fill() {
    let (f, q, g, cg) = maps();
    let (cf, cq) = c_maps(&f, &q, cg);
    let fmap = DistanceMap::from_cells(g, 1.5, &f).unwrap();
    let qmap = DistanceMap::from_cells(g, 1.5, &q).unwrap();
    let cfg = (mcl_robust_table_spec_fp32, mcl_robust_table_fill_fp32);
    check_fills(cfg.0, cfg.1, MCL_ROBUST_TABLE_LEN_F32, &cf, &fmap);
    let cfg = (mcl_robust_table_spec_u8, mcl_robust_table_fill_u8);
    check_fills(cfg.0, cfg.1, MCL_ROBUST_TABLE_LEN_U8, &cq, &qmap);
    let d = mcl_robust_params_default();
    assert_eq!((d.z_hit, d.z_rand, d.range), (0.2, 0.8, 4.0));
    assert_eq!(mcl_robust_rand_density(d).to_bits(), density().to_bits());
}

/// The set's records (either layout) as f32 bits.
fn bits_of<E: Real>(store: &Store<E>, layout: u32) -> Vec<[u32; 4]> {
    (0..N)
        .map(|i| {
            let r = store.record(0, layout, i);
            [r.x, r.y, r.yaw, r.w].map(|v| v.to_f32().to_bits())
        })
        .collect()
}

fn records_bits<E: Real>(recs: &[Record<E>]) -> Vec<[u32; 4]> {
    recs.iter()
        .map(|r| [r.x, r.y, r.yaw, r.w].map(|v| v.to_f32().to_bits()))
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn check_weigh<E: Real, C: DistanceCell, M>(
    obs: ObsFn<<Store<E> as Sets<E>>::C, M>,
    spec_fn: SpecFn<M>,
    fill_fn: FillFn,
    cost_fn: CostFillFn<M>,
    len: u32,
    cmap: &M,
    map: &DistanceMap<'_, C>,
) where
    Store<E>: Sets<E>,
{
    let spec = c_spec(spec_fn, cmap, map, 0.35);
    let ctable = c_fill(fill_fn, &spec, len, &[0, len]);
    let model = MclRobustTableModel {
        table: ctable.as_ptr(),
        table_len: len,
        lo: spec.lo,
        nats_per_unit: spec.nats_per_unit,
    };
    // The cost map, filled by 3 cores and unevenly: the kernels' whole fill.
    let kspec = TableSpec::new(0.35, density(), map);
    let mut table = vec![0u8; C::TABLE_LEN];
    fill::<C>(&kspec, 0, &mut table);
    let n_cells = CostMap::storage_len(map.geometry()) as u32;
    let mut costs = vec![0u8; n_cells as usize];
    cost_map_fill(&TableModel::new(&table, &kspec), map, 0, &mut costs);
    for cuts in [
        vec![0, n_cells],
        (0..3)
            .map(|k| mcl_core_share(n_cells, k, 3).start)
            .chain([n_cells])
            .collect::<Vec<_>>(),
        vec![0, 1, 2, n_cells / 2, n_cells - 1, n_cells],
    ] {
        let mut c = vec![0xAAu8; n_cells as usize];
        for w in cuts.windows(2) {
            let st = unsafe { cost_fn(&model, cmap, w[0], w[1], c.as_mut_ptr(), n_cells) };
            assert_eq!(st, MCL_OK);
        }
        assert_eq!(c, costs, "cuts {cuts:?}");
    }
    let cost_map = MclRobustCostMap {
        cells: costs.as_ptr(),
        cells_len: n_cells,
        nats_per_unit: spec.nats_per_unit,
    };
    let metres = beams();
    let mut gb = vec![GridBeam::default(); metres.len()];
    to_grid_beams(&metres, map, &mut gb);
    let cb: Vec<MclGridBeam> = gb.iter().map(|b| MclGridBeam { x: b.x, y: b.y }).collect();
    // The kernels on the whole set: the cost map, and the table (the same bits).
    let mut recs = initial::<E>();
    let kcosts = CostMap::of(map, &costs, &kspec).unwrap();
    weigh(&mut AosMut(&mut recs), &kcosts, &gb);
    let want = records_bits(&recs);
    let mut by_table = initial::<E>();
    weigh_table(
        &mut AosMut(&mut by_table),
        map,
        &gb,
        &TableModel::new(&table, &kspec),
    );
    assert_eq!(
        records_bits(&by_table),
        want,
        "the cost map weighs as the table"
    );
    let ws: Vec<u32> = want.iter().map(|r| r[3]).collect();
    assert!(ws.iter().any(|&w| w != ws[0]), "the likelihood varies");
    for layout in [MCL_LAYOUT_AOS, MCL_LAYOUT_SOA] {
        let mut store = Store::new(&initial::<E>());
        let set = store.view(0, layout);
        for k in 0..3 {
            let r = mcl_core_particles(N as u32, k, 3);
            let n_beams = cb.len() as u32;
            let st = unsafe { obs(&set, r.start, r.end, cmap, cb.as_ptr(), n_beams, &cost_map) };
            assert_eq!(st, MCL_OK);
        }
        assert_eq!(bits_of(&store, layout), want, "layout {layout}");
    }
}

#[test]
fn robust_observation_matches_the_kernels_weigh() {
    let (f, q, g, cg) = maps();
    let (cf, cq) = c_maps(&f, &q, cg);
    let fmap = DistanceMap::from_cells(g, 1.5, &f).unwrap();
    let qmap = DistanceMap::from_cells(g, 1.5, &q).unwrap();
    let (fs, ff, fc, fl) = (
        mcl_robust_table_spec_fp32,
        mcl_robust_table_fill_fp32,
        mcl_robust_cost_map_fill_fp32,
        MCL_ROBUST_TABLE_LEN_F32,
    );
    let (us, uf, uc, ul) = (
        mcl_robust_table_spec_u8,
        mcl_robust_table_fill_u8,
        mcl_robust_cost_map_fill_u8,
        MCL_ROBUST_TABLE_LEN_U8,
    );
    check_weigh::<f32, f32, _>(mcl_observation_robust_fp32, fs, ff, fc, fl, &cf, &fmap);
    check_weigh::<f32, u8, _>(mcl_observation_robust_fp32qm, us, uf, uc, ul, &cq, &qmap);
    check_weigh::<F16, u8, _>(mcl_observation_robust_fp16qm, us, uf, uc, ul, &cq, &qmap);
}

#[test]
fn averages_follow_the_kernels_through_a_collapse() {
    let on = [(0.001f32, 0.1f32), (0.05, 1.0)];
    for (slow, fast) in on.into_iter().chain([(0.0, 0.0)]) {
        let c = MclRecovery {
            alpha_slow: slow,
            alpha_fast: fast,
        };
        let r = Recovery {
            alpha_slow: slow,
            alpha_fast: fast,
        };
        let (mut a, mut ca) = (Averages::default(), MclAverages::default());
        // Converging, steady, kidnapped (a collapse), a non-finite total, recovering.
        let w: Vec<f32> = (0..30)
            .map(|k| 0.2 + 0.01 * k as f32)
            .chain([0.5; 20])
            .chain([0.005; 12])
            .chain([f32::NAN, f32::INFINITY])
            .chain((0..10).map(|k| 0.005 + 0.04 * k as f32))
            .collect();
        let mut injecting = 0;
        for (k, &w_avg) in w.iter().enumerate() {
            let want = a.update(&r, w_avg);
            let mut p = -1.0f32;
            assert_eq!(
                unsafe { mcl_recovery_update(&c, &mut ca, w_avg, &mut p) },
                MCL_OK
            );
            assert_eq!(p.to_bits(), want.to_bits(), "update {k}");
            assert_eq!(ca, MclAverages::from(a), "update {k}");
            injecting += (p > 0.0) as u32;
        }
        assert_eq!(injecting > 0, r.is_on(), "{r:?}");
    }
}

fn check_inject<E: Real, C: DistanceCell, M>(
    inject_fn: InjectFn<<Store<E> as Sets<E>>::C, M>,
    cmap: &M,
    map: &DistanceMap<'_, C>,
) where
    Store<E>: Sets<E>,
{
    let key = MclRngKey {
        seed: SEED,
        step: 9,
    };
    let rng = Rng::new(SEED).step(9);
    let mut init = initial::<E>();
    for r in &mut init {
        r.w = E::from_f32(0.5);
    }
    for p in [0.3f32, 0.0] {
        let mut recs = init.clone();
        inject(&mut AosMut(&mut recs), 0, p, &rng, map);
        let want = records_bits(&recs);
        let injected = recs.iter().filter(|r| r.w.to_f32() == 1.0).count();
        if p > 0.0 {
            assert!((30..=90).contains(&injected), "{injected} of {N}");
        } else {
            assert_eq!(injected, 0);
        }
        for layout in [MCL_LAYOUT_AOS, MCL_LAYOUT_SOA] {
            for cores in 1..=4 {
                let mut store = Store::new(&init);
                let set = store.view(0, layout);
                for k in 0..cores {
                    let s = mcl_core_share(N as u32, k, cores);
                    let st = unsafe { inject_fn(&set, s.start, s.end, p, key, cmap) };
                    assert_eq!(st, MCL_OK);
                }
                assert_eq!(bits_of(&store, layout), want, "p {p}, {cores} cores");
            }
        }
    }
}

#[test]
fn injection_matches_the_kernels_for_any_split() {
    let (f, q, g, cg) = maps();
    let (cf, cq) = c_maps(&f, &q, cg);
    let fmap = DistanceMap::from_cells(g, 1.5, &f).unwrap();
    let qmap = DistanceMap::from_cells(g, 1.5, &q).unwrap();
    check_inject::<f32, f32, _>(mcl_recovery_inject_fp32, &cf, &fmap);
    check_inject::<f32, u8, _>(mcl_recovery_inject_fp32qm, &cq, &qmap);
    check_inject::<F16, u8, _>(mcl_recovery_inject_fp16qm, &cq, &qmap);
}

#[test]
fn bad_tables_specs_ranges_and_factors_are_refused() {
    let (f, q, _, cg) = maps();
    let (cf, cq) = c_maps(&f, &q, cg);
    let (mut fspec, mut qspec) = (MclRobustTableSpec::default(), MclRobustTableSpec::default());
    let (lf, lq) = (MCL_ROBUST_TABLE_LEN_F32, MCL_ROBUST_TABLE_LEN_U8);
    let mut ft = vec![0u8; lf as usize];
    let mut qt = vec![0u8; lq as usize];
    let mut store = Store::new(&initial::<f32>());
    let set = store.view(0, MCL_LAYOUT_AOS);
    let mut hstore = Store::new(&initial::<F16>());
    let hset = hstore.view(0, MCL_LAYOUT_SOA);
    let before = (
        bits_of(&store, MCL_LAYOUT_AOS),
        bits_of(&hstore, MCL_LAYOUT_SOA),
    );
    let beam = [MclGridBeam { x: 10.0, y: 0.0 }];
    unsafe {
        // Specs: sigma and density positive and finite, a valid map, somewhere to write.
        for (sigma, d) in [
            (0.0, 1.0),
            (-0.3, 1.0),
            (f32::NAN, 1.0),
            (f32::INFINITY, 1.0),
        ]
        .into_iter()
        .chain([(0.35, 0.0), (0.35, -1.0), (0.35, f32::NAN)])
        {
            assert_eq!(
                mcl_robust_table_spec_fp32(sigma, d, &cf, &mut fspec),
                MCL_ERR_PARAM
            );
            assert_eq!(
                mcl_robust_table_spec_u8(sigma, d, &cq, &mut qspec),
                MCL_ERR_PARAM
            );
        }
        assert_eq!(fspec, MclRobustTableSpec::default(), "nothing written");
        assert_eq!(
            mcl_robust_table_spec_fp32(0.35, 1.0, &cf, null_mut()),
            MCL_ERR_NULL
        );
        let mut bad = cq;
        bad.r_max = -1.0;
        assert_eq!(
            mcl_robust_table_spec_u8(0.35, 1.0, &bad, &mut qspec),
            MCL_ERR_MAP
        );
        assert_eq!(
            mcl_robust_table_spec_fp32(0.35, 1.0, &cf, &mut fspec),
            MCL_OK
        );
        assert_eq!(mcl_robust_table_spec_u8(0.35, 1.0, &cq, &mut qspec), MCL_OK);
        // Fills: ranges within the table, a table long enough, the spec of the table's kind.
        let fill_f = |s: &MclRobustTableSpec, a, b, t: &mut [u8], len| {
            mcl_robust_table_fill_fp32(s, a, b, t.as_mut_ptr(), len)
        };
        let fill_q = |s: &MclRobustTableSpec, a, b, t: &mut [u8], len| {
            mcl_robust_table_fill_u8(s, a, b, t.as_mut_ptr(), len)
        };
        assert_eq!(fill_q(&qspec, 0, lq + 1, &mut qt, lq), MCL_ERR_LENGTH);
        assert_eq!(fill_q(&qspec, 9, 8, &mut qt, lq), MCL_ERR_LENGTH);
        assert_eq!(fill_q(&qspec, 0, 10, &mut qt, lq - 1), MCL_ERR_LENGTH);
        assert_eq!(fill_f(&fspec, 0, lf + 1, &mut ft, lf), MCL_ERR_LENGTH);
        assert_eq!(fill_f(&fspec, 0, 10, &mut ft, lf - 1), MCL_ERR_LENGTH);
        assert_eq!(fill_f(&qspec, 0, lf, &mut ft, lf), MCL_ERR_PARAM);
        assert_eq!(fill_q(&fspec, 0, lq, &mut qt, lq), MCL_ERR_PARAM);
        assert_eq!(
            mcl_robust_table_fill_u8(null(), 0, lq, qt.as_mut_ptr(), lq),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_robust_table_fill_u8(&qspec, 0, lq, null_mut(), lq),
            MCL_ERR_NULL
        );
        assert!(ft.iter().chain(&qt).all(|&e| e == 0), "nothing written");
        assert_eq!(fill_f(&fspec, 0, lf, &mut ft, lf), MCL_OK);
        assert_eq!(fill_q(&qspec, 0, lq, &mut qt, lq), MCL_OK);
        // Cost maps: a table of the map's kind and length, the map's length, ranges within it.
        let model = |t: &[u8], len, s: &MclRobustTableSpec| MclRobustTableModel {
            table: t.as_ptr(),
            table_len: len,
            lo: s.lo,
            nats_per_unit: s.nats_per_unit,
        };
        let nc = cq.n_cells;
        let (mut fc, mut qc) = (vec![0u8; nc as usize], vec![0u8; nc as usize]);
        let cfill_f = |m: &MclRobustTableModel, a, b, c: &mut [u8], len| {
            mcl_robust_cost_map_fill_fp32(m, &cf, a, b, c.as_mut_ptr(), len)
        };
        let cfill_q = |m: &MclRobustTableModel, a, b, c: &mut [u8], len| {
            mcl_robust_cost_map_fill_u8(m, &cq, a, b, c.as_mut_ptr(), len)
        };
        let (mf, mq) = (model(&ft, lf, &fspec), model(&qt, lq, &qspec));
        assert_eq!(
            cfill_f(&model(&ft, lf - 1, &fspec), 0, nc, &mut fc, nc),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            cfill_q(&model(&qt, lq - 1, &qspec), 0, nc, &mut qc, nc),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            cfill_f(&model(&ft, lf, &qspec), 0, nc, &mut fc, nc),
            MCL_ERR_PARAM
        );
        assert_eq!(
            cfill_q(&model(&ft, lf, &fspec), 0, nc, &mut qc, nc),
            MCL_ERR_PARAM
        );
        assert_eq!(cfill_q(&mq, 0, nc + 1, &mut qc, nc), MCL_ERR_LENGTH);
        assert_eq!(cfill_q(&mq, 9, 8, &mut qc, nc), MCL_ERR_LENGTH);
        assert_eq!(cfill_q(&mq, 0, 10, &mut qc, nc - 1), MCL_ERR_LENGTH);
        assert_eq!(cfill_f(&mf, 0, nc, &mut fc, nc + 1), MCL_ERR_LENGTH);
        assert_eq!(
            mcl_robust_cost_map_fill_u8(null(), &cq, 0, nc, qc.as_mut_ptr(), nc),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_robust_cost_map_fill_u8(&mq, null(), 0, nc, qc.as_mut_ptr(), nc),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_robust_cost_map_fill_u8(&mq, &cq, 0, nc, null_mut(), nc),
            MCL_ERR_NULL
        );
        assert!(fc.iter().chain(&qc).all(|&e| e == 0), "nothing written");
        assert_eq!(cfill_f(&mf, 0, nc, &mut fc, nc), MCL_OK);
        assert_eq!(cfill_q(&mq, 0, nc, &mut qc, nc), MCL_OK);
        // Observations: a cost map of the map's length.
        let costs = |c: &[u8], len, s: &MclRobustTableSpec| MclRobustCostMap {
            cells: c.as_ptr(),
            cells_len: len,
            nats_per_unit: s.nats_per_unit,
        };
        let obs_f = |m: &MclRobustCostMap| {
            mcl_observation_robust_fp32(&set, 0, N as u32, &cf, beam.as_ptr(), 1, m)
        };
        let obs_q = |m: &MclRobustCostMap| {
            mcl_observation_robust_fp32qm(&set, 0, N as u32, &cq, beam.as_ptr(), 1, m)
        };
        let obs_h = |m: &MclRobustCostMap| {
            mcl_observation_robust_fp16qm(&hset, 0, N as u32, &cq, beam.as_ptr(), 1, m)
        };
        assert_eq!(obs_f(&costs(&fc, nc - 1, &fspec)), MCL_ERR_LENGTH);
        assert_eq!(obs_q(&costs(&qc, nc - 1, &qspec)), MCL_ERR_LENGTH);
        assert_eq!(obs_h(&costs(&qc, nc - 1, &qspec)), MCL_ERR_LENGTH);
        let mut longer = qc.clone();
        longer.push(0);
        assert_eq!(obs_q(&costs(&longer, nc + 1, &qspec)), MCL_ERR_LENGTH);
        let mut m = costs(&qc, nc, &qspec);
        m.cells = null();
        assert_eq!(obs_q(&m), MCL_ERR_NULL);
        assert_eq!(
            mcl_observation_robust_fp32qm(&set, 0, N as u32, &cq, beam.as_ptr(), 1, null()),
            MCL_ERR_NULL
        );
        let m = costs(&qc, nc, &qspec);
        assert_eq!(
            mcl_observation_robust_fp32qm(&set, 0, N as u32 + 1, &cq, beam.as_ptr(), 1, &m),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            mcl_observation_robust_fp32qm(&set, 0, N as u32, &cq, null(), 1, &m),
            MCL_ERR_NULL
        );
        let after = (
            bits_of(&store, MCL_LAYOUT_AOS),
            bits_of(&hstore, MCL_LAYOUT_SOA),
        );
        assert!(before == after, "refused calls leave the weights alone");
        // A longer table than needed is fine for the fill (the first entries are read).
        let mut c2 = vec![0u8; nc as usize];
        assert_eq!(cfill_q(&model(&ft, lf, &qspec), 0, nc, &mut c2, nc), MCL_OK);
        assert_eq!(obs_q(&costs(&c2, nc, &qspec)), MCL_OK);
        assert_eq!(obs_f(&costs(&fc, nc, &fspec)), MCL_OK);
        assert_eq!(obs_h(&m), MCL_OK);
        // Recovery factors: 0 < slow < fast <= 1, or both 0.
        let mut avg = MclAverages {
            w_slow: 0.25,
            w_fast: 0.5,
        };
        let mut p = -1.0f32;
        for (s, f) in [
            (0.1, 0.1),
            (0.2, 0.1),
            (0.0, 0.1),
            (0.1, 0.0),
            (0.001, 1.5),
            (-0.1, 0.5),
            (f32::NAN, 0.5),
            (0.001, f32::NAN),
        ] {
            let r = MclRecovery {
                alpha_slow: s,
                alpha_fast: f,
            };
            assert_eq!(
                mcl_recovery_update(&r, &mut avg, 0.1, &mut p),
                MCL_ERR_PARAM,
                "{r:?}"
            );
        }
        assert_eq!((avg.w_slow, avg.w_fast, p), (0.25, 0.5, -1.0), "untouched");
        let ok = MclRecovery {
            alpha_slow: 0.001,
            alpha_fast: 1.0,
        };
        assert_eq!(
            mcl_recovery_update(null(), &mut avg, 0.1, &mut p),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_recovery_update(&ok, null_mut(), 0.1, &mut p),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_recovery_update(&ok, &mut avg, 0.1, null_mut()),
            MCL_ERR_NULL
        );
        assert_eq!(mcl_recovery_update(&ok, &mut avg, 0.1, &mut p), MCL_OK);
        assert!(p > 0.0 && avg == MclAverages::default(), "a fall injects");
        // Injection: the slots within the set, a valid map.
        let key = MclRngKey::default();
        let n = N as u32;
        assert_eq!(
            mcl_recovery_inject_fp32(&set, 0, n + 1, 0.5, key, &cf),
            MCL_ERR_LENGTH
        );
        assert_eq!(
            mcl_recovery_inject_fp32qm(&set, 0, n, 0.5, key, null()),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_recovery_inject_fp16qm(null(), 0, n, 0.5, key, &cq),
            MCL_ERR_NULL
        );
        assert_eq!(
            mcl_recovery_inject_fp16qm(&hset, 0, n, 0.5, key, &bad),
            MCL_ERR_MAP
        );
    }
}
