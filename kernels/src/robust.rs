//! The robust observation model: per beam, a mixture of the Gaussian hit term of Eq. 1 and a
//! uniform term for readings that no pose explains (a wrong target: multipath, the floor, the
//! edge of a panel), as in the likelihood-field model of Thrun, Burgard and Fox, *Probabilistic
//! Robotics* ch. 6.4, and ROS AMCL's `laser_z_hit` / `laser_z_rand`:
//!
//! ```text
//! p(z_k | x, m) = z_hit N(EDT(end_k); 0, sigma) + z_rand / z_max
//!              ∝ exp(-d_k^2 / (2 sigma^2)) + r,    r = (z_rand / z_hit) sqrt(2 pi) sigma / z_max
//! ll(x) = sum_k [ ln(exp(-d_k^2 / (2 sigma^2)) + r) - ln(1 + r) ]   (<= 0)
//! w <- w * exp(ll(x))
//! ```
//!
//! The Gaussian's normalizer 1 / (sqrt(2 pi) sigma) is folded into r (relative to z_hit), and
//! `- ln(1 + r)` makes a perfect beam cost 0, so ll has the scale of the Gaussian model's
//! exponent; constant factors cancel when the weights are normalized. One wrong beam costs at
//! most `ln(1 + 1/r)` (0.76 nats with the defaults at sigma = 0.35 m) instead of `d^2 / (2
//! sigma^2)` (up to 9.2 nats at r_max = 1.5 m), so it can no longer outweigh the good ones.
//!
//! Defaults ([`RobustParams::default`]): z_hit 0.2 and z_rand 0.8, the uniform over the
//! VL53L5CX's specified range z_max = 4 m. Not AMCL's 0.95 / 0.05: measured on the fitted
//! simulator at 4,096 particles, both sensors, 36 runs per variant (`mclsim localize --particles
//! 4096 --obs-model robust --tof-outliers 0.02 --yaw-drift 0.3`), 0.95 / 0.05 succeeds in 47 to
//! 53 % of the runs (its cap of 4.5 nats per beam still lets one wrong target outweigh the good
//! beams of the true pose), 0.5 / 0.5 in 91.7 % (fp32), 0.2 / 0.8 in 97.2 to 100 %.
//!
//! **The table.** The beam term depends on the beam only through the distance-map cell it
//! reads, so it is tabulated over the cell values once per sigma ([`TableSpec`], [`fill`]; the
//! annealing changes sigma per update, and a caller may keep the table while sigma stays the
//! same, since every entry is a pure function of (sigma, r, r_max, entry index)). An entry is a
//! cost in one byte: `round(-ll_k unit)`, with `unit` = [`MAX_COST`] / (ln(1 + r) - ln(r)) so
//! that the largest cost, a beam no pose explains, is 254 ([`TableSpec`]); the observation does
//! not index the table per beam but reads the cost map built from it (below). The rounding
//! error is half a unit, cap / 508 nats per beam (0.009 nats with the defaults at sigma =
//! 0.35 m, smaller than the u8 map's own quantization error, up to d r_max / (255 sigma^2) =
//! 0.05 nats at d = 1 m).
//!
//! - u8 map (fp32qm, fp16qm): 256 entries, entry q for the distance q r_max / 255: exact for
//!   the map's values.
//! - f32 map (fp32): [`F32_STEPS`] + 1 = 1,025 entries over the f32 bit patterns of the
//!   distance, so the index costs integer operations only (no float conversion): with
//!   `hi = bits(r_max)` and `lo = hi - 1024 2^16` (8 octaves below r_max), a distance d reads
//!   entry `(clamp(bits(d), lo, hi) - lo) >> 16`: 128 entries per octave, each the term at the
//!   middle of its interval (the last one, r_max itself: truncated beams). An interval spans
//!   0.78% of its distances: 7.8 mm at 1 m, 2.7 mm at 0.35 m, so the cost error is at most
//!   the term's slope times half that, 0.02 nats per beam at 1 m with sigma = 0.35 m (the u8
//!   map's quantization alone costs up to 0.05 there); distances below r_max / 256 (5.9 mm)
//!   share entry 0 (their cost is below 2e-4 nats). Distances above r_max, negative ones and
//!   NaN (a corrupt map only) read the last entry, on the host and the target alike.
//!
//! Entries are computed with [`crate::math::exp`] and [`crate::math::ln`] in one fixed order
//! of f32 operations, so host and firmware build the same bits, and any split of the entries
//! among cores gives the same table.
//!
//! **The cost map.** A beam's cost depends on the beam only through the distance-map cell it
//! reads, so the table is folded into a grid once per sigma: [`cost_map_fill`] writes, for
//! every storage cell k of the distance map (the grid, then the r_max sentinel that beams
//! leaving the map read), `table[cell_k.table_index(lo)]`, a u8 grid of the map's geometry
//! ([`CostMap`]) whose last cell is the cost of "outside the map" (the r_max entry). The
//! observation kernel ([`weigh`]) reads it with the distance map's own bounds handling
//! ([`crate::map::grid_index`]), so a beam reads exactly the entry it read in the table (the
//! table weigh, [`weigh_table`], is kept as the reference: the same costs, the same u32 sum,
//! the same bits). Any split of the cells among cores gives the same cost map.
//!
//! Cost per beam: the Gaussian model's end-point transform and bounds check, then one byte load
//! of the cost map and one integer add: the instructions of Eq. 1 on the u8 map (`lbu` + `mac`),
//! integer ones where Eq. 1 on the f32 map has `flw` + `fmadd.s` (an FPU chain), no index
//! arithmetic and no second, dependent load (the table form's f32 path clamped the cell's
//! bits, subtracted a base, shifted, and loaded the entry). Per particle: one u32-to-f32
//! conversion, one multiply, one `exp`, as in the Gaussian model. Per sigma: [`fill`] costs one
//! `exp` and one `ln` per table entry (about 60 f32 operations), [`cost_map_fill`] one map
//! load, the index and one table load per cell.
//!
//! Memory: the table is `C::TABLE_LEN` bytes (256 u8 map, 1,025 f32 map), the cost map one byte
//! per storage cell, w h + 1 ([`CostMap::storage_len`]): a quarter of the f32 map, as much as
//! the u8 map. The firmware keeps one table and one cost map, that of the fixed sigma (the
//! updates after the annealing); an annealed update weighs through its table (`weigh_table`,
//! the same bits), which the workers fill in a share each (`mailbox::plan`).

