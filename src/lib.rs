//! mclsim: host-side glue between the GAP9 cluster emulator, the MCL kernels and their firmware.
//!
//! The command-line tool (`src/main.rs`) is a thin layer over the modules here: [`firmware`]
//! (the bundled firmware image) and [`mcl`] (running the filter on the emulated cluster or on the
//! host).

pub mod firmware;
pub mod mcl;
pub mod paper;
pub mod profile;
