//! What the ABI tests share: a small scenario (grid, beams, odometry), the particle sets of
//! every variant in both layouts and their C views, the initial set, the distance maps built
//! through the C functions.
#![allow(dead_code)] // each test crate uses its part

use kernels::fp16::F16;
use kernels::map::{GridGeometry, OccupancyGrid, FREE, OCCUPIED};
use kernels::motion::OdomIncrement;
use kernels::observation::Beam;
use kernels::particles::{Pose, Real, Record};
use kernels::rng::Rng;
use mclsim_kernels_capi::*;

pub const N: usize = 200; // not a multiple of the block, nor of 8 cores' share
pub const CORES: u32 = 8;
pub const SEED: u32 = 7;

pub fn grid() -> (GridGeometry, Vec<u8>) {
    let (w, h) = (30usize, 24usize);
    let mut c = vec![FREE; w * h];
    for j in 0..h {
        for i in 0..w {
            if i == 0 || j == 0 || i == w - 1 || j == h - 1 || (i == 12 && j < 15) {
                c[j * w + i] = OCCUPIED;
            }
        }
    }
    (
        GridGeometry::new(w as u32, h as u32, 0.05, 0.0, 0.0).unwrap(),
        c,
    )
}

pub fn beams() -> Vec<Beam> {
    (0..12)
        .map(|k| Beam::from_polar(0.03, 0.0, -0.5 + 0.09 * k as f32, 0.3 + 0.02 * k as f32))
        .collect()
}

pub const INC: OdomIncrement = OdomIncrement {
    forward: 0.04,
    lateral: 0.01,
    rotation: 0.05,
};

/// Storage of one variant's two particle sets in one layout, and the C views of them.
pub trait Sets<E: Real> {
    type C;
    fn view(&mut self, set: usize, layout: u32) -> Self::C;
}

pub struct Store<E> {
    pub records: [Vec<Record<E>>; 2],
    pub arrays: [[Vec<E>; 4]; 2],
}

impl<E: Real> Store<E> {
    pub fn new(init: &[Record<E>]) -> Self {
        let col = |f: fn(&Record<E>) -> E| init.iter().map(f).collect::<Vec<E>>();
        let a = [col(|r| r.x), col(|r| r.y), col(|r| r.yaw), col(|r| r.w)];
        Store {
            records: [init.to_vec(), init.to_vec()],
            arrays: [a.clone(), a],
        }
    }
    pub fn record(&self, set: usize, layout: u32, i: usize) -> Record<E> {
        if layout == MCL_LAYOUT_AOS {
            self.records[set][i]
        } else {
            let a = &self.arrays[set];
            Record {
                x: a[0][i],
                y: a[1][i],
                yaw: a[2][i],
                w: a[3][i],
            }
        }
    }
}

impl Sets<f32> for Store<f32> {
    type C = MclParticlesF32;
    fn view(&mut self, set: usize, layout: u32) -> MclParticlesF32 {
        let [x, y, yaw, w] = &mut self.arrays[set];
        MclParticlesF32 {
            layout,
            n: N as u32,
            records: self.records[set].as_mut_ptr().cast(),
            x: x.as_mut_ptr(),
            y: y.as_mut_ptr(),
            yaw: yaw.as_mut_ptr(),
            w: w.as_mut_ptr(),
        }
    }
}

impl Sets<F16> for Store<F16> {
    type C = MclParticlesF16;
    fn view(&mut self, set: usize, layout: u32) -> MclParticlesF16 {
        let [x, y, yaw, w] = &mut self.arrays[set];
        MclParticlesF16 {
            layout,
            n: N as u32,
            records: self.records[set].as_mut_ptr().cast(),
            x: x.as_mut_ptr().cast(),
            y: y.as_mut_ptr().cast(),
            yaw: yaw.as_mut_ptr().cast(),
            w: w.as_mut_ptr().cast(),
        }
    }
}

pub fn initial<E: Real>() -> Vec<Record<E>> {
    let rng = Rng::new(SEED).step(0);
    let mut recs = vec![Record::<E>::default(); N];
    kernels::init::gaussian(
        &mut kernels::particles::AosMut(&mut recs),
        0,
        &rng,
        Pose {
            x: 0.8,
            y: 0.6,
            yaw: 0.3,
        },
        0.2,
        0.3,
    );
    recs
}

pub fn maps() -> (Vec<f32>, Vec<u8>, GridGeometry, MclGridGeometry) {
    let (g, cells) = grid();
    let cg = MclGridGeometry {
        width: g.width,
        height: g.height,
        resolution: g.resolution,
        origin_x: g.origin_x,
        origin_y: g.origin_y,
    };
    let n = g.cells() + 1;
    let (mut f, mut q) = (vec![0.0f32; n], vec![0u8; n]);
    let mut scratch = vec![0u32; unsafe { mcl_distance_transform_scratch_len(&cg) } as usize];
    let sl = scratch.len() as u32;
    unsafe {
        let st = mcl_distance_transform_fp32(
            cells.as_ptr(),
            &cg,
            1.5,
            f.as_mut_ptr(),
            n as u32,
            scratch.as_mut_ptr(),
            sl,
        );
        assert_eq!(st, 0);
        let st = mcl_distance_transform_u8(
            cells.as_ptr(),
            &cg,
            1.5,
            q.as_mut_ptr(),
            n as u32,
            scratch.as_mut_ptr(),
            sl,
        );
        assert_eq!(st, 0);
    }
    // The same as the kernels' own transform.
    let grid = OccupancyGrid::new(g, &cells).unwrap();
    let mut f2 = vec![0.0f32; n];
    let mut s2 = vec![0u32; kernels::edt::scratch_len(&g)];
    kernels::edt::distance_transform(&grid, 1.5, &mut f2, &mut s2).unwrap();
    assert_eq!(f, f2);
    (f, q, g, cg)
}

/// The C views of the maps of [`maps`] (r_max 1.5 m).
pub fn c_maps(f: &[f32], q: &[u8], cg: MclGridGeometry) -> (MclMapF32, MclMapU8) {
    (
        MclMapF32 {
            geometry: cg,
            r_max: 1.5,
            cells: f.as_ptr(),
            n_cells: f.len() as u32,
        },
        MclMapU8 {
            geometry: cg,
            r_max: 1.5,
            cells: q.as_ptr(),
            n_cells: q.len() as u32,
        },
    )
}
