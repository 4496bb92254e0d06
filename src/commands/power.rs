//! `mclsim power`: the paper's Table II from the emulated cluster. For each particle count and
//! variant, the update as the cluster controller sees it (profile's `total`, 8 workers, the
//! placement `auto` resolves to), its time at 400 MHz, the lowest whole frequency that still
//! keeps up with the 15 Hz sensor rate and the time there, the average power at that frequency
//! from the power model (`mclsim::power`, fitted to Table II), the energy per update, and what
//! sensing and processing then take of the drone's power.

use super::values::{self, List, Named};
use anyhow::Result;
use kernels::params::ObsModel;
use kernels::variant::Variant;
use mailbox::{ParticleLayout, ParticlePlacement};
use mclsim::paper;
use mclsim::power::{max_error_mw, min_realtime_mhz, model};
use mclsim::profile::{check, measure, placement_name, Case};
use rayon::prelude::*;
use serde_json::json;

#[derive(clap::Args)]
#[command(
    long_about = "The paper's Table II from the emulated cluster: the update's time at \
400 MHz, the lowest cluster frequency that keeps up with the 15 Hz sensor rate (66.7 ms per \
update), the average power there and the energy per update.

Power model: P(f) = 12.18 mW + 0.1228 mW/MHz x f, the least-squares line through the four \
operating points of the paper's Table II (61 mW at 400 MHz for 1,024 and for 16,384 particles, \
13 mW at 12 MHz, 38 mW at 200 MHz); its error on them is at most 1.26 mW (-1.26 at 200 MHz, \
+0.65 at 12, +0.31 at 400). Sensing and processing add two VL53L5CX at 320 mW each and 280 mW of \
other electronics (the paper's 981 mW in all with GAP9 at 61 mW, about 7% of the drone's power, \
which puts the drone at 981 / 0.07 = 14,014 mW)."
)]
pub struct Args {
    /// Particle counts: a list, each a multiple of 8 from 8 to 1048576.
    #[arg(long, value_name = "N,...", default_value = "1024,16384",
          value_parser = values::particles, allow_hyphen_values = true)]
    particles: List<u32>,
    /// Precision variants: a list of fp32, fp32qm, fp16qm.
    #[arg(long, value_name = "V,...", default_value = "fp32", value_parser = values::variants,
          allow_hyphen_values = true)]
    variant: List<Named<Variant>>,
    /// Observation models: a list of gaussian (the beam end-point model of Eq. 1, the paper's)
    /// and robust (Eq. 1 mixed with a uniform term for wrong-target readings, tabulated per
    /// sigma: `kernels::robust`); one row per model.
    #[arg(long, value_name = "MODEL,...", default_value = "gaussian",
          value_parser = values::obs_models, allow_hyphen_values = true)]
    obs_model: List<Named<ObsModel>>,
    /// MCL updates to average over, 1 to 64.
    #[arg(long, value_name = "K", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    steps: u32,
    /// Print the rows as one pretty-printed JSON array.
    #[arg(long, conflicts_with = "json_lines")]
    json: bool,
    /// Print the rows as JSON lines.
    #[arg(long)]
    json_lines: bool,
}

