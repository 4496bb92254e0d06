//! The `#[repr(C)]` structures of the ABI (particle sets, maps, parameters, plan, pose sums,
//! the robust model's table and the recovery's state) and the compile-time checks that let arrays of them be reinterpreted as the kernels' types.

use super::*;

/// A half-open range [start, end) of particles, blocks or slots.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct MclRange {
    /// First index.
    pub start: u32,
    /// One past the last index.
    pub end: u32,
}

impl From<Range<usize>> for MclRange {
    fn from(r: Range<usize>) -> Self {
        MclRange {
            start: r.start as u32,
            end: r.end as u32,
        }
    }
}

/// A planar pose: metres, radians.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclPose {
    /// x, metres.
    pub x: f32,
    /// y, metres.
    pub y: f32,
    /// Yaw, radians.
    pub yaw: f32,
}

impl From<Pose> for MclPose {
    fn from(p: Pose) -> Self {
        MclPose {
            x: p.x,
            y: p.y,
            yaw: p.yaw,
        }
    }
}

/// One fp32 particle (variants fp32, fp32qm) in the array-of-structures layout.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclRecordF32 {
    /// x, metres.
    pub x: f32,
    /// y, metres.
    pub y: f32,
    /// Yaw, radians.
    pub yaw: f32,
    /// Weight.
    pub w: f32,
}

/// One fp16 particle (variant fp16qm): IEEE binary16 bit patterns.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclRecordF16 {
    /// x, metres (binary16 bits).
    pub x: u16,
    /// y, metres (binary16 bits).
    pub y: u16,
    /// Yaw, radians (binary16 bits).
    pub yaw: u16,
    /// Weight (binary16 bits).
    pub w: u16,
}

/// A set of fp32 particles (variants fp32 and fp32qm). With `layout` = [`MCL_LAYOUT_AOS`],
/// `records` points to `n` records and `x`..`w` are unused; with [`MCL_LAYOUT_SOA`], `x`, `y`,
/// `yaw`, `w` point to `n` values each and `records` is unused.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclParticlesF32 {
    /// [`MCL_LAYOUT_SOA`] or [`MCL_LAYOUT_AOS`].
    pub layout: u32,
    /// Number of particles.
    pub n: u32,
    /// AoS: the records.
    pub records: *mut MclRecordF32,
    /// SoA: x values.
    pub x: *mut f32,
    /// SoA: y values.
    pub y: *mut f32,
    /// SoA: yaw values.
    pub yaw: *mut f32,
    /// SoA: weights.
    pub w: *mut f32,
}

/// A set of fp16 particles (variant fp16qm), binary16 bit patterns; fields as
/// [`MclParticlesF32`].
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclParticlesF16 {
    /// [`MCL_LAYOUT_SOA`] or [`MCL_LAYOUT_AOS`].
    pub layout: u32,
    /// Number of particles.
    pub n: u32,
    /// AoS: the records.
    pub records: *mut MclRecordF16,
    /// SoA: x values.
    pub x: *mut u16,
    /// SoA: y values.
    pub y: *mut u16,
    /// SoA: yaw values.
    pub yaw: *mut u16,
    /// SoA: weights.
    pub w: *mut u16,
}

/// Size, resolution and placement of a grid (ROS map convention, row-major cells).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclGridGeometry {
    /// Cells per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Metres per cell side.
    pub resolution: f32,
    /// World x of the outer corner of cell (0, 0), metres.
    pub origin_x: f32,
    /// World y of the outer corner of cell (0, 0), metres.
    pub origin_y: f32,
}

/// A distance map with f32 cells (variant fp32): `n_cells` = width * height + 1 cells, the
/// grid row-major, then the sentinel cell holding `r_max`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclMapF32 {
    /// The grid.
    pub geometry: MclGridGeometry,
    /// Truncation distance, metres.
    pub r_max: f32,
    /// The cells.
    pub cells: *const f32,
    /// Number of cells, sentinel included.
    pub n_cells: u32,
}

/// A distance map with u8 cells quantized over [0, r_max] (variants fp32qm, fp16qm); fields as
/// [`MclMapF32`].
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclMapU8 {
    /// The grid.
    pub geometry: MclGridGeometry,
    /// Truncation distance, metres.
    pub r_max: f32,
    /// The cells.
    pub cells: *const u8,
    /// Number of cells, sentinel included.
    pub n_cells: u32,
}

