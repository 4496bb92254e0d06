//! The recording reader and the fits on broken copies of the real excerpt
//! (tests/data/flights/A0-excerpt, edited into the test's temporary directory): every broken
//! file is one error line naming the file, the line and the field; never a panic, a hang or a
//! NaN result.

use mclsim::scenario::fit::{fit_odometry, fit_tof};
use mclsim::scenario::recording::{load, Series};
use mclsim::scenario::sequence::import_recording;
use std::path::{Path, PathBuf};

const FILES: [&str; 4] = [
    "state_ToF.csv",
    "state_Crazyflie_group00.csv",
    "state_Crazyflie_group01.csv",
    "state_Vicon.csv",
];

fn excerpt() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/flights/A0-excerpt")
}

/// A copy of the excerpt as `<tmp>/recordings/<name>/A0` with `file` rewritten by `edit`;
/// returns `<tmp>/recordings/<name>` (the layout `fit-sensors` reads).
fn case(name: &str, file: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("recordings")
        .join(name);
    let dir = root.join("A0");
    std::fs::create_dir_all(&dir).unwrap();
    for f in FILES {
        let text = std::fs::read_to_string(excerpt().join(f)).unwrap();
        let text = if f == file { edit(&text) } else { text };
        std::fs::write(dir.join(f), text).unwrap();
    }
    root
}

/// `text` with line `i` (0-based) replaced by `f(i, line)`.
fn lines(text: &str, f: impl Fn(usize, &str) -> String) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| f(i, l) + "\n")
        .collect()
}

/// `line` with comma-separated field `k` set to `v`.
fn set(line: &str, k: usize, v: &str) -> String {
    let mut f: Vec<&str> = line.split(',').collect();
    f[k] = v;
    f.join(",")
}

fn one_line(e: anyhow::Error) -> String {
    let s = format!("{e:#}");
    assert!(!s.contains('\n'), "{s}");
    s
}

#[test]
fn series_interpolation_never_panics() {
    let s = Series {
        t: vec![0.0, 10.0, 20.0],
        v: vec![vec![0.0], vec![1.0], vec![3.0]],
    };
    assert_eq!(s.at(5.0, 0), 0.5);
    assert_eq!(s.at(-1.0, 0), 0.0);
    assert_eq!(s.at(30.0, 0), 3.0);
    assert!(s.at(f64::NAN, 0).is_nan());
    assert!(s.angle_at(f64::NAN, 0).is_nan());
    assert!(s.at(5.0, 7).is_nan(), "no such column");
    let empty = Series::default();
    assert!(empty.at(1.0, 0).is_nan() && empty.angle_at(1.0, 0).is_nan());
    assert_eq!(empty.span(), None);
    let one = Series {
        t: vec![4.0],
        v: vec![vec![2.0]],
    };
    assert_eq!((one.at(9.0, 0), one.angle_at(9.0, 0)), (2.0, 2.0));
    // Times that are not sorted (or NaN) give some value, not a panic.
    let bad = Series {
        t: vec![f64::NAN, 5.0, 1.0, f64::NAN],
        v: vec![vec![1.0]; 4],
    };
    for t in [f64::NAN, 0.0, 2.0, 6.0] {
        let _ = (bad.at(t, 0), bad.angle_at(t, 0));
    }
}

