//! The studies of `localize`: the stress sweep (`--stress`: its rows, rates and models), the
//! kidnapped drone (`--kidnap`: the truth's 2 m jump into free space, blind odometry, the rows),
//! their refusals, and determinism (the same command prints the same rows).

mod common;
use common::{mclsim, text};
use mclsim::eval::kidnap::{jump_target, kidnapped, JUMP_M};
use mclsim::eval::scenarios::standard_with;
use mclsim::scenario::maze::{world, FLIGHT_AREA};
use mclsim::scenario::sensor_model::SensorModel;
use mclsim::scenario::trajectory::{clearance, WAYPOINT_CLEARANCE};
use serde_json::Value;

/// `args` fails with status 2 and one `error:` line containing every one of `want`.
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

/// The JSON rows of a successful run.
fn rows(args: &[&str]) -> (Vec<Value>, String) {
    let out = mclsim(args);
    assert!(out.status.success(), "{args:?}: {}", text(&out));
    let s = String::from_utf8(out.stdout).unwrap();
    let v: Value = serde_json::from_str(&s).unwrap();
    (v.as_array().unwrap().clone(), s)
}

#[test]
fn the_kidnapped_truth_jumps_2_m_into_free_space_and_the_odometry_does_not_see_it() {
    let map = world();
    let model = SensorModel::fitted();
    let g = map.geometry;
    let clear = clearance(&map);
    for i in [0, 3] {
        let base = standard_with(&map, i, &model);
        let (seq, t_jump) = kidnapped(&map, i, 20.0, &model).unwrap();
        let k = seq.frames.iter().position(|f| f.t >= 20.0).unwrap();
        assert_eq!(seq.frames[k].t, t_jump);
        assert!((20.0..20.1).contains(&t_jump), "{t_jump}");
        // The whole standard duration, standard frame for frame before the jump.
        assert_eq!(seq.frames.len(), base.frames.len());
        assert_eq!(seq.frames[..k], base.frames[..k]);
        // The truth jumps 2 m at the jump's frame, from where the standard flight was then.
        let (was, now) = (base.frames[k].truth.unwrap(), seq.frames[k].truth.unwrap());
        let d = (now.x - was.x).hypot(now.y - was.y);
        assert!((d - JUMP_M).abs() < 1e-3, "sequence {i}: jumped {d} m");
        assert_eq!(now.yaw, was.yaw);
        // Into free space: inside the flight area with the waypoint clearance, and the flight
        // after it keeps clear of the walls and flies no faster than the standard ones.
        let a = FLIGHT_AREA;
        assert!(now.x > a.0 && now.x < a.2 && now.y > a.1 && now.y < a.3);
        let (ci, cj) = g.cell_of(now.x, now.y).unwrap();
        assert!(clear[(cj * g.width + ci) as usize] >= WAYPOINT_CLEARANCE);
        for w in seq.frames[k..].windows(2) {
            let (p, q) = (w[0].truth.unwrap(), w[1].truth.unwrap());
            assert!((q.x - p.x).hypot(q.y - p.y) * 15.0 <= 0.51);
            let (ci, cj) = g.cell_of(q.x, q.y).unwrap();
            assert!(clear[(cj * g.width + ci) as usize] >= 0.2);
        }
        // The odometry does not move between the last frame before and the first after, and it
        // moves after it as the new flight does.
        assert_eq!(seq.frames[k].odom, seq.frames[k - 1].odom);
        let later = seq.frames.len() - 1;
        assert_ne!(seq.frames[later].odom, seq.frames[k].odom);
        // The ToF frames after the jump come from the new pose: they differ from the standard
        // flight's.
        assert_ne!(seq.frames[k + 1].front, base.frames[k + 1].front);
        // Deterministic.
        assert_eq!(kidnapped(&map, i, 20.0, &model).unwrap(), (seq, t_jump));
    }
    // The jump must fall inside the flight.
    assert!(kidnapped(&map, 0, 0.0, &model).is_none());
    assert!(kidnapped(&map, 0, 61.0, &model).is_none());
    // A pose with no free space 2 m away anywhere has no target (a point far outside the map).
    let far = kernels::particles::Pose {
        x: 100.0,
        y: 100.0,
        yaw: 0.0,
    };
    assert!(jump_target(&map, far).is_none());
}

