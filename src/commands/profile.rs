//! `mclsim profile`: the paper's Table I on the emulated cluster. Runs K MCL updates of the
//! built-in scenario (`mclsim::profile`) for each particle count and core count, in parallel on
//! the host (rayon, progress on stderr), and prints ns per particle at 400 MHz for observation,
//! motion, resampling and pose, 1 core / 8 cores, the total update, the per-step and total
//! speedups, and beside each figure the paper's Table I value and the ratio. `--isa corev,gap9`
//! runs each configuration with the firmware built for each instruction set (one table per ISA;
//! `gap9`: floats in the integer registers, `mclsim::firmware`).

use super::shard::{self, Shard};
use super::values::{self, List, Named, Placement};
use anyhow::{bail, Result};
use emulator::isa::profile::Isa;
use indicatif::{ProgressBar, ProgressStyle};
use kernels::params::ObsModel;
use kernels::variant::Variant;
use mailbox::plan::Capacity;
use mailbox::{ParticleLayout, ParticlePlacement};
use mclsim::paper;
use mclsim::profile::{measure_observed, measure_on, placement_name, Case, Measured};
use rayon::prelude::*;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    /// Particle counts: a list, each a multiple of 8 from 8 to 1048576 (and what fits the
    /// placement's memory).
    #[arg(long, value_name = "N,...", default_value = "64,256,1024,4096,16384",
          value_parser = values::particles, allow_hyphen_values = true)]
    particles: List<u32>,
    /// Worker core counts: a list, each 1 to 8 (the cluster controller, core 8, is not counted).
    #[arg(long, value_name = "N,...", default_value = "1,8", value_parser = values::workers,
          allow_hyphen_values = true)]
    cores: List<u32>,
    /// Precision variants: a list of fp32, fp32qm, fp16qm (one table per variant, placement and
    /// layout).
    #[arg(long, value_name = "V,...", default_value = "fp32", value_parser = values::variants,
          allow_hyphen_values = true)]
    variant: List<Named<Variant>>,
    /// Where the particles live: a list of paper (L1 up to 1,024 particles, L2 above, as the
    /// paper), auto (the fastest placement that fits, measured: each configuration runs in every
    /// placement that fits, as `mclsim placement` does, and keeps the winner), l1, l2, dma (L2,
    /// streamed through L1 by double-buffered DMA).
    #[arg(long, value_name = "P,...", default_value = "paper", value_parser = values::placements,
          allow_hyphen_values = true)]
    placement: List<Placement>,
    /// Particle layouts: a list of aos (array of structures, the firmware's default: the faster)
    /// and soa (structure of arrays).
    #[arg(long, value_name = "L,...", default_value = "aos", value_parser = values::layouts,
          allow_hyphen_values = true)]
    layout: List<Named<ParticleLayout>>,
    /// Observation models: a list of gaussian (the beam end-point model of Eq. 1, the paper's)
    /// and robust (Eq. 1 mixed with a uniform term for wrong-target readings, tabulated per
    /// sigma: `kernels::robust`); one table per model.
    #[arg(long, value_name = "MODEL,...", default_value = "gaussian",
          value_parser = values::obs_models, allow_hyphen_values = true)]
    obs_model: List<Named<ObsModel>>,
    /// MCL updates to run, 1 to 64 (the figures are averages per update).
    #[arg(long, value_name = "K", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    steps: u32,
    /// Beams per sensor: a list of 4, 8, 16, 24, ..., 64; the scenario has both sensors, so an
    /// update has twice as many (the paper's Table I is consistent with 8 and with 16 per sensor).
    #[arg(long, value_name = "B,...", default_value = "8", value_parser = values::beams,
          allow_hyphen_values = true)]
    beams: List<u32>,
    /// Instruction sets: a list; each configuration runs the firmware built for each (one table
    /// per instruction set).
    #[arg(long, value_name = "ISA,...", default_value = "corev", value_parser = values::isas,
          allow_hyphen_values = true,
          help = format!("Instruction sets: a list of {}; each configuration runs the firmware \
                          built for each (one table per instruction set)", values::rule::ISAS))]
    isa: List<Isa>,
    /// Print the rows as one pretty-printed JSON array (see the README for the fields).
    #[arg(long, conflicts_with = "json_lines")]
    json: bool,
    /// Print the rows as JSON lines: one compact object per line, for jq or pandas.
    #[arg(long)]
    json_lines: bool,
    #[command(flatten)]
    observe: super::observe::Args,
    /// Run only the K-th of N contiguous slices of the configuration list (1 <= K <= N <= 4096)
    /// and print it as JSON for `mclsim merge` (needs --json or --json-lines).
    #[arg(long, value_name = "K/N", value_parser = shard::parse)]
    shard: Option<Shard>,
}

