//! The observation model: the beam end-point model of the paper's Eq. 1 on the distance map.
//!
//! For each valid beam k (a range measured at an angle from a sensor mounted on the drone), the
//! end point in the drone frame is `offset + range (cos angle, sin angle)` ([`Beam`]); moved into
//! the map by the particle's pose it lands at distance EDT(end_k) from the nearest obstacle, and
//!
//! ```text
//! p(z_k | x, m) = 1 / sqrt(2 pi sigma_obs) * exp(-EDT(end_k)^2 / (2 sigma_obs^2))     (Eq. 1)
//! w <- w * prod_k p(z_k | x, m)
//! ```
//!
//! The constant factor 1 / sqrt(2 pi sigma_obs) is the same for every particle and every beam of
//! a step, so it cancels when the weights are normalized (resampling and the pose estimate only
//! use ratios of weights): the kernel leaves it out. The product is computed as the exponential
//! of one sum, `w * exp(-sum_k EDT_k^2 / (2 sigma^2))`, so no per-beam factor can underflow and
//! there is one `exp` per particle instead of one per beam.
//!
//! Cost per beam (the inner loop): the end point in grid units is
//! `p + R(yaw) b` with `b` pre-scaled by 1/resolution once per step ([`GridBeam`]), i.e. 4
//! multiplies and 4 adds, then two truncating conversions, the bounds check of
//! [`DistanceMap::index_grid`], one load and one multiply-add: no divide, no `roundf`, no branch
//! besides the loop. Per particle: one sine/cosine pair, one `exp`. Invalid beams (sensor status,
//! range limits) never reach the kernel: the beam list is built once per step
//! ([`crate::tof::tof_beams`]).

use crate::map::{DistanceCell, DistanceMap};
use crate::math::{exp, sincos};
use crate::particles::{ParticleWrite, Pose};

/// A beam end point in the drone frame, metres.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Beam {
    /// Forward coordinate of the end point, metres.
    pub x: f32,
    /// Leftward coordinate of the end point, metres.
    pub y: f32,
}

impl Beam {
    /// The end point of a beam of `range` metres at `angle` (radians, drone frame) from a sensor
    /// at (`offset_x`, `offset_y`) in the drone frame.
    pub fn from_polar(offset_x: f32, offset_y: f32, angle: f32, range: f32) -> Beam {
        let (s, c) = sincos(angle);
        Beam {
            x: offset_x + range * c,
            y: offset_y + range * s,
        }
    }
}

/// A beam end point in the drone frame scaled to grid cells (metres times 1/resolution); the
/// form the kernel consumes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GridBeam {
    /// Forward coordinate, cells.
    pub x: f32,
    /// Leftward coordinate, cells.
    pub y: f32,
}

/// Scale beams to grid units for `map` into `out`; returns the number written
/// (min of the two lengths). Once per step.
pub fn to_grid_beams<C: DistanceCell>(
    beams: &[Beam],
    map: &DistanceMap<'_, C>,
    out: &mut [GridBeam],
) -> usize {
    let inv = map.inv_resolution();
    let n = beams.len().min(out.len());
    for (o, b) in out.iter_mut().zip(beams) {
        *o = GridBeam {
            x: b.x * inv,
            y: b.y * inv,
        };
    }
    n
}

/// The constants of the model for one map: exp(-acc * scale) is the likelihood of a particle
/// whose beams accumulated `acc` (in the map cell's accumulator units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObservationModel {
    /// sigma_obs, metres.
    pub sigma_obs: f32,
    /// (metres^2 per accumulator unit) / (2 sigma_obs^2).
    pub scale: f32,
}

impl ObservationModel {
    /// The model with `sigma_obs` (metres) for the cells of `map`.
    pub fn new<C: DistanceCell>(sigma_obs: f32, map: &DistanceMap<'_, C>) -> Self {
        let inv_two_sigma2 = 1.0 / (2.0 * sigma_obs * sigma_obs);
        ObservationModel {
            sigma_obs,
            scale: C::acc_unit(map.r_max()) * inv_two_sigma2,
        }
    }
}

/// The exponent of the likelihood of one pose: -sum_k EDT(end_k)^2 / (2 sigma^2) (<= 0).
#[inline(always)]
pub fn log_likelihood<C: DistanceCell>(
    pose: Pose,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
    model: &ObservationModel,
) -> f32 {
    let (s, c) = sincos(pose.yaw);
    let (px, py) = map.to_grid(pose.x, pose.y);
    let mut acc = C::ZERO;
    for b in beams {
        let gx = px + (c * b.x - s * b.y);
        let gy = py + (s * b.x + c * b.y);
        acc = C::add_squared(acc, map.lookup_grid(gx, gy));
    }
    -(C::acc_to_f32(acc) * model.scale)
}

