//! The map: an occupancy grid and its truncated Euclidean distance transform (EDT), with the
//! lookup the observation model does for every beam.
//!
//! Geometry follows the ROS map convention: cell (i, j) (column i, row j, row-major storage
//! `j * width + i`) covers [origin_x + i res, origin_x + (i + 1) res) x [origin_y + j res, ...).
//! A point is mapped to its cell by multiplying by the inverse resolution and truncating with
//! `fcvt.w.s ..., rtz`: no divide and no `roundf` per lookup. (The C lineage of the paper uses
//! `roundf((x - origin) / res)`, i.e. cells centred on the grid points; that is the same lookup
//! with the origin shifted by half a cell.)
//!
//! The distance map stores, per cell, the distance in metres from the cell centre to the
//! nearest occupied cell centre, truncated at `r_max`, either as f32 or quantized to u8
//! (0..=255 for 0..=r_max; [`DistanceCell`]). Points outside the map read `r_max`: the storage
//! has one extra cell after the grid holding `r_max`, and the lookup selects that index, so
//! there is no separate "outside" path.

use crate::math::trunc_i32;

/// Cell state: free space.
pub const FREE: u8 = 0;
/// Cell state: occupied (an obstacle; the sites of the distance transform).
pub const OCCUPIED: u8 = 1;
/// Cell state: unknown (treated like free space by the distance transform).
pub const UNKNOWN: u8 = 2;

/// The largest width or height accepted (squared distances then fit in a u32).
pub const MAX_SIDE: u32 = 32_767;

/// Why a map was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapError {
    /// Width or height is zero or above [`MAX_SIDE`].
    BadSize,
    /// The resolution is not a positive finite number.
    BadResolution,
    /// The origin is not finite.
    BadOrigin,
    /// r_max is not a positive finite number.
    BadRMax,
    /// A slice has the wrong length (expected, got).
    WrongLength(usize, usize),
    /// The distance storage's last cell does not hold r_max.
    BadSentinel,
}

/// Size, resolution and placement of a grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridGeometry {
    /// Cells per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Metres per cell side (0.05 in the paper).
    pub resolution: f32,
    /// World x of the outer corner of cell (0, 0), metres.
    pub origin_x: f32,
    /// World y of the outer corner of cell (0, 0), metres.
    pub origin_y: f32,
}

impl GridGeometry {
    /// A geometry, checked.
    pub fn new(
        width: u32,
        height: u32,
        resolution: f32,
        origin_x: f32,
        origin_y: f32,
    ) -> Result<Self, MapError> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(MapError::BadSize);
        }
        if !(resolution > 0.0 && resolution.is_finite()) {
            return Err(MapError::BadResolution);
        }
        if !(origin_x.is_finite() && origin_y.is_finite()) {
            return Err(MapError::BadOrigin);
        }
        Ok(GridGeometry {
            width,
            height,
            resolution,
            origin_x,
            origin_y,
        })
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.width as usize * self.height as usize
    }

    /// 1 / resolution (one divide, done once per map or per step).
    pub fn inv_resolution(&self) -> f32 {
        1.0 / self.resolution
    }

    /// The cell holding world point (x, y), or None outside the grid.
    pub fn cell_of(&self, x: f32, y: f32) -> Option<(u32, u32)> {
        let inv = self.inv_resolution();
        let gx = (x - self.origin_x) * inv;
        let gy = (y - self.origin_y) * inv;
        if gx >= 0.0 && gy >= 0.0 && gx < self.width as f32 && gy < self.height as f32 {
            Some((trunc_i32(gx) as u32, trunc_i32(gy) as u32))
        } else {
            None
        }
    }

    /// World coordinates of the centre of cell (i, j).
    pub fn cell_centre(&self, i: u32, j: u32) -> (f32, f32) {
        (
            self.origin_x + (i as f32 + 0.5) * self.resolution,
            self.origin_y + (j as f32 + 0.5) * self.resolution,
        )
    }
}

/// An occupancy grid: one byte per cell ([`FREE`], [`OCCUPIED`], [`UNKNOWN`]), row-major.
#[derive(Clone, Copy, Debug)]
pub struct OccupancyGrid<'a> {
    geometry: GridGeometry,
    cells: &'a [u8],
}