/// The placement `p` resolves to for `particles` (`auto` is resolved by measuring; its case
/// starts as L1).
fn placement_for(p: Placement, particles: u32) -> ParticlePlacement {
    match p {
        Placement::Paper if particles <= 1024 => ParticlePlacement::L1,
        Placement::Paper | Placement::L2 => ParticlePlacement::L2,
        Placement::Auto => ParticlePlacement::L1,
        Placement::L1 => ParticlePlacement::L1,
        Placement::Dma => ParticlePlacement::L2Streamed,
    }
}

/// One table of the report: the configurations of one instruction set, variant, requested
/// placement, layout and beam count.
#[derive(Clone, Copy, PartialEq)]
struct Group {
    isa: Isa,
    variant: Variant,
    placement: Placement,
    layout: ParticleLayout,
    beams_per_sensor: u32,
    obs_model: ObsModel,
}

pub fn main(a: Args) -> Result<i32> {
    shard::check_output(a.shard, a.json || a.json_lines)?;
    let mut groups = Vec::new();
    for &Named(variant) in a.variant.iter() {
        for &placement in a.placement.iter() {
            for &Named(layout) in a.layout.iter() {
                for &beams_per_sensor in a.beams.iter() {
                    for &isa in a.isa.iter() {
                        for &Named(obs_model) in a.obs_model.iter() {
                            groups.push(Group {
                                isa,
                                variant,
                                placement,
                                layout,
                                beams_per_sensor,
                                obs_model,
                            });
                        }
                    }
                }
            }
        }
    }
    // (group index, case)
    let mut cases = Vec::new();
    for (g, group) in groups.iter().enumerate() {
        for &particles in a.particles.iter() {
            for &cores in a.cores.iter() {
                cases.push((
                    g,
                    Case {
                        particles,
                        cores,
                        variant: group.variant,
                        placement: placement_for(group.placement, particles),
                        layout: group.layout,
                        steps: a.steps,
                        beams: 2 * group.beams_per_sensor,
                        obs_model: group.obs_model,
                    },
                ));
            }
        }
    }
    // Refuse impossible configurations before running anything.
    let caps = a
        .isa
        .iter()
        .map(|&isa| mclsim::mcl::capacity_for(isa).map(|c| (isa, c)))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let cap_of = |isa: Isa| caps.iter().find(|c| c.0 == isa).expect("a listed isa").1;
    for (g, c) in &cases {
        let cap = cap_of(groups[*g].isa);
        if groups[*g].placement == Placement::Auto {
            let (fits, refused) = mclsim::placement::candidates(c, &cap);
            if fits.is_empty() {
                bail!(
                    "{} {} particles fit no placement (auto): {}",
                    c.variant.name(),
                    c.particles,
                    refused
                        .iter()
                        .map(|r| r.1.clone())
                        .collect::<Vec<_>>()
                        .join("; ")
                );
            }
        } else {
            mclsim::profile::check(c, &cap).map_err(anyhow::Error::msg)?;
        }
    }
    // Every shard checks the whole sweep above, and runs its slice.
    let total = cases.len();
    a.observe.check(total)?;
    if let Some(s) = a.shard {
        cases = cases[s.range(total)].to_vec();
    }
    let bar = ProgressBar::new(cases.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("profiling {bar:30} {pos}/{len} configurations {elapsed}")
            .expect("valid template"),
    );
    let start = std::time::Instant::now();
    let results: Vec<(usize, Case, Measured, Watched)> = cases
        .par_iter()
        .map(|(g, c)| {
            let isa = groups[*g].isa;
            let fail = |e: String| {
                anyhow::anyhow!(
                    "{} particles on {} cores ({isa}): {e}",
                    c.particles,
                    c.cores
                )
            };
            let watched = a.observe.any();
            let name = |case: &Case| config_name(&groups[*g], case);
            let m = if groups[*g].placement == Placement::Auto {
                // Watched: the winner once more, with the observers.
                auto(c, &cap_of(isa), isa).map_err(fail).and_then(|(w, m)| {
                    let mut json = None;
                    if watched {
                        json = watch(&a.observe, &w, isa, &name(&w), total > 1)
                            .map_err(|e| fail(e.to_string()))?
                            .1;
                    }
                    Ok((w, m, json))
                })
            } else if watched {
                watch(&a.observe, c, isa, &name(c), total > 1)
                    .map_err(|e| fail(e.to_string()))
                    .map(|(m, json)| (*c, m, json))
            } else {
                measure_on(c, isa)
                    .map_err(|e| fail(e.to_string()))
                    .map(|m| (*c, m, None))
            };
            bar.inc(1);
            m.map(|(c, m, json)| (*g, c, m, json))
        })
        .collect::<Result<_>>()?;
    // The observers' JSON (the profile by function) goes into each configuration's total row.
    let (results, watched): (Vec<(usize, Case, Measured)>, Vec<_>) = results
        .into_iter()
        .map(|(g, c, m, json)| ((g, c, m), json))
        .unzip();
    bar.finish_and_clear();
    let host = start.elapsed().as_secs_f64();
    let ns = |cycles: f64, c: &Case| cycles * cost_models::NS_PER_CYCLE / c.particles as f64;
    if a.json || a.json_lines {
        let mut rows = Vec::new();
        for ((g, c, m), watched) in results.iter().zip(&watched) {
            let names = paper::STEPS.iter().chain(["total"].iter());
            let cycles = [m.steps[0], m.steps[1], m.steps[2], m.steps[3], m.total];
            for (k, (step, &cy)) in names.zip(cycles.iter()).enumerate() {
                let paper = if k < 4 {
                    paper::table_i(k, c.particles, c.cores)
                } else {
                    paper::table_i_total(c.particles, c.cores)
                };
                let mut row = json!({
                    "isa": groups[*g].isa.name(), "particles": c.particles, "cores": c.cores, "variant": c.variant.name(),
                    "placement": placement_name(c.placement), "layout": c.layout.name(),
                    "beams_per_sensor": c.beams / 2, "beams": c.beams, "obs_model": c.obs_model.name(), "step": step,
                    "cycles": cy, "ns_per_particle": ns(cy, c), "paper_ns_per_particle": paper,
                });
                if let (4, Some((key, value))) = (k, watched) {
                    row[*key] = value.clone();
                }
                rows.push(row);
            }
        }
        shard::print("profile", a.shard, total, &rows, a.json_lines)?;
        return Ok(0);
    }
    for (g, group) in groups.iter().enumerate() {
        let of_group: Vec<(Case, Measured)> = results
            .iter()
            .filter(|r| r.0 == g)
            .map(|r| (r.1, r.2))
            .collect();
        print_table(&a, group, &of_group, ns);
        print_stalls(&of_group);
    }
    let instructions: u64 = results.iter().map(|(_, _, m)| m.instructions).sum();
    println!(
        "host: {:.1} s for {} configurations ({:.0} million emulated instructions)",
        host,
        results.len(),
        instructions as f64 / 1e6
    );
    Ok(0)
}

