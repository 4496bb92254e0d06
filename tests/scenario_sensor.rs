//! The simulated sensors: ToF statistics against the fitted parameters, beams against the map.

use kernels::edt::{distance_transform, scratch_len};
use kernels::map::{DistanceMap, OccupancyGrid};
use kernels::observation::Beam;
use kernels::tof::{tof_beams, TofConfig};
use mclsim::eval::scenarios::standard;
use mclsim::scenario::maze::world;
use mclsim::scenario::tof_model::{
    measure, status_fractions, SimRng, BIAS, OUTLIER_MAX, OUTLIER_RATE, SIGMA,
};

#[test]
fn range_noise_and_status_follow_the_fitted_model() {
    let mut rng = SimRng::new(11);
    for d in [0.7f32, 1.8, 3.2] {
        let n = 40_000;
        let (mut valid, mut no_target, mut res) = (0usize, 0usize, vec![]);
        for _ in 0..n {
            let (mm, s) = measure(Some(d), &mut rng);
            match s {
                5 => {
                    valid += 1;
                    res.push(mm as f64 * 1e-3 - d as f64);
                }
                255 => no_target += 1,
                _ => {}
            }
        }
        let f = status_fractions(d);
        assert!(
            (valid as f32 / n as f32 - f[0]).abs() < 0.01,
            "valid rate at {d}"
        );
        assert!(
            (no_target as f32 / n as f32 - f[2]).abs() < 0.01,
            "no-target rate at {d}"
        );
        // Robust statistics (median, MAD) ignore the outliers.
        res.sort_by(|a, b| a.total_cmp(b));
        let med = res[res.len() / 2];
        let mut dev: Vec<f64> = res.iter().map(|r| (r - med).abs()).collect();
        dev.sort_by(|a, b| a.total_cmp(b));
        let sigma = 1.4826 * dev[dev.len() / 2];
        let (b, s) = (BIAS.0 + BIAS.1 * d, SIGMA.0 + SIGMA.1 * d);
        assert!((med - b as f64).abs() < 0.002, "bias at {d}: {med} vs {b}");
        assert!(
            (sigma / s as f64 - 1.0).abs() < 0.08,
            "sigma at {d}: {sigma} vs {s}"
        );
        // Outliers are long by at most OUTLIER_MAX; some fall within 5 sigma.
        let out = res
            .iter()
            .filter(|r| (*r - b as f64) > 5.0 * s as f64)
            .count();
        let rate = out as f32 / res.len() as f32;
        assert!(rate <= OUTLIER_RATE + 0.001, "outliers at {d}: {rate}");
        if 5.0 * s < 0.5 * OUTLIER_MAX {
            assert!(rate > 0.2 * OUTLIER_RATE, "outliers at {d}: {rate}");
        }
        assert!(res
            .iter()
            .all(|r| *r - (b as f64) < OUTLIER_MAX as f64 + 6.0 * s as f64));
    }
    assert_eq!(measure(None, &mut rng), (0, 255));
    assert_eq!(measure(Some(4.5), &mut rng), (0, 255));
}

#[test]
fn beams_of_simulated_frames_end_on_walls_at_the_true_pose() {
    let map = world();
    let g = map.geometry;
    let grid = OccupancyGrid::new(g, &map.cells).unwrap();
    let mut out = vec![0f32; DistanceMap::<f32>::storage_len(&g)];
    let mut scratch = vec![0u32; scratch_len(&g)];
    let dm = distance_transform(&grid, 1.5, &mut out, &mut scratch).unwrap();
    let seq = standard(&map, 0).truncated(20.0);
    let cfg = TofConfig::default();
    let mut d = vec![];
    for f in &seq.frames {
        let mut beams = [Beam::default(); 16];
        let nb = tof_beams(f.front.as_ref(), f.rear.as_ref(), &cfg, &mut beams);
        let p = f.truth.unwrap();
        let (s, c) = p.yaw.sin_cos();
        for b in &beams[..nb] {
            d.push(dm.distance(p.x + c * b.x - s * b.y, p.y + s * b.x + c * b.y));
        }
    }
    d.sort_by(|a, b| a.total_cmp(b));
    // End points lie in the cell on or next to a wall face (a corner cell diagonally: 0.07).
    assert!(
        d[d.len() * 95 / 100] <= 0.051,
        "p95 {}",
        d[d.len() * 95 / 100]
    );
    assert!(
        d[d.len() * 99 / 100] <= 0.11,
        "p99 {}",
        d[d.len() * 99 / 100]
    );
    assert!(d.len() > 10 * seq.frames.len(), "{} beams", d.len());
}
