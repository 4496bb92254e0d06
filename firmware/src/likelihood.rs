//! The robust observation model's per-sigma data, built by the workers (`kernels::robust`): the
//! likelihood table of a sigma, and the cost map folded from it over the distance map's cells.
//!
//! - **The fixed sigma's cost map.** Every update after the annealing uses the configuration's
//!   sigma_obs; its cost map is built once, before the first update, by a fork of its own
//!   ([`build_entry`], in the controller's transfer region): each worker fills its
//!   `core_share` of the table's entries, the team meets at a barrier, then each worker fills
//!   its share of the cost map's cells. A run whose updates are all annealed builds none.
//! - **An annealed update** (a sigma of its own, [`Robust::Table`]) builds no cost map: in its
//!   observation phase each worker fills its share of the update's table
//!   ([`fill_table_share`]), the team meets, and every worker weighs through the table
//!   (`robust::weigh_table`, the same costs and bits as the cost map's `weigh`). A table is 256
//!   (u8 map) or 1,025 (f32 map) entries, a cost map one per map cell (24,151 on localize's
//!   maze), so an annealed update pays for its table, not for a cost map; its beams cost a
//!   table index and a second load more (the README's robust-model section has the cycles).
//!
//! Any split of the entries or of the cells gives the same table and cost map, so the workers'
//! build has the host's bits (`kernels::robust::likelihood`, which builds them whole).

use core::slice::{from_raw_parts, from_raw_parts_mut};

use kernels::map::{DistanceCell, DistanceMap, GridGeometry};
use kernels::partition::core_share;
use kernels::robust::{cost_map_fill, fill, CostMap, TableModel, TableSpec};
use kernels::variant::VariantTypes;

use crate::team::team_barrier;

/// The robust model in one update (what a step task carries).
#[derive(Clone, Copy)]
pub enum Robust {
    /// Eq. 1.
    Off,
    /// The cost map of the fixed sigma, built before the first update.
    Costs(CostMap<'static>),
    /// An annealed update: the table of its sigma at `at` (`C::TABLE_LEN` bytes in L1), which
    /// the workers fill at the start of the observation phase.
    Table {
        /// Address of the table.
        at: u32,
        /// What its entries are computed from.
        spec: TableSpec,
    },
}

/// The build of the fixed sigma's cost map (the task of a fork, on the controller's stack).
pub struct BuildTask {
    /// Address of the distance cells (grid, then the sentinel).
    pub map: u32,
    /// Map geometry.
    pub geometry: GridGeometry,
    /// Map truncation, metres.
    pub r_max: f32,
    /// Address of the table (`C::TABLE_LEN` bytes).
    pub table: u32,
    /// The table of the fixed sigma.
    pub spec: TableSpec,
    /// Address of the cost map (w h + 1 bytes).
    pub costs: u32,
    /// Workers.
    pub cores: u32,
}

/// Fill worker `k`'s share of the table of `spec` at `at`, then meet the team: the table is
/// whole when this returns.
pub fn fill_table_share<C: DistanceCell>(spec: &TableSpec, at: u32, k: usize, cores: u32) {
    let r = core_share(C::TABLE_LEN, k, cores as usize);
    // SAFETY: the plan sized the table C::TABLE_LEN bytes at `at`; each worker writes its own
    // entries, and nobody reads the table before the barrier.
    let out = unsafe { from_raw_parts_mut((at as usize + r.start) as *mut u8, r.len()) };
    fill::<C>(spec, r.start, out);
    team_barrier(cores);
}

/// A fork entry: build the cost map of `arg` (a `*const BuildTask`) as worker `core`.
pub extern "C" fn build_entry<V: VariantTypes>(arg: u32, core: u32) {
    // SAFETY: the controller forks with the address of a live task and keeps it until the join.
    let t = unsafe { &*(arg as *const BuildTask) };
    build::<V::Cell>(t, core as usize);
}

fn build<C: DistanceCell>(t: &BuildTask, k: usize) {
    fill_table_share::<C>(&t.spec, t.table, k, t.cores);
    // SAFETY: the controller checked the cells with `DistanceMap::from_cells`; nobody writes
    // them, and the table is whole and read-only until the build's join.
    let cells = unsafe { from_raw_parts(t.map as *const C, t.geometry.cells() + 1) };
    let Ok(map) = DistanceMap::from_cells(t.geometry, t.r_max, cells) else {
        panic!()
    };
    let table = unsafe { from_raw_parts(t.table as *const u8, C::TABLE_LEN) };
    let r = core_share(CostMap::storage_len(&t.geometry), k, t.cores as usize);
    // SAFETY: the plan sized the cost map w h + 1 bytes at `costs`; each worker writes its own
    // cells.
    let out = unsafe { from_raw_parts_mut((t.costs as usize + r.start) as *mut u8, r.len()) };
    cost_map_fill(&TableModel::new(table, &t.spec), &map, r.start, out);
}
