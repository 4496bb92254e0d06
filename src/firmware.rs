//! The bundled firmware image: `firmware/` built for `riscv32imafc-unknown-none-elf` by this
//! package's build script and embedded in the tool, so `mclsim run` works with no program argument.

/// The firmware ELF, as built by `build.rs`.
pub const ELF: &[u8] = include_bytes!(env!("MCLSIM_FIRMWARE_ELF"));

/// Where the build script left the firmware ELF (for inspection with `llvm-objdump`).
pub const PATH: &str = env!("MCLSIM_FIRMWARE_ELF");
