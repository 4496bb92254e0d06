//! mclsim: host-side glue between the GAP9 cluster emulator, the MCL kernels and their firmware.
//!
//! The command-line tool (`src/main.rs`) is a thin layer over the modules here: [`firmware`]
//! (the bundled firmware image), [`flame`] (cycles by call stack: the profile by function),
//! [`diff`] (the comparison of two runs' JSON), [`input`] (bounded reading of input files), [`mcl`] (running
//! the filter on the emulated cluster or on the host), [`memory`] (the memory planner), [`placement`] (the placement
//! study),
//! [`profile`] (the Table I scenario), [`paper`] (the published figures), [`power`] (the cluster's
//! power model), [`scenario`]
//! (simulated flights, sensors and maps) and [`eval`] (the kernels run natively on them, and
//! localization accuracy like the paper's section IV-B).

pub mod c_header;
pub mod diff;
pub mod eval;
pub mod firmware;
pub mod flame;
pub mod input;
pub mod mcl;
pub mod memory;
pub mod paper;
pub mod placement;
pub mod power;
pub mod profile;
pub mod scenario;
pub mod timeline;