#[test]
fn broken_recordings_are_one_error_line() {
    let tof = "state_ToF.csv";
    let est = "state_Crazyflie_group00.csv";
    let att = "state_Crazyflie_group01.csv";
    let vic = "state_Vicon.csv";
    type Edit = Box<dyn Fn(&str) -> String>;
    let cases: Vec<(&str, &str, Edit, &str)> = vec![
        (
            "tof_nan_stamp",
            tof,
            Box::new(|t| lines(t, |i, l| if i == 65 { set(l, 0, "nan") } else { l.into() })),
            "state_ToF.csv line 66: non-finite timestamp",
        ),
        (
            "tof_all_nan_stamps",
            tof,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i % 65 == 0 {
                        set(l, 0, "nan")
                    } else {
                        l.into()
                    }
                })
            }),
            "state_ToF.csv line 1: non-finite timestamp",
        ),
        (
            "tof_inf_stamp",
            tof,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i == 130 {
                        set(l, 0, "-inf")
                    } else {
                        l.into()
                    }
                })
            }),
            "state_ToF.csv line 131: non-finite timestamp",
        ),
        (
            "est_nan_stamps",
            est,
            Box::new(|t| lines(t, |i, l| if i > 0 { set(l, 0, "NaN") } else { l.into() })),
            "state_Crazyflie_group00.csv line 2: non-finite timestamp",
        ),
        (
            "att_nan_stamps",
            att,
            Box::new(|t| lines(t, |i, l| if i > 0 { set(l, 0, "nan") } else { l.into() })),
            "state_Crazyflie_group01.csv line 2: non-finite timestamp",
        ),
        (
            "vicon_nan_stamp",
            vic,
            Box::new(|t| lines(t, |i, l| if i == 9 { set(l, 1, "nan") } else { l.into() })),
            "state_Vicon.csv line 10: non-finite timestamp",
        ),
        (
            "vicon_huge_stamp_mid",
            vic,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i == 300 || i == 301 {
                        set(l, 1, "1e15")
                    } else {
                        l.into()
                    }
                })
            }),
            "state_Vicon.csv line 301: timestamp 1e15 ms is beyond",
        ),
        (
            "vicon_jump",
            vic,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i == 300 || i == 301 {
                        set(l, 1, "1000000000")
                    } else {
                        l.into()
                    }
                })
            }),
            "state_Vicon.csv line 301: timestamp 1e9 ms jumps",
        ),
        (
            "vicon_time_reversed",
            vic,
            Box::new(|t| {
                let mut v: Vec<&str> = t.lines().collect();
                v[1..].reverse();
                v.join("\n")
            }),
            "goes back",
        ),
        (
            "vicon_constant_stamps",
            vic,
            Box::new(|t| lines(t, |i, l| if i > 0 { set(l, 1, "60000") } else { l.into() })),
            "do not advance with the row order",
        ),
        (
            "est_nan",
            est,
            Box::new(|t| lines(t, |i, l| if i == 5 { set(l, 1, "nan") } else { l.into() })),
            "state_Crazyflie_group00.csv line 6: stateEstimate.x is NaN",
        ),
        (
            "att_yaw_inf",
            att,
            Box::new(|t| lines(t, |i, l| if i == 3 { set(l, 3, "inf") } else { l.into() })),
            "state_Crazyflie_group01.csv line 4: stateEstimate.yaw is inf",
        ),
        (
            "est_3_fields",
            est,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i > 0 {
                        l.splitn(4, ',').take(3).collect::<Vec<_>>().join(",")
                    } else {
                        l.into()
                    }
                })
            }),
            "line 2: 3 fields, expected at least 4",
        ),
        (
            "tof_dist_nan",
            tof,
            Box::new(|t| lines(t, |i, l| if i == 28 { set(l, 0, "nan") } else { l.into() })),
            "state_ToF.csv line 29: distance_mm is NaN",
        ),
        (
            "tof_dist_huge",
            tof,
            Box::new(|t| lines(t, |i, l| if i == 2 { set(l, 0, "1e300") } else { l.into() })),
            "state_ToF.csv line 3: distance_mm 1e300 is out of range 0..=32767",
        ),
        (
            "tof_dist_negative",
            tof,
            Box::new(|t| lines(t, |i, l| if i == 2 { set(l, 0, "-5") } else { l.into() })),
            "state_ToF.csv line 3: distance_mm -5 is out of range",
        ),
        (
            "tof_status_300",
            tof,
            Box::new(|t| lines(t, |i, l| if i == 4 { set(l, 2, "300") } else { l.into() })),
            "state_ToF.csv line 5: status 300 is out of range 0..=255",
        ),
        (
            "vicon_nan_z",
            vic,
            Box::new(|t| lines(t, |i, l| if i == 7 { set(l, 4, "nan") } else { l.into() })),
            "state_Vicon.csv line 8: posz is NaN",
        ),
        (
            "vicon_quat_zero",
            vic,
            Box::new(|t| {
                lines(t, |i, l| {
                    if i == 7 {
                        (5..9).fold(l.to_string(), |l, k| set(&l, k, "0"))
                    } else {
                        l.into()
                    }
                })
            }),
            "state_Vicon.csv line 8: quaternion qw,qx,qy,qz has norm 0",
        ),
        (
            "vicon_one_drone_row",
            vic,
            Box::new(|t| {
                let mut first = true;
                t.lines()
                    .filter(|l| {
                        if !l.starts_with("Drone,") {
                            return true;
                        }
                        std::mem::take(&mut first)
                    })
                    .map(|l| format!("{l}\n"))
                    .collect()
            }),
            "state_Vicon.csv: Vicon body \"Drone\" has 1 row, at least 2",
        ),
    ];
    for (name, file, edit, want) in cases {
        let root = case(name, file, edit);
        let dir = root.join("A0");
        let want_path = if want.contains(".csv") {
            dir.display().to_string()
        } else {
            String::new()
        };
        let errors = [
            fit_tof(&root).map(|_| ()),
            fit_odometry(&dir, 0.0).map(|_| ()),
            import_recording(&dir).map(|_| ()),
        ];
        for e in errors {
            let e = one_line(e.expect_err(name));
            assert!(e.contains(want) && e.contains(&want_path), "{name}: {e}");
        }
    }
}

