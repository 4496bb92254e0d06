//! `mclsim memory`: the planner's sizes against sizes computed by hand from the plan's rules
//! (mailbox/src/plan.rs), and its answers against `mclsim profile`'s refusals at the boundary of
//! every placement (the largest count that fits runs, 8 more are refused with the same reason).

mod common;
use common::mclsim;
use kernels::variant::Variant;
use mailbox::ParticlePlacement;
use serde_json::Value;

fn check(args: &[&str]) -> (i32, Vec<Value>) {
    let mut a = vec!["memory", "--check"];
    a.extend_from_slice(args);
    a.push("--json");
    let out = mclsim(&a);
    let rows = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{a:?}: {e}: {}", String::from_utf8_lossy(&out.stderr)));
    (out.status.code().unwrap(), rows)
}

#[test]
fn sizes_match_the_plan_computed_by_hand() {
    // fp32, array of structures, particles in L1, 1,024 particles, 8 workers, 4 updates of 16
    // beams, the profile scenario's 80 x 80 map (6,400 cells + the sentinel).
    let (code, rows) = check(&[
        "--particles",
        "1024",
        "--variant",
        "fp32",
        "--placement",
        "l1",
        "--layout",
        "aos",
        "--cores",
        "8",
        "--steps",
        "4",
        "--beams",
        "8",
    ]);
    assert_eq!(code, 0);
    let r = &rows[0];
    assert_eq!(r["fits"], true);
    assert_eq!(r["map"], "L1");
    let set = 1024 * 4 * 4; // 16 bytes a record
    let map = (80 * 80 + 1) * 4; // f32 cells
    let blocks = 1024 / 16;
    let beam_stride = 128 + 8; // 16 beams of 8 bytes, rounded to the 64-byte bank period, + 8
    let up8 = |x: u64| x.div_ceil(8) * 8;
    // L1: sets A and B, the map, no chunk buffers, prefix (blocks + 1 f32), pose sums (20 bytes
    // a block), one copy of the beams per worker; every buffer on an 8-byte boundary.
    let mut l1 = up8(2 * set + map);
    l1 = up8(l1 + 4 * (blocks + 1));
    l1 = up8(l1 + 20 * blocks) + 8 * beam_stride;
    assert_eq!(r["l1_used"], l1, "{r}");
    // L2: set A (the initial and final set), the map, 16 bytes of odometry, 16 beams of 8 bytes
    // and 24 bytes of results per update.
    let l2 = up8(set + map) + 4 * 16 + 4 * 16 * 8 + 4 * 24;
    assert_eq!(r["l2_used"], l2, "{r}");
    assert_eq!(r["l1_spare"], r["l1_arena"].as_u64().unwrap() - l1);

    // fp16qm, structure of arrays, particles in L2, 4,096 particles: u8 distance cells, 2-byte
    // states; the map fits L1.
    let (code, rows) = check(&[
        "--particles",
        "4096",
        "--variant",
        "fp16qm",
        "--placement",
        "l2",
        "--layout",
        "soa",
    ]);
    assert_eq!(code, 0);
    let r = &rows[0];
    assert_eq!(r["map"], "L1");
    let stride = 4096 * 2; // one array of 2-byte values
    let set = 4 * stride;
    let map = 80 * 80 + 1;
    let blocks = 4096 / 16;
    let l2 = up8(2 * set + map) + 4 * 16 + 4 * 16 * 8 + 4 * 24;
    assert_eq!(r["l2_used"], l2, "{r}");
    let mut l1 = up8(map);
    l1 = up8(l1 + 4 * (blocks + 1));
    l1 = up8(l1 + 20 * blocks) + 8 * beam_stride;
    assert_eq!(r["l1_used"], l1, "{r}");

    // 16,384 fp32 particles do not fit L1: by how much is what the plan needs less the arena.
    let (code, rows) = check(&[
        "--particles",
        "16384",
        "--variant",
        "fp32",
        "--placement",
        "l1",
    ]);
    assert_eq!(code, 1);
    let r = &rows[0];
    assert_eq!(r["fits"], false);
    assert_eq!(r["short_of"], "L1");
    let needed: u64 = r["reason"]
        .as_str()
        .unwrap()
        .split(' ')
        .nth(3)
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(r["short_bytes"], needed - r["l1_arena"].as_u64().unwrap());
}

