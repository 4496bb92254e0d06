//! `mclsim localize` and `mclsim fit-sensors` on bad input: one error line, exit status 2.

use std::process::Command;

fn mclsim(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mclsim"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bad_input_is_one_error_line() {
    let dir = std::env::temp_dir().join(format!("mclsim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let yaml = dir.join("bad.yaml");
    std::fs::write(
        &yaml,
        "image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
    )
    .unwrap();
    std::fs::write(dir.join("bad.pgm"), b"P5\n10 10\n255\n\x00").unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "localize".into(),
                "--map".into(),
                yaml.display().to_string(),
                "--sequence-dir".into(),
                dir.display().to_string(),
            ],
            "bytes of pixels",
        ),
        (
            vec!["localize".into(), "--engine".into(), "gpu".into()],
            "expected native or emu",
        ),
        (
            vec!["localize".into(), "--variant".into(), "fp64".into()],
            "--variant",
        ),
        (
            vec!["localize".into(), "--sensors".into(), "3".into()],
            "--sensors",
        ),
        (
            vec!["localize".into(), "--sequences".into(), "9".into()],
            "--sequences",
        ),
        (
            vec!["localize".into(), "--beams".into(), "7".into()],
            "--beams",
        ),
        (
            vec!["localize".into(), "--anneal".into(), "0.5,3".into()],
            "--anneal",
        ),
        (
            vec!["localize".into(), "--anneal".into(), "3".into()],
            "--anneal",
        ),
        (vec!["fit-sensors".into(), "/nonexistent".into()], "error"),
    ];
    for (args, want) in cases {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let (code, _, err) = mclsim(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(want),
            "{args:?}: {err}"
        );
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn short_localize_prints_json_rows() {
    let (code, out, err) = mclsim(&[
        "localize",
        "--particles",
        "256",
        "--variant",
        "fp32",
        "--seeds",
        "1",
        "--sequences",
        "0",
        "--max-seconds",
        "8",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let row = &v[0];
    for k in [
        "particles",
        "variant",
        "sensors",
        "runs",
        "success_rate",
        "ate_rmse_m",
        "ate_mean_m",
        "convergence_s",
    ] {
        assert!(row.get(k).is_some(), "missing {k} in {row}");
    }
    assert_eq!(row["particles"], 256);
    assert_eq!(row["runs"], 1);
}

#[test]
fn written_scenario_localizes_like_the_in_memory_one() {
    let dir = std::env::temp_dir().join(format!("mclsim-scen-{}", std::process::id()));
    let d = dir.display().to_string();
    let (code, _, err) = mclsim(&["localize", "--write-scenario", &d, "--sequences", "0"]);
    assert_eq!(code, 0, "{err}");
    let common = [
        "--particles",
        "256",
        "--variant",
        "fp32qm",
        "--seeds",
        "1",
        "--max-seconds",
        "8",
        "--json",
    ];
    let yaml = dir.join("maze.yaml").display().to_string();
    let mut from_disk = vec!["localize", "--map", &yaml, "--sequence-dir", &d];
    from_disk.extend(common);
    let mut in_memory = vec!["localize", "--sequences", "0"];
    in_memory.extend(common);
    let (c1, a, e1) = mclsim(&from_disk);
    let (c2, b, e2) = mclsim(&in_memory);
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    assert_eq!(a, b);
    std::fs::remove_dir_all(&dir).ok();
}
