//! Exact Euclidean distance transform of an occupancy grid (Felzenszwalb and Huttenlocher,
//! "Distance Transforms of Sampled Functions", Theory of Computing 2012), truncated at r_max.
//!
//! Two passes of the 1D transform d(q) = min_p (q - p)^2 + f(p): down every column (f = 0 at
//! occupied cells, +inf elsewhere), then along every row on the column results. The 1D pass keeps
//! the lower envelope of the parabolas; the intersection abscissas are rationals, compared by
//! cross-multiplication in i64, so the squared distances (integers, in cells^2) are exact — no
//! float rounding can pick a wrong parabola. Only then are they converted to metres:
//! `sqrt(d2) * resolution` (correctly rounded sqrt, then one rounding), truncated at r_max, and
//! encoded as the distance map's cell type.
//!
//! Cells of unknown occupancy ([`UNKNOWN`]) get r_max in the distance map, like the outside of
//! the map: the beam end-point model explains an end point by a mapped obstacle near it, and an
//! end point in unmapped space is explained by none (the obstacle that stopped the beam is not
//! in the map). Taking their distance to the nearest mapped obstacle instead would reward poses
//! whose beams end in the unmapped space between or around mapped areas; on the simulated maze
//! that made 4,096-particle global localization lock into wrong places (success 78% -> 94%,
//! convergence 12 s -> 4 s with r_max there; `mclsim localize`). Free and occupied cells keep
//! the exact transform.
//!
//! There is no allocator: the caller passes a scratch slice of [`scratch_len`] u32 (the squared
//! column pass plus three line buffers), and the output storage of
//! [`DistanceMap::storage_len`] cells. O(width * height) time.

use crate::map::{
    DistanceCell, DistanceMap, GridGeometry, MapError, OccupancyGrid, OCCUPIED, UNKNOWN,
};
use crate::math;

/// "No site": the squared distance of a line without any occupied cell.
pub const INF: u32 = u32::MAX;

/// Scratch u32 needed by [`distance_transform`] and [`squared_distance_transform`] for a grid:
/// width * height + 3 * max(width, height).
pub fn scratch_len(geometry: &GridGeometry) -> usize {
    geometry.cells() + 3 * geometry.width.max(geometry.height) as usize
}

/// Numerator and denominator of the abscissa where the parabolas rooted at p < r intersect:
/// s = ((f(r) + r^2) - (f(p) + p^2)) / (2 (r - p)), denominator positive.
#[inline(always)]
fn intersection(f: &[u32], p: usize, r: usize) -> (i64, i64) {
    let fp = f[p] as i64 + (p as i64) * (p as i64);
    let fr = f[r] as i64 + (r as i64) * (r as i64);
    (fr - fp, 2 * (r as i64 - p as i64))
}

/// The exact 1D squared distance transform of `f` into `d` (same length), with `v` (same
/// length) as the envelope's stack. Entries of `f` equal to [`INF`] are not sites; if there is
/// no site at all, `d` is all [`INF`].
pub fn transform_1d(f: &[u32], d: &mut [u32], v: &mut [u32]) {
    let n = f.len();
    assert!(d.len() == n && v.len() >= n);
    let mut k = 0usize; // parabolas in the envelope: v[0..k]
    for q in 0..n {
        if f[q] == INF {
            continue;
        }
        // Pop while the new parabola's intersection with the top one lies at or left of the
        // top one's own left boundary (its intersection with the one below it).
        while k >= 2 {
            let (a, b) = (v[k - 2] as usize, v[k - 1] as usize);
            let (n_new, d_new) = intersection(f, b, q);
            let (n_top, d_top) = intersection(f, a, b);
            if n_new * d_top <= n_top * d_new {
                k -= 1;
            } else {
                break;
            }
        }
        v[k] = q as u32;
        k += 1;
    }
    if k == 0 {
        d.fill(INF);
        return;
    }
    let mut j = 0usize;
    for (q, out) in d.iter_mut().enumerate() {
        // Move right while the next parabola's left boundary is strictly left of q.
        while j + 1 < k {
            let (num, den) = intersection(f, v[j] as usize, v[j + 1] as usize);
            if num < q as i64 * den {
                j += 1;
            } else {
                break;
            }
        }
        let p = v[j] as usize;
        let dq = q.abs_diff(p) as u32;
        *out = dq * dq + f[p];
    }
}

