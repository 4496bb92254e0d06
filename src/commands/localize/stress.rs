//! `localize --stress`: every configuration at every wrong-target rate of
//! [`mclsim::eval::stress::RATES`] (as `--tof-outliers`) with both observation models (as
//! `--obs-model gaussian` and `robust`), on the standard sequences; a row per (rate, model,
//! configuration) with the columns of `localize`, and with `--plots DIR` the figures
//! stress_success.svg and stress_ate.svg (one line per model and configuration).
//!
//! The point list (for `--shard`) is rates, then models, then the configurations in
//! `localize`'s order.

use super::sweep::{run_points, Point};
use super::{Args, Config};
use anyhow::{Context, Result};
use kernels::params::{MclParams, ObsModel};
use mclsim::eval::metrics::{evaluate, summarize, RunMetrics, Summary};
use mclsim::eval::runner::World;
use mclsim::eval::scenarios::standard_set_with;
use mclsim::eval::stress::{self, RATES};
use mclsim::scenario::sensor_model::{Overrides, SensorModel};
use mclsim::scenario::sequence::Sequence;
use serde_json::json;

/// The observation models compared.
pub(super) const MODELS: [ObsModel; 2] = [ObsModel::Gaussian, ObsModel::ROBUST];

/// One (rate, model, configuration) point.
struct Key {
    rate: f64,
    model: ObsModel,
    config: Config,
}

/// Run the sweep over `configs` on the selected standard sequences simulated with `model` at each
/// rate (after `--max-seconds`), print it and write its figures.
pub(super) fn main(
    a: &Args,
    world: &World,
    model: &SensorModel,
    configs: &[Config],
    params: MclParams,
) -> Result<i32> {
    let mut keys = vec![];
    for &rate in &RATES {
        for model in MODELS {
            for &config in configs {
                keys.push(Key {
                    rate,
                    model,
                    config,
                });
            }
        }
    }
    let total = keys.len();
    if let Some(s) = a.shard {
        keys.drain(s.range(total).end..);
        keys.drain(..s.range(total).start);
    }
    // The sequences of each rate: the standard ones with the rate's wrong-target readings.
    let sets: Vec<Vec<Sequence>> = RATES
        .iter()
        .map(|&rate| {
            let m = model.clone().with(&Overrides {
                tof_outliers: Some(rate),
                ..Overrides::default()
            });
            let seqs = standard_set_with(&world.map, &a.sequences, &m);
            match a.max_seconds {
                Some(t) => seqs.iter().map(|s| s.truncated(t)).collect(),
                None => seqs,
            }
        })
        .collect();
    let points = keys
        .iter()
        .map(|k| Point {
            config: k.config,
            set: RATES.iter().position(|&r| r == k.rate).unwrap_or(0),
            params: MclParams {
                obs_model: k.model,
                sigma_obs: super::sigma_obs(a, &k.model),
                ..params
            },
            label: format!(
                "{} % wrong targets, {} model, {}",
                100.0 * k.rate,
                k.model.name(),
                k.config
            ),
        })
        .collect::<Vec<_>>();
    let (runs, elapsed) = run_points(a, world, &sets, &points, |trace, _, seq| {
        let m: RunMetrics = evaluate(&trace.t, &trace.errors(seq));
        (m.success, m)
    });
    let summaries: Vec<Summary> = runs.iter().map(|r| summarize(r)).collect();
    let num = |x: f64| if x.is_finite() { json!(x) } else { json!(null) };
    if a.json || a.json_lines {
        let rows: Vec<_> = keys
            .iter()
            .zip(&summaries)
            .map(|(k, s)| {
                let c = k.config;
                json!({"tof_outliers": k.rate, "obs_model": k.model.name(),
                       "sigma_obs": super::decimal(super::sigma_obs(a, &k.model)),
                       "recovery": super::recovery_name(&params.recovery),
                       "particles": c.particles, "variant": c.variant.name(),
                       "sensors": c.sensors, "beams_per_sensor": c.beams,
                       "runs": s.runs, "success_rate": s.success_rate,
                       "ate_rmse_m": num(s.ate_rmse), "ate_mean_m": num(s.ate_mean),
                       "convergence_s": num(s.convergence_s)})
            })
            .collect();
        super::shard::print("localize", a.shard, total, &rows, a.json_lines)?;
    } else {
        print_table(a, a.sequences.len(), elapsed, &keys, &summaries);
    }
    if let Some(dir) = &a.plots {
        let several = configs.len() > 1;
        let rows: Vec<stress::Row> = keys
            .iter()
            .zip(&summaries)
            .map(|(k, s)| stress::Row {
                rate: k.rate,
                line: if several {
                    format!(
                        "{}, {} {} ToF {} particles",
                        k.model.name(),
                        k.config.variant.name(),
                        k.config.sensors,
                        k.config.particles
                    )
                } else {
                    k.model.name().to_string()
                },
                summary: s.clone(),
            })
            .collect();
        stress::figures(dir, &rows)
            .with_context(|| format!("cannot write the figures into {}", dir.display()))?;
        eprintln!("wrote figures into {}", dir.display());
    }
    Ok(0)
}

fn print_table(a: &Args, seqs: usize, elapsed: f64, keys: &[Key], summaries: &[Summary]) {
    println!(
        "stress: wrong-target readings x observation models, {} sequences x {} seeds, sigma_obs {} m (gaussian) and {} m (robust), native kernels ({:.1} s)",
        seqs,
        a.seeds.len(),
        super::sigma_obs(a, &ObsModel::Gaussian),
        super::sigma_obs(a, &ObsModel::ROBUST),
        elapsed
    );
    println!(
        "outliers  obs_model  particles  variant  sensors  beams  runs  success  ATE_rmse_m  convergence_s"
    );
    let cell = |x: f64, width: usize, digits: usize| {
        if x.is_finite() {
            format!("{x:width$.digits$}")
        } else {
            format!("{:>width$}", "-")
        }
    };
    for (k, s) in keys.iter().zip(summaries) {
        println!(
            "{:7.1}%  {:9}  {:9}  {:7}  {:7}  {:5}  {:4}  {:6.1}%  {}  {}",
            100.0 * k.rate,
            k.model.name(),
            k.config.particles,
            k.config.variant.name(),
            k.config.sensors,
            k.config.beams,
            s.runs,
            100.0 * s.success_rate,
            cell(s.ate_rmse, 10, 3),
            cell(s.convergence_s, 13, 1)
        );
    }
    if summaries.iter().any(|s| !s.ate_rmse.is_finite()) {
        println!("-: ATE is taken over the successful runs, and that configuration had none");
    }
}
