//! mclsim's emulator of a GAP9/PULP-class RISC-V cluster.
//!
//! It runs any bare-metal RV32IMAFC + Zfh + CORE-V ELF: [`loader`] reads the program, [`memory`] is
//! the address map, [`isa`] the encoding table and the semantics of each extension, [`hart`] and
//! [`csr`] the architectural state, [`decode_cache`] the predecoded instructions, and [`machine`] the
//! run loop. The emulator knows nothing of MCL.

pub mod counters;
pub mod csr;
pub mod decode_cache;
pub mod devices;
pub mod gdb;
pub mod hart;
pub mod isa;
pub mod loader;
pub mod machine;
pub mod memory;
pub mod observe;
pub mod outcome;
pub mod scheduler;
#[cfg(test)]
mod test_rng;
pub mod timing;
pub mod trace;

pub use loader::{LoadError, Program};
pub use machine::{Config, Machine};
pub use observe::{Flow, Observer, Retired, View};
pub use outcome::{CoreStats, Exit, Outcome};
pub use trace::Tracer;
