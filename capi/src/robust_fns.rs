//! The C functions of the robust observation model (`kernels::robust`): its parameters, the
//! table of one sigma (spec, then fill, which cores may split by entry range), its cost map
//! (the table's entry per distance-map cell, which cores may split by cell range) and the
//! observation per variant, which reads the cost map.

use super::*;

/// The default mixture (`kernels::robust::RobustParams::default`): z_hit 0.2, z_rand 0.8,
/// range 4 m.
#[no_mangle]
pub extern "C" fn mcl_robust_params_default() -> MclRobustParams {
    let p = kernels::robust::RobustParams::default();
    MclRobustParams {
        z_hit: p.z_hit,
        z_rand: p.z_rand,
        range: p.range,
    }
}

/// The uniform term's density relative to the hit weight, z_rand / (z_hit range), per metre
/// (`kernels::robust::RobustParams::rand_density`): what the table specs take.
#[no_mangle]
pub extern "C" fn mcl_robust_rand_density(params: MclRobustParams) -> f32 {
    kernels::robust::RobustParams {
        z_hit: params.z_hit,
        z_rand: params.z_rand,
        range: params.range,
    }
    .rand_density()
}

/// The spec of the robust model's table for `sigma` (metres) and the uniform density
/// `rand_density` ([`mcl_robust_rand_density`]) on an f32 map (variant fp32), into `out`.
/// [`MCL_ERR_PARAM`] if sigma or the density is not positive and finite. One core, once per
/// sigma (every value is a pure function of the arguments).
///
/// # Safety
/// `map` is valid (its cells too), `out` writable.
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_table_spec_fp32(
    sigma: f32,
    rand_density: f32,
    map: *const MclMapF32,
    out: *mut MclRobustTableSpec,
) -> i32 {
    status(robust_table_spec(sigma, rand_density, map, out))
}

/// The spec of the robust model's table on a u8 map (variants fp32qm, fp16qm); as
/// [`mcl_robust_table_spec_fp32`].
///
/// # Safety
/// As [`mcl_robust_table_spec_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_table_spec_u8(
    sigma: f32,
    rand_density: f32,
    map: *const MclMapU8,
    out: *mut MclRobustTableSpec,
) -> i32 {
    status(robust_table_spec(sigma, rand_density, map, out))
}

/// Fill the entries [begin, end) of the f32 map's table (variant fp32) from `spec` (built by
/// [`mcl_robust_table_spec_fp32`]) into `table[begin..end]`; `table` has `table_len`, at least
/// [`MCL_ROBUST_TABLE_LEN_F32`], entries and only this call's are written, so cores may fill
/// their ranges at the same time (`mcl_core_share(MCL_ROBUST_TABLE_LEN_F32, k, cores)`): any
/// split gives the same table. [`MCL_ERR_LENGTH`] for a range beyond the table or a short
/// table, [`MCL_ERR_PARAM`] for a spec of a u8 map.
///
/// # Safety
/// `spec` is valid, `table` holds `table_len` bytes; no other call accesses those entries
/// during the call.
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_table_fill_fp32(
    spec: *const MclRobustTableSpec,
    begin: u32,
    end: u32,
    table: *mut u8,
    table_len: u32,
) -> i32 {
    status(robust_table_fill::<f32>(spec, begin, end, table, table_len))
}

/// Fill the entries [begin, end) of the u8 map's table (variants fp32qm, fp16qm; `table_len`
/// at least [`MCL_ROBUST_TABLE_LEN_U8`], the spec from [`mcl_robust_table_spec_u8`]); as
/// [`mcl_robust_table_fill_fp32`].
///
/// # Safety
/// As [`mcl_robust_table_fill_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_table_fill_u8(
    spec: *const MclRobustTableSpec,
    begin: u32,
    end: u32,
    table: *mut u8,
    table_len: u32,
) -> i32 {
    status(robust_table_fill::<u8>(spec, begin, end, table, table_len))
}

