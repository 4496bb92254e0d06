//! Systematic resampling ("the resampling wheel"), split across cores with per-block partial
//! weight sums as in the paper (section III-C-2).
//!
//! One uniform random number u in [0, 1) places the first of N evenly spaced arrows; arrow j
//! points at a_j = (u + j) W / N on the cumulative weight axis (W = total weight), and picks the
//! particle whose cumulative interval [c_(i-1), c_i) contains it. Three phases:
//!
//! 1. **Partial sums** ([`block_sums`], per core): each block of [`BLOCK`] particles sums its
//!    weights sequentially (this is the paper's normalization pass; nothing is divided, the
//!    division by W is folded into the arrow spacing W / N).
//! 2. **Plan** ([`Plan::new`], one core, or every core redundantly: it is cheap and
//!    deterministic): an exclusive prefix over the blocks in block order gives each block's
//!    starting cumulative weight P_b, the total W, the spacing and u.
//! 3. **Draw**, per core, in one of two ways that produce the same bits:
//!    - [`draw_by_source`] (the paper's figure): core k walks its own source blocks and writes
//!      the copies of the arrows that fall in its part of the wheel; how many that is depends on
//!      the weights, so the destination range comes from [`Plan::slots_for_blocks`].
//!    - [`draw_by_destination`]: core k fills an even share of the destination slots, finding
//!      its first source particle by binary search over P_b. The copying, which dominates, is
//!      balanced whatever the weights.
//!
//! Cumulative weights are defined as c_i = P_b + s_i, with s_i the running sum inside block b
//! starting from 0, so the last c of a block equals P_(b+1) bit for bit and c is monotone:
//! every core, and either draw method, sees the very same wheel. Resampled particles get weight 1.
//! If the total weight is not a positive normal number (all weights zero, or NaN/inf) the wheel
//! is meaningless: the plan is "degenerate" and the draw copies particle j to slot j.
//!
//! Precision: arrow positions carry the f32 rounding of u + j, at most 2^-24 j arrow spacings
//! (2^-10 of a spacing at N = 16,384), and the cumulative sums their own rounding; arrows that
//! land at or beyond W go to the last particle. These only move a copy to a neighbouring
//! particle when an arrow falls within that distance of an interval's end, and they are the
//! same on every core count and on host and target.

use core::ops::Range;

use crate::particles::{Particle, ParticleRead, ParticleWrite};
use crate::partition::{block_count, block_particles, BLOCK};
use crate::rng::{StepRng, STREAM_RESAMPLE};

/// Phase 1: the weight sum of each block in `blocks` into `out` (one entry per block, in order).
pub fn block_sums<P: ParticleRead>(parts: &P, blocks: Range<usize>, out: &mut [f32]) {
    let n = parts.len();
    assert_eq!(out.len(), blocks.len(), "one output per block");
    for (o, b) in out.iter_mut().zip(blocks) {
        let mut s = 0.0f32;
        for i in block_particles(b, n) {
            s += parts.weight(i);
        }
        *o = s;
    }
}

/// Phase 2: the resampling wheel of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// Number of particles N.
    pub n: usize,
    /// Total weight W.
    pub total: f32,
    /// Arrow spacing W / N.
    pub spacing: f32,
    /// Offset of the first arrow, in arrow spacings, in [0, 1).
    pub u: f32,
    /// True if W is not a positive normal number: the draw then copies slot j from particle j.
    pub degenerate: bool,
}

impl Plan {
    /// Turn the block sums in `prefix[..nb]` (nb = number of blocks) into the exclusive prefix
    /// P_0..P_nb in place (`prefix.len() == nb + 1`, P_nb = W) and draw u from `rng`.
    pub fn new(prefix: &mut [f32], n: usize, rng: &StepRng) -> Plan {
        Self::with_offset(prefix, n, rng.uniform(0, STREAM_RESAMPLE))
    }

