//! Pose computation: the filter's estimate as the weighted mean of the particles, with a
//! circular mean for the yaw (atan2 of the weighted sums of sin and cos, so headings on both
//! sides of the +-pi seam average to the seam, not to zero).
//!
//! Like every reduction here it runs in two phases: per core, one [`PoseSums`] per block of
//! particles, each summed sequentially ([`block_pose_sums`], one sine/cosine pair per particle);
//! then one core adds the block sums in block order and divides ([`combine`]). Bit-identical for
//! any number of cores.

use core::ops::Range;

use crate::math::{atan2, sincos, PI};
use crate::particles::{ParticleRead, Pose};
use crate::partition::block_particles;

/// Weighted sums over a block of particles.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct PoseSums {
    /// Sum of weights.
    pub w: f32,
    /// Sum of w x.
    pub wx: f32,
    /// Sum of w y.
    pub wy: f32,
    /// Sum of w sin(yaw).
    pub wsin: f32,
    /// Sum of w cos(yaw).
    pub wcos: f32,
}

impl PoseSums {
    /// Add one weighted pose.
    #[inline(always)]
    pub fn add(&mut self, p: Pose, w: f32) {
        let (s, c) = sincos(p.yaw);
        self.w += w;
        self.wx += w * p.x;
        self.wy += w * p.y;
        self.wsin += w * s;
        self.wcos += w * c;
    }

    /// Add another block's sums.
    #[inline(always)]
    pub fn merge(&mut self, o: &PoseSums) {
        self.w += o.w;
        self.wx += o.wx;
        self.wy += o.wy;
        self.wsin += o.wsin;
        self.wcos += o.wcos;
    }
}

/// Phase 1: the sums of each block in `blocks` into `out` (one entry per block, in order).
pub fn block_pose_sums<P: ParticleRead>(parts: &P, blocks: Range<usize>, out: &mut [PoseSums]) {
    let n = parts.len();
    assert_eq!(out.len(), blocks.len(), "one output per block");
    for (o, b) in out.iter_mut().zip(blocks) {
        let mut s = PoseSums::default();
        for i in block_particles(b, n) {
            let p = parts.get(i);
            s.add(p.pose, p.w);
        }
        *o = s;
    }
}

/// Phase 2: the total of all block sums (in block order).
pub fn total(sums: &[PoseSums]) -> PoseSums {
    let mut t = PoseSums::default();
    for s in sums {
        t.merge(s);
    }
    t
}

/// Phase 2: the weighted mean pose from the block sums, or None if the total weight is not
/// positive. The yaw is the circular mean in [-PI, PI).
pub fn combine(sums: &[PoseSums]) -> Option<Pose> {
    let t = total(sums);
    if !(t.w > 0.0 && t.w.is_finite()) {
        return None;
    }
    let inv = 1.0 / t.w;
    let yaw = atan2(t.wsin, t.wcos);
    Some(Pose {
        x: t.wx * inv,
        y: t.wy * inv,
        yaw: if yaw >= PI { -PI } else { yaw },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::SoaMut;
    use crate::partition::{block_count, core_blocks};
    use std::vec;
    use std::vec::Vec;

    fn estimate(x: &mut [f32], y: &mut [f32], t: &mut [f32], w: &mut [f32], cores: usize) -> Pose {
        let parts = SoaMut::new(x, y, t, w);
        let nb = block_count(parts.len());
        let mut sums = vec![PoseSums::default(); nb];
        for k in 0..cores {
            let b = core_blocks(nb, k, cores);
            let r = b.clone();
            block_pose_sums(&parts.as_read(), b, &mut sums[r]);
        }
        combine(&sums).unwrap()
    }

    #[test]
    fn circular_mean_straddles_the_seam() {
        let n = 100;
        let mut x: Vec<f32> = (0..n).map(|i| i as f32 * 0.01).collect();
        let mut y = vec![2.0f32; n];
        // Headings alternate between pi - 0.1 and -pi + 0.1: the mean is pi (= -PI), not 0.
        let mut t: Vec<f32> = (0..n)
            .map(|i| if i % 2 == 0 { PI - 0.1 } else { -PI + 0.1 })
            .collect();
        let mut w = vec![1.0f32; n];
        let p = estimate(&mut x, &mut y, &mut t, &mut w, 1);
        assert_eq!(p.yaw, -PI, "{p:?}");
        assert!((p.x - 0.495).abs() < 1e-5 && (p.y - 2.0).abs() < 1e-6);
        // Weighted towards the positive side: a bit below pi.
        for (i, wi) in w.iter_mut().enumerate() {
            *wi = if i % 2 == 0 { 3.0 } else { 1.0 };
        }
        let p = estimate(&mut x, &mut y, &mut t, &mut w, 4);
        let expect = (3.0 * (PI as f64 - 0.1).sin() + (-(PI as f64) + 0.1).sin())
            .atan2(3.0 * (PI as f64 - 0.1).cos() + (-(PI as f64) + 0.1).cos());
        assert!(
            (p.yaw as f64 - expect).abs() < 1e-6,
            "{} vs {expect}",
            p.yaw
        );
        assert!(p.yaw > 3.0);
    }

    #[test]
    fn weighted_mean_and_core_count_invariance() {
        let n = 1000;
        let mut x: Vec<f32> = (0..n).map(|i| (i as f32 * 0.37).sin() * 3.0).collect();
        let mut y: Vec<f32> = (0..n).map(|i| (i as f32 * 0.11).cos()).collect();
        let mut t: Vec<f32> = (0..n).map(|i| (i as f32 * 0.05).sin() * 0.5).collect();
        let mut w: Vec<f32> = (0..n).map(|i| 0.1 + (i % 7) as f32).collect();
        let p1 = estimate(&mut x, &mut y, &mut t, &mut w, 1);
        for cores in [2, 4, 8] {
            let p = estimate(&mut x, &mut y, &mut t, &mut w, cores);
            assert_eq!(p1.x.to_bits(), p.x.to_bits());
            assert_eq!(p1.y.to_bits(), p.y.to_bits());
            assert_eq!(p1.yaw.to_bits(), p.yaw.to_bits());
        }
        let sw: f64 = w.iter().map(|&v| v as f64).sum();
        let mx: f64 = x
            .iter()
            .zip(&w)
            .map(|(&a, &b)| a as f64 * b as f64)
            .sum::<f64>()
            / sw;
        assert!((p1.x as f64 - mx).abs() < 1e-5);
        assert_eq!(combine(&[PoseSums::default()]), None);
    }
}