use crate::map::{grid_coords, grid_index, DistanceCell, DistanceMap, GridGeometry, MapError};

use crate::math::{exp, ln, sincos, trunc_i32};
use crate::observation::{self, GridBeam, ObservationModel};
use crate::particles::{ParticleWrite, Pose};

/// Intervals of the f32 map's table over [0, r_max] (the table has one more entry, r_max).
pub const F32_STEPS: usize = 1024;

/// The largest table (the f32 map's), entries.
pub const MAX_TABLE_LEN: usize = F32_STEPS + 1;

/// The mixture weights of the robust model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobustParams {
    /// Weight of the Gaussian hit term (AMCL's `laser_z_hit`), positive.
    pub z_hit: f32,
    /// Weight of the uniform term (AMCL's `laser_z_rand`), positive.
    pub z_rand: f32,
    /// The range the uniform term spreads over, z_max, metres.
    pub range: f32,
}

impl Default for RobustParams {
    fn default() -> Self {
        RobustParams {
            z_hit: 0.2,
            z_rand: 0.8,
            range: 4.0,
        }
    }
}

impl RobustParams {
    /// z_rand / (z_hit z_max): the uniform term's density relative to the hit weight, per
    /// metre (what the firmware's configuration carries).
    pub fn rand_density(&self) -> f32 {
        self.z_rand / (self.z_hit * self.range)
    }
}

/// Which per-beam likelihood the filter uses.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum ObsModel {
    /// The beam end-point model of Eq. 1 ([`crate::observation`]), the paper's.
    #[default]
    Gaussian,
    /// The Gaussian hit term mixed with a uniform term (this module).
    Robust(RobustParams),
}

impl ObsModel {
    /// The robust model with the default mixture.
    pub const ROBUST: ObsModel = ObsModel::Robust(RobustParams {
        z_hit: 0.2,
        z_rand: 0.8,
        range: 4.0,
    });

    /// `gaussian` or `robust`.
    pub fn name(&self) -> &'static str {
        match self {
            ObsModel::Gaussian => "gaussian",
            ObsModel::Robust(_) => "robust",
        }
    }
}

