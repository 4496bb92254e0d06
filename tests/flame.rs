//! The profile by function (`--folded`, `--flamegraph`, `--flame-cores`, the `flame` field of
//! `--json`): a hand-written program's stacks are exactly the calls it makes (nested calls, a
//! tail call, a trap, returns without a call) with the cycles counted by hand in functional
//! mode; per core the folded counts sum to the run's cycles and per stall cause to its counter
//! (the bundled firmware on 8 workers and the controller, observed); the firmware's stacks show
//! the kernels' demangled names with L2 waits under them when the particles live in L2.

mod common;
use common::{assemble_file, mclsim, text};
use mclsim::flame::{folded::Cores, Flame, STALLS};
use mclsim::mcl::{run_emulated_observed, RunOptions};
use std::collections::BTreeMap;

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("flame");
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn parse_folded(text: &str) -> BTreeMap<String, u64> {
    text.lines()
        .map(|l| {
            let (s, n) = l.rsplit_once(' ').unwrap();
            (s.to_string(), n.parse().unwrap())
        })
        .collect()
}

#[test]
fn the_stacks_of_a_program_are_its_calls() {
    let elf = assemble_file("calls");
    let folded = tmp("calls.folded");
    let svg = tmp("calls.svg");
    let out = mclsim(&[
        "run",
        elf.to_str().unwrap(),
        "--functional",
        "--json",
        "--folded",
        folded.to_str().unwrap(),
        "--flamegraph",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let got = parse_folded(&std::fs::read_to_string(&folded).unwrap());
    // Functional mode: one cycle per instruction, counted in tests/programs/calls.s (la and
    // call are two instructions each, tail too).
    let want: BTreeMap<String, u64> = [
        ("core 0;_start", 7),
        ("core 0;main", 9),
        ("core 0;main;f", 5),
        ("core 0;main;f;g", 2),
        ("core 0;main;t", 3),
        ("core 0;main;g", 2),
        ("core 0;main;handler", 4),
        ("core 0;done", 4),
    ]
    .into_iter()
    .map(|(s, n)| (s.to_string(), n))
    .collect();
    assert_eq!(got, want);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cycles"], 36, "{v}");
    assert_eq!(v["flame"]["core_cycles"][0]["cycles"], 36);
    let g = v["flame"]["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["function"] == "g")
        .unwrap();
    assert_eq!(
        (g["self_cycles"].as_u64(), g["total_cycles"].as_u64()),
        (Some(4), Some(4))
    );
    let main = v["flame"]["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["function"] == "main")
        .unwrap();
    assert_eq!(main["total_cycles"], 9 + 5 + 2 + 3 + 2 + 4);
    let svg_bytes = std::fs::read(&svg).unwrap();
    let text_svg = String::from_utf8_lossy(&svg_bytes);
    assert!(
        text_svg.starts_with("<?xml") && text_svg.contains("handler"),
        "{text_svg}"
    );
    assert!(text_svg.contains("cycles by call stack"));
    // The same run writes the same bytes.
    let (folded2, svg2) = (tmp("calls2.folded"), tmp("calls2.svg"));
    let again = mclsim(&[
        "run",
        elf.to_str().unwrap(),
        "--functional",
        "--folded",
        folded2.to_str().unwrap(),
        "--flamegraph",
        svg2.to_str().unwrap(),
    ]);
    assert!(again.status.success());
    assert_eq!(std::fs::read(&svg2).unwrap(), svg_bytes);
    assert_eq!(
        std::fs::read(&folded2).unwrap(),
        std::fs::read(&folded).unwrap()
    );
}

#[test]
fn merged_stacks_drop_the_core_roots_and_timing_sums_hold() {
    let elf = assemble_file("calls");
    let folded = tmp("calls_merged.folded");
    let out = mclsim(&[
        "run",
        elf.to_str().unwrap(),
        "--json",
        "--flame-cores",
        "merged",
        "--folded",
        folded.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let got = parse_folded(&std::fs::read_to_string(&folded).unwrap());
    assert!(got.keys().all(|s| !s.starts_with("core ")), "{got:?}");
    assert!(
        got.contains_key("main;f;g") && got.contains_key("main;g"),
        "{got:?}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        got.values().sum::<u64>(),
        v["cores"][0]["cycles"].as_u64().unwrap()
    );
    // The timing model stalls on the jumps: pseudo-frames under the functions.
    assert!(got.keys().any(|s| s.ends_with("[jump stall]")), "{got:?}");
    let bad = mclsim(&["run", elf.to_str().unwrap(), "--flame-cores", "all"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad).contains("each"), "{}", text(&bad));
}

#[test]
fn firmware_folded_counts_sum_to_each_cores_cycles_and_counters() {
    let (inp, cfg) = common::streamed_firmware_case();
    let mut flame = Flame::new(mclsim::firmware::elf(cfg.isa)).unwrap();
    let seen = run_emulated_observed(&cfg, &inp, &RunOptions::default(), Some(&mut flame)).unwrap();
    let profile = flame.profile();
    let per_core = profile.core_cycles();
    let active: Vec<_> = seen.outcome.cores.iter().filter(|c| c.cycles > 0).collect();
    assert_eq!(active.len(), 9, "8 workers and the controller");
    for c in &active {
        assert_eq!(
            per_core.get(&c.core),
            Some(&c.counters.cycles),
            "core {}",
            c.core
        );
        for (k, frame) in STALLS.iter().enumerate() {
            let sum: u64 = profile
                .stacks
                .iter()
                .filter(|((core, f), _)| *core == c.core && f.last().is_some_and(|l| l == frame))
                .map(|(_, n)| n)
                .sum();
            let counter = emulator::counters::STALL_CAUSES[k];
            assert_eq!(
                sum,
                c.counters.stall_cycles()[k],
                "core {} {counter}",
                c.core
            );
        }
    }
    let l2: u64 = active.iter().map(|c| c.counters.l2_wait).sum();
    assert!(l2 > 0);
    // Merged: the same cycles in one set.
    let merged: u64 = profile.folded(Cores::Merged).values().sum();
    let all: u64 = active.iter().map(|c| c.counters.cycles).sum();
    assert_eq!(merged, all);
}

#[test]
fn profile_writes_the_firmwares_stacks_with_demangled_kernels_and_l2_waits() {
    let folded = tmp("fw.folded");
    let out = mclsim(&[
        "profile",
        "--particles",
        "256",
        "--cores",
        "8",
        "--steps",
        "2",
        "--placement",
        "l2",
        "--folded",
        folded.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let got = parse_folded(&std::fs::read_to_string(&folded).unwrap());
    let obs = got
        .keys()
        .find(|s| s.contains("observation") && s.ends_with(";[l2 wait]"))
        .unwrap_or_else(|| panic!("no observation kernel waiting on L2: {got:?}"));
    assert!(obs.starts_with("core "), "{obs}");
    assert!(
        !obs.contains("17h") && !obs.contains("_ZN"),
        "demangled, no hash: {obs}"
    );
    for core in 0..9 {
        assert!(got.keys().any(|s| s.starts_with(&format!("core {core};"))));
    }
    // Two configurations: PATH is a directory, one file per configuration.
    let dir = tmp("fw_sweep");
    let _ = std::fs::remove_dir_all(&dir);
    let out = mclsim(&[
        "profile",
        "--particles",
        "64",
        "--cores",
        "1,8",
        "--steps",
        "1",
        "--placement",
        "l1",
        "--flamegraph",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "corev-fp32-64p-1c-l1-aos-8b-gaussian.svg",
            "corev-fp32-64p-8c-l1-aos-8b-gaussian.svg"
        ]
    );
    // A file where a directory is needed: refused before any run.
    let file = tmp("fw.folded");
    let bad = mclsim(&[
        "profile",
        "--particles",
        "64",
        "--cores",
        "1,8",
        "--steps",
        "1",
        "--folded",
        file.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad));
    assert!(text(&bad).starts_with("error: --folded"), "{}", text(&bad));
}