/// Exact squared distances in cells^2 from each cell to the nearest occupied cell, row-major into
/// `out` (width * height), [`INF`] everywhere if nothing is occupied. `scratch` needs
/// 3 * max(width, height) u32.
pub fn squared_distance_transform(grid: &OccupancyGrid, out: &mut [u32], scratch: &mut [u32]) {
    let g = grid.geometry();
    let (w, h) = (g.width as usize, g.height as usize);
    let line = w.max(h);
    assert_eq!(out.len(), w * h, "output length");
    assert!(scratch.len() >= 3 * line, "scratch length");
    let (fl, rest) = scratch.split_at_mut(line);
    let (dl, vl) = rest.split_at_mut(line);
    let cells = grid.cells();
    // Columns.
    for x in 0..w {
        for y in 0..h {
            fl[y] = if cells[y * w + x] == OCCUPIED { 0 } else { INF };
        }
        transform_1d(&fl[..h], &mut dl[..h], vl);
        for y in 0..h {
            out[y * w + x] = dl[y];
        }
    }
    // Rows.
    for y in 0..h {
        fl[..w].copy_from_slice(&out[y * w..(y + 1) * w]);
        transform_1d(&fl[..w], &mut dl[..w], vl);
        out[y * w..(y + 1) * w].copy_from_slice(&dl[..w]);
    }
}

/// Distance in metres for a squared distance in cells^2, truncated at r_max:
/// min(sqrt(d2) * resolution, r_max).
pub fn metres(d2: u32, resolution: f32, r_max: f32) -> f32 {
    if d2 == INF {
        return r_max;
    }
    let d = math::sqrt(d2 as f32) * resolution;
    if d < r_max {
        d
    } else {
        r_max
    }
}

