//! How the particles are split among cores, and the fixed blocks that make reductions
//! partition-invariant.
//!
//! Particles are grouped into blocks of [`BLOCK`] consecutive indices. Every reduction (weight
//! sums, pose sums, resampling prefix sums) first sums each block sequentially in index order,
//! then combines the block results sequentially in block order. Core k of n owns a contiguous run
//! of whole blocks ([`core_blocks`]), so whether one core or eight computed them, the same numbers
//! are added in the same order and the float results are bit-identical.

use core::ops::Range;

/// Particles per reduction block. 16 keeps the per-block results small (a 16,384-particle
/// filter has 1,024 blocks: 4 KiB of partial weight sums) while the per-block overhead stays
/// negligible.
pub const BLOCK: usize = 16;

/// Number of blocks for `n` particles (the last one may be partial).
pub const fn block_count(n: usize) -> usize {
    n.div_ceil(BLOCK)
}

/// Particle range of block `b` among `n` particles.
pub fn block_particles(b: usize, n: usize) -> Range<usize> {
    let start = b * BLOCK;
    start.min(n)..(start + BLOCK).min(n)
}

/// The blocks owned by core `core` of `cores` (contiguous, as even as possible, in core order).
pub fn core_blocks(n_blocks: usize, core: usize, cores: usize) -> Range<usize> {
    assert!(cores > 0 && core < cores, "core {core} of {cores}");
    (n_blocks * core / cores)..(n_blocks * (core + 1) / cores)
}

/// The particles owned by core `core` of `cores`: the particles of its blocks.
pub fn core_particles(n: usize, core: usize, cores: usize) -> Range<usize> {
    let b = core_blocks(block_count(n), core, cores);
    (b.start * BLOCK).min(n)..(b.end * BLOCK).min(n)
}

/// The particles of a run of blocks.
pub fn blocks_particles(blocks: &Range<usize>, n: usize) -> Range<usize> {
    (blocks.start * BLOCK).min(n)..(blocks.end * BLOCK).min(n)
}

/// An even split of `len` items (e.g. resampled slots) for core `core` of `cores`.
pub fn core_share(len: usize, core: usize, cores: usize) -> Range<usize> {
    assert!(cores > 0 && core < cores, "core {core} of {cores}");
    (len * core / cores)..(len * (core + 1) / cores)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_ranges_tile_the_particles_in_whole_blocks() {
        for n in [0usize, 1, 15, 16, 17, 64, 1000, 16384] {
            for cores in [1usize, 2, 3, 4, 8] {
                let mut next = 0;
                for k in 0..cores {
                    let r = core_particles(n, k, cores);
                    assert_eq!(r.start, next);
                    assert!(r.start == n || r.start / BLOCK * BLOCK == r.start);
                    next = r.end;
                }
                assert_eq!(next, n);
            }
        }
        assert_eq!(block_particles(2, 40), 32..40);
        assert_eq!(block_count(33), 3);
    }
}
