//! The C functions of the recovery (`kernels::recovery`, augmented MCL): the averages' update
//! (one core, after the plan) and the injection into destination slots (every core on its
//! share of the back set, after the draw).

use super::*;

/// Update the averages `averages` with the mean weight `w_avg` of this update (`plan.total /
/// plan.n`, as `kernels::driver` computes it) under the factors `recovery`, and write
/// p_inject, the probability with which [`mcl_recovery_inject_fp32`] & co replace each slot,
/// to `p_inject` (0 with recovery off or a `w_avg` that is not finite; after an update that
/// injects, the averages are reset to 0, as AMCL does). One core per update. Callers that
/// anneal sigma_obs pass factors of 0 for the annealed updates (`kernels::recovery` explains
/// why). [`MCL_ERR_PARAM`] (nothing written) unless 0 < alpha_slow < alpha_fast <= 1 or both
/// are 0.
///
/// # Safety
/// `recovery` is valid; `averages` and `p_inject` are writable and nobody else accesses them
/// during the call.
#[no_mangle]
pub unsafe extern "C" fn mcl_recovery_update(
    recovery: *const MclRecovery,
    averages: *mut MclAverages,
    w_avg: f32,
    p_inject: *mut f32,
) -> i32 {
    let (Some(r), Some(a), false) = (recovery.as_ref(), averages.as_mut(), p_inject.is_null())
    else {
        return MCL_ERR_NULL;
    };
    let r = match recovery_of(r) {
        Ok(r) => r,
        Err(e) => return e,
    };
    let mut avg = Averages {
        w_slow: a.w_slow,
        w_fast: a.w_fast,
    };
    *p_inject = avg.update(&r, w_avg);
    *a = avg.into();
    MCL_OK
}

/// Recovery injection, fp32: each destination slot j in [slot_begin, slot_end) of `back` (the
/// resampled set, after the draw) becomes, with probability `p_inject`
/// ([`mcl_recovery_update`]), a pose drawn uniformly over the free space of `map`, weight 1
/// (random draws keyed by j and `key`, so any split of the slots among cores gives the same
/// bits; the driver's split is `mcl_core_share(n, k, cores)`). Nothing changes for
/// `p_inject` <= 0.
///
/// # Safety
/// As [`mcl_motion_fp32`], for those slots of `back`; the map's cells are not written during
/// the call.
#[no_mangle]
pub unsafe extern "C" fn mcl_recovery_inject_fp32(
    back: *const MclParticlesF32,
    slot_begin: u32,
    slot_end: u32,
    p_inject: f32,
    key: MclRngKey,
    map: *const MclMapF32,
) -> i32 {
    status(recovery_inject(
        back, slot_begin, slot_end, p_inject, key, map,
    ))
}

/// Recovery injection, fp32qm (u8 map); as [`mcl_recovery_inject_fp32`].
///
/// # Safety
/// As [`mcl_recovery_inject_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_recovery_inject_fp32qm(
    back: *const MclParticlesF32,
    slot_begin: u32,
    slot_end: u32,
    p_inject: f32,
    key: MclRngKey,
    map: *const MclMapU8,
) -> i32 {
    status(recovery_inject(
        back, slot_begin, slot_end, p_inject, key, map,
    ))
}

/// Recovery injection, fp16qm (f16 particles, u8 map); as [`mcl_recovery_inject_fp32`].
///
/// # Safety
/// As [`mcl_recovery_inject_fp32`].
#[no_mangle]
pub unsafe extern "C" fn mcl_recovery_inject_fp16qm(
    back: *const MclParticlesF16,
    slot_begin: u32,
    slot_end: u32,
    p_inject: f32,
    key: MclRngKey,
    map: *const MclMapU8,
) -> i32 {
    status(recovery_inject(
        back, slot_begin, slot_end, p_inject, key, map,
    ))
}
