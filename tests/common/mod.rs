//! Shared helpers of the integration tests: assembling test programs with LLVM (llc from the
//! rustup component llvm-tools, linked by rust-lld) and running the `mclsim` binary.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Every extension the emulator implements, as LLVM names them.
pub const ALL_ATTRS: &str = "+m,+a,+f,+c,+zfh,+zicsr,+zifencei,+xcvalu,+xcvmem,+xcvsimd,+xcvelw,+xcvmac,+xcvbi,+xcvbitmanip";

/// Directory of LLVM's tools in the Rust toolchain (llvm-tools component).
pub fn llvm_bin(tool: &str) -> PathBuf {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .unwrap();
    let vv = String::from_utf8(Command::new("rustc").arg("-vV").output().unwrap().stdout).unwrap();
    let host = vv.lines().find_map(|l| l.strip_prefix("host: ")).unwrap();
    let root = PathBuf::from(String::from_utf8(sysroot.stdout).unwrap().trim());
    let p = root.join("lib/rustlib").join(host).join("bin").join(tool);
    assert!(
        p.exists(),
        "{} not found: run `rustup component add llvm-tools`",
        p.display()
    );
    p
}

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Assemble `source` (with tests/programs/macros.inc prepended) and link it at 0x80000000 with
/// tests/programs/link.ld; returns the ELF path under the test's temporary directory.
pub fn assemble(name: &str, source: &str, attrs: &str) -> PathBuf {
    assemble_linked(name, source, attrs, "link.ld")
}

/// As [`assemble`], with another linker script of tests/programs (e.g. `link_l2.ld`).
pub fn assemble_linked(name: &str, source: &str, attrs: &str, script: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("programs");
    std::fs::create_dir_all(&dir).unwrap();
    let macros = std::fs::read_to_string(repo().join("tests/programs/macros.inc")).unwrap();
    let mut ll = String::new();
    for line in macros.lines().chain(source.lines()) {
        let line = line.split('#').next().unwrap();
        let esc = line.replace('\\', "\\5C").replace('"', "\\22");
        ll.push_str(&format!("module asm \"{esc}\"\n"));
    }
    let ll_path = dir.join(format!("{name}.ll"));
    let obj = dir.join(format!("{name}.o"));
    let elf = dir.join(format!("{name}.elf"));
    std::fs::write(&ll_path, ll).unwrap();
    let out = Command::new(llvm_bin("llc"))
        .args([
            "-mtriple=riscv32",
            &format!("-mattr={attrs}"),
            "-filetype=obj",
            "-o",
        ])
        .arg(&obj)
        .arg(&ll_path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "llc failed for {name}:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = Command::new(llvm_bin("rust-lld"))
        .args(["-flavor", "gnu", "-T"])
        .arg(repo().join("tests/programs").join(script))
        .arg(&obj)
        .arg("-o")
        .arg(&elf)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "link failed for {name}:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    elf
}

/// Assemble tests/programs/NAME.s.
pub fn assemble_file(name: &str) -> PathBuf {
    let src = std::fs::read_to_string(repo().join("tests/programs").join(format!("{name}.s")))
        .unwrap_or_else(|e| panic!("tests/programs/{name}.s: {e}"));
    assemble(name, &src, ALL_ATTRS)
}

/// Run `mclsim` with these arguments.
pub fn mclsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mclsim"))
        .args(args)
        .output()
        .unwrap()
}

/// Standard output and error as one string, for assertion messages.
pub fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The firmware case the observer tests share: 256 fp32 particles streamed by DMA from L2 on 8
/// workers (AoS), 2 updates of 16 beams, the map in L2: every device works (DMA, event unit,
/// L2 waits). Its inputs and run configuration.
pub fn streamed_firmware_case() -> (mclsim::mcl::Inputs, mclsim::mcl::RunConfig) {
    let case = mclsim::profile::Case {
        particles: 256,
        cores: 8,
        variant: kernels::variant::Variant::Fp32,
        placement: mailbox::ParticlePlacement::L2Streamed,
        layout: mailbox::ParticleLayout::Aos,
        steps: 2,
        beams: 16,
        obs_model: kernels::params::ObsModel::Gaussian,
    };
    let cfg = mclsim::mcl::RunConfig {
        map_at: mailbox::MapPlacement::L2,
        ..mclsim::profile::config(&case)
    };
    (mclsim::profile::inputs(&case).unwrap(), cfg)
}