impl<'a> OccupancyGrid<'a> {
    /// A grid over `cells` (length width * height).
    pub fn new(geometry: GridGeometry, cells: &'a [u8]) -> Result<Self, MapError> {
        if cells.len() != geometry.cells() {
            return Err(MapError::WrongLength(geometry.cells(), cells.len()));
        }
        Ok(OccupancyGrid { geometry, cells })
    }
    /// The geometry.
    pub fn geometry(&self) -> &GridGeometry {
        &self.geometry
    }
    /// The cells, row-major.
    pub fn cells(&self) -> &'a [u8] {
        self.cells
    }
    /// True if cell (i, j) is occupied.
    pub fn is_occupied(&self, i: u32, j: u32) -> bool {
        self.cells[j as usize * self.geometry.width as usize + i as usize] == OCCUPIED
    }
}

/// How one distance-map cell is stored: f32 metres, or u8 quantized over [0, r_max].
///
/// The observation model sums squared distances over the beams in the cell's own accumulator
/// (f32 for f32 cells; exact u32 sums of q^2 for u8 cells, scaled to metres^2 once per particle).
pub trait DistanceCell: Copy + PartialEq + core::fmt::Debug + crate::robust::TableCell {
    /// Accumulator of squared distances.
    type Acc: Copy;
    /// The empty sum.
    const ZERO: Self::Acc;
    /// Bytes per cell.
    const BYTES: usize;
    /// Encode a distance in metres, 0 <= d <= r_max.
    fn encode(d: f32, r_max: f32) -> Self;
    /// Decode to metres.
    fn decode(self, r_max: f32) -> f32;
    /// acc + (this cell's distance)^2, in accumulator units.
    fn add_squared(acc: Self::Acc, cell: Self) -> Self::Acc;
    /// The accumulator as f32 (in accumulator units).
    fn acc_to_f32(acc: Self::Acc) -> f32;
    /// Metres^2 per accumulator unit.
    fn acc_unit(r_max: f32) -> f32;
}

impl DistanceCell for f32 {
    type Acc = f32;
    const ZERO: f32 = 0.0;
    const BYTES: usize = 4;
    #[inline(always)]
    fn encode(d: f32, _r_max: f32) -> f32 {
        d
    }
    #[inline(always)]
    fn decode(self, _r_max: f32) -> f32 {
        self
    }
    #[inline(always)]
    fn add_squared(acc: f32, cell: f32) -> f32 {
        acc + cell * cell
    }
    #[inline(always)]
    fn acc_to_f32(acc: f32) -> f32 {
        acc
    }
    fn acc_unit(_r_max: f32) -> f32 {
        1.0
    }
}

impl DistanceCell for u8 {
    type Acc = u32;
    const ZERO: u32 = 0;
    const BYTES: usize = 1;
    /// q = round(255 d / r_max), clamped to 0..=255.
    #[inline(always)]
    fn encode(d: f32, r_max: f32) -> u8 {
        let q = d * (255.0 / r_max) + 0.5;
        let q = if q > 255.0 { 255.0 } else { q };
        let q = if q > 0.0 { q } else { 0.0 };
        trunc_i32(q) as u8
    }
    #[inline(always)]
    fn decode(self, r_max: f32) -> f32 {
        self as f32 * (r_max / 255.0)
    }
    #[inline(always)]
    fn add_squared(acc: u32, cell: u8) -> u32 {
        let q = cell as u32;
        acc + q * q
    }
    #[inline(always)]
    fn acc_to_f32(acc: u32) -> f32 {
        acc as f32
    }
    fn acc_unit(r_max: f32) -> f32 {
        let quantum = r_max / 255.0;
        quantum * quantum
    }
}

/// A truncated Euclidean distance map over a grid, stored as `C` cells, plus one sentinel cell
/// holding r_max that every lookup outside the grid reads.
#[derive(Clone, Copy, Debug)]
pub struct DistanceMap<'a, C> {
    geometry: GridGeometry,
    r_max: f32,
    inv_resolution: f32,
    cells: &'a [C],
}

/// Grid coordinates as used by [`DistanceMap::lookup_grid`]: (world - origin) / resolution + 1,
/// so that cell (i, j) covers [i + 1, i + 2) x [j + 1, j + 2) and every point left of or below
/// the grid truncates to a non-positive integer.
pub const GRID_OFFSET: f32 = 1.0;