    /// As [`Plan::new`] with a given offset `u` in [0, 1).
    pub fn with_offset(prefix: &mut [f32], n: usize, u: f32) -> Plan {
        let nb = block_count(n);
        assert_eq!(
            prefix.len(),
            nb + 1,
            "prefix needs one entry per block plus one"
        );
        assert!(n <= crate::rng::MAX_PARTICLES);
        let mut running = 0.0f32;
        for p in prefix[..nb].iter_mut() {
            let s = *p;
            *p = running;
            running += s;
        }
        prefix[nb] = running;
        let spacing = if n > 0 { running / n as f32 } else { 0.0 };
        let degenerate = !(running.is_finite() && spacing >= f32::MIN_POSITIVE);
        Plan {
            n,
            total: running,
            spacing,
            u,
            degenerate,
        }
    }

    /// Position of arrow j on the cumulative weight axis.
    #[inline(always)]
    pub fn arrow(&self, j: usize) -> f32 {
        (self.u + j as f32) * self.spacing
    }

    /// The number of arrows strictly below `c`: the first slot whose arrow is at or above `c`.
    /// One divide for the estimate, then exact correction against [`Plan::arrow`].
    pub fn arrows_below(&self, c: f32) -> usize {
        let n = self.n;
        let guess = c / self.spacing - self.u;
        let mut j = if guess > 0.0 {
            let g = guess as u32 as usize; // saturating truncation
            g.min(n)
        } else {
            0
        };
        while j < n && self.arrow(j) < c {
            j += 1;
        }
        while j > 0 && self.arrow(j - 1) >= c {
            j -= 1;
        }
        j
    }

    /// The destination slots that [`draw_by_source`] writes for source `blocks` (given the
    /// prefix from [`Plan::new`]).
    pub fn slots_for_blocks(&self, prefix: &[f32], blocks: &Range<usize>) -> Range<usize> {
        let nb = block_count(self.n);
        if self.degenerate {
            let n = self.n;
            return (blocks.start * BLOCK).min(n)..(blocks.end * BLOCK).min(n);
        }
        let lo = if blocks.start == 0 {
            0
        } else {
            self.arrows_below(prefix[blocks.start])
        };
        let hi = if blocks.end >= nb {
            self.n
        } else {
            self.arrows_below(prefix[blocks.end])
        };
        lo..hi.max(lo)
    }
}

/// A resampled copy: the pose with weight 1.
#[inline(always)]
fn copy_of(p: Particle) -> Particle {
    Particle {
        pose: p.pose,
        w: 1.0,
    }
}

/// Phase 3, by source: copy the particles of source `blocks` to the arrows that fall in their
/// intervals. `dst` is the window of destination slots `plan.slots_for_blocks(prefix, &blocks)`.
pub fn draw_by_source<S: ParticleRead, D: ParticleWrite>(
    src: &S,
    plan: &Plan,
    prefix: &[f32],
    blocks: Range<usize>,
    dst: &mut D,
) {
    let n = plan.n;
    assert_eq!(src.len(), n);
    let slots = plan.slots_for_blocks(prefix, &blocks);
    assert_eq!(
        dst.len(),
        slots.len(),
        "destination window must match slots_for_blocks"
    );
    if plan.degenerate {
        for (k, i) in slots.enumerate() {
            dst.set(k, copy_of(src.get(i)));
        }
        return;
    }
    let first = slots.start;
    let mut j = slots.start;
    for b in blocks {
        let base = prefix[b];
        let mut s = 0.0f32;
        for i in block_particles(b, n) {
            s += src.weight(i);
            let c = base + s;
            let last = i + 1 == n;
            if j < slots.end && (plan.arrow(j) < c || last) {
                let p = copy_of(src.get(i));
                while j < slots.end && (plan.arrow(j) < c || last) {
                    dst.set(j - first, p);
                    j += 1;
                }
            }
        }
    }
    debug_assert_eq!(j, slots.end);
}

