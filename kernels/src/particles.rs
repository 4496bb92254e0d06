//! Particle state (x, y, yaw, weight) and its memory layouts.
//!
//! A particle is a pose hypothesis of the drone in map coordinates (metres, radians in [-pi, pi))
//! with an importance weight. Kernels read and write particles through two small traits,
//! [`ParticleRead`] and [`ParticleWrite`], always as f32 values; the layout and the storage type
//! are the view's business:
//!
//! - structure of arrays ([`Soa`], [`SoaMut`]): four separate slices x, y, yaw, w;
//! - array of structures ([`Aos`], [`AosMut`]): one slice of [`Record`]s (the firmware's
//!   default, see below).
//!
//! The element type is [`Real`]: `f32` (variants fp32, fp32qm) or [`F16`] (fp16qm, rounded to
//! nearest even on every store). A view can be a window: a kernel run by core k of n gets a view
//! over its own particles only, so cores never share a mutable slice. Resampling double-buffers
//! the state ([`SoaBuffers`], [`AosBuffers`]): it reads the front set and writes the back set,
//! then the two swap.
//!
//! # Choice of layout: array of structures
//!
//! The firmware runs either layout (mailbox field `layout`, 0 SoA, 1 AoS) with bit-identical
//! results; the default is AoS because it was faster in every configuration measured with the
//! `mclsim profile` scenario (16 beams, 4 updates; ns per particle per update at 400 MHz,
//! `mclsim profile --particles 256,4096 --cores 1,8 --variant V --layout L`):
//!
//! | variant | particles | cores | SoA total | AoS total | AoS vs SoA |
//! |---|---|---|---|---|---|
//! | fp32 | 256 (L1) | 1 | 3388 | 3257 | -3.9 % |
//! | fp32 | 256 (L1) | 8 | 593 | 569 | -3.9 % |
//! | fp32 | 4096 (L2) | 1 | 4019 | 3895 | -3.1 % |
//! | fp32 | 4096 (L2) | 8 | 561 | 547 | -2.5 % |
//! | fp16qm | 256 (L1) | 1 | 3428 | 3372 | -1.6 % |
//! | fp16qm | 256 (L1) | 8 | 588 | 578 | -1.8 % |
//! | fp16qm | 4096 (L2) | 1 | 4064 | 4009 | -1.4 % |
//! | fp16qm | 4096 (L2) | 8 | 559 | 555 | -0.6 % |
//!
//! (The table was measured again after the timing model began to deliver shared-unit requests
//! in exact time order; the per-step figures below are from the first measurement, on an
//! earlier build.)
//!
//! Where the difference comes from (per-region counters of the firmware, slowest worker, per
//! update):
//!
//! - motion (-1.5 to -3 %, both variants): a particle's x, y, yaw are one base address plus
//!   constant offsets instead of three arrays, so fewer address computations and loads
//!   (fp32, 256, 1 core: 4,649 -> 3,875 loads, 3,844 -> 3,076 load stalls, 85.8 k -> 83.2 k
//!   instructions);
//! - resampling (fp32 -7 to -17 %): the draw copies a whole particle from a random source, one
//!   record instead of four scattered values (fp32, 256, 1 core: 17.7 k -> 13.9 k instructions,
//!   215 -> 13 load stalls; 8 cores: TCDM contention 259 -> 151); for fp16qm it is neutral
//!   (+1 to +1.5 % at 1 core, equal at 8);
//! - pose (-3 to -14 %): the weighted sums read x, y, yaw, w of each particle; with one record
//!   the loads come from one base and are scheduled ahead of their use, so load stalls all but
//!   vanish, in L1 and in L2 (fp32, 256, 1 core: 103 -> 4; 4096: 1,543 -> 4; fp16qm 4096:
//!   16,388 -> 4), and TCDM contention on 8 cores falls (fp32 256: 185 -> 39; the four SoA
//!   arrays are a multiple of the 64-byte bank period apart for these counts);
//! - observation (the largest step): within +-1.7 %, the beam loop dominates and reads the pose
//!   once per particle; fp32 is about 1 % faster with AoS, fp16qm 1.3 to 1.7 % slower (the
//!   same loads and fewer instructions, slightly more FPU stalls, more barrier sleep at 8
//!   cores); motion, resampling and pose more than make up for it.
//!
//! With particles streamed by DMA (L2+DMA) an AoS chunk is one contiguous transfer, but the
//! write-back moves whole records (SoA stores only the rows the kernel changed); that placement
//! is not the paper's and was not part of the choice.

