//! One grammar for the command line (`commands::values`): the same list syntax and value rules
//! for an option in every subcommand, its rule in `--help`, duplicates refused, hyphen values
//! reported against their option, symmetric pairing rules, JSON lines, progress lines on a
//! pipe, `-` (JSON null) for figures over no run, and sequence headers checked by name.

mod common;
use common::mclsim;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("grammar-{name}"));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `args` fails with status 2 and one `error:` line on stderr containing every one of `want`.
fn fails(args: &[&str], want: &[&str]) {
    let out = mclsim(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert!(err.starts_with("error: "), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    for w in want {
        assert!(err.contains(w), "{args:?}: {err} should contain {w:?}");
    }
}

#[test]
fn list_options_share_one_parser_and_rule() {
    // The same value is refused by both subcommands with the same rule, naming the option.
    for cmd in ["profile", "localize"] {
        for (value, said) in [
            ("-1", "-1 is not a particle count"),
            ("4294967296", "4294967296 is not a particle count"),
            ("0", "0 is not a particle count"),
            ("12", "12 is not a particle count"),
        ] {
            fails(
                &[cmd, "--particles", value],
                &["'--particles", said, "a multiple of 8 from 8 to 1048576"],
            );
        }
        fails(
            &[cmd, "--variant", "fp32,fp64"],
            &["'--variant", "\"fp64\" is not a variant"],
        );
        fails(&[cmd, "--variant", "fp32,fp32"], &["fp32 is listed twice"]);
        fails(&[cmd, "--particles", "64,256,64"], &["64 is listed twice"]);
        fails(&[cmd, "--beams", "7"], &["'--beams", "beams per sensor"]);
        fails(&[cmd, "--particles", "64,,256"], &["empty value"]);
        // The rule is in --help.
        let help = mclsim(&[cmd, "--help"]);
        let h = String::from_utf8_lossy(&help.stdout);
        assert!(help.status.success());
        assert!(
            h.contains("a multiple of 8 from 8 to 1048576"),
            "{cmd}: {h}"
        );
        assert!(h.contains("4, 8, 16, 24, ..., 64"), "{cmd}: {h}");
        assert!(h.contains("a value listed twice is"), "{cmd}: {h}");
    }
    fails(&["profile", "--cores", "1,1"], &["1 is listed twice"]);
    fails(
        &["profile", "--cores", "0"],
        &["'--cores", "1 to 8 worker cores"],
    );
    fails(&["localize", "--sequences", "0,0"], &["0 is listed twice"]);
    fails(&["localize", "--seeds", "1-3,2"], &["2 is listed twice"]);
    fails(&["localize", "--sensors", "2,2"], &["2 is listed twice"]);
    fails(
        &["localize", "--sensors", "3"],
        &["'--sensors", "3 is not a sensor count"],
    );
    fails(
        &["profile", "--placement", "l1,l1"],
        &["l1 is listed twice"],
    );
    // clap's own errors are one line too.
    fails(&["profile", "--no-such-option"], &["--no-such-option"]);
}

#[test]
fn map_and_sequence_dir_go_together() {
    let d = tmp("pairing");
    let dir = d.display().to_string();
    fails(&["localize", "--sequence-dir", &dir], &["--map"]);
    fails(&["localize", "--map", "m.yaml"], &["--sequence-dir"]);
    fails(
        &[
            "localize",
            "--map",
            "m.yaml",
            "--sequence-dir",
            &dir,
            "--sequences",
            "0",
        ],
        &["--sequences", "--sequence-dir"],
    );
    fails(
        &[
            "localize",
            "--map",
            "m.yaml",
            "--sequence-dir",
            &dir,
            "--world",
            "real",
        ],
        &["--world", "--map"],
    );
}

#[test]
fn profile_takes_lists_of_variants_and_prints_json_lines() {
    let out = mclsim(&[
        "profile",
        "--particles",
        "64",
        "--cores",
        "8",
        "--steps",
        "1",
        "--variant",
        "fp32,fp16qm",
        "--json-lines",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}")))
        .collect();
    assert_eq!(rows.len(), 2 * 5, "{text}");
    for v in ["fp32", "fp16qm"] {
        let n = rows.iter().filter(|r| r["variant"] == v).count();
        assert_eq!(n, 5, "{v}: {text}");
    }
    assert!(rows
        .iter()
        .all(|r| r["beams_per_sensor"] == 8 && r["beams"] == 16));
    // The two variants differ in cycles (fp16 halves the particle state).
    let cycles = |v: &str| {
        rows.iter()
            .find(|r| r["variant"] == v && r["step"] == "total")
            .unwrap()["cycles"]
            .as_f64()
            .unwrap()
    };
    assert_ne!(cycles("fp32"), cycles("fp16qm"));
}

#[test]
fn localize_reports_progress_on_a_pipe_and_no_nan() {
    // 8 particles for 2 s: no run converges (measured: 0 of 1), so ATE and convergence time are
    // over no run.
    let args = [
        "localize",
        "--particles",
        "8",
        "--variant",
        "fp32",
        "--sequences",
        "0",
        "--seeds",
        "1",
        "--max-seconds",
        "2",
    ];
    let out = mclsim(&args);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(out.status.success(), "{stderr}");
    assert!(!stdout.contains("NaN"), "{stdout}");
    let row = stdout
        .lines()
        .find(|l| l.trim_start().starts_with("8 "))
        .unwrap_or_else(|| panic!("no row: {stdout}"));
    assert!(row.contains("0.0%"), "{row}");
    assert!(row.trim_end().ends_with('-'), "{row}");
    assert!(
        stdout.contains("ATE is taken over the successful runs, and that configuration had none"),
        "{stdout}"
    );
    // stderr is a pipe here: a plain line per finished configuration.
    assert!(
        stderr.contains(
            "finished 8 particles, fp32, 2 sensor(s), 8 beams/sensor: 0/1 runs succeeded (1 of 1 configurations"
        ),
        "{stderr}"
    );
    let mut json = args.to_vec();
    json.push("--json-lines");
    let out = mclsim(&json);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 1, "{text}");
    let row: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    assert!(
        row["ate_rmse_m"].is_null() && row["convergence_s"].is_null(),
        "{row}"
    );
    assert_eq!(row["beams_per_sensor"], 8);
}

#[test]
fn seeds_are_a_list_and_the_default_is_one_to_six() {
    let run = |seeds: &[&str]| {
        let mut a = vec![
            "localize",
            "--particles",
            "64",
            "--variant",
            "fp32",
            "--sequences",
            "0",
            "--max-seconds",
            "3",
            "--json",
        ];
        a.extend_from_slice(seeds);
        let out = mclsim(&a);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
        rows[0].clone()
    };
    let default = run(&[]);
    assert_eq!(default["runs"], 6);
    assert_eq!(default, run(&["--seeds", "1-6"]));
    assert_eq!(default, run(&["--seeds", "6,5,4,3,2,1"]));
    assert_eq!(run(&["--seeds", "2,7"])["runs"], 2);
}

#[test]
fn sequence_headers_are_checked_by_name() {
    let d = tmp("header");
    let dir = d.display().to_string();
    let out = mclsim(&["localize", "--write-scenario", &dir, "--sequences", "0"]);
    assert!(out.status.success());
    let csv = d.join("seq0.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let yaml = d.join("maze.yaml").display().to_string();
    let args = [
        "localize",
        "--map",
        &yaml,
        "--sequence-dir",
        &dir,
        "--engine",
        "emu",
        "--max-seconds",
        "1",
    ];
    // A header with the right column count but wrong names.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let h = lines.iter().position(|l| l.starts_with("t_s")).unwrap();
    lines[h] = lines[h].replacen("gt_x,gt_y", "foo,bar", 1);
    std::fs::write(&csv, lines.join("\n")).unwrap();
    fails(
        &args,
        &["seq0.csv", "header column 2 is \"foo\", expected \"gt_x\""],
    );
    // A three-column header.
    lines[h] = "t_s,foo,bar".into();
    std::fs::write(&csv, lines.join("\n")).unwrap();
    fails(&args, &["seq0.csv", "header column 2 is \"foo\""]);
    // No header: the first data row is refused as a header.
    lines.remove(h);
    std::fs::write(&csv, lines.join("\n")).unwrap();
    fails(&args, &["seq0.csv", "header column 1"]);
}

#[test]
fn import_recording_has_json() {
    let d = tmp("import");
    let out_csv = d.join("a0.csv").display().to_string();
    let rec = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/flights/A0-excerpt");
    let out = mclsim(&[
        "import-recording",
        &rec.display().to_string(),
        &out_csv,
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["out"], out_csv.as_str());
    assert!(v["frames"].as_u64().unwrap() > 10, "{v}");
    assert!(v["seconds"].as_f64().unwrap() > 1.0, "{v}");
}

#[test]
fn obs_model_lists_share_profile_s_parser_and_rule() {
    // Every subcommand with --obs-model MODEL,... refuses the same values with the same rule.
    for cmd in ["profile", "placement", "power", "memory"] {
        fails(
            &[cmd, "--obs-model", "gaussian,beam"],
            &["'--obs-model", "\"beam\" is not an observation model"],
        );
        fails(
            &[cmd, "--obs-model", "robust,robust"],
            &["robust is listed twice"],
        );
        fails(&[cmd, "--obs-model", ""], &["'--obs-model"]);
    }
}
