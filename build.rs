//! Builds the firmware (`firmware/`, a separate Cargo project) for `riscv32imafc-unknown-none-elf`
//! and tells the tool where the ELF is (`MCLSIM_FIRMWARE_ELF`), so `cargo build` and `cargo test`
//! always have an up-to-date firmware image.

use std::env;
use std::path::PathBuf;
use std::process::Command;

const TARGET: &str = "riscv32imafc-unknown-none-elf";

fn main() {
    let manifest = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap());
    let fw = manifest.join("firmware");
    for p in ["src", "Cargo.toml", "link.x", ".cargo/config.toml"] {
        println!("cargo:rerun-if-changed=firmware/{p}");
    }
    println!("cargo:rerun-if-changed=kernels/src");
    println!("cargo:rerun-if-changed=mailbox/src");
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    let target_dir = out.join("firmware-target");
    let cargo = env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    // Source paths end up in the image (panic locations): map the checkout's path to a fixed
    // one, so the firmware — and every cycle count — is the same wherever the repository lives.
    // Cargo joins this array to the rustflags of firmware/.cargo/config.toml.
    let root = env::var("CARGO_MANIFEST_DIR").unwrap();
    let toml_string = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"");
    cmd.current_dir(&fw)
        .args(["build", "--release", "--target", TARGET, "--target-dir"])
        .arg(&target_dir)
        .arg("--config")
        .arg(format!(
            "target.{TARGET}.rustflags=[\"--remap-path-prefix={}=/mclsim\"]",
            toml_string(&root)
        ));
    // The outer build's settings must not leak into the firmware build (flags for the host,
    // clippy's wrapper, the jobserver of the outer cargo).
    for (k, _) in env::vars() {
        let leaks = k.starts_with("CARGO_") && k != "CARGO_HOME"
            || matches!(
                k.as_str(),
                "RUSTFLAGS"
                    | "RUSTC_WRAPPER"
                    | "RUSTC_WORKSPACE_WRAPPER"
                    | "MAKEFLAGS"
                    | "MFLAGS"
                    | "TARGET"
                    | "HOST"
                    | "OUT_DIR"
                    | "PROFILE"
                    | "OPT_LEVEL"
                    | "DEBUG"
                    | "NUM_JOBS"
                    | "RUSTC_LINKER"
            );
        if leaks {
            cmd.env_remove(&k);
        }
    }
    let status = cmd
        .status()
        .expect("cannot run cargo to build the firmware");
    if !status.success() {
        panic!(
            "building the firmware failed; is the target installed? \
             run `rustup target add {TARGET}`"
        );
    }
    let elf = target_dir
        .join(TARGET)
        .join("release")
        .join("mclsim-firmware");
    println!("cargo:rustc-env=MCLSIM_FIRMWARE_ELF={}", elf.display());
}
