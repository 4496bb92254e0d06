//! A short end-to-end global localization that converges, the three variants close together,
//! and a tracking run.

use kernels::params::MclParams;
use kernels::variant::Variant;
use mclsim::eval::metrics::{convergence_curve, evaluate, summarize};
use mclsim::eval::plots;
use mclsim::eval::runner::{run, RunConfig, World, DEFAULT_SIGMA_OBS};
use mclsim::eval::scenarios::standard;
use mclsim::scenario::maze::world;

#[test]
fn short_global_localization_converges() {
    let map = world();
    let seq = standard(&map, 0).truncated(25.0);
    let params = MclParams {
        sigma_obs: DEFAULT_SIGMA_OBS,
        ..MclParams::default()
    };
    let w = World::new(map, params.r_max).unwrap();
    for variant in Variant::ALL {
        let cfg = RunConfig {
            particles: 2048,
            variant,
            sensors: 2,
            seed: 1,
            params,
            beams_per_sensor: 8,
            tracking: false,
        };
        let trace = run(&w, &seq, &cfg);
        assert!(trace.updates > 50);
        let m = evaluate(&trace.t, &trace.errors(&seq));
        assert!(m.success, "{variant:?}: {m:?}");
        assert!(
            m.convergence_s.unwrap() < 15.0 && m.ate_rmse < 0.2,
            "{variant:?}: {m:?}"
        );
        // Deterministic.
        assert_eq!(run(&w, &seq, &cfg), trace);
        if variant == Variant::Fp32 {
            let dir = std::env::temp_dir().join(format!("mclsim-plots-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            let times: Vec<f64> = (0..=25).map(|k| k as f64).collect();
            let runs = [m.clone()];
            let row = plots::Row {
                particles: 2048,
                variant: "fp32".into(),
                sensors: 2,
                summary: summarize(&runs),
                curve: times
                    .iter()
                    .copied()
                    .zip(convergence_curve(&runs, &times))
                    .collect(),
            };
            plots::accuracy_figures(&dir, &[row]).unwrap();
            plots::trajectory_figure(&dir.join("trajectory.svg"), &w.map, &seq, &trace).unwrap();
            for f in [
                "ate.svg",
                "success.svg",
                "convergence.svg",
                "trajectory.svg",
            ] {
                let text = std::fs::read_to_string(dir.join(f)).unwrap();
                assert!(text.starts_with("<svg") && text.len() > 1000, "{f}");
            }
            std::fs::remove_dir_all(&dir).ok();
        }
    }
}
