//! Region ids of the firmware's markers (the emulator's per-core, per-region profile in
//! `Outcome::regions`).
//!
//! | id | region | cores | covers |
//! |---|---|---|---|
//! | 1 | [`OBSERVATION`] | every worker | the beam end-point model on its particles, then the barrier |
//! | 2 | [`MOTION`] | every worker | the motion model on its particles, then the barrier |
//! | 3 | [`RESAMPLING`] | every worker | block weight sums, plan (worker 0), draw, with their barriers |
//! | 4 | [`POSE`] | every worker | block pose sums, combine (worker 0), with their barriers |
//! | 5 | [`STEP`] | controller | one whole update: set-up, fork, the four steps, join, outputs |
//! | 6 | [`TRANSFER`] | controller | copies into L1 before the first update and out after the last; the robust model's cost-map build, forked to the workers before the first update |
//!
//! Each worker region ends after the barrier that closes its step, so on every worker it spans
//! the step's wall time; the counters tell computing from waiting (`sleep`). With streamed
//! particles, every step includes its DMA waits (motion leaves its last chunk in L1 for
//! observation, which stores it). A run of K updates gives each worker region a count of K.

/// Observation step (workers).
pub const OBSERVATION: u32 = 1;
/// Motion step (workers).
pub const MOTION: u32 = 2;
/// Resampling step (workers).
pub const RESAMPLING: u32 = 3;
/// Pose computation (workers).
pub const POSE: u32 = 4;
/// One whole update (controller).
pub const STEP: u32 = 5;
/// Copies between L2 and L1 outside the updates, and the cost-map build (controller).
pub const TRANSFER: u32 = 6;
/// The four MCL steps, in the order of the paper's Table I.
pub const MCL_STEPS: [(u32, &str); 4] = [
    (OBSERVATION, "observation"),
    (MOTION, "motion"),
    (RESAMPLING, "resampling"),
    (POSE, "pose"),
];

/// The name of region `id` (`None`: not a firmware region).
pub fn name(id: u32) -> Option<&'static str> {
    match id {
        STEP => Some("step"),
        TRANSFER => Some("transfer"),
        _ => MCL_STEPS.iter().find(|&&(i, _)| i == id).map(|&(_, n)| n),
    }
}
