//! `mclsim placement`: the placement study (`mclsim::placement`) for each configuration of the
//! lists: every placement that fits (l1, l2, dma) side by side, ns per particle per step, the
//! bytes each uses in the L1 and L2 arenas, the winner and why (the stall causes that make up
//! the gap), and the placements refused with the planner's reason.

use super::shard::{self, Shard};
use super::values::{self, List, Named};
use anyhow::Result;
use kernels::params::ObsModel;
use kernels::variant::Variant;
use mailbox::{ParticleLayout, ParticlePlacement};
use mclsim::placement::{causes, study, why, Study, CAUSES};
use mclsim::profile::{placement_name, Case};
use rayon::prelude::*;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    /// Particle counts: a list, each a multiple of 8 from 8 to 1048576.
    #[arg(long, value_name = "N,...", default_value = "1024,4096,16384",
          value_parser = values::particles, allow_hyphen_values = true)]
    particles: List<u32>,
    /// Worker core counts: a list, each 1 to 8.
    #[arg(long, value_name = "N,...", default_value = "1,8", value_parser = values::workers,
          allow_hyphen_values = true)]
    cores: List<u32>,
    /// Precision variants: a list of fp32, fp32qm, fp16qm.
    #[arg(long, value_name = "V,...", default_value = "fp32", value_parser = values::variants,
          allow_hyphen_values = true)]
    variant: List<Named<Variant>>,
    /// Particle layouts: a list of aos, soa.
    #[arg(long, value_name = "L,...", default_value = "aos", value_parser = values::layouts,
          allow_hyphen_values = true)]
    layout: List<Named<ParticleLayout>>,
    /// Observation models: a list of gaussian (the beam end-point model of Eq. 1, the paper's)
    /// and robust (Eq. 1 mixed with a uniform term for wrong-target readings, tabulated per
    /// sigma: `kernels::robust`); one study per model.
    #[arg(long, value_name = "MODEL,...", default_value = "gaussian",
          value_parser = values::obs_models, allow_hyphen_values = true)]
    obs_model: List<Named<ObsModel>>,
    /// MCL updates to run, 1 to 64 (the figures are averages per update).
    #[arg(long, value_name = "K", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    steps: u32,
    /// Beams per sensor: a list of 4, 8, 16, 24, ..., 64.
    #[arg(long, value_name = "B,...", default_value = "8", value_parser = values::beams,
          allow_hyphen_values = true)]
    beams: List<u32>,
    /// Print the rows (one per configuration and placement) as one pretty-printed JSON array.
    #[arg(long, conflicts_with = "json_lines")]
    json: bool,
    /// Print the rows as JSON lines.
    #[arg(long)]
    json_lines: bool,
    /// Run only the K-th of N contiguous slices of the configuration list (1 <= K <= N <= 4096)
    /// and print it as JSON for `mclsim merge` (needs --json or --json-lines).
    #[arg(long, value_name = "K/N", value_parser = shard::parse)]
    shard: Option<Shard>,
}

const STEP_NAMES: [&str; 5] = ["observation", "motion", "resampling", "pose", "total"];

fn cycles_of(m: &mclsim::profile::Measured) -> [f64; 5] {
    [m.steps[0], m.steps[1], m.steps[2], m.steps[3], m.total]
}

pub fn main(a: Args) -> Result<i32> {
    shard::check_output(a.shard, a.json || a.json_lines)?;
    let mut cases = vec![];
    for &Named(variant) in a.variant.iter() {
        for &Named(layout) in a.layout.iter() {
            for &b in a.beams.iter() {
                for &Named(obs_model) in a.obs_model.iter() {
                    for &particles in a.particles.iter() {
                        for &cores in a.cores.iter() {
                            cases.push(Case {
                                particles,
                                cores,
                                variant,
                                placement: ParticlePlacement::L1,
                                layout,
                                steps: a.steps,
                                beams: 2 * b,
                                obs_model,
                            });
                        }
                    }
                }
            }
        }
    }
    let cap = mclsim::mcl::capacity().map_err(|e| anyhow::anyhow!("{e}"))?;
    // A configuration no placement holds is refused before any run.
    for c in &cases {
        let (fits, refused) = mclsim::placement::candidates(c, &cap);
        if fits.is_empty() {
            anyhow::bail!(
                "{} {} particles fit no placement ({})",
                c.variant.name(),
                c.particles,
                refused
                    .iter()
                    .map(|(p, e)| format!("{}: {e}", placement_name(*p)))
                    .collect::<Vec<_>>()
                    .join("; ")
            );
        }
    }
    let total = cases.len();
    if let Some(s) = a.shard {
        cases = cases[s.range(total)].to_vec();
    }
    let studies: Vec<Study> = cases
        .par_iter()
        .map(|c| study(c, &cap).map_err(anyhow::Error::msg))
        .collect::<Result<_>>()?;
    if a.json || a.json_lines {
        let rows: Vec<_> = studies.iter().flat_map(rows).collect();
        shard::print("placement", a.shard, total, &rows, a.json_lines)?;
        return Ok(0);
    }
    for s in &studies {
        print_study(s);
    }
    println!(
        "The paper placed the particles in L1 up to 1,024 and in L2 above, without DMA; `profile --placement auto` takes each study's winner."
    );
    Ok(0)
}