use crate::fp16::F16;

/// A storage scalar of the particle state: f32 or f16. Arithmetic is always f32.
pub trait Real: Copy + Default + PartialEq + core::fmt::Debug {
    /// Bytes per value (for memory accounting).
    const BYTES: usize;
    /// The stored value as f32 (exact).
    fn to_f32(self) -> f32;
    /// An f32 rounded to this storage type (round to nearest even).
    fn from_f32(v: f32) -> Self;
}

impl Real for f32 {
    const BYTES: usize = 4;
    #[inline(always)]
    fn to_f32(self) -> f32 {
        self
    }
    #[inline(always)]
    fn from_f32(v: f32) -> Self {
        v
    }
}

impl Real for F16 {
    const BYTES: usize = 2;
    #[inline(always)]
    fn to_f32(self) -> f32 {
        F16::to_f32(self)
    }
    #[inline(always)]
    fn from_f32(v: f32) -> Self {
        F16::from_f32(v)
    }
}

/// A planar pose: position in metres, yaw in radians.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// x in metres.
    pub x: f32,
    /// y in metres.
    pub y: f32,
    /// Yaw in radians, [-pi, pi) when produced by the kernels.
    pub yaw: f32,
}

/// One particle as f32 values: a pose and its weight.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Particle {
    /// The pose hypothesis.
    pub pose: Pose,
    /// The importance weight (not normalized; 1.0 after resampling).
    pub w: f32,
}

/// Read access to a set (or window) of particles, by index within the view.
pub trait ParticleRead {
    /// Number of particles in the view.
    fn len(&self) -> usize;
    /// True if the view holds no particle.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The pose of particle `i`.
    fn pose(&self, i: usize) -> Pose;
    /// The weight of particle `i`.
    fn weight(&self, i: usize) -> f32;
    /// Pose and weight of particle `i`.
    #[inline(always)]
    fn get(&self, i: usize) -> Particle {
        Particle {
            pose: self.pose(i),
            w: self.weight(i),
        }
    }
}

/// Write access to a set (or window) of particles.
pub trait ParticleWrite: ParticleRead {
    /// Store the pose of particle `i` (rounded to the storage type).
    fn set_pose(&mut self, i: usize, p: Pose);
    /// Store the weight of particle `i` (rounded to the storage type).
    fn set_weight(&mut self, i: usize, w: f32);
    /// Store pose and weight of particle `i`.
    #[inline(always)]
    fn set(&mut self, i: usize, p: Particle) {
        self.set_pose(i, p.pose);
        self.set_weight(i, p.w);
    }
}

/// Structure-of-arrays view for reading: four slices of equal length.
#[derive(Clone, Copy, Debug)]
pub struct Soa<'a, E> {
    x: &'a [E],
    y: &'a [E],
    yaw: &'a [E],
    w: &'a [E],
}

impl<'a, E: Real> Soa<'a, E> {
    /// A view over four slices; panics if their lengths differ.
    pub fn new(x: &'a [E], y: &'a [E], yaw: &'a [E], w: &'a [E]) -> Self {
        let n = x.len();
        assert!(
            y.len() == n && yaw.len() == n && w.len() == n,
            "SoA slices differ in length"
        );
        Soa { x, y, yaw, w }
    }
    /// The window [begin, end) of this view.
    pub fn window(&self, begin: usize, end: usize) -> Soa<'a, E> {
        Soa {
            x: &self.x[begin..end],
            y: &self.y[begin..end],
            yaw: &self.yaw[begin..end],
            w: &self.w[begin..end],
        }
    }
}

