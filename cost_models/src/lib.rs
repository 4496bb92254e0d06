//! GAP9 cluster parameters, each with its source.
//!
//! Sources are the rows of `gap9-timing.md` and `pulp-cluster-map.md` (public facts collected for
//! this project, copied under `docs/reference/`): **RTL** = measured on the CV32E40P RTL or stated in
//! its user manual; **MODEL** = the value GreenWaves/ETH put into their GVSoC model of GAP9;
//! **EST** = an estimate. `cost_models` knows nothing of the emulator: it only states facts.

pub mod memory_map;
