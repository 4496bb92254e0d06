//! mclsim: host-side glue between the GAP9 cluster emulator, the MCL kernels and their firmware.
//!
//! The command-line tool (`src/main.rs`) is a thin layer over the modules here.

pub mod firmware;
pub mod paper;
