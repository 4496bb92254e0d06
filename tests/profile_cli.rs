//! `mclsim profile` end to end on a small sweep: JSON rows with every step and the total for each
//! configuration, beside the paper's Table I; the 8-core run is faster than the 1-core run; bad
//! configurations are refused with one error line.

mod common;
use common::{mclsim, text};

#[test]
fn json_rows_for_each_configuration_and_step() {
    let out = mclsim(&[
        "profile",
        "--particles",
        "64,256",
        "--cores",
        "1,8",
        "--steps",
        "2",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 2 * 2 * 5);
    let get = |p: u64, c: u64, step: &str| {
        rows.iter()
            .find(|r| r["particles"] == p && r["cores"] == c && r["step"] == step)
            .unwrap_or_else(|| panic!("no row {p} {c} {step}"))
    };
    for p in [64, 256] {
        for step in ["observation", "motion", "resampling", "pose", "total"] {
            let one = get(p, 1, step);
            let eight = get(p, 8, step);
            for r in [one, eight] {
                assert_eq!(r["variant"], "fp32");
                assert_eq!(r["placement"], "l1");
                assert_eq!(r["layout"], "aos");
                assert_eq!(r["beams"], 16);
                assert!(r["cycles"].as_f64().unwrap() > 0.0, "{r}");
                assert!(r["paper_ns_per_particle"].as_f64().unwrap() > 0.0, "{r}");
                let ns = r["ns_per_particle"].as_f64().unwrap();
                let cycles = r["cycles"].as_f64().unwrap();
                assert!((ns - cycles * 2.5 / p as f64).abs() < 1e-6, "{r}");
            }
            let (t1, t8) = (
                one["ns_per_particle"].as_f64().unwrap(),
                eight["ns_per_particle"].as_f64().unwrap(),
            );
            assert!(t8 < t1, "{p} {step}: 8 cores {t8} vs 1 core {t1}");
        }
        // The whole update includes the four steps.
        let sum: f64 = ["observation", "motion", "resampling", "pose"]
            .iter()
            .map(|s| get(p, 1, s)["cycles"].as_f64().unwrap())
            .sum();
        assert!(get(p, 1, "total")["cycles"].as_f64().unwrap() >= sum);
    }
}

#[test]
fn deterministic_figures() {
    let run = || {
        let o = mclsim(&[
            "profile",
            "--particles",
            "64",
            "--cores",
            "8",
            "--steps",
            "1",
            "--json",
        ]);
        assert!(o.status.success(), "{}", text(&o));
        o.stdout
    };
    assert_eq!(run(), run());
}

#[test]
fn impossible_configurations_are_refused() {
    for (args, msg) in [
        (
            vec!["--particles", "16384", "--placement", "l1"],
            "of the L1 arena",
        ),
        (
            vec!["--variant", "fp64"],
            "\"fp64\" is not a variant: expected fp32, fp32qm or fp16qm",
        ),
        (vec!["--particles", "100"], "multiple of 8"),
        (vec!["--cores", "9"], "expected 1 to 8 worker cores"),
        (
            vec!["--placement", "l3"],
            "\"l3\" is not a placement: expected auto, paper, l1, l2 or dma",
        ),
        (
            vec!["--layout", "soaos"],
            "\"soaos\" is not a layout: expected aos or soa",
        ),
        // Refused by the plan alone, before its inputs are built (the largest count the grammar
        // takes: two sets of 16 MiB against the 1.25 MiB L2 arena).
        (
            vec!["--particles", "1048576", "--cores", "1"],
            "fp32 1048576 particles in l2: the placement needs 33580712 bytes of the L2 arena",
        ),
    ] {
        let mut a = vec!["profile"];
        a.extend(args.iter());
        let out = mclsim(&a);
        let t = text(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {t}");
        assert_eq!(t.lines().count(), 1, "{args:?}: {t}");
        assert!(t.starts_with("error: ") && t.contains(msg), "{args:?}: {t}");
    }
}
