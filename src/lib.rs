//! mclsim: host-side glue between the GAP9 cluster emulator, the MCL kernels and their firmware.
//!
//! The command-line tool (`src/main.rs`) is a thin layer over the modules here:
//! [`scenario`] simulates flights, sensors and maps; [`eval`] runs the kernels natively on them
//! and measures localization accuracy like the paper's section IV-B.

pub mod eval;
pub mod firmware;
pub mod scenario;