/// Table indexing per distance-cell type (a supertrait of [`DistanceCell`]).
pub trait TableCell {
    /// Entries of the table for this cell type.
    const TABLE_LEN: usize;
    /// The table entry of this cell (< `TABLE_LEN`); `lo` from [`TableCell::index_base`].
    fn table_index(self, lo: u32) -> usize;
    /// The distance, metres, entry `i` stands for (`lo` from [`TableCell::index_base`]).
    fn entry_distance(i: usize, r_max: f32, lo: u32) -> f32;
    /// The index base for a map truncated at `r_max`.
    fn index_base(r_max: f32) -> u32;
}

impl TableCell for u8 {
    const TABLE_LEN: usize = 256;
    #[inline(always)]
    fn table_index(self, _lo: u32) -> usize {
        self as usize
    }
    fn entry_distance(i: usize, r_max: f32, _lo: u32) -> f32 {
        // As `DistanceCell::decode`.
        i as f32 * (r_max / 255.0)
    }
    fn index_base(_r_max: f32) -> u32 {
        0
    }
}

/// Mantissa bits below the f32 table's index: 2^7 entries per octave.
pub const F32_SHIFT: u32 = 16;

impl TableCell for f32 {
    const TABLE_LEN: usize = MAX_TABLE_LEN;
    #[inline(always)]
    fn table_index(self, lo: u32) -> usize {
        let hi = lo + ((F32_STEPS as u32) << F32_SHIFT);
        let b = self.to_bits();
        let b = if b < lo { lo } else { b };
        let b = if b > hi { hi } else { b };
        ((b - lo) >> F32_SHIFT) as usize
    }
    fn entry_distance(i: usize, r_max: f32, lo: u32) -> f32 {
        if i >= F32_STEPS {
            return r_max;
        }
        f32::from_bits(lo + ((i as u32) << F32_SHIFT) + (1 << (F32_SHIFT - 1)))
    }
    fn index_base(r_max: f32) -> u32 {
        r_max
            .to_bits()
            .saturating_sub((F32_STEPS as u32) << F32_SHIFT)
    }
}

/// What a table is computed from (the same on host and firmware, built from the same values).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableSpec {
    /// sigma of this update, metres.
    pub sigma: f32,
    /// r: the uniform term relative to the Gaussian's peak.
    pub ratio: f32,
    /// The map's truncation, metres.
    pub r_max: f32,
    /// Index base of the cell type ([`TableCell::index_base`]).
    pub lo: u32,
    /// 1 / (2 sigma^2).
    pub inv_two_sigma2: f32,
    /// ln(1 + r): the term of a perfect beam.
    pub peak: f32,
    /// Table units per nat: [`MAX_COST`] over the largest cost, ln(1 + r) - ln(r).
    pub unit: f32,
    /// Nats per table unit (1 / unit).
    pub nats_per_unit: f32,
}

/// The largest table entry: the cost of a beam that no pose explains.
pub const MAX_COST: f32 = 254.0;

impl TableSpec {
    /// The spec for `sigma` (metres), the uniform density `rand_density`
    /// ([`RobustParams::rand_density`]) and the cells of `map`.
    pub fn new<C: DistanceCell>(sigma: f32, rand_density: f32, map: &DistanceMap<'_, C>) -> Self {
        const SQRT_TAU: f32 = 2.506_628_3;
        let ratio = rand_density * SQRT_TAU * sigma;
        let peak = ln(1.0 + ratio);
        let cap = peak - ln(ratio);
        TableSpec {
            sigma,
            ratio,
            r_max: map.r_max(),
            lo: C::index_base(map.r_max()),
            inv_two_sigma2: 1.0 / (2.0 * sigma * sigma),
            peak,
            unit: MAX_COST / cap,
            nats_per_unit: cap / MAX_COST,
        }
    }

    /// Entry `i` of the table for cells `C`: round(-ll unit), ll the beam term of the module
    /// docs at the entry's distance.
    pub fn entry<C: TableCell>(&self, i: usize) -> u8 {
        let d = C::entry_distance(i, self.r_max, self.lo);
        let hit = exp(-(d * d) * self.inv_two_sigma2);
        let nats = self.peak - ln(hit + self.ratio);
        let units = nats * self.unit + 0.5;
        if units <= 0.0 {
            0
        } else if units >= 255.0 {
            255
        } else {
            trunc_i32(units) as u8
        }
    }
}

