//! Internal: the kernels' views over the C structures, checked once per call (null pointers,
//! ranges, layouts, maps, tables, recovery factors).

use super::*;

/// A C particle set of storage type `E`.
pub(crate) trait CSet {
    type E: Real;
    fn layout(&self) -> u32;
    fn n(&self) -> usize;
    fn records(&self) -> *mut Record<Self::E>;
    fn arrays(&self) -> [*mut Self::E; 4];
}

impl CSet for MclParticlesF32 {
    type E = f32;
    fn layout(&self) -> u32 {
        self.layout
    }
    fn n(&self) -> usize {
        self.n as usize
    }
    fn records(&self) -> *mut Record<f32> {
        self.records.cast()
    }
    fn arrays(&self) -> [*mut f32; 4] {
        [self.x, self.y, self.yaw, self.w]
    }
}

impl CSet for MclParticlesF16 {
    type E = F16;
    fn layout(&self) -> u32 {
        self.layout
    }
    fn n(&self) -> usize {
        self.n as usize
    }
    fn records(&self) -> *mut Record<F16> {
        self.records.cast()
    }
    fn arrays(&self) -> [*mut F16; 4] {
        [self.x.cast(), self.y.cast(), self.yaw.cast(), self.w.cast()]
    }
}

/// Check the set's pointers for its layout.
pub(crate) fn check_set<S: CSet>(s: &S) -> Result<(), i32> {
    match s.layout() {
        MCL_LAYOUT_AOS if s.records().is_null() => Err(MCL_ERR_NULL),
        MCL_LAYOUT_SOA if s.arrays().iter().any(|p| p.is_null()) => Err(MCL_ERR_NULL),
        MCL_LAYOUT_AOS | MCL_LAYOUT_SOA => Ok(()),
        _ => Err(MCL_ERR_LAYOUT),
    }
}

/// The set behind `p`, checked.
///
/// # Safety
/// `p` is null or points to a valid set structure.
pub(crate) unsafe fn set_ref<'a, S: CSet>(p: *const S) -> Result<&'a S, i32> {
    let s = p.as_ref().ok_or(MCL_ERR_NULL)?;
    check_set(s)?;
    Ok(s)
}

pub(crate) fn check_range(begin: u32, end: u32, n: usize) -> Result<Range<usize>, i32> {
    if begin <= end && end as usize <= n {
        Ok(begin as usize..end as usize)
    } else {
        Err(MCL_ERR_LENGTH)
    }
}

/// SoA read view of the whole set.
///
/// # Safety
/// Checked set, layout SoA; nobody writes the set while the view lives.
pub(crate) unsafe fn soa_read<'a, S: CSet>(s: &S) -> Soa<'a, S::E> {
    let [x, y, t, w] = s.arrays();
    let n = s.n();
    Soa::new(
        from_raw_parts(x, n),
        from_raw_parts(y, n),
        from_raw_parts(t, n),
        from_raw_parts(w, n),
    )
}

/// AoS read view of the whole set.
///
/// # Safety
/// As [`soa_read`], layout AoS.
pub(crate) unsafe fn aos_read<'a, S: CSet>(s: &S) -> Aos<'a, S::E> {
    Aos(from_raw_parts(s.records(), s.n()))
}

/// SoA writable view of the particles `r` (checked against n).
///
/// # Safety
/// Checked set, layout SoA; nothing else accesses those particles while the view lives.
pub(crate) unsafe fn soa_window<'a, S: CSet>(s: &S, r: Range<usize>) -> SoaMut<'a, S::E> {
    let [x, y, t, w] = s.arrays();
    let m = r.len();
    SoaMut::new(
        from_raw_parts_mut(x.add(r.start), m),
        from_raw_parts_mut(y.add(r.start), m),
        from_raw_parts_mut(t.add(r.start), m),
        from_raw_parts_mut(w.add(r.start), m),
    )
}

