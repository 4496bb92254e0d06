//! Particles in L2, processed in L1 chunks with double-buffered DMA (the streamed placement):
//! motion and observation of each worker's particles go through two L1 buffers of `chunk`
//! particles; while the kernel computes chunk c in one buffer, the DMA brings chunk c + 1 into
//! the other, and writes chunk c back when the kernel is done.
//!
//! For each chunk c of the worker's range:
//!
//! 1. wait for chunk c's load (issued one chunk earlier, or before the loop for c = 0);
//! 2. if there is a chunk c + 1: wait for the write-back of chunk c - 1, which used the other
//!    buffer, then start loading chunk c + 1 into it;
//! 3. run the kernel on chunk c in L1;
//! 4. start writing chunk c back;
//!
//! and after the loop wait for the last write-backs. At most two transfers per worker are in
//! flight, 16 for 8 workers: exactly the DMA's 16 ids.
//!
//! One transfer moves several arrays of the SoA set at once: a 2D transfer with rows of
//! `m x bytes` (m = particles in the chunk) every `stride` bytes in L2, packed in L1 (array j of
//! the chunk at `j m bytes`). Motion loads and stores x, y, yaw (3 rows); observation loads all
//! four and stores only w. The kernels see the chunk as an ordinary SoA window and get the
//! chunk's global index for their random draws, so the result is bit-identical to the L1 and
//! plain L2 placements.
//!
//! With the AoS layout a chunk is `m` contiguous records: one 1D transfer of all four values
//! each way (motion writes back w unchanged, observation x, y, yaw unchanged), so the same
//! bits; the store moves 4/3 (motion) or 4 (observation) times the bytes of the SoA store.

use core::ops::Range;

use kernels::map::{DistanceCell, DistanceMap};
use kernels::motion;
use kernels::observation::{self, GridBeam};
use kernels::particles::Real;

use mailbox::ParticleLayout;

use crate::dma::{self, Transfer};
use crate::step::{SetLayout, SetPtr, StepTask};

/// Motion of particles `r` of `set` through the worker's buffers `bufs`.
pub fn motion<E: Real, L: SetLayout<E>>(
    t: &StepTask,
    set: &SetPtr<E>,
    r: Range<usize>,
    bufs: [u32; 2],
) {
    run::<E, L>(
        t.layout,
        set,
        r,
        t.chunk as usize,
        bufs,
        0..3,
        0..3,
        |view, first| motion::predict(view, first, &t.increment, &t.noise, &t.rng),
    );
}

/// Observation of particles `r` of `set` through the worker's buffers `bufs`.
pub fn observe<E: Real, C: DistanceCell, L: SetLayout<E>>(
    t: &StepTask,
    set: &SetPtr<E>,
    r: Range<usize>,
    bufs: [u32; 2],
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
) {
    run::<E, L>(
        t.layout,
        set,
        r,
        t.chunk as usize,
        bufs,
        0..4,
        3..4,
        |view, _| observation::weigh(view, map, beams, &t.model),
    );
}

/// Move arrays `rows` of particles `p` between `set` (L2) and the chunk buffer `buf` (L1); in
/// AoS the whole records (one 1D transfer), whatever `rows`.
fn transfer<E: Real>(
    layout: ParticleLayout,
    to_l1: bool,
    set: &SetPtr<E>,
    p: &Range<usize>,
    buf: u32,
    rows: &Range<u32>,
) -> Transfer {
    if layout == ParticleLayout::Aos {
        let rec = set.stride();
        return dma::start(
            to_l1,
            buf,
            set.base() + p.start as u32 * rec,
            p.len() as u32 * rec,
        );
    }
    let row = (p.len() * E::BYTES) as u32;
    dma::start_rows(
        to_l1,
        buf + rows.start * row,
        set.base() + rows.start * set.stride() + (p.start * E::BYTES) as u32,
        rows.len() as u32,
        row,
        set.stride(),
    )
}

#[allow(clippy::too_many_arguments)]
fn run<E: Real, L: SetLayout<E>>(
    layout: ParticleLayout,
    set: &SetPtr<E>,
    r: Range<usize>,
    chunk: usize,
    bufs: [u32; 2],
    rows_in: Range<u32>,
    rows_out: Range<u32>,
    mut kernel: impl FnMut(&mut L::Write<'_>, usize),
) {
    let chunks = r.len().div_ceil(chunk);
    let part = |c: usize| r.start + c * chunk..(r.start + (c + 1) * chunk).min(r.end);
    let mut loads: [Option<Transfer>; 2] = [None, None];
    let mut stores: [Option<Transfer>; 2] = [None, None];
    if chunks > 0 {
        loads[0] = Some(transfer(layout, true, set, &part(0), bufs[0], &rows_in));
    }
    for c in 0..chunks {
        let (cur, next) = (c % 2, (c + 1) % 2);
        if let Some(l) = loads[cur].take() {
            l.wait();
        }
        if c + 1 < chunks {
            if let Some(s) = stores[next].take() {
                s.wait();
            }
            loads[next] = Some(transfer(
                layout,
                true,
                set,
                &part(c + 1),
                bufs[next],
                &rows_in,
            ));
        }
        let p = part(c);
        let m = p.len();
        let buf = bufs[cur];
        // SAFETY: the buffer is this worker's and its load is complete; the DMA touches the
        // other buffer only. SoA rows the transfer did not load (w for motion) are never read by
        // the kernel.
        let mut view = unsafe { L::chunk(buf, m) };
        kernel(&mut view, p.start);
        stores[cur] = Some(transfer(layout, false, set, &p, buf, &rows_out));
    }
    for s in stores.into_iter().flatten() {
        s.wait();
    }
}