/// Fill `out` with entries `first..first + out.len()` of the table of `spec` for cells `C`.
pub fn fill<C: TableCell>(spec: &TableSpec, first: usize, out: &mut [u8]) {
    for (k, o) in out.iter_mut().enumerate() {
        *o = spec.entry::<C>(first + k);
    }
}

/// A built table and its scales: the robust model of one update.
#[derive(Clone, Copy, Debug)]
pub struct TableModel<'a> {
    /// The entries ([`TableCell::TABLE_LEN`] for the map's cells).
    pub table: &'a [u8],
    /// Index base ([`TableSpec::lo`]).
    pub lo: u32,
    /// Nats per table unit ([`TableSpec::nats_per_unit`]).
    pub nats_per_unit: f32,
}

impl<'a> TableModel<'a> {
    /// The model of the table `table` built from `spec`.
    pub fn new(table: &'a [u8], spec: &TableSpec) -> Self {
        TableModel {
            table,
            lo: spec.lo,
            nats_per_unit: spec.nats_per_unit,
        }
    }
}

/// The exponent of one pose's likelihood under the robust model with the table (<= 0): the
/// reference form of [`log_likelihood`] (the same bits), one table load per beam.
#[inline(always)]
pub fn table_log_likelihood<C: DistanceCell>(
    pose: Pose,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
    model: &TableModel<'_>,
) -> f32 {
    let (s, c) = sincos(pose.yaw);
    let (px, py) = map.to_grid(pose.x, pose.y);
    let mut acc = 0u32;
    for b in beams {
        let gx = px + (c * b.x - s * b.y);
        let gy = py + (s * b.x + c * b.y);
        let i = map.lookup_grid(gx, gy).table_index(model.lo);
        debug_assert!(i < model.table.len());
        // SAFETY: `table_index` is below C::TABLE_LEN and `weigh_table` checked the table's
        // length.
        acc += unsafe { *model.table.get_unchecked(i) } as u32;
    }
    -(acc as f32 * model.nats_per_unit)
}

/// The robust observation kernel with the table (the reference of [`weigh`], the same bits):
/// `w <- w * exp(table_log_likelihood)` for every particle.
pub fn weigh_table<P: ParticleWrite, C: DistanceCell>(
    parts: &mut P,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
    model: &TableModel<'_>,
) {
    assert!(model.table.len() >= C::TABLE_LEN, "table too short");
    for i in 0..parts.len() {
        let ll = table_log_likelihood(parts.pose(i), map, beams, model);
        let w = parts.weight(i) * exp(ll);
        parts.set_weight(i, w);
    }
}

/// Fill `out` with cells `first..first + out.len()` of the cost map of `table` on `map`: cell k
/// is `table[map.cells()[k].table_index(lo)]`, the cost of a beam that reads distance cell k
/// (the last storage cell, the r_max sentinel, gives the cost outside the map). Any split of
/// the cells gives the same cost map.
///
/// Panics if the table is shorter than `C::TABLE_LEN` or the range passes the map's storage.
pub fn cost_map_fill<C: DistanceCell>(
    table: &TableModel<'_>,
    map: &DistanceMap<'_, C>,
    first: usize,
    out: &mut [u8],
) {
    let t = &table.table[..C::TABLE_LEN];
    let cells = &map.cells()[first..first + out.len()];
    for (o, &d) in out.iter_mut().zip(cells) {
        *o = t[d.table_index(table.lo)];
    }
}

/// The robust model of one update folded into the map: one cost per distance-map storage cell
/// ([`cost_map_fill`]), the geometry of the map and the nats per cost unit.
#[derive(Clone, Copy, Debug)]
pub struct CostMap<'a> {
    geometry: GridGeometry,
    inv_resolution: f32,
    cells: &'a [u8],
    nats_per_unit: f32,
}

impl<'a> CostMap<'a> {
    /// Storage cells of a cost map: width * height + 1 (the cost outside the map), as
    /// [`DistanceMap::storage_len`].
    pub fn storage_len(geometry: &GridGeometry) -> usize {
        geometry.cells() + 1
    }

