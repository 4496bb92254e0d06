//! A C ABI over the no_std MCL kernels ([`kernels`]): the particle sets, the distance map and
//! the parameters as `#[repr(C)]` structures, and one `extern "C"` function per step of an
//! update and per precision variant (suffixes `_fp32`, `_fp32qm`, `_fp16qm`), the robust
//! observation model (`kernels::robust`: its table and its cost map, built per sigma, possibly
//! split among cores) and the recovery (`kernels::recovery`: augmented MCL's averages and injection), plus
//! the partition helpers that give core k of n its particles, blocks and slots. The headers are
//! `capi/include/mclsim_kernels.h` (the types, constants and the paper's kernels) and
//! `capi/include/mclsim_robust.h` (the functions of `robust_fns` and `recovery_fns`), generated
//! by cbindgen (`tests/header.rs` regenerates them and fails if a committed one differs).
//!
//! Build the static library for the cluster with
//!
//! ```sh
//! cargo build --release -p mclsim-kernels-capi --target riscv32imafc-unknown-none-elf
//! ```
//!
//! (`target/riscv32imafc-unknown-none-elf/release/libmclsim_kernels_capi.a`, ABI ilp32f, what
//! `sdk/bin/mclsim-cc` links; the target is a parameter: any target the kernels build for). For
//! GAP9's ABI (ilp32, floats in the integer registers: `mclsim-cc --isa gap9`, `mclsim run --isa
//! gap9`, the GAP SDK) build `--target riscv32imc-unknown-none-elf` with the rustflags
//! `-C target-feature=+zfinx,+zhinx --cfg mclsim_zfinx` (the README has the command).
//!
//! # One update on core k of n (as `kernels::driver` and the firmware run it)
//!
//! ```text
//! r = mcl_core_particles(n, k, cores); b = mcl_core_blocks(mcl_block_count(n), k, cores)
//! mcl_motion_V(&front, r.start, r.end, &inc, &noise, key)
//! mcl_observation_V(&front, r.start, r.end, &map, beams, n_beams, &model)
//! mcl_resampling_block_sums_V(&front, b.start, b.end, prefix, nb + 1)
//! -- barrier; core 0: mcl_resampling_plan(prefix, nb + 1, n, key, &plan); barrier
//! s = mcl_core_share(n, k, cores)
//! mcl_resampling_draw_by_destination_V(&front, &back, &plan, prefix, nb + 1, s.start, s.end)
//! mcl_pose_block_sums_V(&front, b.start, b.end, sums, nb)
//! -- barrier; core 0: mcl_pose_combine(sums, nb, &pose); swap front and back
//! ```
//!
//! With the robust observation model, the table of the update's sigma and then its cost map (the
//! table's entry for every distance-map cell: one byte load per beam) are built before the
//! observation (once per sigma: keep them while sigma stays the same), and the observation
//! reads the cost map; with recovery, core 0 updates the averages after the plan and every core
//! injects into its share of the back set after the draw:
//!
//! ```text
//! once per sigma: mcl_robust_table_spec_M(sigma, density, &map, &spec)   (M: fp32 or u8)
//! t = mcl_core_share(MCL_ROBUST_TABLE_LEN_M, k, cores)
//! mcl_robust_table_fill_M(&spec, t.start, t.end, table, MCL_ROBUST_TABLE_LEN_M); barrier
//! c = mcl_core_share(map.n_cells, k, cores)        (the cost map: w h + 1 cells, as the map)
//! mcl_robust_cost_map_fill_M(&table_model, &map, c.start, c.end, costs, map.n_cells); barrier
//! mcl_observation_robust_V(&front, r.start, r.end, &map, beams, n_beams, &cost_map)
//! ...; core 0, after mcl_resampling_plan: mcl_recovery_update(&rec, &avg, plan.total / n, &p)
//! ...; after the draw and a barrier: mcl_recovery_inject_V(&back, s.start, s.end, p, key, &map)
//! ```
//!
//! # Safety at the boundary
//!
//! Every function takes raw pointers. What the caller guarantees, for every call:
//!
//! - each pointer is null or points to valid, properly aligned memory of the type and length
//!   the function documents, for the whole call;
//! - memory a call writes is not accessed by any other core or call during it: the particle
//!   windows, block ranges and slot ranges of concurrent calls are disjoint (the partition
//!   helpers give disjoint ranges), the front and back sets of a draw do not overlap, and
//!   memory a call only reads is not written by anyone during it.
//!
//! What the functions check (cheap, once per call) and report as a negative status instead of
//! touching memory: null pointers ([`MCL_ERR_NULL`]), ranges beyond the set or inconsistent
//! lengths ([`MCL_ERR_LENGTH`]), an unknown layout ([`MCL_ERR_LAYOUT`]), a map the kernels
//! refuse (size, resolution, r_max, sentinel cell: [`MCL_ERR_MAP`]), a plan whose particle
//! count differs from the set's ([`MCL_ERR_PLAN`]), and parameters out of their range (a
//! robust model's sigma or density, a table built for the other map kind, recovery factors:
//! [`MCL_ERR_PARAM`]). Anything the kernels still find wrong
//! (an index out of bounds) is a panic: on the target (`target_os = "none"`) the panic handler
//! calls the C library's `abort()`, which the application links (picolibc on mclsim, the GAP
//! SDK's libc on the board); on a host the Rust standard library's handler runs.
#![cfg_attr(target_os = "none", no_std)]
#![warn(missing_docs)]
// A C function takes every input as a parameter (no Rust structs of borrowed views to bundle them).
#![allow(clippy::too_many_arguments)]

