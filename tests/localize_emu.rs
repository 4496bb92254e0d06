//! `mclsim localize --engine emu`: a short sequence on the emulated cluster equals the native run
//! bit for bit (every update's pose, the final particles, and the localization runner's estimate),
//! for every variant.

mod common;
use common::{mclsim, text};

#[test]
fn emulated_localization_equals_native() {
    let out = mclsim(&[
        "localize",
        "--engine",
        "emu",
        "--particles",
        "64",
        "--max-seconds",
        "4",
    ]);
    let t = text(&out);
    assert!(out.status.success(), "{t}");
    for v in ["fp32", "fp32qm", "fp16qm"] {
        let line = t
            .lines()
            .find(|l| l.starts_with(&format!("{v} 2 sensor(s) 64 particles")))
            .unwrap_or_else(|| panic!("no line for {v}: {t}"));
        assert!(line.contains("emulated = native bit for bit"), "{line}");
        let updates: usize = line
            .split(", ")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(updates >= 3, "too few updates to compare: {line}");
    }
}