pub fn main(a: Args) -> Result<i32> {
    let mut cases = vec![];
    for &Named(variant) in a.variant.iter() {
        for &particles in a.particles.iter() {
            for &Named(obs_model) in a.obs_model.iter() {
                cases.push(Case {
                    particles,
                    cores: 8,
                    variant,
                    // As the paper: particles in L1 up to 1,024, in L2 above.
                    placement: if particles <= 1024 {
                        ParticlePlacement::L1
                    } else {
                        ParticlePlacement::L2
                    },
                    layout: ParticleLayout::Aos,
                    steps: a.steps,
                    beams: 16,
                    obs_model,
                });
            }
        }
    }
    let cap = mclsim::mcl::capacity().map_err(|e| anyhow::anyhow!("{e}"))?;
    for c in &cases {
        check(c, &cap).map_err(anyhow::Error::msg)?;
    }
    let measured: Vec<f64> = cases
        .par_iter()
        .map(|c| {
            measure(c)
                .map(|m| m.total)
                .map_err(|e| anyhow::anyhow!("{e}"))
        })
        .collect::<Result<_>>()?;
    let m = model();
    let drone_mw = paper::SENSING_PROCESSING_MW / paper::SENSING_PROCESSING_SHARE;
    let mut rows = vec![];
    for (c, &cycles) in cases.iter().zip(&measured) {
        let f = min_realtime_mhz(cycles);
        let ms_400 = cycles / 400e3;
        let ms_min = cycles / (f * 1e3);
        let mw_min = m.mw(f);
        let sensing = 2.0 * paper::SENSOR_MW + paper::ELECTRONICS_MW + mw_min;
        let paper_point = paper::TABLE_II
            .iter()
            .filter(|p| p.particles == c.particles && p.mhz < 400.0)
            .map(|p| p.mhz)
            .next();
        rows.push(json!({
            "particles": c.particles, "variant": c.variant.name(), "obs_model": c.obs_model.name(),
            "placement": placement_name(c.placement), "cores": c.cores,
            "cycles_per_update": cycles, "ms_per_update_400mhz": ms_400,
            "mw_at_400mhz": m.mw(400.0), "mj_per_update_400mhz": m.mw(400.0) * ms_400 / 1e3,
            "min_realtime_mhz": f, "ms_per_update_at_min": ms_min, "mw_at_min": mw_min,
            "mj_per_update": mw_min * ms_min / 1e3,
            "sensing_processing_mw": sensing, "share_of_drone": sensing / drone_mw,
            "paper_min_realtime_mhz": paper_point,
        }));
    }
    if a.json || a.json_lines {
        super::print_rows(&rows, a.json_lines)?;
        return Ok(0);
    }
    println!(
        "8 workers; power model P(f) = {:.2} mW + {:.4} mW/MHz x f (fitted to Table II, error at most {:.2} mW); real time = one update per 15 Hz ToF frame (66.7 ms)",
        m.static_mw,
        m.mw_per_mhz,
        max_error_mw()
    );
    println!(
        "{:>9} {:>7} {:>8} {:>4} {:>11} {:>8} {:>16} {:>10} {:>8} {:>8} {:>14} {:>8}",
        "particles",
        "variant",
        "model",
        "pl",
        "ms@400MHz",
        "mW@400",
        "min MHz",
        "ms@min",
        "mW@min",
        "mJ/upd",
        "sens+proc mW",
        "of drone"
    );
    for r in &rows {
        let paper_mhz = r["paper_min_realtime_mhz"]
            .as_f64()
            .map_or(String::new(), |p| format!(" (paper {p:.0})"));
        println!(
            "{:>9} {:>7} {:>8} {:>4} {:>11.3} {:>8.1} {:>16} {:>10.2} {:>8.1} {:>8.3} {:>14.0} {:>7.1}%",
            r["particles"].as_u64().unwrap_or(0),
            r["variant"].as_str().unwrap_or(""),
            r["obs_model"].as_str().unwrap_or(""),
            r["placement"].as_str().unwrap_or(""),
            r["ms_per_update_400mhz"].as_f64().unwrap_or(0.0),
            r["mw_at_400mhz"].as_f64().unwrap_or(0.0),
            format!(
                "{:.0}{paper_mhz}",
                r["min_realtime_mhz"].as_f64().unwrap_or(0.0)
            ),
            r["ms_per_update_at_min"].as_f64().unwrap_or(0.0),
            r["mw_at_min"].as_f64().unwrap_or(0.0),
            r["mj_per_update"].as_f64().unwrap_or(0.0),
            r["sensing_processing_mw"].as_f64().unwrap_or(0.0),
            100.0 * r["share_of_drone"].as_f64().unwrap_or(0.0)
        );
    }
    Ok(0)
}
