//! `mclsim diff`: two profiles of the firmware (particles in L1, then in L2) compare step by
//! step with the rows' own figures, the functions and stall causes that changed come first and
//! L2 waits grew; the differential flame graph is written; two runs compare by cores and
//! regions; inputs that are not two comparable JSON outputs get one `error:` line and status 2.

mod common;
use common::{assemble_file, mclsim, text};
use serde_json::Value;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("diff");
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// `mclsim ARGS --json` into tmp(NAME); returns the path and the parsed output.
fn json_of(name: &str, args: &[&str]) -> (PathBuf, Value) {
    let mut a = args.to_vec();
    a.push("--json");
    let out = mclsim(&a);
    assert!(out.status.success(), "{}", text(&out));
    let p = tmp(name);
    std::fs::write(&p, &out.stdout).unwrap();
    (p, serde_json::from_slice(&out.stdout).unwrap())
}

fn profile(placement: &str) -> (PathBuf, Value) {
    json_of(
        &format!("{placement}.json"),
        &[
            "profile",
            "--particles",
            "256",
            "--cores",
            "8",
            "--steps",
            "2",
            "--placement",
            placement,
            "--flame-cores",
            "each",
        ],
    )
}

fn fails(args: &[&str], want: &str) {
    let out = mclsim(args);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: ") && err.contains(want), "{err}");
}

#[test]
fn two_placements_compare_by_step_function_and_stall_cause() {
    let (a, av) = profile("l1");
    let (b, bv) = profile("l2");
    let svg = tmp("l1_l2.svg");
    let out = mclsim(&[
        "diff",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--json",
        "--flamegraph",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["command"], "profile");
    let pairs = d["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 1);
    let p = &pairs[0];
    assert_eq!(p["differs"]["placement"], serde_json::json!(["l1", "l2"]));
    // Every step, with the rows' own cycles.
    let steps = p["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 5);
    for s in steps {
        let row = |v: &Value| {
            v.as_array()
                .unwrap()
                .iter()
                .find(|r| r["step"] == s["name"])
                .unwrap()["cycles"]
                .as_f64()
                .unwrap()
        };
        assert_eq!(s["before"].as_f64().unwrap(), row(&av));
        assert_eq!(s["after"].as_f64().unwrap(), row(&bv));
        let change = s["after"].as_f64().unwrap() - s["before"].as_f64().unwrap();
        assert_eq!(s["change"].as_f64().unwrap(), change);
    }
    // Functions, most changed first; the kernels are among them.
    let f = p["functions"].as_array().unwrap();
    let size = |v: &Value| v["change"].as_f64().unwrap().abs();
    assert!(f.windows(2).all(|w| size(&w[0]) >= size(&w[1])));
    assert!(f
        .iter()
        .any(|r| r["name"].as_str().unwrap().contains("observation")));
    assert!(size(&f[0]) > 0.0);
    // L2 waits grew the most when the particles moved to L2.
    let stalls = p["stalls"].as_array().unwrap();
    assert_eq!(stalls[0]["name"], "l2_wait", "{stalls:?}");
    assert!(stalls[0]["change"].as_f64().unwrap() > 0.0);
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("<svg") && svg.contains("observation"));
    // The text report says the same.
    let out = mclsim(&["diff", a.to_str().unwrap(), b.to_str().unwrap()]);
    let t = String::from_utf8_lossy(&out.stdout);
    assert!(t.contains("compared: placement l1 -> l2"), "{t}");
    assert!(t.contains("resampling") && t.contains("l2_wait"), "{t}");
}

#[test]
fn two_runs_compare_by_cores_and_regions() {
    let elf = assemble_file("calls");
    let e = elf.to_str().unwrap();
    let (a, _) = json_of(
        "fun.json",
        &[
            "run",
            e,
            "--functional",
            "--folded",
            tmp("f.folded").to_str().unwrap(),
        ],
    );
    let (b, bv) = json_of("tim.json", &["run", e, "--flame-cores", "merged"]);
    let out = mclsim(&["diff", a.to_str().unwrap(), b.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", text(&out));
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    let p = &d["pairs"][0];
    assert_eq!(
        p["differs"]["model"],
        serde_json::json!(["functional", "timing"])
    );
    let total = &p["steps"][0];
    assert_eq!(total["name"], "total");
    assert_eq!(total["before"].as_f64(), Some(36.0));
    assert_eq!(total["after"].as_f64(), bv["cycles"].as_f64());
    assert!(p["functions"]
        .as_array()
        .unwrap()
        .iter()
        .any(|f| f["name"] == "handler"));
    // Unprofiled: no differential flame graph.
    let (c, _) = json_of("plain.json", &["run", e]);
    fails(
        &[
            "diff",
            a.to_str().unwrap(),
            c.to_str().unwrap(),
            "--flamegraph",
            tmp("x.svg").to_str().unwrap(),
        ],
        "no profile by function",
    );
}

#[test]
fn two_placement_studies_compare_placement_by_placement() {
    let args = [
        "placement",
        "--particles",
        "256",
        "--cores",
        "8",
        "--steps",
        "1",
    ];
    let (a, av) = json_of("aos.json", &args);
    let (b, _) = json_of("soa.json", &[&args[..], &["--layout", "soa"]].concat());
    let out = mclsim(&["diff", a.to_str().unwrap(), b.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", text(&out));
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    let fits = av
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["fits"] == true)
        .count();
    let pairs = d["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), fits);
    for p in pairs {
        assert_eq!(p["differs"]["layout"], serde_json::json!(["aos", "soa"]));
        assert_eq!(p["first"]["placement"], p["second"]["placement"]);
        assert!(p["steps"]
            .as_array()
            .unwrap()
            .iter()
            .any(|s| s["name"] == "total"));
    }
}

#[test]
fn diff_rejects_what_it_cannot_compare() {
    let garbage = tmp("garbage.json");
    std::fs::write(&garbage, "not json {").unwrap();
    let other = tmp("other.json");
    std::fs::write(&other, r#"{"hello": [1, 2]}"#).unwrap();
    let g = garbage.to_str().unwrap();
    let o = other.to_str().unwrap();
    fails(&["diff", g, o], "not JSON");
    fails(&["diff", o, o], "not the --json output");
    fails(&["diff", "/nonexistent/a.json", o], "a.json");
    let elf = assemble_file("calls");
    let (run, _) = json_of("run.json", &["run", elf.to_str().unwrap()]);
    let (one, _) = json_of(
        "p1.json",
        &[
            "profile",
            "--particles",
            "64",
            "--cores",
            "1,2",
            "--steps",
            "1",
        ],
    );
    let (two, _) = json_of(
        "p2.json",
        &[
            "profile",
            "--particles",
            "64",
            "--cores",
            "4,8",
            "--steps",
            "1",
        ],
    );
    fails(
        &["diff", run.to_str().unwrap(), one.to_str().unwrap()],
        "different commands",
    );
    fails(
        &["diff", one.to_str().unwrap(), two.to_str().unwrap()],
        "no configuration",
    );
}