/// The JSON rows of a study: one per placement, fitting or not.
fn rows(s: &Study) -> Vec<serde_json::Value> {
    let c = &s.case;
    let winner = s.winner().expect("a study has a candidate");
    let base = json!({"particles": c.particles, "cores": c.cores, "variant": c.variant.name(),
        "layout": c.layout.name(), "beams_per_sensor": c.beams / 2, "steps": c.steps,
        "obs_model": c.obs_model.name()});
    let mut out = vec![];
    for k in &s.candidates {
        let mut r = base.clone();
        let ns = |cy: f64| cy * cost_models::NS_PER_CYCLE / c.particles as f64;
        let cy = cycles_of(&k.measured);
        r["placement"] = json!(placement_name(k.placement));
        r["fits"] = json!(true);
        r["cycles"] = json!(STEP_NAMES
            .iter()
            .zip(cy)
            .map(|(n, v)| (n.to_string(), json!(v)))
            .collect::<serde_json::Map<_, _>>());
        r["ns_per_particle"] = json!(STEP_NAMES
            .iter()
            .zip(cy)
            .map(|(n, v)| (n.to_string(), json!(ns(v))))
            .collect::<serde_json::Map<_, _>>());
        let per = causes(k, c.steps);
        r["stalls_per_update"] = json!(CAUSES
            .iter()
            .zip(per)
            .map(|((n, _), v)| (n.to_string(), json!(v)))
            .collect::<serde_json::Map<_, _>>());
        r["l1_bytes"] = json!(k.fit.layout.l1_total);
        r["l2_bytes"] = json!(k.fit.layout.l2_total);
        r["map"] = json!(match k.fit.map_at {
            mailbox::MapPlacement::L1 => "L1",
            mailbox::MapPlacement::L2 => "L2",
        });
        r["winner"] = json!(k.placement == winner.placement);
        r["why"] = if k.placement == winner.placement {
            json!(null)
        } else {
            json!(why(winner, k, c.steps))
        };
        out.push(r);
    }
    for (p, reason) in &s.refused {
        let mut r = base.clone();
        r["placement"] = json!(placement_name(*p));
        r["fits"] = json!(false);
        r["reason"] = json!(reason);
        out.push(r);
    }
    out
}

fn print_study(s: &Study) {
    let c = &s.case;
    println!(
        "{} particles, {} cores, {}, {}, {} beams/sensor, {} updates{}: ns per particle at 400 MHz",
        c.particles,
        c.cores,
        c.variant.name(),
        c.layout.name(),
        c.beams / 2,
        c.steps,
        match c.obs_model {
            ObsModel::Gaussian => String::new(),
            m => format!(", {} observation model", m.name()),
        }
    );
    let mut head = format!("  {:<30}", "step");
    for k in &s.candidates {
        head.push_str(&format!(" {:>10}", placement_name(k.placement)));
    }
    println!("{head}");
    for (i, step) in STEP_NAMES.iter().enumerate() {
        let mut line = format!("  {step:<30}");
        for k in &s.candidates {
            let v = cycles_of(&k.measured)[i] * cost_models::NS_PER_CYCLE / c.particles as f64;
            line.push_str(&format!(" {v:>10.0}"));
        }
        println!("{line}");
    }
    for (n, (name, _)) in CAUSES.iter().enumerate() {
        let mut line = format!("  {:<30}", format!("{name} /upd"));
        for k in &s.candidates {
            line.push_str(&format!(" {:>10.0}", causes(k, c.steps)[n]));
        }
        println!("{line}");
    }
    for (label, get) in [
        (
            "L1 arena bytes",
            (|k: &mclsim::placement::Candidate| k.fit.layout.l1_total) as fn(&_) -> u32,
        ),
        ("L2 arena bytes", |k| k.fit.layout.l2_total),
    ] {
        let mut line = format!("  {label:<30}");
        for k in &s.candidates {
            line.push_str(&format!(" {:>10}", get(k)));
        }
        println!("{line}");
    }
    let w = s.winner().expect("a study has a candidate");
    println!("  winner: {}", placement_name(w.placement));
    for k in s.candidates.iter().filter(|k| k.placement != w.placement) {
        println!("    {}", why(w, k, c.steps));
    }
    for (p, reason) in &s.refused {
        println!("    {} does not fit: {reason}", placement_name(*p));
    }
}
