//! `mclsim placement`: every placement that fits runs side by side, one winner (the fewest
//! cycles per update) with the reason against each other placement, refused placements with the
//! planner's reason, the bytes each uses as `mclsim memory --check` computes them, and
//! `profile --placement auto` keeps exactly the study's winner.

mod common;
use common::mclsim;
use serde_json::Value;

fn json(args: &[&str]) -> Vec<Value> {
    let out = mclsim(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_study_names_one_winner_and_why() {
    let rows = json(&[
        "placement",
        "--particles",
        "1024,4096",
        "--cores",
        "8",
        "--steps",
        "1",
        "--json",
    ]);
    for n in [1024, 4096] {
        let of: Vec<&Value> = rows.iter().filter(|r| r["particles"] == n).collect();
        assert_eq!(of.len(), 3, "{n}: l1, l2 and dma, fitting or not");
        let fitting: Vec<&Value> = of.iter().copied().filter(|r| r["fits"] == true).collect();
        let winners: Vec<&Value> = fitting
            .iter()
            .copied()
            .filter(|r| r["winner"] == true)
            .collect();
        assert_eq!(winners.len(), 1, "{n}");
        let total = |r: &Value| r["cycles"]["total"].as_f64().unwrap();
        let best = fitting.iter().map(|r| total(r)).fold(f64::MAX, f64::min);
        assert_eq!(total(winners[0]), best, "{n}: the winner is the fastest");
        for &r in &fitting {
            if r["winner"] == false {
                let why = r["why"].as_str().unwrap();
                assert!(
                    why.contains(&format!("faster than {}", r["placement"].as_str().unwrap())),
                    "{why}"
                );
            }
            // The bytes are the planner's.
            let p = r["placement"].as_str().unwrap();
            let ns = n.to_string();
            let m = json(&[
                "memory",
                "--check",
                "--particles",
                &ns,
                "--variant",
                "fp32",
                "--placement",
                p,
                "--steps",
                "1",
                "--json",
            ]);
            assert_eq!(m[0]["l1_used"], r["l1_bytes"], "{n} {p}");
            assert_eq!(m[0]["l2_used"], r["l2_bytes"], "{n} {p}");
        }
        // 4,096 fp32 particles do not fit L1: refused with the planner's reason.
        let l1 = of.iter().find(|r| r["placement"] == "l1").unwrap();
        assert_eq!(l1["fits"], n == 1024);
        if n == 4096 {
            assert!(l1["reason"]
                .as_str()
                .unwrap()
                .contains("bytes of the L1 arena"));
        }
    }
}

#[test]
fn profile_auto_keeps_the_studys_winner() {
    let study = json(&[
        "placement",
        "--particles",
        "1024,16384",
        "--cores",
        "8",
        "--steps",
        "1",
        "--json",
    ]);
    let auto = json(&[
        "profile",
        "--particles",
        "1024,16384",
        "--cores",
        "8",
        "--steps",
        "1",
        "--placement",
        "auto",
        "--json",
    ]);
    for n in [1024, 16384] {
        let w = study
            .iter()
            .find(|r| r["particles"] == n && r["winner"] == true)
            .unwrap();
        let total = auto
            .iter()
            .find(|r| r["particles"] == n && r["step"] == "total")
            .unwrap();
        assert_eq!(total["placement"], w["placement"], "{n}");
        assert_eq!(total["cycles"], w["cycles"]["total"], "{n}");
    }
}

#[test]
fn the_robust_model_is_studied_with_its_cost_map() {
    let rows = json(&[
        "placement",
        "--particles",
        "4096",
        "--cores",
        "8",
        "--steps",
        "1",
        "--obs-model",
        "gaussian,robust",
        "--json",
    ]);
    let of = |m: &str, p: &str| {
        rows.iter()
            .find(|r| r["obs_model"] == m && r["placement"] == p)
            .unwrap_or_else(|| panic!("no {m} {p} row"))
    };
    // The same placements fit; the robust model's table and cost map (80 x 80 + 1 bytes) take
    // L1 room beside the map.
    for p in ["l2", "dma"] {
        let (g, r) = (of("gaussian", p), of("robust", p));
        assert_eq!(g["fits"], r["fits"], "{p}");
        if g["fits"] == true {
            let grown = r["l1_bytes"].as_u64().unwrap() - g["l1_bytes"].as_u64().unwrap();
            assert!(
                (1025 + 6401..1025 + 6401 + 16).contains(&grown),
                "{p}: {grown}"
            );
            assert_ne!(
                g["cycles"]["observation"], r["cycles"]["observation"],
                "{p}"
            );
        }
    }
    assert_eq!(rows.iter().filter(|r| r["winner"] == true).count(), 2);
}
