//! `mclsim power`: the paper's Table II keys, the real-time frequency is the lowest whole MHz at
//! which an update fits one 15 Hz frame, the energy is power times time, and the emulated
//! kernels keep up at lower frequencies than the paper's 12 MHz (1,024) and 200 MHz (16,384).

mod common;
use common::mclsim;

#[test]
fn table_ii_rows_from_the_emulated_cluster() {
    let out = mclsim(&["power", "--steps", "2", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 2);
    let period_ms = 1000.0 / 15.0;
    let m = mclsim::power::model();
    for r in &rows {
        for k in [
            "particles",
            "variant",
            "min_realtime_mhz",
            "ms_per_update_400mhz",
            "mw_at_min",
            "mj_per_update",
        ] {
            assert!(!r[k].is_null(), "{k} missing in {r}");
        }
        let f = |k: &str| r[k].as_f64().unwrap();
        let cycles = f("cycles_per_update");
        assert!((f("ms_per_update_400mhz") - cycles / 400e3).abs() < 1e-9);
        // The lowest whole MHz that keeps up: one MHz less does not.
        let mhz = f("min_realtime_mhz");
        assert!(cycles / (mhz * 1e3) <= period_ms, "{r}");
        assert!(
            mhz == 1.0 || cycles / ((mhz - 1.0) * 1e3) > period_ms,
            "{r}"
        );
        assert!((f("mw_at_min") - m.mw(mhz)).abs() < 1e-9);
        assert!(
            (f("mj_per_update") - f("mw_at_min") * f("ms_per_update_at_min") / 1e3).abs() < 1e-9
        );
        // Faster kernels than the paper's: a lower real-time frequency.
        assert!(mhz < f("paper_min_realtime_mhz"), "{r}");
    }
}

#[test]
fn one_row_per_observation_model() {
    let out = mclsim(&[
        "power",
        "--particles",
        "1024",
        "--steps",
        "1",
        "--obs-model",
        "gaussian,robust",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    let models: Vec<_> = rows
        .iter()
        .map(|r| r["obs_model"].as_str().unwrap())
        .collect();
    assert_eq!(models, ["gaussian", "robust"]);
    // Two models, two computations: the robust one weighs with its cost map.
    assert_ne!(rows[0]["cycles_per_update"], rows[1]["cycles_per_update"]);
    let out = mclsim(&["power", "--obs-model", "gaussian,beam"]);
    assert_eq!(out.status.code(), Some(2));
}