/// The odometry increment since the last update, in the frame of the earlier pose.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclOdomIncrement {
    /// Forward, metres.
    pub forward: f32,
    /// Leftward, metres.
    pub lateral: f32,
    /// Heading change, radians.
    pub rotation: f32,
}

/// Standard deviations of the odometry noise per update.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclMotionNoise {
    /// Forward, metres.
    pub sigma_forward: f32,
    /// Lateral, metres.
    pub sigma_lateral: f32,
    /// Rotation, radians.
    pub sigma_rotation: f32,
}

/// A beam end point in the drone frame, metres.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclBeam {
    /// Forward, metres.
    pub x: f32,
    /// Leftward, metres.
    pub y: f32,
}

/// A beam end point in the drone frame in grid cells (metres / resolution), what the
/// observation consumes ([`mcl_to_grid_beams`]).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclGridBeam {
    /// Forward, cells.
    pub x: f32,
    /// Leftward, cells.
    pub y: f32,
}

/// The observation model's constants for one map ([`mcl_observation_model_fp32`] & co).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclObservationModel {
    /// sigma_obs, metres.
    pub sigma_obs: f32,
    /// (metres^2 per accumulator unit) / (2 sigma_obs^2).
    pub scale: f32,
}

/// The random keys of one update: the filter's seed and the update's number (the keys are
/// `kernels::rng::Rng::new(seed).step(step)`, recomputed in each call: a few instructions).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct MclRngKey {
    /// The filter's seed.
    pub seed: u32,
    /// The update's number.
    pub step: u32,
}

/// The resampling plan of one update ([`mcl_resampling_plan`]).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclPlan {
    /// Number of particles.
    pub n: u32,
    /// Total weight.
    pub total: f32,
    /// Arrow spacing, total / n.
    pub spacing: f32,
    /// Offset of the first arrow in spacings, [0, 1).
    pub u: f32,
    /// 1 if the total weight is not a positive normal number (the draw copies slot j from
    /// particle j), else 0.
    pub degenerate: u32,
}

/// Weighted sums over one block of particles ([`mcl_pose_block_sums_fp32`] & co).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclPoseSums {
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

/// The robust observation model's mixture weights (`kernels::robust::RobustParams`; the
/// defaults, [`mcl_robust_params_default`]: z_hit 0.2, z_rand 0.8, range 4 m).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclRobustParams {
    /// Weight of the Gaussian hit term (AMCL's `laser_z_hit`), positive.
    pub z_hit: f32,
    /// Weight of the uniform term (AMCL's `laser_z_rand`), positive.
    pub z_rand: f32,
    /// The range the uniform term spreads over, z_max, metres.
    pub range: f32,
}

/// What the robust model's table of one sigma and one map kind is computed from
/// (`kernels::robust::TableSpec`): written by [`mcl_robust_table_spec_fp32`] or
/// [`mcl_robust_table_spec_u8`], read by the fills and copied into an [`MclRobustTableModel`];
/// the caller does not change it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclRobustTableSpec {
    /// sigma of this update, metres.
    pub sigma: f32,
    /// r: the uniform term relative to the Gaussian's peak.
    pub ratio: f32,
    /// The map's truncation, metres.
    pub r_max: f32,
    /// Index base of the map's cell type (0 for u8 cells).
    pub lo: u32,
    /// 1 / (2 sigma^2).
    pub inv_two_sigma2: f32,
    /// ln(1 + r): the term of a perfect beam.
    pub peak: f32,
    /// Table units per nat.
    pub unit: f32,
    /// Nats per table unit (1 / unit).
    pub nats_per_unit: f32,
}

impl From<TableSpec> for MclRobustTableSpec {
    fn from(s: TableSpec) -> Self {
        MclRobustTableSpec {
            sigma: s.sigma,
            ratio: s.ratio,
            r_max: s.r_max,
            lo: s.lo,
            inv_two_sigma2: s.inv_two_sigma2,
            peak: s.peak,
            unit: s.unit,
            nats_per_unit: s.nats_per_unit,
        }
    }
}