/// Phase 3, by destination: fill destination `slots` (`dst` is their window).
pub fn draw_by_destination<S: ParticleRead, D: ParticleWrite>(
    src: &S,
    plan: &Plan,
    prefix: &[f32],
    slots: Range<usize>,
    dst: &mut D,
) {
    let n = plan.n;
    assert_eq!(src.len(), n);
    assert_eq!(
        dst.len(),
        slots.len(),
        "destination window must match the slots"
    );
    if slots.is_empty() {
        return;
    }
    if plan.degenerate {
        for (k, i) in slots.enumerate() {
            dst.set(k, copy_of(src.get(i)));
        }
        return;
    }
    let nb = block_count(n);
    // The block of the first arrow: the first b with P_(b+1) > a (binary search), else the last.
    let a0 = plan.arrow(slots.start);
    let (mut lo, mut hi) = (0usize, nb);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if prefix[mid + 1] > a0 {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let mut b = lo.min(nb - 1);
    let mut i = b * BLOCK;
    let mut next_block = i + BLOCK;
    let mut s = src.weight(i);
    let mut c = prefix[b] + s;
    for (k, j) in slots.enumerate() {
        let a = plan.arrow(j);
        while c <= a && i + 1 < n {
            i += 1;
            if i == next_block {
                b += 1;
                next_block += BLOCK;
                s = 0.0;
            }
            s += src.weight(i);
            c = prefix[b] + s;
        }
        dst.set(k, copy_of(src.get(i)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::{Pose, SoaMut};
    use crate::partition::{core_blocks, core_share};
    use crate::rng::Rng;
    use std::vec;
    use std::vec::Vec;

    struct Set {
        x: Vec<f32>,
        y: Vec<f32>,
        t: Vec<f32>,
        w: Vec<f32>,
    }

    impl Set {
        fn new(weights: &[f32]) -> Set {
            let n = weights.len();
            Set {
                x: (0..n).map(|i| i as f32).collect(),
                y: vec![0.0; n],
                t: vec![0.0; n],
                w: weights.to_vec(),
            }
        }
        fn view(&mut self) -> SoaMut<'_, f32> {
            SoaMut::new(&mut self.x, &mut self.y, &mut self.t, &mut self.w)
        }
    }

    /// Resample with `cores` cores and either method; returns the source index of every slot.
    fn resample(weights: &[f32], u: f32, cores: usize, by_source: bool) -> Vec<usize> {
        let n = weights.len();
        let mut src = Set::new(weights);
        let mut dst = Set::new(&vec![0.0; n]);
        let sv = src.view();
        let nb = block_count(n);
        let mut prefix = vec![0.0f32; nb + 1];
        for k in 0..cores {
            let blocks = core_blocks(nb, k, cores);
            let r = blocks.clone();
            block_sums(&sv.as_read(), blocks, &mut prefix[r]);
        }
        let plan = Plan::with_offset(&mut prefix, n, u);
        let mut dv = dst.view();
        for k in 0..cores {
            if by_source {
                let blocks = core_blocks(nb, k, cores);
                let slots = plan.slots_for_blocks(&prefix, &blocks);
                let mut win = dv.window(slots.start, slots.end);
                draw_by_source(&sv.as_read(), &plan, &prefix, blocks, &mut win);
            } else {
                let slots = core_share(n, k, cores);
                let mut win = dv.window(slots.start, slots.end);
                draw_by_destination(&sv.as_read(), &plan, &prefix, slots, &mut win);
            }
        }
        (0..n)
            .map(|j| {
                assert_eq!(dv.weight(j), 1.0);
                dv.pose(j).x as usize
            })
            .collect()
    }

    fn lcg(state: &mut u64) -> f32 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 40) as f32 / (1u64 << 24) as f32
    }

    #[test]
    fn counts_are_floor_or_ceil_of_n_times_normalized_weight() {
        let mut s = 5u64;
        for (n, zeros) in [
            (64usize, false),
            (1000, false),
            (1000, true),
            (4096, true),
            (33, false),
        ] {
            for trial in 0..5 {
                let weights: Vec<f32> = (0..n)
                    .map(|_| {
                        let v = lcg(&mut s);
                        if zeros && v < 0.3 {
                            0.0
                        } else {
                            v * v * v
                        }
                    })
                    .collect();
                let u = lcg(&mut s);
                let picks = resample(&weights, u, 1, true);
                let mut counts = vec![0usize; n];
                for &p in &picks {
                    counts[p] += 1;
                }
                let total: f64 = weights.iter().map(|&w| w as f64).sum();
                for i in 0..n {
                    let e = n as f64 * weights[i] as f64 / total;
                    let c = counts[i] as f64;
                    // floor/ceil, with slack for f32 rounding of the cumulative sums.
                    assert!(
                        c >= e.floor() - 1.0 && c <= e.ceil() + 1.0,
                        "n {n} trial {trial} particle {i}: count {c} expected {e}"
                    );
                    if weights[i] == 0.0 {
                        assert_eq!(counts[i], 0, "zero weight picked");
                    }
                    // Exact floor/ceil unless e is within float noise of an integer.
                    let frac = e - e.floor();
                    if frac > 1e-3 && frac < 1.0 - 1e-3 {
                        assert!(c == e.floor() || c == e.ceil(), "particle {i}: {c} vs {e}");
                    }
                }
                // Sorted output (systematic resampling preserves order).
                assert!(picks.windows(2).all(|p| p[0] <= p[1]));
            }
        }
    }

    #[test]
    fn all_core_counts_and_both_methods_give_the_same_slots() {
        let mut s = 17u64;
        for n in [1usize, 15, 16, 17, 100, 1024, 3000] {
            let weights: Vec<f32> = (0..n)
                .map(|i| {
                    let v = lcg(&mut s);
                    // One heavy particle in the middle stresses the balance.
                    if i == n / 2 {
                        500.0
                    } else if v < 0.2 {
                        0.0
                    } else {
                        v
                    }
                })
                .collect();
            let u = lcg(&mut s);
            let reference = resample(&weights, u, 1, true);
            for cores in [1usize, 2, 3, 4, 8] {
                assert_eq!(
                    resample(&weights, u, cores, true),
                    reference,
                    "by source, {cores}"
                );
                assert_eq!(
                    resample(&weights, u, cores, false),
                    reference,
                    "by dest, {cores}"
                );
            }
        }
    }

    #[test]
    fn extreme_offsets_and_degenerate_weights() {
        let w = vec![1.0f32; 50];
        for u in [0.0f32, 0.5] {
            let picks = resample(&w, u, 3, true);
            assert_eq!(picks, (0..50).collect::<Vec<_>>(), "u = {u}");
            assert_eq!(resample(&w, u, 4, false), picks);
        }
        // u just below 1: u + j rounds up to j + 1 for some j, so arrows land exactly on an
        // interval's upper end and move to the next particle (a shift below 2^-24 j spacings).
        // Still a valid draw, and the same for every split.
        let u = 0.999_999_94;
        let picks = resample(&w, u, 1, true);
        assert_eq!(picks.len(), 50);
        assert!(picks.windows(2).all(|p| p[1] >= p[0] && p[1] - p[0] <= 2));
        for cores in [2, 8] {
            assert_eq!(resample(&w, u, cores, true), picks);
            assert_eq!(resample(&w, u, cores, false), picks);
        }
        // All zero: identity.
        let z = vec![0.0f32; 40];
        assert_eq!(resample(&z, 0.5, 2, true), (0..40).collect::<Vec<_>>());
        assert_eq!(resample(&z, 0.5, 8, false), (0..40).collect::<Vec<_>>());
        // One particle holds all the weight.
        let mut one = vec![0.0f32; 40];
        one[39] = 2.0;
        assert!(resample(&one, 0.3, 4, true).iter().all(|&p| p == 39));
        assert!(resample(&one, 0.3, 4, false).iter().all(|&p| p == 39));
        one[39] = 0.0;
        one[0] = 2.0;
        assert!(resample(&one, 0.99, 4, true).iter().all(|&p| p == 0));
        assert!(resample(&one, 0.99, 4, false).iter().all(|&p| p == 0));
    }

    #[test]
    fn plan_draws_its_offset_from_the_rng() {
        let mut prefix = vec![1.0f32, 2.0, 0.0];
        let r = Rng::new(4).step(2);
        let plan = Plan::new(&mut prefix, 20, &r);
        assert_eq!(prefix, vec![0.0, 1.0, 3.0]);
        assert_eq!(plan.u, r.uniform(0, STREAM_RESAMPLE));
        assert!((0.0..1.0).contains(&plan.u));
        assert_eq!(plan.total, 3.0);
        let _ = Pose::default();
    }
}