    /// A cost map over `cells` (row-major costs, then the cost outside the map) with
    /// `nats_per_unit` ([`TableSpec::nats_per_unit`]); the length is checked.
    pub fn new(
        geometry: GridGeometry,
        cells: &'a [u8],
        nats_per_unit: f32,
    ) -> Result<Self, MapError> {
        let n = Self::storage_len(&geometry);
        if cells.len() != n {
            return Err(MapError::WrongLength(n, cells.len()));
        }
        Ok(CostMap {
            geometry,
            inv_resolution: geometry.inv_resolution(),
            cells,
            nats_per_unit,
        })
    }

    /// The cost map of `map` over `cells` (filled by [`cost_map_fill`] from a table of `spec`).
    pub fn of<C: DistanceCell>(
        map: &DistanceMap<'_, C>,
        cells: &'a [u8],
        spec: &TableSpec,
    ) -> Result<Self, MapError> {
        Self::new(*map.geometry(), cells, spec.nats_per_unit)
    }

    /// The geometry (the distance map's).
    pub fn geometry(&self) -> &GridGeometry {
        &self.geometry
    }
    /// The costs (grid, then the cost outside).
    pub fn cells(&self) -> &'a [u8] {
        self.cells
    }
    /// The cost of a beam that ends outside the map (the r_max entry).
    pub fn outside(&self) -> u8 {
        self.cells[self.cells.len() - 1]
    }
    /// Nats per cost unit.
    pub fn nats_per_unit(&self) -> f32 {
        self.nats_per_unit
    }

    /// Shifted grid coordinates of a world point, as [`DistanceMap::to_grid`].
    #[inline(always)]
    pub fn to_grid(&self, x: f32, y: f32) -> (f32, f32) {
        grid_coords(&self.geometry, self.inv_resolution, x, y)
    }

    /// The cost at shifted grid coordinates (gx, gy); the cost outside the map outside the grid
    /// (including NaN), as [`DistanceMap::lookup_grid`].
    #[inline(always)]
    pub fn lookup_grid(&self, gx: f32, gy: f32) -> u8 {
        let idx = grid_index(&self.geometry, self.cells.len() - 1, gx, gy);
        debug_assert!(idx < self.cells.len());
        // SAFETY: `grid_index` returns either iy * width + ix with ix < width and iy < height,
        // below width * height, or cells.len() - 1; `new` checked cells.len() == w h + 1.
        unsafe { *self.cells.get_unchecked(idx) }
    }
}

/// The exponent of one pose's likelihood under the robust model (<= 0): the cost map's cells
/// under the beams' end points, summed, times the nats per unit.
#[inline(always)]
pub fn log_likelihood(pose: Pose, costs: &CostMap<'_>, beams: &[GridBeam]) -> f32 {
    let (s, c) = sincos(pose.yaw);
    let (px, py) = costs.to_grid(pose.x, pose.y);
    let mut acc = 0u32;
    for b in beams {
        let gx = px + (c * b.x - s * b.y);
        let gy = py + (s * b.x + c * b.y);
        acc += costs.lookup_grid(gx, gy) as u32;
    }
    -(acc as f32 * costs.nats_per_unit)
}

/// The robust observation kernel: `w <- w * exp(log_likelihood)` for every particle.
pub fn weigh<P: ParticleWrite>(parts: &mut P, costs: &CostMap<'_>, beams: &[GridBeam]) {
    for i in 0..parts.len() {
        let ll = log_likelihood(parts.pose(i), costs, beams);
        let w = parts.weight(i) * exp(ll);
        parts.set_weight(i, w);
    }
}

/// The likelihood of one update: the Gaussian model's constants or the robust model's cost map.
#[derive(Clone, Copy, Debug)]
pub enum Likelihood<'a> {
    /// Eq. 1 ([`crate::observation`]).
    Gaussian(ObservationModel),
    /// The robust mixture (this module), folded into the map.
    Robust(CostMap<'a>),
}

impl From<ObservationModel> for Likelihood<'_> {
    fn from(m: ObservationModel) -> Self {
        Likelihood::Gaussian(m)
    }
}