impl<E: Real> ParticleRead for Soa<'_, E> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.x.len()
    }
    #[inline(always)]
    fn pose(&self, i: usize) -> Pose {
        Pose {
            x: self.x[i].to_f32(),
            y: self.y[i].to_f32(),
            yaw: self.yaw[i].to_f32(),
        }
    }
    #[inline(always)]
    fn weight(&self, i: usize) -> f32 {
        self.w[i].to_f32()
    }
}

/// Structure-of-arrays view for reading and writing.
#[derive(Debug)]
pub struct SoaMut<'a, E> {
    x: &'a mut [E],
    y: &'a mut [E],
    yaw: &'a mut [E],
    w: &'a mut [E],
}

impl<'a, E: Real> SoaMut<'a, E> {
    /// A view over four slices; panics if their lengths differ.
    pub fn new(x: &'a mut [E], y: &'a mut [E], yaw: &'a mut [E], w: &'a mut [E]) -> Self {
        let n = x.len();
        assert!(
            y.len() == n && yaw.len() == n && w.len() == n,
            "SoA slices differ in length"
        );
        SoaMut { x, y, yaw, w }
    }
    /// The window [begin, end), borrowed mutably.
    pub fn window(&mut self, begin: usize, end: usize) -> SoaMut<'_, E> {
        SoaMut {
            x: &mut self.x[begin..end],
            y: &mut self.y[begin..end],
            yaw: &mut self.yaw[begin..end],
            w: &mut self.w[begin..end],
        }
    }
    /// A read-only view of the same particles.
    pub fn as_read(&self) -> Soa<'_, E> {
        Soa {
            x: self.x,
            y: self.y,
            yaw: self.yaw,
            w: self.w,
        }
    }
}

impl<E: Real> ParticleRead for SoaMut<'_, E> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.x.len()
    }
    #[inline(always)]
    fn pose(&self, i: usize) -> Pose {
        Pose {
            x: self.x[i].to_f32(),
            y: self.y[i].to_f32(),
            yaw: self.yaw[i].to_f32(),
        }
    }
    #[inline(always)]
    fn weight(&self, i: usize) -> f32 {
        self.w[i].to_f32()
    }
}

impl<E: Real> ParticleWrite for SoaMut<'_, E> {
    #[inline(always)]
    fn set_pose(&mut self, i: usize, p: Pose) {
        self.x[i] = E::from_f32(p.x);
        self.y[i] = E::from_f32(p.y);
        self.yaw[i] = E::from_f32(p.yaw);
    }
    #[inline(always)]
    fn set_weight(&mut self, i: usize, w: f32) {
        self.w[i] = E::from_f32(w);
    }
}

/// One particle stored contiguously (array-of-structures layout).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[repr(C)]
pub struct Record<E> {
    /// x in metres.
    pub x: E,
    /// y in metres.
    pub y: E,
    /// Yaw in radians.
    pub yaw: E,
    /// Weight.
    pub w: E,
}

/// Array-of-structures view for reading.
#[derive(Clone, Copy, Debug)]
pub struct Aos<'a, E>(pub &'a [Record<E>]);

/// Array-of-structures view for reading and writing.
#[derive(Debug)]
pub struct AosMut<'a, E>(pub &'a mut [Record<E>]);

impl<E: Real> ParticleRead for Aos<'_, E> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.0.len()
    }
    #[inline(always)]
    fn pose(&self, i: usize) -> Pose {
        let r = &self.0[i];
        Pose {
            x: r.x.to_f32(),
            y: r.y.to_f32(),
            yaw: r.yaw.to_f32(),
        }
    }
    #[inline(always)]
    fn weight(&self, i: usize) -> f32 {
        self.0[i].w.to_f32()
    }
}

impl<E: Real> ParticleRead for AosMut<'_, E> {
    #[inline(always)]
    fn len(&self) -> usize {
        self.0.len()
    }
    #[inline(always)]
    fn pose(&self, i: usize) -> Pose {
        Aos(&*self.0).pose(i)
    }
    #[inline(always)]
    fn weight(&self, i: usize) -> f32 {
        self.0[i].w.to_f32()
    }
}

