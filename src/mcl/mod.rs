//! Running the MCL filter: on the emulated GAP9 cluster with the bundled firmware
//! ([`run_emulated`]), or natively on the host with the same kernels ([`run_native`]), from the
//! same configuration and inputs.
//!
//! | module | what |
//! |---|---|
//! | [`inputs`] | configuration, map, particles, per-update odometry and beams, outputs |
//! | [`emulated`] | the firmware on a 9-core timed machine, through the mailbox (`mailbox` crate) |
//! | [`native`] | the host reference (`kernels::driver`) |
//!
//! Both refuse a configuration that does not fit the firmware's arenas with the same
//! [`mailbox::plan::PlanError`]: the host before running (`RunOptions::host_check`), the firmware
//! from the mailbox (reported as [`RunError::Firmware`] with the same status and numbers).

pub mod emulated;
pub mod inputs;
pub mod native;

pub use emulated::{
    capacity, capacity_for, run_emulated, run_emulated_observed, run_emulated_with, EmulatedRun,
    RunOptions,
};
pub use inputs::{DistanceCells, Inputs, MapInput, RunConfig, StepData, StepOutput};
pub use native::{run_native, NativeRun};

use mailbox::plan::PlanError;
use mailbox::status::{self, Field};

/// Why a run failed.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The inputs are inconsistent (e.g. map cells of another variant).
    Input(String),
    /// The firmware image could not be loaded or its mailbox read.
    Load(String),
    /// The host's footprint check refused the configuration.
    Plan(PlanError),
    /// The firmware refused the configuration or failed: its status and error fields.
    Firmware {
        /// Status code ([`mailbox::status`]).
        status: u32,
        /// `error_detail`.
        detail: u32,
        /// `error_needed`.
        needed: u32,
        /// `error_available`.
        available: u32,
    },
    /// The run did not end through the end-of-computation register with the mailbox status
    /// (trap, deadlock, cycle limit): how it ended, and the status it left.
    Exit(emulator::Exit, u32),
}

impl RunError {
    /// The mailbox outputs (status, detail, needed, available) this error corresponds to, for
    /// host refusals and firmware statuses alike.
    pub fn status(&self) -> Option<(u32, u32, u32, u32)> {
        match self {
            RunError::Plan(e) => Some(e.to_output()),
            RunError::Firmware {
                status,
                detail,
                needed,
                available,
            } => Some((*status, *detail, *needed, *available)),
            _ => None,
        }
    }
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Input(s) => write!(f, "bad inputs: {s}"),
            RunError::Load(s) => write!(f, "firmware: {s}"),
            RunError::Plan(e) => write!(f, "refused: {e}"),
            RunError::Firmware {
                status: s,
                detail,
                needed,
                available,
            } => {
                write!(f, "firmware status {s} ({})", status::name(*s))?;
                match *s {
                    status::BAD_CONFIG => match Field::from_code(*detail) {
                        Some(field) => write!(f, ": field `{}`", field.name()),
                        None => write!(f, ": field {detail}"),
                    },
                    status::NO_FIT_L1 | status::NO_FIT_L2 => {
                        write!(f, ": needs {needed} bytes, has {available}")
                    }
                    status::BAD_MAP | status::BAD_STEP | status::BAD_VERSION => {
                        write!(f, ": detail {detail}")
                    }
                    _ => Ok(()),
                }
            }
            RunError::Exit(e, s) => write!(f, "the run ended with {e} (status {s})"),
        }
    }
}

impl std::error::Error for RunError {}