/// The likelihood of one update with `obs` at `sigma` (metres) on `map`, for a caller that runs
/// every core itself (the host): the robust model's table is built into `table` (at least
/// `C::TABLE_LEN` entries) and its cost map into `costs` (at least
/// [`CostMap::storage_len`] cells) unless `built`, the sigma they hold (by bits; NaN for none),
/// is `sigma` already. The caller keeps `map` for as long as `built` is set.
pub fn likelihood<'t, C: DistanceCell>(
    obs: &ObsModel,
    sigma: f32,
    map: &DistanceMap<'_, C>,
    table: &mut [u8],
    costs: &'t mut [u8],
    built: &mut f32,
) -> Likelihood<'t> {
    match obs {
        ObsModel::Gaussian => Likelihood::Gaussian(ObservationModel::new(sigma, map)),
        ObsModel::Robust(p) => {
            let spec = TableSpec::new(sigma, p.rand_density(), map);
            let costs = &mut costs[..CostMap::storage_len(map.geometry())];
            if built.to_bits() != sigma.to_bits() {
                let table = &mut table[..C::TABLE_LEN];
                fill::<C>(&spec, 0, table);
                cost_map_fill(&TableModel::new(table, &spec), map, 0, costs);
                *built = sigma;
            }
            Likelihood::Robust(CostMap::of(map, costs, &spec).expect("cost map length"))
        }
    }
}