impl From<&MclRobustTableSpec> for TableSpec {
    fn from(s: &MclRobustTableSpec) -> Self {
        TableSpec {
            sigma: s.sigma,
            ratio: s.ratio,
            r_max: s.r_max,
            lo: s.lo,
            inv_two_sigma2: s.inv_two_sigma2,
            peak: s.peak,
            unit: s.unit,
            nats_per_unit: s.nats_per_unit,
        }
    }
}

/// A built table and its scales (`kernels::robust::TableModel`): what the cost map of one
/// update is filled from. `table` points to `table_len` entries, at least
/// [`MCL_ROBUST_TABLE_LEN_F32`] for an f32 map and [`MCL_ROBUST_TABLE_LEN_U8`] for a u8 map, all
/// filled from one spec; `lo` and `nats_per_unit` are that spec's.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclRobustTableModel {
    /// The entries.
    pub table: *const u8,
    /// Number of entries `table` holds.
    pub table_len: u32,
    /// Index base ([`MclRobustTableSpec::lo`]).
    pub lo: u32,
    /// Nats per table unit ([`MclRobustTableSpec::nats_per_unit`]).
    pub nats_per_unit: f32,
}

/// A built cost map: the robust model of one update (`kernels::robust::CostMap`, on the
/// geometry of the map it was filled from). `cells` points to `cells_len` costs, the map's
/// width * height + 1 (the last: the cost outside the map), all filled from one table by
/// [`mcl_robust_cost_map_fill_fp32`] or [`mcl_robust_cost_map_fill_u8`]; `nats_per_unit` is
/// the table's spec's.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MclRobustCostMap {
    /// The costs, row-major, then the cost outside the map.
    pub cells: *const u8,
    /// Number of costs `cells` holds (width * height + 1 of the map).
    pub cells_len: u32,
    /// Nats per cost unit ([`MclRobustTableSpec::nats_per_unit`]).
    pub nats_per_unit: f32,
}

/// The recovery's smoothing factors (`kernels::recovery::Recovery`): 0 < alpha_slow <
/// alpha_fast <= 1 (AMCL: 0.001 and 0.1), or both 0 (off: nothing runs).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclRecovery {
    /// alpha_slow: smoothing of the long-term average.
    pub alpha_slow: f32,
    /// alpha_fast: smoothing of the short-term average.
    pub alpha_fast: f32,
}

/// The long- and short-term averages of the mean weight, carried from update to update
/// (`kernels::recovery::Averages`; both 0 at the start).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MclAverages {
    /// Long-term average.
    pub w_slow: f32,
    /// Short-term average.
    pub w_fast: f32,
}

impl From<Averages> for MclAverages {
    fn from(a: Averages) -> Self {
        MclAverages {
            w_slow: a.w_slow,
            w_fast: a.w_fast,
        }
    }
}

// The C structures passed as arrays are reinterpreted as the kernels' types; these checks make
// that sound for this build (the kernels' `Record` is `repr(C)`, `F16` `repr(transparent)`;
// `GridBeam` and `PoseSums` have Rust's layout, checked field by field here).
const _: () = {
    assert!(size_of::<MclRecordF32>() == size_of::<Record<f32>>());
    assert!(align_of::<MclRecordF32>() == align_of::<Record<f32>>());
    assert!(size_of::<MclRecordF16>() == size_of::<Record<F16>>());
    assert!(align_of::<MclRecordF16>() == align_of::<Record<F16>>());
    assert!(size_of::<u16>() == size_of::<F16>() && align_of::<u16>() == align_of::<F16>());
    assert!(size_of::<MclGridBeam>() == size_of::<GridBeam>());
    assert!(align_of::<MclGridBeam>() == align_of::<GridBeam>());
    assert!(offset_of!(GridBeam, x) == 0 && offset_of!(GridBeam, y) == 4);
    assert!(size_of::<MclPoseSums>() == size_of::<PoseSums>());
    assert!(align_of::<MclPoseSums>() == align_of::<PoseSums>());
    assert!(offset_of!(PoseSums, w) == offset_of!(MclPoseSums, w));
    assert!(offset_of!(PoseSums, wx) == offset_of!(MclPoseSums, wx));
    assert!(offset_of!(PoseSums, wy) == offset_of!(MclPoseSums, wy));
    assert!(offset_of!(PoseSums, wsin) == offset_of!(MclPoseSums, wsin));
    assert!(offset_of!(PoseSums, wcos) == offset_of!(MclPoseSums, wcos));
};