#[test]
fn kidnap_rows_recovery_settings_and_determinism() {
    let args = [
        "localize",
        "--kidnap",
        "12",
        "--particles",
        "1024",
        "--variant",
        "fp32",
        "--seeds",
        "1,2",
        "--sequences",
        "0",
        "--max-seconds",
        "30",
        "--json",
    ];
    let (r, text1) = rows(&args);
    let recoveries: Vec<&str> = r.iter().map(|x| x["recovery"].as_str().unwrap()).collect();
    assert_eq!(recoveries.len(), KIDNAP_SETTINGS, "{recoveries:?}");
    assert_eq!(recoveries[0], "off");
    for x in &r {
        for key in [
            "kidnap_s",
            "jump_m",
            "recovery",
            "particles",
            "variant",
            "sensors",
            "beams_per_sensor",
            "runs",
            "tracking_at_jump_rate",
            "recovered_rate",
            "recovery_s_mean",
            "recovery_s_max",
        ] {
            assert!(x.get(key).is_some(), "{key} missing in {x}");
        }
        assert_eq!(x["kidnap_s"], 12.0);
        assert_eq!(x["jump_m"], 2.0);
        assert_eq!(x["runs"], 2);
        let rec = x["recovered_rate"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&rec));
        // A recovery time exactly when some run recovered, and within the flight after the jump.
        match x["recovery_s_max"].as_f64() {
            Some(m) => assert!(rec > 0.0 && m > 0.0 && m <= 18.0, "{x}"),
            None => assert_eq!(rec, 0.0),
        }
    }
    // The same command, the same rows.
    assert_eq!(rows(&args).1, text1);
}

/// Recovery settings `--kidnap` compares (off, and on).
const KIDNAP_SETTINGS: usize = 2;

#[test]
fn kidnap_and_stress_refusals() {
    fails(
        &["localize", "--kidnap", "0"],
        &["--kidnap 0", "positive time"],
    );
    fails(&["localize", "--kidnap", "-1"], &["--kidnap -1"]);
    fails(
        &["localize", "--kidnap", "nan"],
        &["--kidnap NaN", "positive"],
    );
    fails(
        &["localize", "--kidnap", "70", "--sequences", "0"],
        &["--kidnap 70", "standard sequence 0"],
    );
    fails(
        &[
            "localize",
            "--kidnap",
            "20",
            "--sequences",
            "0",
            "--max-seconds",
            "15",
        ],
        &["--kidnap 20", "--max-seconds"],
    );
    fails(
        &["localize", "--kidnap", "20", "--engine", "emu"],
        &["--engine emu"],
    );
    fails(
        &["localize", "--stress", "--engine", "emu"],
        &["--engine emu"],
    );
    fails(
        &["localize", "--stress", "--tof-outliers", "0.01"],
        &["--stress", "--tof-outliers"],
    );
    fails(
        &["localize", "--stress", "--obs-model", "robust"],
        &["--stress", "--obs-model"],
    );
    fails(
        &["localize", "--stress", "--kidnap", "20"],
        &["--stress", "--kidnap"],
    );
    fails(
        &[
            "localize",
            "--stress",
            "--sequence-dir",
            "d",
            "--map",
            "m.yaml",
        ],
        &["--stress", "--sequence-dir"],
    );
}