/// The truncated distance map of `grid` into `out` (length
/// [`DistanceMap::storage_len`]): exact squared transform, then metres, truncation and encoding;
/// unknown cells and the last cell (the sentinel of lookups outside the map) get r_max. `scratch` needs [`scratch_len`] u32.
pub fn distance_transform<'a, C: DistanceCell>(
    grid: &OccupancyGrid,
    r_max: f32,
    out: &'a mut [C],
    scratch: &mut [u32],
) -> Result<DistanceMap<'a, C>, MapError> {
    let g = *grid.geometry();
    if !(r_max > 0.0 && r_max.is_finite()) {
        return Err(MapError::BadRMax);
    }
    let n = g.cells();
    if out.len() != n + 1 {
        return Err(MapError::WrongLength(n + 1, out.len()));
    }
    if scratch.len() < scratch_len(&g) {
        return Err(MapError::WrongLength(scratch_len(&g), scratch.len()));
    }
    let (sq, lines) = scratch.split_at_mut(n);
    squared_distance_transform(grid, sq, lines);
    for ((o, &d2), &cell) in out.iter_mut().zip(sq.iter()).zip(grid.cells()) {
        let d = if cell == UNKNOWN {
            r_max
        } else {
            metres(d2, g.resolution, r_max)
        };
        *o = C::encode(d, r_max);
    }
    out[n] = C::encode(r_max, r_max);
    DistanceMap::from_cells(g, r_max, out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{FREE, OCCUPIED, UNKNOWN};
    use std::vec;
    use std::vec::Vec;

    /// A small deterministic generator for test maps.
    fn lcg(state: &mut u64) -> u32 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 33) as u32
    }

    fn random_grid(w: u32, h: u32, density_percent: u32, seed: u64) -> Vec<u8> {
        let mut s = seed;
        (0..w * h)
            .map(|_| {
                if lcg(&mut s) % 100 < density_percent {
                    OCCUPIED
                } else {
                    FREE
                }
            })
            .collect()
    }

    fn brute_force(cells: &[u8], w: usize, h: usize) -> Vec<u32> {
        let sites: Vec<(i64, i64)> = (0..w * h)
            .filter(|&k| cells[k] == OCCUPIED)
            .map(|k| ((k % w) as i64, (k / w) as i64))
            .collect();
        (0..w * h)
            .map(|k| {
                let (x, y) = ((k % w) as i64, (k / w) as i64);
                sites
                    .iter()
                    .map(|&(sx, sy)| ((x - sx).pow(2) + (y - sy).pow(2)) as u32)
                    .min()
                    .unwrap_or(INF)
            })
            .collect()
    }

    #[test]
    fn squared_edt_equals_brute_force_on_random_maps() {
        let cases = [
            (1u32, 1u32, 50u32),
            (1, 17, 20),
            (23, 1, 20),
            (40, 30, 1),
            (40, 30, 5),
            (37, 53, 30),
            (64, 64, 0),
            (64, 64, 100),
            (80, 20, 2),
        ];
        for (c, &(w, h, density)) in cases.iter().enumerate() {
            for seed in 0..4u64 {
                let cells = random_grid(w, h, density, seed * 31 + c as u64);
                let g = GridGeometry::new(w, h, 0.05, 0.0, 0.0).unwrap();
                let grid = OccupancyGrid::new(g, &cells).unwrap();
                let mut out = vec![0u32; g.cells()];
                let mut scratch = vec![0u32; 3 * w.max(h) as usize];
                squared_distance_transform(&grid, &mut out, &mut scratch);
                let expect = brute_force(&cells, w as usize, h as usize);
                assert_eq!(out, expect, "{w}x{h} density {density}% seed {seed}");
            }
        }
    }

    #[test]
    fn envelope_handles_ties_and_equal_intersections() {
        // Sites with equal f at symmetric positions produce coincident intersections.
        let f = [INF, 0, INF, INF, 0, INF, 0, 0, INF, INF, INF, 0];
        let mut d = [0u32; 12];
        let mut v = [0u32; 12];
        transform_1d(&f, &mut d, &mut v);
        let expect: Vec<u32> = (0..12i64)
            .map(|q| {
                (0..12i64)
                    .filter(|&p| f[p as usize] != INF)
                    .map(|p| ((q - p) * (q - p)) as u32 + f[p as usize])
                    .min()
                    .unwrap()
            })
            .collect();
        assert_eq!(&d[..], &expect[..]);
        // Non-zero f values (the row pass sees these).
        let f = [9, INF, 4, 25, 1, INF, INF, 0, 16, INF];
        let mut d = [0u32; 10];
        transform_1d(&f, &mut d, &mut v);
        for q in 0..10i64 {
            let e = (0..10i64)
                .filter(|&p| f[p as usize] != INF)
                .map(|p| ((q - p) * (q - p)) as u32 + f[p as usize])
                .min()
                .unwrap();
            assert_eq!(d[q as usize], e, "q {q}");
        }
    }

    #[test]
    fn metric_maps_match_f64_distances_and_quantization_bound() {
        let (w, h) = (60u32, 45u32);
        let r_max = 1.5f32;
        let res = 0.05f32;
        let cells = random_grid(w, h, 2, 7);
        let g = GridGeometry::new(w, h, res, -1.0, 0.5).unwrap();
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut f32_cells = vec![0f32; DistanceMap::<f32>::storage_len(&g)];
        let mut u8_cells = vec![0u8; DistanceMap::<u8>::storage_len(&g)];
        let mf = distance_transform(&grid, r_max, &mut f32_cells, &mut scratch).unwrap();
        let mq = distance_transform(&grid, r_max, &mut u8_cells, &mut scratch).unwrap();
        let exact = brute_force(&cells, w as usize, h as usize);
        let mut worst_f = 0.0f64;
        let mut worst_q = 0.0f64;
        for (k, &e) in exact.iter().enumerate() {
            let truth = if e == INF {
                r_max as f64
            } else {
                ((e as f64).sqrt() * res as f64).min(r_max as f64)
            };
            let ef = (mf.cells()[k] as f64 - truth).abs();
            let eq = (mq.cells()[k].decode(r_max) as f64 - truth).abs();
            worst_f = worst_f.max(ef);
            worst_q = worst_q.max(eq);
        }
        // f32: two roundings (sqrt, times resolution) plus the f32 resolution itself.
        let f32_bound = 2e-7 * r_max as f64;
        assert!(worst_f <= f32_bound, "f32 EDT error {worst_f:e}");
        let q_bound = r_max as f64 / 255.0 / 2.0 + f32_bound + 1e-7;
        assert!(worst_q <= q_bound, "u8 EDT error {worst_q:e} > {q_bound:e}");
        // Quantization really is in play: some error is near the half step.
        assert!(worst_q > 0.8 * r_max as f64 / 510.0);
        // The sentinel and the outside lookup.
        assert_eq!(mf.distance(-5.0, 0.0), r_max);
        assert_eq!(mq.cells()[g.cells()], 255);
    }

    #[test]
    fn unknown_cells_are_r_max_and_do_not_change_the_others() {
        // A row: occupied at 0, free 1..=5, unknown 6..=9.
        let g = GridGeometry::new(10, 1, 0.1, 0.0, 0.0).unwrap();
        let mut cells = vec![FREE; 10];
        cells[0] = OCCUPIED;
        cells[6..].fill(UNKNOWN);
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut out = vec![0f32; 11];
        let m = distance_transform(&grid, 0.75, &mut out, &mut scratch).unwrap();
        let d: Vec<f32> = m.cells()[..10].to_vec();
        let free: Vec<f32> = (0..6).map(|k| (k as f32 * 0.1).min(0.75)).collect();
        assert_eq!(&d[..6], &free[..]);
        assert!(d[6..].iter().all(|&x| x == 0.75), "{d:?}");
        // Unknown cells are not obstacles either: the free cells' distances ignore them.
        cells[6..].fill(FREE);
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut out2 = vec![0f32; 11];
        let m2 = distance_transform(&grid, 0.75, &mut out2, &mut scratch).unwrap();
        assert_eq!(&m2.cells()[..6], &d[..6]);
        assert_eq!(m2.cells()[7], 0.7);
    }

    #[test]
    fn empty_map_is_r_max_everywhere() {
        let g = GridGeometry::new(5, 4, 0.05, 0.0, 0.0).unwrap();
        let cells = vec![FREE; 20];
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut out = vec![0f32; 21];
        let m = distance_transform(&grid, 1.5, &mut out, &mut scratch).unwrap();
        assert!(m.cells().iter().all(|&d| d == 1.5));
    }
}