#[test]
fn fits_without_data_are_errors_not_nan() {
    // Vicon z never above 0.2 m: no sample in flight.
    let root = case("never_flies", "state_Vicon.csv", |t| {
        lines(t, |i, l| if i > 0 { set(l, 4, "0.1") } else { l.into() })
    });
    let e = one_line(fit_tof(&root).unwrap_err());
    assert!(e.contains("no valid samples"), "{e}");
    // Central zones valid in 4 frames only: 16 valid samples, no bin reaches 20.
    let root = case("few_valid", "state_ToF.csv", |t| {
        lines(t, |i, l| {
            let z = i % 65;
            if !(20 * 65..24 * 65).contains(&i) && [28, 29, 36, 37].contains(&z) {
                set(l, 2, "255")
            } else {
                l.into()
            }
        })
    });
    let e = one_line(fit_tof(&root).unwrap_err());
    assert!(e.contains("too few valid samples"), "{e}");
    // A missing directory names itself.
    let e = one_line(fit_tof(Path::new("/nonexistent-mclsim")).unwrap_err());
    assert!(
        e.contains("cannot read directory /nonexistent-mclsim"),
        "{e}"
    );
}

#[test]
fn odometry_fit_bounds_its_samples() {
    // Vicon stamps 59 s apart per body (valid steps) make a flight of hours: refused, not
    // sampled every 100 ms.
    let root = case("hours_long", "state_Vicon.csv", |t| {
        lines(t, |i, l| {
            if i > 0 {
                set(l, 1, &(i / 2 * 59_000).to_string())
            } else {
                l.into()
            }
        })
    });
    let dir = root.join("A0");
    assert!(load(&dir, 0.0).is_ok());
    let e = one_line(fit_odometry(&dir, 0.0).unwrap_err());
    assert!(e.contains("the odometry fit needs 1 to 3600 s"), "{e}");
}

#[test]
fn the_real_excerpt_still_loads() {
    let r = load(&excerpt(), 0.0).unwrap();
    assert_eq!(r.tof.len(), 60);
    assert!(r.body("Drone").is_some() && r.body("Surface").is_some());
    assert!(r.short_bodies.is_empty());
    let f = fit_odometry(&excerpt(), -100.0).unwrap();
    assert!(f.duration_s > 4.0 && f.pos_rw.is_finite());
}