/// A file name stem for a configuration (the watching options' outputs on a sweep).
fn config_name(g: &Group, c: &Case) -> String {
    format!(
        "{}-{}-{}p-{}c-{}-{}-{}b-{}",
        g.isa.name(),
        c.variant.name(),
        c.particles,
        c.cores,
        placement_name(c.placement),
        c.layout.name(),
        c.beams / 2,
        c.obs_model.name()
    )
}

/// What the observers of a run add to its `--json` row: (field, value).
type Watched = Option<(&'static str, serde_json::Value)>;

/// Run `c` on `isa` with the observers `args` asks for, write their outputs (to files named
/// `name` when `several` configurations run: see `observe::Watch::write`) and return the
/// figures (those of the run unwatched) and what the observers add to `--json`.
fn watch(
    args: &super::observe::Args,
    c: &Case,
    isa: Isa,
    name: &str,
    several: bool,
) -> Result<(Measured, Watched)> {
    let subject = super::observe::Subject {
        elf: mclsim::firmware::elf(isa),
        isa,
        clock_hz: cost_models::CLOCK_HZ,
        label: name,
    };
    let mut w = super::observe::Watch::new(args, &subject)?;
    let m = {
        let mut fan = emulator::observe::Fanout::default();
        w.attach(&mut fan);
        measure_observed(c, isa, Some(&mut fan)).map_err(|e| anyhow::anyhow!("{e}"))?
    };
    let json = w.json(args);
    w.write(args, several.then_some(name))?;
    Ok((m, json))
}

/// `--placement auto` on `isa`: the fastest placement that fits, measured (the corev firmware:
/// `mclsim::placement::study`, the study `mclsim placement` prints; another ISA: the same
/// candidates and rule, fewest cycles per update with ties to the first of l1, l2, dma).
fn auto(c: &Case, cap: &Capacity, isa: Isa) -> Result<(Case, Measured), String> {
    let winner = |placement, measured| (Case { placement, ..*c }, measured);
    if isa == Isa::Corev {
        let s = mclsim::placement::study(c, cap)?;
        let w = s.winner().expect("a study has a candidate");
        return Ok(winner(w.placement, w.measured));
    }
    let mut best: Option<(Case, Measured)> = None;
    for (placement, _) in mclsim::placement::candidates(c, cap).0 {
        let m = measure_on(&Case { placement, ..*c }, isa).map_err(|e| e.to_string())?;
        if best.as_ref().is_none_or(|b| m.total < b.1.total) {
            best = Some(winner(placement, m));
        }
    }
    best.ok_or_else(|| {
        format!(
            "{} {} particles fit no placement",
            c.variant.name(),
            c.particles
        )
    })
}

fn print_table(
    a: &Args,
    group: &Group,
    results: &[(Case, Measured)],
    ns: impl Fn(f64, &Case) -> f64,
) {
    let find = |p: u32, c: u32| {
        results
            .iter()
            .find(|(k, _)| k.particles == p && k.cores == c)
    };
    // The default ISA keeps the title it always had; another names its firmware build.
    let isa = match group.isa {
        Isa::Corev => String::new(),
        isa => format!(", isa {isa}"),
    };
    println!(
        "ns per particle at 400 MHz{isa}, variant {}{}, placement {}, layout {}, {} beams per sensor \
         ({} per update), {} updates; each cell: emulated (paper Table I, ratio emulated/paper)",
        group.variant.name(),
        match group.obs_model {
            ObsModel::Gaussian => "",
            ObsModel::Robust(_) => ", robust observation model",
        },
        group.placement,
        group.layout.name(),
        group.beams_per_sensor,
        2 * group.beams_per_sensor,
        a.steps
    );
    let mut head = format!("{:<20}", "step");
    for &p in a.particles.iter() {
        let pl = results
            .iter()
            .find(|(k, _)| k.particles == p)
            .map_or("", |(k, _)| placement_name(k.placement));
        head.push_str(&format!(" | {:^30}", format!("{p} particles ({pl})")));
    }
    println!("{head}");
    for cores in a.cores.iter() {
        for (k, step) in paper::STEPS.iter().chain(["total"].iter()).enumerate() {
            let mut line = format!("{:<20}", format!("{step} {cores}c"));
            for &p in a.particles.iter() {
                let cell = find(p, *cores).map(|(c, m)| {
                    let cy = if k < 4 { m.steps[k] } else { m.total };
                    let v = ns(cy, c);
                    let paper = if k < 4 {
                        paper::table_i(k, p, *cores)
                    } else {
                        paper::table_i_total(p, *cores)
                    };
                    match paper {
                        Some(pp) => format!("{v:8.0} ({pp:5.0}, {:4.2})", v / pp),
                        None => format!("{v:8.0}"),
                    }
                });
                line.push_str(&format!(" | {:>30}", cell.unwrap_or_default()));
            }
            println!("{line}");
        }
    }
    if a.cores.contains(&1) {
        for &many in a.cores.iter().filter(|&&c| c > 1) {
            for (k, step) in paper::STEPS.iter().chain(["total"].iter()).enumerate() {
                let mut line = format!("{:<20}", format!("speedup {step}"));
                for &p in a.particles.iter() {
                    let s = match (find(p, 1), find(p, many)) {
                        (Some((_, one)), Some((_, m))) => {
                            let (x, y) = if k < 4 {
                                (one.steps[k], m.steps[k])
                            } else {
                                (one.total, m.total)
                            };
                            let paper = if k < 4 {
                                paper::table_i(k, p, 1).zip(paper::table_i(k, p, many))
                            } else {
                                paper::table_i_total(p, 1).zip(paper::table_i_total(p, many))
                            };
                            match paper {
                                Some((a1, a8)) => {
                                    format!("{:6.2}x (paper {:4.2}x)", x / y, a1 / a8)
                                }
                                None => format!("{:6.2}x", x / y),
                            }
                        }
                        _ => String::new(),
                    };
                    line.push_str(&format!(" | {s:>30}"));
                }
                println!("{line} ({many} cores)");
            }
        }
    }
}

/// Where the cycles of each step go, for the largest configuration on the most cores: the stall
/// counters of the step's slowest worker as a share of its cycles.
fn print_stalls(results: &[(Case, Measured)]) {
    let Some((c, m)) = results.iter().max_by_key(|(c, _)| (c.cores, c.particles)) else {
        return;
    };
    println!(
        "where the cycles go ({} particles, {} cores, slowest worker; % of the step's cycles):",
        c.particles, c.cores
    );
    println!(
        "{:<12} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}",
        "step", "IPC", "load-use", "tcdm", "fpu-wait", "fpu-dep", "l2-wait", "icache", "barrier"
    );
    for (step, k) in paper::STEPS.iter().zip(&m.counters) {
        let pct = |v: u64| 100.0 * v as f64 / k.cycles.max(1) as f64;
        println!(
            "{:<12} {:>8.2} {:>8.1}% {:>8.1}% {:>8.1}% {:>8.1}% {:>8.1}% {:>8.1}% {:>8.1}%",
            step,
            k.instructions as f64 / k.cycles.max(1) as f64,
            pct(k.load_stall),
            pct(k.tcdm_contention),
            pct(k.fpu_contention),
            pct(k.fpu_stall),
            pct(k.l2_wait),
            pct(k.icache_stall),
            pct(k.sleep),
        );
    }
}