/// Fill the cells [begin, end) of the cost map of the f32 map `map` (variant fp32) from the
/// table `model` (filled entirely from a spec of this map, [`mcl_robust_table_fill_fp32`]) into
/// `costs[begin..end]`: cell k is the table's entry for the map's cell k, the last one (the
/// map's r_max sentinel) the cost of a beam that leaves the map. `costs` has `costs_len` bytes,
/// the map's `n_cells` (width * height + 1), and only this call's are written, so cores may fill
/// their ranges at the same time (`mcl_core_share(n_cells, k, cores)`): any split gives the same
/// cost map. [`MCL_ERR_LENGTH`] for a range beyond the cost map, a `costs_len` other than the
/// map's or a short table, [`MCL_ERR_PARAM`] for a table of another map kind.
///
/// # Safety
/// `model` and `map` are valid (their table and cells too), `costs` holds `costs_len` bytes;
/// no other call accesses those cells during the call.
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_cost_map_fill_fp32(
    model: *const MclRobustTableModel,
    map: *const MclMapF32,
    begin: u32,
    end: u32,
    costs: *mut u8,
    costs_len: u32,
) -> i32 {
    status(robust_cost_map_fill(
        model, map, begin, end, costs, costs_len,
    ))
}

/// Fill the cells [begin, end) of the cost map of the u8 map `map` (variants fp32qm, fp16qm;
/// the table from [`mcl_robust_table_fill_u8`]); as [`mcl_robust_cost_map_fill_fp32`].
///
/// # Safety
/// As [`mcl_robust_cost_map_fill_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_robust_cost_map_fill_u8(
    model: *const MclRobustTableModel,
    map: *const MclMapU8,
    begin: u32,
    end: u32,
    costs: *mut u8,
    costs_len: u32,
) -> i32 {
    status(robust_cost_map_fill(
        model, map, begin, end, costs, costs_len,
    ))
}

/// Observation with the robust model, fp32: multiply the weights of particles [begin, end) by
/// their likelihood under the cost map `costs` (filled entirely from this map,
/// [`mcl_robust_cost_map_fill_fp32`]) given the `n_beams` beams (grid units) on `map` (the
/// cost map's geometry). [`MCL_ERR_LENGTH`] for a cost map whose `cells_len` is not the map's
/// `n_cells`.
///
/// # Safety
/// As [`mcl_observation_fp32`]; the cost map holds `cells_len` bytes nobody writes during the
/// call.
#[no_mangle]
pub unsafe extern "C" fn mcl_observation_robust_fp32(
    set: *const MclParticlesF32,
    begin: u32,
    end: u32,
    map: *const MclMapF32,
    beams: *const MclGridBeam,
    n_beams: u32,
    costs: *const MclRobustCostMap,
) -> i32 {
    status(observation_robust(
        set, begin, end, map, beams, n_beams, costs,
    ))
}

/// Observation with the robust model, fp32qm (u8 map and its cost map); as
/// [`mcl_observation_robust_fp32`].
///
/// # Safety
/// As [`mcl_observation_robust_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_observation_robust_fp32qm(
    set: *const MclParticlesF32,
    begin: u32,
    end: u32,
    map: *const MclMapU8,
    beams: *const MclGridBeam,
    n_beams: u32,
    costs: *const MclRobustCostMap,
) -> i32 {
    status(observation_robust(
        set, begin, end, map, beams, n_beams, costs,
    ))
}

/// Observation with the robust model, fp16qm (f16 particles, u8 map and its cost map); as
/// [`mcl_observation_robust_fp32`].
///
/// # Safety
/// As [`mcl_observation_robust_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_observation_robust_fp16qm(
    set: *const MclParticlesF16,
    begin: u32,
    end: u32,
    map: *const MclMapU8,
    beams: *const MclGridBeam,
    n_beams: u32,
    costs: *const MclRobustCostMap,
) -> i32 {
    status(observation_robust(
        set, begin, end, map, beams, n_beams, costs,
    ))
}