#[test]
fn memory_agrees_with_profile_at_every_boundary() {
    let cap = mclsim::mcl::capacity().unwrap();
    for variant in [Variant::Fp32, Variant::Fp16Qm] {
        for placement in ParticlePlacement::ALL {
            let case = mclsim::profile::Case {
                particles: 8,
                cores: 8,
                variant,
                placement,
                layout: mailbox::ParticleLayout::Aos,
                steps: 1,
                beams: 16,
                obs_model: kernels::params::ObsModel::Gaussian,
            };
            let q = mclsim::profile::query(&case);
            let (most, _) = mclsim::memory::max_particles(&q, &cap).unwrap();
            for n in [most, most + 8] {
                let (p, v) = (mclsim::profile::placement_name(placement), variant.name());
                let ns = n.to_string();
                let (code, rows) = check(&[
                    "--particles",
                    &ns,
                    "--variant",
                    v,
                    "--placement",
                    p,
                    "--steps",
                    "1",
                ]);
                let fits = rows[0]["fits"].as_bool().unwrap();
                assert_eq!(fits, n == most, "{v} {p} {n}");
                assert_eq!(code, if fits { 0 } else { 1 });
                let out = mclsim(&[
                    "profile",
                    "--particles",
                    &ns,
                    "--cores",
                    "8",
                    "--steps",
                    "1",
                    "--variant",
                    v,
                    "--placement",
                    p,
                    "--json",
                ]);
                let err = String::from_utf8_lossy(&out.stderr);
                assert_eq!(out.status.success(), fits, "{v} {p} {n}: {err}");
                if !fits {
                    let reason = rows[0]["reason"].as_str().unwrap();
                    assert!(err.contains(reason), "{v} {p} {n}: {err} vs {reason}");
                }
            }
        }
    }
}

#[test]
fn the_planner_table_and_plot() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("memory-plot");
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("fig8.svg");
    let out = mclsim(&[
        "memory",
        "--areas",
        "1,16,256",
        "--variant",
        "fp32,fp16qm",
        "--placement",
        "l1,l2",
        "--json",
        "--plot",
        &svg.display().to_string(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 2 * 2 * 3);
    let most = |v: &str, p: &str, a: f64| {
        rows.iter()
            .find(|r| r["variant"] == v && r["placement"] == p && r["area_m2"] == a)
            .unwrap()["max_particles"]
            .as_u64()
            .unwrap()
    };
    // fp16 halves the particle state: about twice as many fit; larger maps leave fewer.
    assert!(most("fp16qm", "l2", 16.0) > 19 * most("fp32", "l2", 16.0) / 10);
    assert!(most("fp32", "l2", 256.0) < most("fp32", "l2", 1.0));
    assert!(most("fp32", "l1", 16.0) < most("fp32", "l2", 16.0));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.contains("fp16qm l2 aos"),
        "{}",
        &text[..200]
    );
}

#[test]
fn the_robust_model_adds_its_table_and_cost_map_where_they_fit() {
    let rows = |particles: &str| {
        let (code, rows) = check(&[
            "--particles",
            particles,
            "--variant",
            "fp32",
            "--placement",
            "l1",
            "--obs-model",
            "gaussian,robust",
        ]);
        assert_eq!(code, 0);
        assert_eq!(rows.len(), 2);
        assert_eq!(
            (&rows[0]["obs_model"], &rows[1]["obs_model"]),
            (&"gaussian".into(), &"robust".into())
        );
        rows
    };
    let used = |r: &Value, k: &str| r[k].as_u64().unwrap();
    // 1,024 particles: the map in L1 with its cost map, after the f32 table (1,025 bytes) and
    // 80 x 80 + 1 cost bytes, each buffer on an 8-byte boundary.
    let r = rows("1024");
    assert_eq!((&r[0]["map"], &r[1]["map"]), (&"L1".into(), &"L1".into()));
    let grown = used(&r[1], "l1_used") - used(&r[0], "l1_used");
    assert!((1025 + 6401..1025 + 6401 + 16).contains(&grown), "{grown}");
    assert_eq!(used(&r[1], "l2_used"), used(&r[0], "l2_used"));
    // 3,200 particles: the map in L2 (no room in L1), its cost map still in L1.
    let r = rows("3200");
    assert_eq!((&r[0]["map"], &r[1]["map"]), (&"L2".into(), &"L2".into()));
    let grown = used(&r[1], "l1_used") - used(&r[0], "l1_used");
    assert!((1025 + 6401..1025 + 6401 + 16).contains(&grown), "{grown}");
    assert_eq!(used(&r[1], "l2_used"), used(&r[0], "l2_used"));
    // 3,400 particles: the table fits L1, the cost map no longer: it goes beside the map in L2.
    let r = rows("3400");
    let grown = used(&r[1], "l2_used") - used(&r[0], "l2_used");
    assert!((6401..6401 + 8).contains(&grown), "{grown}");
    let grown = used(&r[1], "l1_used") - used(&r[0], "l1_used");
    assert!((1025..1025 + 16).contains(&grown), "{grown}");
}