/// The observation kernel of either model.
#[inline(always)]
pub fn weigh_with<P: ParticleWrite, C: DistanceCell>(
    parts: &mut P,
    map: &DistanceMap<'_, C>,
    beams: &[GridBeam],
    lik: &Likelihood<'_>,
) {
    match lik {
        Likelihood::Gaussian(m) => observation::weigh(parts, map, beams, m),
        Likelihood::Robust(t) => weigh(parts, t, beams),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edt::{distance_transform, scratch_len};
    use crate::map::{GridGeometry, OccupancyGrid, FREE, OCCUPIED};
    use crate::particles::{ParticleRead, SoaMut};
    use std::vec;

    fn spec_u8(sigma: f32) -> TableSpec {
        let g = GridGeometry::new(2, 1, 0.05, 0.0, 0.0).unwrap();
        let cells = [0u8, 0, 255];
        let map = DistanceMap::from_cells(g, 1.5, &cells[..]).unwrap();
        TableSpec::new(sigma, RobustParams::default().rand_density(), &map)
    }

    #[test]
    fn entries_follow_the_mixture_and_split_fills_agree() {
        let s = spec_u8(0.35);
        let r = s.ratio as f64;
        let mut whole = vec![0u8; 256];
        fill::<u8>(&s, 0, &mut whole);
        assert_eq!(whole[0], 0, "a perfect beam costs nothing");
        for (q, &e) in whole.iter().enumerate() {
            let d = q as f64 * 1.5 / 255.0;
            let hit = (-d * d / (2.0 * 0.35f64 * 0.35)).exp();
            let nats = (1.0 + r).ln() - (hit + r).ln();
            let ours = e as f64 * s.nats_per_unit as f64;
            let half = 0.5 * s.nats_per_unit as f64 + 1e-5;
            assert!((ours - nats).abs() <= half, "q {q}: {ours} vs {nats}");
        }
        // Monotone, and bounded by ln(1 + 1/r): one wrong beam costs at most that.
        assert!(whole.windows(2).all(|w| w[0] <= w[1]));
        let cap = (1.0 + 1.0 / r).ln();
        assert!(whole[255] <= 254 && cap < 5.0 && s.nats_per_unit < 0.02);
        // Any split of the entries gives the same table.
        let mut parts = vec![0u8; 256];
        for (a, b) in [(0usize, 31usize), (31, 32), (32, 200), (200, 256)] {
            fill::<u8>(&s, a, &mut parts[a..b]);
        }
        assert_eq!(parts, whole);
    }

    #[test]
    fn f32_index_clamps_and_entries_are_interval_midpoints() {
        let lo = f32::index_base(1.5);
        assert_eq!(0.0f32.table_index(lo), 0);
        assert_eq!(0.005f32.table_index(lo), 0);
        assert_eq!(1.5f32.table_index(lo), F32_STEPS);
        assert_eq!(7.0f32.table_index(lo), F32_STEPS);
        assert_eq!((-1.0f32).table_index(lo), F32_STEPS);
        assert_eq!(f32::NAN.table_index(lo), F32_STEPS);
        for k in [0usize, 1, 100, 1023] {
            let d = f32::entry_distance(k, 1.5, lo);
            assert_eq!(d.table_index(lo), k, "midpoint of entry {k}");
        }
        // 128 entries per octave: an interval is within 0.8% of its distances.
        for d in [0.01f32, 0.1, 0.35, 1.0, 1.49] {
            let m = f32::entry_distance(d.table_index(lo), 1.5, lo);
            assert!((m / d - 1.0).abs() < 0.004, "{d}: {m}");
        }
        assert_eq!(f32::entry_distance(F32_STEPS, 1.5, lo), 1.5);
        assert!(f32::entry_distance(0, 1.5, lo) < 1.5 / 250.0);
    }

    /// A map with a wall, one pose on it, beams that hit and one that reads far off.
    #[test]
    fn an_outlier_beam_costs_at_most_the_uniform_floor() {
        let (w, h) = (40usize, 30usize);
        let mut cells = vec![FREE; w * h];
        for y in 0..h {
            cells[y * w + 30] = OCCUPIED;
        }
        let g = GridGeometry::new(w as u32, h as u32, 0.05, 0.0, 0.0).unwrap();
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut store = vec![0u8; DistanceMap::<u8>::storage_len(&g)];
        let map = distance_transform(&grid, 1.5, &mut store, &mut scratch).unwrap();
        let spec = TableSpec::new(0.35, RobustParams::default().rand_density(), &map);
        let mut table = vec![0u8; 256];
        fill::<u8>(&spec, 0, &mut table);
        let model = TableModel::new(&table, &spec);
        let gauss = ObservationModel::new(0.35, &map);
        // Pose at x = 0.525 (cell 10), facing the wall at x = 1.525: 1.0 m ahead.
        let pose = Pose {
            x: 0.525,
            y: 0.725,
            yaw: 0.0,
        };
        let hit = GridBeam { x: 20.0, y: 0.0 };
        let wrong = GridBeam { x: 1e4, y: 0.0 }; // ends outside the map: reads r_max
        let good = [hit; 15];
        let mut bad = good.to_vec();
        bad.push(wrong);
        let r_good = table_log_likelihood(pose, &map, &good, &model);
        let r_bad = table_log_likelihood(pose, &map, &bad, &model);
        let g_good = observation::log_likelihood(pose, &map, &good, &gauss);
        let g_bad = observation::log_likelihood(pose, &map, &bad, &gauss);
        let floor = (1.0 + 1.0 / spec.ratio).ln();
        assert!(r_good > -1e-3, "hits cost ~0: {r_good}");
        let slack = spec.nats_per_unit;
        assert!(r_good - r_bad <= floor + slack && r_good - r_bad > 0.5 * floor);
        assert!(g_good - g_bad > r_good - r_bad + 1.0, "gaussian pays more");
        // The kernel multiplies weights by exp(ll).
        let (mut x, mut y, mut t, mut wt) = (vec![pose.x], vec![pose.y], vec![0.0], vec![2.0]);
        let mut p = SoaMut::new(&mut x, &mut y, &mut t, &mut wt);
        let mut costs = vec![0u8; CostMap::storage_len(map.geometry())];
        cost_map_fill(&model, &map, 0, &mut costs);
        let cm = CostMap::of(&map, &costs, &spec).unwrap();
        assert_eq!(cm.outside(), table[255], "outside costs the r_max entry");
        assert_eq!(log_likelihood(pose, &cm, &bad).to_bits(), r_bad.to_bits());
        weigh_with(&mut p, &map, &bad, &Likelihood::Robust(cm));
        assert_eq!(p.weight(0), 2.0 * exp(r_bad));
    }

    fn lcg(state: &mut u64) -> f32 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((*state >> 40) as f32) / (1u64 << 24) as f32
    }

    /// The cost-map weigh against the table weigh: the same bits for random poses (some off
    /// the map) and beams (some leaving it), with a whole fill and with split fills.
    fn cost_map_matches_table<C: DistanceCell>(map: &DistanceMap<'_, C>, seed: u64) {
        let mut s = seed;
        for sigma in [0.25f32, 0.35, 0.8] {
            let spec = TableSpec::new(sigma, RobustParams::default().rand_density(), map);
            let mut table = vec![0u8; C::TABLE_LEN];
            fill::<C>(&spec, 0, &mut table);
            let model = TableModel::new(&table, &spec);
            let n = CostMap::storage_len(map.geometry());
            let mut whole = vec![0u8; n];
            cost_map_fill(&model, map, 0, &mut whole);
            let mut split = vec![0xAAu8; n];
            let cuts = [0, 1, n / 3, n / 3 + 7, n - 1, n];
            for w in cuts.windows(2) {
                cost_map_fill(&model, map, w[0], &mut split[w[0]..w[1]]);
            }
            assert_eq!(split, whole, "split fills equal the whole fill");
            let cm = CostMap::of(map, &whole, &spec).unwrap();
            let inv = map.inv_resolution();
            let (w_m, h_m) = (
                map.geometry().width as f32 * map.geometry().resolution,
                map.geometry().height as f32 * map.geometry().resolution,
            );
            let beams: std::vec::Vec<GridBeam> = (0..40)
                .map(|k| {
                    // Most beams within r_max + 0.3 m; every eighth far off the map.
                    let r = if k % 8 == 7 {
                        50.0
                    } else {
                        0.1 + 1.7 * lcg(&mut s)
                    };
                    let a = core::f32::consts::TAU * lcg(&mut s);
                    GridBeam {
                        x: r * a.cos() * inv,
                        y: r * a.sin() * inv,
                    }
                })
                .collect();
            let n_p = 300;
            let (mut x, mut y, mut t, mut wt) = (vec![], vec![], vec![], vec![]);
            for _ in 0..n_p {
                x.push(map.geometry().origin_x - 0.5 + (w_m + 1.0) * lcg(&mut s));
                y.push(map.geometry().origin_y - 0.5 + (h_m + 1.0) * lcg(&mut s));
                t.push(core::f32::consts::TAU * lcg(&mut s) - core::f32::consts::PI);
                wt.push(0.5 + lcg(&mut s));
            }
            let (mut x2, mut y2, mut t2, mut w2) = (x.clone(), y.clone(), t.clone(), wt.clone());
            let mut a = SoaMut::new(&mut x, &mut y, &mut t, &mut wt);
            let mut b = SoaMut::new(&mut x2, &mut y2, &mut t2, &mut w2);
            for i in 0..n_p {
                let p = a.pose(i);
                let lt = table_log_likelihood(p, map, &beams, &model);
                let lc = log_likelihood(p, &cm, &beams);
                assert_eq!(lt.to_bits(), lc.to_bits(), "pose {i} sigma {sigma}");
            }
            weigh_table(&mut a, map, &beams, &model);
            weigh(&mut b, &cm, &beams);
            for i in 0..n_p {
                assert_eq!(a.weight(i).to_bits(), b.weight(i).to_bits());
            }
        }
    }

    #[test]
    fn the_cost_map_weighs_the_bits_of_the_table_on_both_maps() {
        let (w, h) = (37usize, 23usize);
        let mut cells = vec![FREE; w * h];
        let mut s = 5u64;
        for c in cells.iter_mut() {
            if lcg(&mut s) < 0.03 {
                *c = OCCUPIED;
            }
        }
        let g = GridGeometry::new(w as u32, h as u32, 0.05, -0.3, 0.2).unwrap();
        let grid = OccupancyGrid::new(g, &cells).unwrap();
        let mut scratch = vec![0u32; scratch_len(&g)];
        let mut q = vec![0u8; DistanceMap::<u8>::storage_len(&g)];
        let qmap = distance_transform(&grid, 1.5, &mut q, &mut scratch).unwrap();
        cost_map_matches_table(&qmap, 1);
        let mut f = vec![0f32; DistanceMap::<f32>::storage_len(&g)];
        let fmap = distance_transform(&grid, 1.5, &mut f, &mut scratch).unwrap();
        cost_map_matches_table(&fmap, 2);
        // The host's `likelihood` builds the same cost map, and keeps it while sigma stays.
        let (mut table, mut costs, mut built) =
            (vec![0u8; MAX_TABLE_LEN], vec![0u8; g.cells() + 1], f32::NAN);
        let Likelihood::Robust(cm) = likelihood(
            &ObsModel::ROBUST,
            0.35,
            &fmap,
            &mut table,
            &mut costs,
            &mut built,
        ) else {
            panic!("robust");
        };
        let spec = TableSpec::new(0.35, RobustParams::default().rand_density(), &fmap);
        let mut t2 = vec![0u8; MAX_TABLE_LEN];
        fill::<f32>(&spec, 0, &mut t2);
        assert_eq!(cm.outside(), t2[F32_STEPS]);
        assert_eq!(built, 0.35);
        assert!(CostMap::new(g, &t2[..10], 1.0).is_err());
    }
}