/// Shifted grid coordinates of world point (x, y) on `geometry` with `inv_resolution` =
/// 1 / resolution (see [`GRID_OFFSET`]): [`DistanceMap::to_grid`], and the same for every grid
/// of the map's geometry (`robust::CostMap`).
#[inline(always)]
pub fn grid_coords(geometry: &GridGeometry, inv_resolution: f32, x: f32, y: f32) -> (f32, f32) {
    (
        (x - geometry.origin_x) * inv_resolution + GRID_OFFSET,
        (y - geometry.origin_y) * inv_resolution + GRID_OFFSET,
    )
}

/// Storage index of the cell at shifted grid coordinates (gx, gy) on `geometry`; `sentinel`
/// (width * height) outside the grid (including NaN): [`DistanceMap::index_grid`], and the same
/// for every grid of the map's geometry (`robust::CostMap`).
#[inline(always)]
pub fn grid_index(geometry: &GridGeometry, sentinel: usize, gx: f32, gy: f32) -> usize {
    let w = geometry.width;
    let ix = trunc_i32(gx).wrapping_sub(1) as u32;
    let iy = trunc_i32(gy).wrapping_sub(1) as u32;
    let inside = (ix < w) & (iy < geometry.height);
    let idx = iy.wrapping_mul(w).wrapping_add(ix) as usize;
    // On rv32 (no conditional move) LLVM turns this select, and any mask trick written in
    // its place, into one short forward branch: about 3 cycles per beam.
    if inside {
        idx
    } else {
        sentinel
    }
}

impl<'a, C: DistanceCell> DistanceMap<'a, C> {
    /// Storage cells needed for a grid: width * height + 1 (the sentinel).
    pub fn storage_len(geometry: &GridGeometry) -> usize {
        geometry.cells() + 1
    }

    /// A distance map over `cells` (row-major distances, then the r_max sentinel), checked.
    pub fn from_cells(
        geometry: GridGeometry,
        r_max: f32,
        cells: &'a [C],
    ) -> Result<Self, MapError> {
        if !(r_max > 0.0 && r_max.is_finite()) {
            return Err(MapError::BadRMax);
        }
        let n = Self::storage_len(&geometry);
        if cells.len() != n {
            return Err(MapError::WrongLength(n, cells.len()));
        }
        if cells[n - 1] != C::encode(r_max, r_max) {
            return Err(MapError::BadSentinel);
        }
        Ok(DistanceMap {
            geometry,
            r_max,
            inv_resolution: geometry.inv_resolution(),
            cells,
        })
    }