impl<E: Real> ParticleWrite for AosMut<'_, E> {
    #[inline(always)]
    fn set_pose(&mut self, i: usize, p: Pose) {
        let r = &mut self.0[i];
        r.x = E::from_f32(p.x);
        r.y = E::from_f32(p.y);
        r.yaw = E::from_f32(p.yaw);
    }
    #[inline(always)]
    fn set_weight(&mut self, i: usize, w: f32) {
        self.0[i].w = E::from_f32(w);
    }
}

/// A double-buffered particle set in some layout: the front set is the current state, the back
/// set receives the resampled particles, then [`DoubleBuffer::swap`] exchanges them.
pub trait DoubleBuffer {
    /// Storage type of the state.
    type Elem: Real;
    /// Read view of the front set.
    type Front<'b>: ParticleRead
    where
        Self: 'b;
    /// Mutable view of a window of one set.
    type Window<'b>: ParticleWrite
    where
        Self: 'b;
    /// Number of particles (per set).
    fn len(&self) -> usize;
    /// True if there are no particles.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The front set, read-only.
    fn front(&self) -> Self::Front<'_>;
    /// The window [begin, end) of the front set, mutable.
    fn front_window(&mut self, begin: usize, end: usize) -> Self::Window<'_>;
    /// The front set read-only together with the window [begin, end) of the back set, mutable.
    fn front_and_back_window(
        &mut self,
        begin: usize,
        end: usize,
    ) -> (Self::Front<'_>, Self::Window<'_>);
    /// Exchange front and back.
    fn swap(&mut self);
}

/// Double-buffered structure of arrays: two sets of four slices.
#[derive(Debug)]
pub struct SoaBuffers<'a, E> {
    sets: [[&'a mut [E]; 4]; 2],
    front: usize,
}

impl<'a, E: Real> SoaBuffers<'a, E> {
    /// Two sets of (x, y, yaw, w) slices, all of the same length; `a` is the initial front set.
    pub fn new(a: [&'a mut [E]; 4], b: [&'a mut [E]; 4]) -> Self {
        let n = a[0].len();
        assert!(
            a.iter().chain(b.iter()).all(|s| s.len() == n),
            "SoA buffer slices differ in length"
        );
        SoaBuffers {
            sets: [a, b],
            front: 0,
        }
    }
}

fn soa_window<'b, E: Real>(set: &'b mut [&mut [E]; 4], begin: usize, end: usize) -> SoaMut<'b, E> {
    let [x, y, yaw, w] = set;
    SoaMut::new(
        &mut x[begin..end],
        &mut y[begin..end],
        &mut yaw[begin..end],
        &mut w[begin..end],
    )
}

impl<'a, E: Real> DoubleBuffer for SoaBuffers<'a, E> {
    type Elem = E;
    type Front<'b>
        = Soa<'b, E>
    where
        Self: 'b;
    type Window<'b>
        = SoaMut<'b, E>
    where
        Self: 'b;
    fn len(&self) -> usize {
        self.sets[0][0].len()
    }
    fn front(&self) -> Soa<'_, E> {
        let s = &self.sets[self.front];
        Soa::new(s[0], s[1], s[2], s[3])
    }
    fn front_window(&mut self, begin: usize, end: usize) -> SoaMut<'_, E> {
        soa_window(&mut self.sets[self.front], begin, end)
    }
    fn front_and_back_window(&mut self, begin: usize, end: usize) -> (Soa<'_, E>, SoaMut<'_, E>) {
        let [a, b] = &mut self.sets;
        let (f, bk) = if self.front == 0 { (a, b) } else { (b, a) };
        (Soa::new(f[0], f[1], f[2], f[3]), soa_window(bk, begin, end))
    }
    fn swap(&mut self) {
        self.front ^= 1;
    }
}