#[test]
fn stress_rows_rates_models_figures_and_determinism() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stress-figures");
    std::fs::remove_dir_all(&dir).ok();
    let d = dir.to_str().unwrap();
    let args = [
        "localize",
        "--stress",
        "--particles",
        "256",
        "--variant",
        "fp32,fp16qm",
        "--seeds",
        "1",
        "--sequences",
        "0",
        "--max-seconds",
        "12",
        "--json",
        "--plots",
        d,
    ];
    let (r, text1) = rows(&args);
    // 5 rates x 2 models x 2 configurations, rates then models then configurations.
    assert_eq!(r.len(), 20);
    let mut k = 0;
    for rate in [0.0, 0.005, 0.01, 0.02, 0.05] {
        for model in ["gaussian", "robust"] {
            for variant in ["fp32", "fp16qm"] {
                let x = &r[k];
                assert_eq!(x["tof_outliers"].as_f64(), Some(rate), "{x}");
                assert_eq!(x["obs_model"], model, "{x}");
                assert_eq!(x["variant"], variant, "{x}");
                assert_eq!(x["particles"], 256);
                assert_eq!(x["runs"], 1);
                // Each model's own default sigma_obs (no --sigma-obs given).
                let sigma = if model == "robust" { 0.25 } else { 0.35 };
                assert_eq!(x["sigma_obs"].as_f64(), Some(sigma), "{x}");
                for key in [
                    "sensors",
                    "beams_per_sensor",
                    "success_rate",
                    "ate_rmse_m",
                    "ate_mean_m",
                    "convergence_s",
                ] {
                    assert!(x.get(key).is_some(), "{key} missing in {x}");
                }
                k += 1;
            }
        }
    }
    for f in ["stress_success.svg", "stress_ate.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("robust"), "{f}");
    }
    // The same command, the same rows; JSON lines, the same rows one per line.
    assert_eq!(rows(&args).1, text1);
    let mut lines: Vec<&str> = args[..args.len() - 3].to_vec();
    lines.push("--json-lines");
    let out = mclsim(&lines);
    assert!(out.status.success(), "{}", text(&out));
    let l: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(l, r);
}

#[test]
fn stress_and_kidnap_shards_merge_into_the_unsharded_rows() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stress-shards");
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).unwrap();
    for study in [
        &["--stress"][..],
        &["--kidnap", "8", "--variant", "fp32,fp16qm"][..],
    ] {
        let mut base = vec![
            "localize",
            "--particles",
            "256",
            "--seeds",
            "1",
            "--sequences",
            "0",
            "--max-seconds",
            "12",
        ];
        base.extend_from_slice(study);
        let mut whole = base.clone();
        whole.push("--json");
        let (_, unsharded) = rows(&whole);
        let mut files = vec![];
        for k in ["1/3", "2/3", "3/3"] {
            let mut a = base.clone();
            a.extend_from_slice(&["--json", "--shard", k]);
            let out = mclsim(&a);
            assert!(out.status.success(), "{}", text(&out));
            let f = dir.join(format!("{}-{}.json", study[0], &k[..1]));
            std::fs::write(&f, out.stdout).unwrap();
            files.push(f.to_str().unwrap().to_string());
        }
        let mut m = vec!["merge"];
        m.extend(files.iter().map(String::as_str));
        let out = mclsim(&m);
        assert!(out.status.success(), "{}", text(&out));
        // The same rows, byte for byte (serde_json's float_roundtrip reads back every float
        // exactly).
        assert_eq!(
            String::from_utf8_lossy(&out.stdout).trim_end(),
            unsharded.trim_end(),
            "{study:?}"
        );
    }
}

/// `--sigma-obs` defaults per observation model (0.35 m Gaussian, 0.25 m robust), a given value
/// holds for both, and the value changes the run.
#[test]
fn sigma_obs_defaults_per_model() {
    let base = [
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
        "12",
        "--json",
    ];
    let run = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        rows(&a).0.remove(0)
    };
    let sigma = |r: &Value| r["sigma_obs"].as_f64().unwrap();
    assert_eq!(sigma(&run(&[])), 0.35);
    let robust = run(&["--obs-model", "robust"]);
    assert_eq!(sigma(&robust), 0.25);
    let given = run(&["--obs-model", "robust", "--sigma-obs", "0.35"]);
    assert_eq!(sigma(&given), 0.35);
    assert_ne!(
        robust["ate_mean_m"], given["ate_mean_m"],
        "sigma_obs reaches the filter"
    );
    assert_eq!(sigma(&run(&["--sigma-obs", "0.3"])), 0.3);
    fails(
        &["localize", "--sigma-obs", "0"],
        &["--sigma-obs 0", "positive"],
    );
}