    /// The geometry.
    pub fn geometry(&self) -> &GridGeometry {
        &self.geometry
    }
    /// The truncation distance r_max in metres.
    pub fn r_max(&self) -> f32 {
        self.r_max
    }
    /// 1 / resolution.
    pub fn inv_resolution(&self) -> f32 {
        self.inv_resolution
    }
    /// The stored cells (grid, then the sentinel).
    pub fn cells(&self) -> &'a [C] {
        self.cells
    }

    /// Shifted grid coordinates of a world point (see [`GRID_OFFSET`]).
    #[inline(always)]
    pub fn to_grid(&self, x: f32, y: f32) -> (f32, f32) {
        grid_coords(&self.geometry, self.inv_resolution, x, y)
    }

    /// Storage index of the cell at shifted grid coordinates (gx, gy); the sentinel index
    /// width * height outside the grid (including NaN).
    #[inline(always)]
    pub fn index_grid(&self, gx: f32, gy: f32) -> usize {
        grid_index(&self.geometry, self.cells.len() - 1, gx, gy)
    }

    /// The cell at shifted grid coordinates (gx, gy); the r_max sentinel outside the grid.
    #[inline(always)]
    pub fn lookup_grid(&self, gx: f32, gy: f32) -> C {
        let idx = self.index_grid(gx, gy);
        debug_assert!(idx < self.cells.len());
        // SAFETY: `index_grid` returns either iy * width + ix with ix < width and iy < height,
        // which is below width * height, or cells.len() - 1; `from_cells` checked that
        // cells.len() == width * height + 1 >= 1.
        unsafe { *self.cells.get_unchecked(idx) }
    }

    /// The truncated distance to the nearest obstacle at world point (x, y), in metres (r_max
    /// outside the grid).
    pub fn distance(&self, x: f32, y: f32) -> f32 {
        let (gx, gy) = self.to_grid(x, y);
        self.lookup_grid(gx, gy).decode(self.r_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec;

    #[test]
    fn geometry_is_checked() {
        assert_eq!(
            GridGeometry::new(0, 5, 0.05, 0.0, 0.0),
            Err(MapError::BadSize)
        );
        assert_eq!(
            GridGeometry::new(5, 5, 0.0, 0.0, 0.0),
            Err(MapError::BadResolution)
        );
        assert_eq!(
            GridGeometry::new(5, 5, f32::NAN, 0.0, 0.0),
            Err(MapError::BadResolution)
        );
        assert_eq!(
            GridGeometry::new(5, 5, 0.05, f32::INFINITY, 0.0),
            Err(MapError::BadOrigin)
        );
        assert!(GridGeometry::new(5, 5, 0.05, -1.0, 2.0).is_ok());
    }

    #[test]
    fn lookup_follows_the_cell_convention_and_reads_r_max_outside() {
        let g = GridGeometry::new(4, 3, 0.5, -1.0, 2.0).unwrap();
        // Cell k holds k as its distance (f32), sentinel r_max = 9.
        let mut cells: std::vec::Vec<f32> = (0..12).map(|k| k as f32).collect();
        cells.push(9.0);
        let m = DistanceMap::from_cells(g, 9.0, &cells).unwrap();
        assert_eq!(m.distance(-1.0, 2.0), 0.0); // lower-left corner belongs to cell (0, 0)
        assert_eq!(m.distance(-0.51, 2.49), 0.0);
        assert_eq!(m.distance(-0.5, 2.0), 1.0); // next column starts exactly at the edge
        assert_eq!(m.distance(0.99, 2.99), 7.0); // cell (3, 1)
        assert_eq!(m.distance(0.99, 3.01), 11.0);
        for (x, y) in [
            (-1.01, 2.0),
            (-1.0, 1.99),
            (1.0, 2.5),
            (0.0, 3.5),
            (-1.49, 2.2), // within one cell left of the grid: must not truncate to column 0
            (-1e30, 2.5),
            (1e30, 2.5),
            (f32::NAN, 2.5),
            (0.0, f32::NAN),
        ] {
            assert_eq!(m.distance(x, y), 9.0, "({x}, {y}) is outside");
        }
        assert_eq!(g.cell_of(0.99, 2.99), Some((3, 1)));
        assert_eq!(g.cell_of(-1.49, 2.2), None);
    }

    #[test]
    fn storage_is_checked() {
        let g = GridGeometry::new(2, 2, 0.05, 0.0, 0.0).unwrap();
        let short = [0u8; 4];
        assert_eq!(
            DistanceMap::from_cells(g, 1.5, &short[..]).unwrap_err(),
            MapError::WrongLength(5, 4)
        );
        let bad = [0u8; 5];
        assert_eq!(
            DistanceMap::from_cells(g, 1.5, &bad[..]).unwrap_err(),
            MapError::BadSentinel
        );
        let good = [0u8, 0, 0, 0, 255];
        assert!(DistanceMap::from_cells(g, 1.5, &good[..]).is_ok());
        assert_eq!(
            DistanceMap::from_cells(g, 0.0, &good[..]).unwrap_err(),
            MapError::BadRMax
        );
        let grid = vec![0u8; 3];
        assert!(OccupancyGrid::new(g, &grid).is_err());
    }

    #[test]
    fn u8_quantization_rounds_to_nearest_and_saturates() {
        let r = 1.5f32;
        assert_eq!(u8::encode(0.0, r), 0);
        assert_eq!(u8::encode(r, r), 255);
        assert_eq!(u8::encode(2.0 * r, r), 255);
        assert_eq!(u8::encode(-1.0, r), 0);
        for k in 0..=255u32 {
            let d = k as f32 * r / 255.0;
            assert_eq!(u8::encode(d, r) as u32, k);
            assert!((u8::decode(k as u8, r) - d).abs() < 1e-6);
        }
        assert_eq!(u8::add_squared(7, 3), 16);
        assert!((u8::acc_unit(r) - (r / 255.0) * (r / 255.0)).abs() < 1e-12);
    }
}
