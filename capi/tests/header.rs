//! The committed headers are what cbindgen generates from `capi/src` now: this test regenerates
//! them and fails on any difference, so CI notices a changed ABI whose headers were not
//! regenerated. `MCLSIM_BLESS=1` rewrites them instead.
//!
//! Two headers, split by the crate's modules:
//! - `include/mclsim_kernels.h`: the types (all of `src/types.rs`), constants and the paper's
//!   kernels (every function of `src/lib.rs` but those of the two modules below);
//! - `include/mclsim_robust.h`: the robust observation model and the recovery (the functions of
//!   `src/robust_fns.rs` and `src/recovery_fns.rs`), which includes the first for its types.

use std::path::Path;

/// The modules of the second header.
const ROBUST_MODULES: [&str; 2] = ["src/robust_fns.rs", "src/recovery_fns.rs"];

/// The names of the C functions a module defines (`extern "C" fn NAME`).
fn functions(src: &str) -> Vec<String> {
    src.lines()
        .filter_map(|l| l.split_once("extern \"C\" fn ").map(|(_, r)| r))
        .map(|r| r.split(['(', '<']).next().unwrap().trim().to_string())
        .collect()
}

/// The names of the structs a module defines (`pub struct NAME`).
fn structs(src: &str) -> Vec<String> {
    src.lines()
        .filter_map(|l| l.strip_prefix("pub struct "))
        .map(|r| r.split([' ', '{', '<']).next().unwrap().to_string())
        .collect()
}

/// Compare `generated` with the committed `path` (or write it with `MCLSIM_BLESS=1`).
fn check(path: &Path, generated: &[u8]) {
    if std::env::var_os("MCLSIM_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(path, generated).expect("write the header");
        return;
    }
    let committed = std::fs::read(path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is not what cbindgen generates from capi/src; regenerate it with \
         MCLSIM_BLESS=1 cargo test --release -p mclsim-kernels-capi --test header",
        path.display()
    );
}

fn generate(builder: cbindgen::Builder) -> Vec<u8> {
    let mut out = Vec::new();
    builder
        .generate()
        .expect("cbindgen parses capi/src")
        .write(&mut out);
    out
}

#[test]
fn committed_headers_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut robust_fns = vec![];
    for m in ROBUST_MODULES {
        let src = std::fs::read_to_string(dir.join(m)).expect("a robust module");
        robust_fns.extend(functions(&src));
    }
    assert!(robust_fns.len() >= 10, "{robust_fns:?}");

    // The first header has every type (`src/types.rs`), also those only the second one's
    // functions take, and every function but the second one's.
    let types = std::fs::read_to_string(dir.join("src/types.rs")).expect("src/types.rs");
    let mut kernels = config.clone();
    kernels.export.include.extend(structs(&types));
    kernels.export.exclude.extend(robust_fns.iter().cloned());
    let main = generate(
        cbindgen::Builder::new()
            .with_config(kernels)
            .with_src(dir.join("src/lib.rs")),
    );
    check(&dir.join("include/mclsim_kernels.h"), &main);

    let mut robust = config;
    robust.include_guard = Some("MCLSIM_ROBUST_H".into());
    robust.header = Some(
        "/* C ABI of mclsim's MCL kernels: the robust observation model and the recovery\n   \
         (crate mclsim-kernels-capi; the types and the other kernels: mclsim_kernels.h). */"
            .into(),
    );
    robust.includes = vec!["mclsim_kernels.h".into()];
    robust.sys_includes = vec![];
    let mut b = cbindgen::Builder::new().with_config(robust);
    for m in ROBUST_MODULES {
        b = b.with_src(dir.join(m));
    }
    let second = generate(b);
    let text = String::from_utf8_lossy(&second);
    for f in &robust_fns {
        assert!(
            text.contains(&format!("{f}(")),
            "{f} missing in mclsim_robust.h"
        );
        assert!(
            !String::from_utf8_lossy(&main).contains(&format!("{f}(")),
            "{f} in both headers"
        );
    }
    check(&dir.join("include/mclsim_robust.h"), &second);
}