/// AoS writable view of the particles `r`.
///
/// # Safety
/// As [`soa_window`], layout AoS.
pub(crate) unsafe fn aos_window<'a, S: CSet>(s: &S, r: Range<usize>) -> AosMut<'a, S::E> {
    AosMut(from_raw_parts_mut(s.records().add(r.start), r.len()))
}

/// Run `$body` with `$v` bound to a writable view of the particles `$r` of the checked set `$s`,
/// monomorphized per layout.
macro_rules! with_window {
    ($s:expr, $r:expr, |$v:ident| $body:expr) => {
        match $s.layout() {
            MCL_LAYOUT_SOA => {
                let mut $v = soa_window($s, $r);
                $body
            }
            _ => {
                let mut $v = aos_window($s, $r);
                $body
            }
        }
    };
}

/// Run `$body` with `$v` bound to a read view of the whole checked set `$s`.
macro_rules! with_read {
    ($s:expr, |$v:ident| $body:expr) => {
        match $s.layout() {
            MCL_LAYOUT_SOA => {
                let $v = soa_read($s);
                $body
            }
            _ => {
                let $v = aos_read($s);
                $body
            }
        }
    };
}

pub(crate) fn status(r: Result<(), i32>) -> i32 {
    match r {
        Ok(()) => MCL_OK,
        Err(e) => e,
    }
}

pub(crate) fn step_rng(key: MclRngKey) -> StepRng {
    Rng::new(key.seed).step(key.step)
}

pub(crate) fn geometry(g: &MclGridGeometry) -> Result<GridGeometry, i32> {
    GridGeometry::new(g.width, g.height, g.resolution, g.origin_x, g.origin_y)
        .map_err(|_| MCL_ERR_MAP)
}

/// A C distance map of cell type `C`.
pub(crate) trait CMap {
    type C: DistanceCell;
    fn geometry(&self) -> &MclGridGeometry;
    fn r_max(&self) -> f32;
    fn cells(&self) -> *const Self::C;
    fn n_cells(&self) -> usize;
}

impl CMap for MclMapF32 {
    type C = f32;
    fn geometry(&self) -> &MclGridGeometry {
        &self.geometry
    }
    fn r_max(&self) -> f32 {
        self.r_max
    }
    fn cells(&self) -> *const f32 {
        self.cells
    }
    fn n_cells(&self) -> usize {
        self.n_cells as usize
    }
}

impl CMap for MclMapU8 {
    type C = u8;
    fn geometry(&self) -> &MclGridGeometry {
        &self.geometry
    }
    fn r_max(&self) -> f32 {
        self.r_max
    }
    fn cells(&self) -> *const u8 {
        self.cells
    }
    fn n_cells(&self) -> usize {
        self.n_cells as usize
    }
}

/// The kernels' view of a C map, checked.
///
/// # Safety
/// `p` is null or points to a valid map whose `cells` hold `n_cells` cells nobody writes.
pub(crate) unsafe fn map_view<'a, M: CMap>(p: *const M) -> Result<DistanceMap<'a, M::C>, i32> {
    let m = p.as_ref().ok_or(MCL_ERR_NULL)?;
    if m.cells().is_null() {
        return Err(MCL_ERR_NULL);
    }
    let g = geometry(m.geometry())?;
    let cells = from_raw_parts(m.cells(), m.n_cells());
    DistanceMap::from_cells(g, m.r_max(), cells).map_err(|_| MCL_ERR_MAP)
}

pub(crate) fn plan_of(p: &MclPlan, n: usize) -> Result<Plan, i32> {
    if p.n as usize != n || n > kernels::rng::MAX_PARTICLES {
        return Err(MCL_ERR_PLAN);
    }
    Ok(Plan {
        n,
        total: p.total,
        spacing: p.spacing,
        u: p.u,
        degenerate: p.degenerate != 0,
    })
}