use core::mem::{align_of, offset_of, size_of};
use core::ops::Range;
use core::slice::{from_raw_parts, from_raw_parts_mut};

use kernels::fp16::F16;
use kernels::map::{DistanceCell, DistanceMap, GridGeometry, OccupancyGrid};
use kernels::motion::{MotionNoise, OdomIncrement};
use kernels::observation::{GridBeam, ObservationModel};
use kernels::particles::{Aos, AosMut, Pose, Real, Record, Soa, SoaMut};
use kernels::pose::PoseSums;
use kernels::recovery::{Averages, Recovery};
use kernels::resampling::Plan;
use kernels::rng::{Rng, StepRng};
use kernels::robust::{CostMap, TableCell, TableModel, TableSpec};

#[cfg(target_os = "none")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "C" {
        fn abort() -> !;
    }
    // SAFETY: the C library's abort takes no argument and does not return.
    unsafe { abort() }
}

/// Success.
pub const MCL_OK: i32 = 0;
/// A required pointer was null.
pub const MCL_ERR_NULL: i32 = -1;
/// A range lies beyond the set, or a length does not match the particle count.
pub const MCL_ERR_LENGTH: i32 = -2;
/// The set's `layout` is neither [`MCL_LAYOUT_SOA`] nor [`MCL_LAYOUT_AOS`].
pub const MCL_ERR_LAYOUT: i32 = -3;
/// The map was refused (size, resolution, origin, r_max, cell count or sentinel cell).
pub const MCL_ERR_MAP: i32 = -4;
/// The plan's particle count differs from the set's, or exceeds the kernels' maximum.
pub const MCL_ERR_PLAN: i32 = -5;
/// A parameter is out of its range: a robust model's sigma or uniform density that is not
/// positive and finite, a table spec or model for the other map kind (its `lo`), or recovery
/// factors other than 0 < alpha_slow < alpha_fast <= 1 (or both 0: off).
pub const MCL_ERR_PARAM: i32 = -6;

/// Structure of arrays: four arrays x, y, yaw, w of `n` values.
pub const MCL_LAYOUT_SOA: u32 = 0;
/// Array of structures: `n` records (x, y, yaw, w).
pub const MCL_LAYOUT_AOS: u32 = 1;
/// Particles per reduction block (`kernels::partition::BLOCK`).
pub const MCL_BLOCK: u32 = 16;
const _: () = assert!(MCL_BLOCK as usize == kernels::partition::BLOCK);
/// Entries of the robust model's table for a u8 map (variants fp32qm, fp16qm).
pub const MCL_ROBUST_TABLE_LEN_U8: u32 = 256;
/// Entries of the robust model's table for an f32 map (variant fp32;
/// `kernels::robust::MAX_TABLE_LEN`, the largest table).
pub const MCL_ROBUST_TABLE_LEN_F32: u32 = 1025;
const _: () = assert!(MCL_ROBUST_TABLE_LEN_U8 as usize == <u8 as TableCell>::TABLE_LEN);
const _: () = assert!(MCL_ROBUST_TABLE_LEN_F32 as usize == <f32 as TableCell>::TABLE_LEN);
const _: () = assert!(MCL_ROBUST_TABLE_LEN_F32 as usize == kernels::robust::MAX_TABLE_LEN);

mod types;
#[macro_use]
mod views;
mod partition_fns;
mod recovery_fns;
mod robust_fns;
mod setup_fns;
mod step_fns;
mod steps;

pub use partition_fns::*;
pub use recovery_fns::*;
pub use robust_fns::*;
pub use setup_fns::*;
pub use step_fns::*;
use steps::*;
pub use types::*;
use views::*;
