//! `localize --kidnap SECONDS`: the kidnapped drone ([`mclsim::eval::kidnap`]): every selected
//! standard sequence with the truth jumping 2 m at SECONDS, every configuration with recovery
//! off and on (`--recovery SLOW,FAST`, or 0.01,0.5 when it is off); a row per (recovery,
//! configuration): the share of runs that tracked the truth
//! just before the jump, the share that recovered by the end, and the recovery time
//! ([`mclsim::eval::metrics::recovery`]: from the jump until the estimate meets `localize`'s
//! success rule again, converged within 0.2 m and 36 degrees and never more than 1 m off
//! afterwards), its mean and largest over the recovered runs.
//!
//! The point list (for `--shard`) is the recovery settings, then the configurations in
//! `localize`'s order.

use super::sweep::{run_points, Point};
use super::{Args, Config};
use anyhow::{bail, Result};
use kernels::params::MclParams;
use kernels::recovery::Recovery as Alphas;
use mclsim::eval::kidnap::{kidnapped, JUMP_M};
use mclsim::eval::metrics::{recovery, Recovery as Recovered};
use mclsim::eval::runner::World;
use mclsim::scenario::sensor_model::SensorModel;
use serde_json::json;

/// Recovery when on and `--recovery` is off: alpha_slow 0.01, alpha_fast 0.5. Measured
/// (`mclsim localize --kidnap 30 --particles 4096 [--obs-model robust] --recovery A,B`, 36 runs
/// per variant, the README has the tables): AMCL's suggested 0.001,0.1 recover 33-39 % of the
/// kidnapped runs with the robust model (no more than without recovery) and 19-31 % with the
/// Gaussian one; 0.0005,0.05 the same 39 %; 0.01,0.5 recover 81-100 % (robust) and 89-94 %
/// (Gaussian), and leave the goal runs of issue 20 at 100 % (the short-term average follows a
/// collapse within a few updates, the long-term one within a hundred).
pub(super) const ON: Alphas = Alphas {
    alpha_slow: 0.01,
    alpha_fast: 0.5,
};

/// The recovery settings compared: off, and on with `--recovery` (its pair, or [`ON`] when it
/// is off), named as `--recovery` writes them.
fn settings(a: &Args) -> Vec<(String, Alphas)> {
    let on = if a.recovery.is_on() { a.recovery } else { ON };
    vec![
        ("off".to_string(), Alphas::OFF),
        (super::recovery_name(&on), on),
    ]
}

/// One (recovery, configuration) point.
struct Key {
    recovery: String,
    alphas: Alphas,
    config: Config,
}

/// The summary of a point's runs.
struct Summary {
    runs: usize,
    tracking_at_jump: f64,
    recovered: f64,
    mean_s: f64,
    max_s: f64,
}

fn summarize(runs: &[Recovered]) -> Summary {
    let n = runs.len().max(1) as f64;
    let times: Vec<f64> = runs.iter().filter_map(|r| r.recovery_s).collect();
    Summary {
        runs: runs.len(),
        tracking_at_jump: runs.iter().filter(|r| r.tracking_at_jump).count() as f64 / n,
        recovered: times.len() as f64 / n,
        mean_s: if times.is_empty() {
            f64::NAN
        } else {
            times.iter().sum::<f64>() / times.len() as f64
        },
        max_s: times.iter().copied().fold(f64::NAN, f64::max),
    }
}

/// Run the kidnapped flights of the selected standard sequences (sensor model `model`), jump at
/// `jump_s`, over
/// `configs`, and print the rows.
pub(super) fn main(
    a: &Args,
    world: &World,
    model: &SensorModel,
    configs: &[Config],
    params: MclParams,
    jump_s: f64,
) -> Result<i32> {
    let mut seqs = vec![];
    let mut jumps = vec![];
    for &i in a.sequences.iter() {
        let Some((mut s, t)) = kidnapped(&world.map, i, jump_s, model) else {
            bail!(
                "--kidnap {jump_s}: standard sequence {i} has no frame after {jump_s} s or no free pose {JUMP_M} m from its pose then"
            );
        };
        if let Some(m) = a.max_seconds {
            s = s.truncated(m);
            if s.duration() <= t {
                bail!(
                    "--kidnap {jump_s}: the jump is not inside the first {m} s (--max-seconds) of standard sequence {i}"
                );
            }
        }
        seqs.push(s);
        jumps.push(t);
    }
    let mut keys = vec![];
    for (recovery, alphas) in settings(a) {
        for &config in configs {
            keys.push(Key {
                recovery: recovery.clone(),
                alphas,
                config,
            });
        }
    }
    let total = keys.len();
    if let Some(s) = a.shard {
        keys.drain(s.range(total).end..);
        keys.drain(..s.range(total).start);
    }
    let points = keys
        .iter()
        .map(|k| Point {
            config: k.config,
            set: 0,
            params: MclParams {
                recovery: k.alphas,
                ..params
            },
            label: format!("kidnapped, recovery {}, {}", k.recovery, k.config),
        })
        .collect::<Vec<_>>();
    let sets = [seqs];
    let (runs, elapsed) = run_points(a, world, &sets, &points, |trace, qi, seq| {
        let r = recovery(&trace.t, &trace.errors(seq), jumps[qi]);
        (r.recovery_s.is_some(), r)
    });
    let summaries: Vec<Summary> = runs.iter().map(|r| summarize(r)).collect();
    let num = |x: f64| if x.is_finite() { json!(x) } else { json!(null) };
    if a.json || a.json_lines {
        let rows: Vec<_> = keys
            .iter()
            .zip(&summaries)
            .map(|(k, s)| {
                let c = k.config;
                json!({"kidnap_s": jump_s, "jump_m": JUMP_M, "recovery": k.recovery,
                       "particles": c.particles, "variant": c.variant.name(),
                       "sensors": c.sensors, "beams_per_sensor": c.beams, "runs": s.runs,
                       "tracking_at_jump_rate": s.tracking_at_jump,
                       "recovered_rate": s.recovered, "recovery_s_mean": num(s.mean_s),
                       "recovery_s_max": num(s.max_s)})
            })
            .collect();
        super::shard::print("localize", a.shard, total, &rows, a.json_lines)?;
        return Ok(0);
    }
    println!(
        "kidnapped drone: the truth jumps {JUMP_M} m at {jump_s} s (the odometry does not see it), {} sequences x {} seeds, native kernels ({elapsed:.1} s)",
        sets[0].len(),
        a.seeds.len()
    );
    println!(
        "recovery   particles  variant  sensors  beams  runs  tracking_at_jump  recovered  recovery_s_mean  recovery_s_max"
    );
    let cell = |x: f64, width: usize| {
        if x.is_finite() {
            format!("{x:width$.1}")
        } else {
            format!("{:>width$}", "-")
        }
    };
    for (k, s) in keys.iter().zip(&summaries) {
        println!(
            "{:9}  {:9}  {:7}  {:7}  {:5}  {:4}  {:15.1}%  {:8.1}%  {}  {}",
            k.recovery,
            k.config.particles,
            k.config.variant.name(),
            k.config.sensors,
            k.config.beams,
            s.runs,
            100.0 * s.tracking_at_jump,
            100.0 * s.recovered,
            cell(s.mean_s, 15),
            cell(s.max_s, 14)
        );
    }
    if summaries.iter().any(|s| !s.mean_s.is_finite()) {
        println!(
            "-: recovery times are taken over the recovered runs, and that configuration had none"
        );
    }
    Ok(0)
}
