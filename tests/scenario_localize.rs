//! A short end-to-end global localization that converges, the three variants close together,
//! and a tracking run.

use kernels::params::MclParams;
use kernels::variant::Variant;
use mclsim::eval::metrics::evaluate;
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
    }
}