/// The prefix array of `n` particles, checked (`len` = blocks + 1).
///
/// # Safety
/// `p` is null or points to `len` f32 nobody writes during the call.
pub(crate) unsafe fn prefix_ref<'a>(p: *const f32, len: u32, n: usize) -> Result<&'a [f32], i32> {
    if p.is_null() {
        return Err(MCL_ERR_NULL);
    }
    if len as usize != kernels::partition::block_count(n) + 1 {
        return Err(MCL_ERR_LENGTH);
    }
    Ok(from_raw_parts(p, len as usize))
}

/// The `n` grid beams behind `p`, checked (none for `n` = 0, whatever `p`).
///
/// # Safety
/// `p` is null or points to `n` beams nobody writes during the call.
pub(crate) unsafe fn beams_ref<'a>(p: *const MclGridBeam, n: u32) -> Result<&'a [GridBeam], i32> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(MCL_ERR_NULL)
    } else {
        Ok(from_raw_parts(p.cast(), n as usize))
    }
}

/// The table of cells `C` behind `p` (`len` entries), checked: not null, at least
/// `C::TABLE_LEN` entries.
///
/// # Safety
/// `p` is null or points to `len` bytes.
pub(crate) unsafe fn table_len_ok<C: TableCell>(p: *const u8, len: u32) -> Result<(), i32> {
    if p.is_null() {
        Err(MCL_ERR_NULL)
    } else if (len as usize) < C::TABLE_LEN {
        Err(MCL_ERR_LENGTH)
    } else {
        Ok(())
    }
}

/// The kernels' table model of the C model `p` for cells `C` of a map truncated at `r_max`,
/// checked: the table (see [`table_len_ok`]) and its index base, which must be the one of that
/// map and cell type (any other base could index beyond the table).
///
/// # Safety
/// `p` is null or valid, its table holds `table_len` entries nobody writes during the call.
pub(crate) unsafe fn table_model<'a, C: TableCell>(
    p: *const MclRobustTableModel,
    r_max: f32,
) -> Result<TableModel<'a>, i32> {
    let m = p.as_ref().ok_or(MCL_ERR_NULL)?;
    table_len_ok::<C>(m.table, m.table_len)?;
    if m.lo != C::index_base(r_max) {
        return Err(MCL_ERR_PARAM);
    }
    Ok(TableModel {
        table: from_raw_parts(m.table, C::TABLE_LEN),
        lo: m.lo,
        nats_per_unit: m.nats_per_unit,
    })
}

/// The kernels' cost map of the C cost map `p` on the geometry of `map`, checked: not null,
/// `cells_len` the map's storage length (width * height + 1).
///
/// # Safety
/// `p` is null or valid, its cells hold `cells_len` bytes nobody writes during the call.
pub(crate) unsafe fn cost_map_view<'a, C: DistanceCell>(
    p: *const MclRobustCostMap,
    map: &DistanceMap<'_, C>,
) -> Result<CostMap<'a>, i32> {
    let m = p.as_ref().ok_or(MCL_ERR_NULL)?;
    if m.cells.is_null() {
        return Err(MCL_ERR_NULL);
    }
    let cells = from_raw_parts(m.cells, m.cells_len as usize);
    CostMap::new(*map.geometry(), cells, m.nats_per_unit).map_err(|_| MCL_ERR_LENGTH)
}

/// The kernels' recovery factors of `r`, checked: 0 < alpha_slow < alpha_fast <= 1, or both 0.
pub(crate) fn recovery_of(r: &MclRecovery) -> Result<Recovery, i32> {
    let (s, f) = (r.alpha_slow, r.alpha_fast);
    let off = s == 0.0 && f == 0.0;
    if off || (0.0 < s && s < f && f <= 1.0) {
        Ok(Recovery {
            alpha_slow: s,
            alpha_fast: f,
        })
    } else {
        Err(MCL_ERR_PARAM)
    }
}