/// The observation kernel: multiply every particle's weight by its likelihood,
/// `w <- w * exp(log_likelihood)`.
pub fn weigh<P: ParticleWrite, C: DistanceCell>(
    parts: &mut P,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
    model: &ObservationModel,
) {
    for i in 0..parts.len() {
        let ll = log_likelihood(parts.pose(i), map, beams, model);
        let w = parts.weight(i) * exp(ll);
        parts.set_weight(i, w);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edt::{distance_transform, scratch_len};
    use crate::map::{GridGeometry, OccupancyGrid, FREE, OCCUPIED};
    use crate::particles::{ParticleRead, SoaMut};
    use std::vec;
    use std::vec::Vec;

    struct Fixture {
        w: usize,
        h: usize,
        res: f64,
        ox: f64,
        oy: f64,
        r_max: f64,
        cells: Vec<u8>,
    }

    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    fn fixture() -> Fixture {
        let (w, h) = (80usize, 60usize);
        let mut s = 3u64;
        let mut cells = vec![FREE; w * h];
        // Walls around, a few boxes and random clutter.
        for x in 0..w {
            cells[x] = OCCUPIED;
            cells[(h - 1) * w + x] = OCCUPIED;
        }
        for y in 0..h {
            cells[y * w] = OCCUPIED;
            cells[y * w + w - 1] = OCCUPIED;
        }
        for y in 20..30 {
            for x in 30..34 {
                cells[y * w + x] = OCCUPIED;
            }
        }
        for c in cells.iter_mut() {
            if lcg(&mut s) < 0.01 {
                *c = OCCUPIED;
            }
        }
        Fixture {
            w,
            h,
            res: 0.05,
            ox: -1.0,
            oy: -0.5,
            r_max: 1.5,
            cells,
        }
    }

    impl Fixture {
        /// Brute-force truncated EDT (f64) at a world point; None if the point is within 1e-4
        /// cells of a cell boundary (where f32 and f64 may pick different cells).
        fn edt(&self, x: f64, y: f64) -> Option<f64> {
            let gx = (x - self.ox) / self.res;
            let gy = (y - self.oy) / self.res;
            let near = |g: f64| (g - g.round()).abs() < 1e-4;
            if near(gx) || near(gy) {
                return None;
            }
            if gx < 0.0 || gy < 0.0 || gx >= self.w as f64 || gy >= self.h as f64 {
                return Some(self.r_max);
            }
            let (i, j) = (gx.floor() as i64, gy.floor() as i64);
            let mut best = f64::INFINITY;
            for k in 0..self.w * self.h {
                if self.cells[k] == OCCUPIED {
                    let (a, b) = ((k % self.w) as i64, (k / self.w) as i64);
                    best = best.min((((a - i).pow(2) + (b - j).pow(2)) as f64).sqrt());
                }
            }
            Some((best * self.res).min(self.r_max))
        }
    }

    fn random_beams(count: usize, seed: u64) -> Vec<Beam> {
        let mut s = seed;
        (0..count)
            .map(|_| {
                let a = (lcg(&mut s) * 2.0 - 1.0) * std::f64::consts::PI;
                let r = 0.1 + lcg(&mut s) * 2.5;
                Beam::from_polar(0.02, -0.01, a as f32, r as f32)
            })
            .collect()
    }

    fn check_against_eq1<C: DistanceCell>(quantized: bool) {
        let fx = fixture();
        let g = GridGeometry::new(
            fx.w as u32,
            fx.h as u32,
            fx.res as f32,
            fx.ox as f32,
            fx.oy as f32,
        )
        .unwrap();
        let grid = OccupancyGrid::new(g, &fx.cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut store = vec![C::encode(0.0, 1.0); crate::map::DistanceMap::<C>::storage_len(&g)];
        let map = distance_transform(&grid, fx.r_max as f32, &mut store, &mut scratch).unwrap();
        // Sharp enough that the test is sensitive, flat enough that 16 beams at r_max stay above
        // the floor of exp (16 * 1.5^2 / (2 * 0.25) = 72 < 87).
        let sigma = 0.5f64;
        let model = ObservationModel::new(sigma as f32, &map);
        let beams = random_beams(16, 9);
        let mut gb = vec![GridBeam::default(); beams.len()];
        to_grid_beams(&beams, &map, &mut gb);

        let mut s = 77u64;
        let n = 400;
        let mut poses = Vec::new();
        let mut refs = Vec::new(); // f64 likelihood with Eq. 1's constant, and the error bound
        'outer: while poses.len() < n {
            let p = Pose {
                x: (fx.ox + 0.2 + lcg(&mut s) * (fx.w as f64 * fx.res - 0.4)) as f32,
                y: (fx.oy + 0.2 + lcg(&mut s) * (fx.h as f64 * fx.res - 0.4)) as f32,
                yaw: ((lcg(&mut s) * 2.0 - 1.0) * std::f64::consts::PI) as f32,
            };
            let (sn, cs) = (p.yaw as f64).sin_cos();
            let mut lik = 1.0f64;
            let mut bound = 0.0f64;
            for b in &beams {
                let ex = p.x as f64 + cs * b.x as f64 - sn * b.y as f64;
                let ey = p.y as f64 + sn * b.x as f64 + cs * b.y as f64;
                let Some(d) = fx.edt(ex, ey) else {
                    continue 'outer;
                };
                let c = 1.0 / (2.0 * std::f64::consts::PI * sigma).sqrt();
                lik *= c * (-d * d / (2.0 * sigma * sigma)).exp();
                let q = if quantized {
                    fx.r_max / 510.0 + 1e-6
                } else {
                    1e-6
                };
                bound += (2.0 * d * q + q * q) / (2.0 * sigma * sigma);
            }
            poses.push(p);
            refs.push((lik, bound));
        }
        let mut x: Vec<f32> = poses.iter().map(|p| p.x).collect();
        let mut y: Vec<f32> = poses.iter().map(|p| p.y).collect();
        let mut t: Vec<f32> = poses.iter().map(|p| p.yaw).collect();
        let mut w = vec![1.0f32; n];
        let mut parts = SoaMut::new(&mut x, &mut y, &mut t, &mut w);
        weigh(&mut parts, &map, &gb, &model);

        // Unnormalized: our weight is Eq. 1 without its constant factor, per pose.
        let c16 = (1.0 / (2.0 * std::f64::consts::PI * sigma).sqrt()).powi(16);
        for (i, &(lik, bound)) in refs.iter().enumerate() {
            let ours = parts.weight(i) as f64;
            let err = (ours.ln() - (lik / c16).ln()).abs();
            assert!(
                err <= bound + 1e-5,
                "pose {i}: log error {err:e} > {bound:e}"
            );
        }
        // Normalized: the constant cancels.
        let sum_ours: f64 = (0..n).map(|i| parts.weight(i) as f64).sum();
        let sum_ref: f64 = refs.iter().map(|r| r.0).sum();
        let mut worst = 0.0f64;
        for (i, &(lik, bound)) in refs.iter().enumerate() {
            let a = parts.weight(i) as f64 / sum_ours;
            let b = lik / sum_ref;
            let rel = (a / b - 1.0).abs();
            worst = worst.max(rel);
            // Each normalized weight is off by at most its own error and the sum's.
            let max_b = refs.iter().map(|r| r.1).fold(0.0, f64::max);
            assert!(
                rel <= ((bound + max_b) * 1.01).exp_m1() + 1e-4,
                "pose {i}: {rel:e}"
            );
        }
        if !quantized {
            assert!(worst < 1e-4, "f32 map: normalized weights off by {worst:e}");
        }
        // The test is not vacuous: the likelihoods vary a lot between poses.
        let (mn, mx) = refs
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), r| (a.min(r.0), b.max(r.0)));
        assert!(mx / mn > 1e6);
    }

    #[test]
    fn weights_follow_eq1_on_random_poses_f32_map() {
        check_against_eq1::<f32>(false);
    }

    #[test]
    fn weights_follow_eq1_on_random_poses_u8_map_within_quantization() {
        check_against_eq1::<u8>(true);
    }

    #[test]
    fn beams_outside_the_map_read_r_max_and_no_beam_keeps_the_weight() {
        let fx = fixture();
        let g = GridGeometry::new(fx.w as u32, fx.h as u32, 0.05, -1.0, -0.5).unwrap();
        let grid = OccupancyGrid::new(g, &fx.cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut store = vec![0f32; crate::map::DistanceMap::<f32>::storage_len(&g)];
        let map = distance_transform(&grid, 1.5, &mut store, &mut scratch).unwrap();
        let model = ObservationModel::new(2.0, &map);
        let far = [GridBeam { x: 1e4, y: 0.0 }];
        let ll = log_likelihood(Pose::default(), &map, &far, &model);
        assert!((ll - (-1.5 * 1.5 / 8.0)).abs() < 1e-6, "{ll}");
        assert_eq!(log_likelihood(Pose::default(), &map, &[], &model), 0.0);
    }
}