/// Double-buffered array of structures: two slices of records.
#[derive(Debug)]
pub struct AosBuffers<'a, E> {
    sets: [&'a mut [Record<E>]; 2],
    front: usize,
}

impl<'a, E: Real> AosBuffers<'a, E> {
    /// Two record slices of the same length; `a` is the initial front set.
    pub fn new(a: &'a mut [Record<E>], b: &'a mut [Record<E>]) -> Self {
        assert_eq!(a.len(), b.len(), "AoS buffers differ in length");
        AosBuffers {
            sets: [a, b],
            front: 0,
        }
    }
}

impl<'a, E: Real> DoubleBuffer for AosBuffers<'a, E> {
    type Elem = E;
    type Front<'b>
        = Aos<'b, E>
    where
        Self: 'b;
    type Window<'b>
        = AosMut<'b, E>
    where
        Self: 'b;
    fn len(&self) -> usize {
        self.sets[0].len()
    }
    fn front(&self) -> Aos<'_, E> {
        Aos(self.sets[self.front])
    }
    fn front_window(&mut self, begin: usize, end: usize) -> AosMut<'_, E> {
        AosMut(&mut self.sets[self.front][begin..end])
    }
    fn front_and_back_window(&mut self, begin: usize, end: usize) -> (Aos<'_, E>, AosMut<'_, E>) {
        let [a, b] = &mut self.sets;
        let (f, bk) = if self.front == 0 { (a, b) } else { (b, a) };
        (Aos(f), AosMut(&mut bk[begin..end]))
    }
    fn swap(&mut self) {
        self.front ^= 1;
    }
}

/// Set every particle of the view to weight 1 (the state right after resampling).
pub fn reset_weights<P: ParticleWrite>(parts: &mut P) {
    for i in 0..parts.len() {
        parts.set_weight(i, 1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec;

    #[test]
    fn soa_and_aos_store_the_same_rounded_values() {
        let p = Particle {
            pose: Pose {
                x: 1.234_567,
                y: -7.654_321,
                yaw: 3.0,
            },
            w: 0.123_456_7,
        };
        let (mut x, mut y, mut t, mut w) = (
            vec![F16(0); 3],
            vec![F16(0); 3],
            vec![F16(0); 3],
            vec![F16(0); 3],
        );
        let mut soa = SoaMut::new(&mut x, &mut y, &mut t, &mut w);
        soa.set(1, p);
        let mut recs = vec![Record::<F16>::default(); 3];
        let mut aos = AosMut(&mut recs);
        aos.set(1, p);
        assert_eq!(soa.get(1), aos.get(1));
        assert_eq!(soa.get(1).pose.x, F16::from_f32(1.234_567).to_f32());
        assert_ne!(soa.get(1).pose.x, 1.234_567);
        let mut xs = vec![0.0f32; 2];
        let (mut ys, mut ts, mut ws) = (xs.clone(), xs.clone(), xs.clone());
        let mut s32 = SoaMut::new(&mut xs, &mut ys, &mut ts, &mut ws);
        s32.set(0, p);
        assert_eq!(s32.get(0), p);
    }

    #[test]
    fn buffers_swap_and_windows_index_from_their_start() {
        let mut v: [std::vec::Vec<f32>; 8] = core::array::from_fn(|k| vec![k as f32; 10]);
        let [a0, a1, a2, a3, b0, b1, b2, b3] = &mut v;
        let mut bufs = SoaBuffers::new([a0, a1, a2, a3], [b0, b1, b2, b3]);
        assert_eq!(bufs.front().pose(3).x, 0.0);
        {
            let (front, mut back) = bufs.front_and_back_window(4, 6);
            assert_eq!(back.len(), 2);
            back.set(0, front.get(9));
            assert_eq!(back.pose(0).x, 0.0);
        }
        bufs.swap();
        assert_eq!(bufs.front().pose(4).x, 0.0);
        assert_eq!(bufs.front().pose(3).x, 4.0);
        let mut win = bufs.front_window(2, 5);
        win.set_weight(0, 9.0);
        assert_eq!(bufs.front().weight(2), 9.0);
    }
}
