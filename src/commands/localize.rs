//! `mclsim localize`: global localization accuracy like the paper's section IV-B. For every
//! configuration (particle count x variant x sensor count) the kernels localize every sequence
//! with every seed natively (rayon, one run per thread), starting from particles uniform over
//! the free space; the table gives success rate, ATE after convergence (RMSE and mean, pooled
//! over successful runs) and mean time to convergence.
//!
//! sigma_obs: the paper's "sigma_obs = 2.0" has no unit. Read as metres the likelihood is nearly
//! flat (8 beams per sensor at r_max = 1.5 m from any wall keep e^-4.5 of a perfect particle's
//! weight): on the standard sequences no run converges and tracking from the true pose drifts
//! away, because the odometry noise (0.1 m per update) spreads the particles faster than so weak
//! a likelihood pulls them back. Read as cells (the EDT of the lineage's code is in cells),
//! 2 cells = 0.1 m: tracking is good, but the likelihood is so sharp that the first updates
//! collapse the particles onto the best early match, often in an artificial maze. The default is
//! 0.35 m (`--sigma-obs` sets any value), annealed (`--anneal 3,10`, `kernels::params::Anneal`):
//! the first update uses 3 x sigma_obs, about the beam end-point error of the best of 4,096
//! uniformly spread particles, and the factor returns linearly to 1 over 10 updates; `--anneal
//! 1,0` is the paper's fixed sigma. The sweeps are in the README.
//!
//! By default the six standard simulated sequences run in the maze map; `--map` with
//! `--sequence-dir` localizes recorded or user sequences (format: `scenario::sequence`) in a
//! user map; `--write-scenario DIR` writes the maze map (PGM + YAML) and the standard sequences.
//!
//! A run that could only report an empty 0 % is refused before any run, with one error line
//! naming the sequence: fewer than 2 frames (after `--max-seconds`, which must be positive),
//! no ground truth or none inside the map, or no filter update (the odometry never passes the
//! update gate); so are `--seeds 0` and a `--plots` path that is not a directory.

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use kernels::gate::UpdateGate;
use kernels::params::{Anneal, MclParams};
use kernels::particles::Pose;
use kernels::variant::Variant;
use mclsim::eval::metrics::{convergence_curve, evaluate, summarize, RunMetrics};
use mclsim::eval::plots;
use mclsim::eval::runner::{check_geometry, run, RunConfig, World, DEFAULT_SIGMA_OBS};
use mclsim::eval::scenarios::{standard_set, COUNT};
use mclsim::scenario::map_io::{read_map, write_map, Map};
use mclsim::scenario::maze::{real_only, world};
use mclsim::scenario::sequence::{self, Sequence};
use mclsim::scenario::show;
use rayon::prelude::*;
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Particle counts, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "64,256,1024,4096,16384")]
    particles: Vec<usize>,
    /// Variants, comma-separated (fp32, fp32qm, fp16qm).
    #[arg(long, value_delimiter = ',', default_value = "fp32,fp32qm,fp16qm")]
    variant: Vec<String>,
    /// Sensors: 1 (front) or 2 (front and rear); comma-separated for both.
    #[arg(long, value_delimiter = ',', default_value = "2")]
    sensors: Vec<u8>,
    /// Filter seeds per sequence.
    #[arg(long, default_value_t = 6)]
    seeds: u32,
    /// Standard sequences: `all` or comma-separated indices 0-5.
    #[arg(long, default_value = "all")]
    sequences: String,
    /// Use only the first SECONDS of each sequence.
    #[arg(long)]
    max_seconds: Option<f64>,
    /// sigma_obs of the beam end-point model, metres.
    #[arg(long, default_value_t = DEFAULT_SIGMA_OBS)]
    sigma_obs: f32,
    /// Beams per sensor (4, 8, 16, ..., 64).
    #[arg(long, default_value_t = 8)]
    beams: usize,
    /// sigma_obs annealing `FACTOR,UPDATES`: the first update uses FACTOR x sigma_obs, which
    /// returns linearly to sigma_obs over UPDATES updates; `1,0` is the paper's fixed sigma.
    #[arg(long, default_value = "3,10")]
    anneal: String,
    /// The simulated world: `maze` (the real maze and three artificial ones, 31.2 m^2) or
    /// `real` (the real maze only, 16 m^2).
    #[arg(long, default_value = "maze")]
    world: String,
    /// A map_server YAML map (with --sequence-dir) instead of the simulated maze.
    #[arg(long, requires = "sequence_dir")]
    map: Option<PathBuf>,
    /// Directory of sequence files (*.csv) to localize instead of the standard sequences.
    #[arg(long)]
    sequence_dir: Option<PathBuf>,
    /// Write the maze map and the standard sequences into DIR, then exit.
    #[arg(long)]
    write_scenario: Option<PathBuf>,
    /// Write the figures (SVG) into DIR.
    #[arg(long)]
    plots: Option<PathBuf>,
    /// native (the kernels on the host) or emu (the firmware on the emulator).
    #[arg(long, default_value = "native")]
    engine: String,
    /// Tracking instead of global localization: particles start around the first true pose.
    #[arg(long)]
    tracking: bool,
    /// Print JSON rows.
    #[arg(long)]
    json: bool,
}

/// (particles, variant, sensors, sequence index, seed), the run's metrics and its trace.
type RunResult = (
    (usize, Variant, u8, usize, u32),
    RunMetrics,
    mclsim::eval::runner::Trace,
);

/// One configuration's runs.
struct ConfigResult {
    particles: usize,
    variant: Variant,
    sensors: u8,
    runs: Vec<RunMetrics>,
}

fn parse_indices(s: &str) -> Result<Vec<usize>> {
    if s == "all" {
        return Ok((0..COUNT).collect());
    }
    s.split(',')
        .map(|x| match x.trim().parse::<usize>() {
            Ok(i) if i < COUNT => Ok(i),
            _ => bail!(
                "--sequences: {x:?} is not `all` or an index 0-{}",
                COUNT - 1
            ),
        })
        .collect()
}

pub fn main(a: Args) -> Result<i32> {
    let emu = match a.engine.as_str() {
        "native" => false,
        "emu" => true,
        e => bail!("--engine {e:?}: expected native or emu"),
    };
    let variants: Vec<Variant> = a
        .variant
        .iter()
        .map(|v| {
            Variant::from_name(v)
                .ok_or_else(|| anyhow::anyhow!("--variant {v:?}: expected fp32, fp32qm or fp16qm"))
        })
        .collect::<Result<_>>()?;
    if let Some(&s) = a.sensors.iter().find(|&&s| s != 1 && s != 2) {
        bail!("--sensors {s}: expected 1 or 2");
    }
    if let Some(&p) = a.particles.iter().find(|&&p| p == 0 || p > 1 << 20) {
        bail!("--particles {p}: expected 1 to 1048576");
    }
    if kernels::tof::ZoneSelection::middle(a.beams).is_none() {
        bail!("--beams {}: expected 4, 8, 16, 24, ..., 64", a.beams);
    }
    let anneal = parse_anneal(&a.anneal)?;
    if !(a.sigma_obs > 0.0 && a.sigma_obs.is_finite()) {
        bail!("--sigma-obs must be positive");
    }
    if let Some(m) = a.max_seconds.filter(|m| !(*m > 0.0 && m.is_finite())) {
        bail!("--max-seconds {m}: expected a positive number of seconds");
    }
    if a.seeds == 0 {
        bail!("--seeds 0: expected at least 1 seed per sequence");
    }
    let map = match &a.map {
        Some(p) => read_map(p)?,
        None => match a.world.as_str() {
            "maze" => world(),
            "real" => real_only(),
            w => bail!("--world {w:?}: expected maze or real"),
        },
    };
    // The sequences and, for messages, where each comes from.
    let (mut seqs, sources): (Vec<Sequence>, Vec<String>) = match &a.sequence_dir {
        Some(d) => {
            let mut files: Vec<_> = std::fs::read_dir(d)
                .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", d.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "csv"))
                .collect();
            files.sort();
            if files.is_empty() {
                bail!("{}: no *.csv sequence files", d.display());
            }
            let seqs = files
                .iter()
                .map(|f| sequence::read(f))
                .collect::<Result<_>>()?;
            (
                seqs,
                files.iter().map(|f| f.display().to_string()).collect(),
            )
        }
        None => {
            let seqs = standard_set(&map, &parse_indices(&a.sequences)?);
            let names = seqs
                .iter()
                .map(|s| format!("standard sequence {}", s.name))
                .collect();
            (seqs, names)
        }
    };
    if let Some(dir) = &a.write_scenario {
        write_map(&map, dir, "maze")?;
        for s in &seqs {
            sequence::write(s, &dir.join(format!("{}.csv", s.name)))?;
        }
        eprintln!(
            "wrote {}/maze.yaml and {} sequences",
            dir.display(),
            seqs.len()
        );
        return Ok(0);
    }
    if let Some(m) = a.max_seconds {
        seqs = seqs.iter().map(|s| s.truncated(m)).collect();
    }
    let params = MclParams {
        sigma_obs: a.sigma_obs,
        anneal,
        ..MclParams::default()
    };
    check_geometry(&map.geometry, params.r_max)?;
    check_sequences(&a, &seqs, &sources, !emu, &map, &params)?;
    // The figures' directory, before the runs (it would fail only after them).
    if let Some(dir) = a.plots.as_ref().filter(|_| !emu) {
        if dir.exists() && !dir.is_dir() {
            bail!("--plots {}: exists and is not a directory", dir.display());
        }
        std::fs::create_dir_all(dir)
            .with_context(|| format!("--plots: cannot create {}", dir.display()))?;
    }
    let world = World::new(map, params.r_max)?;
    if emu {
        return emu_check(&a, &world, &seqs, &variants, params);
    }
    let mut jobs = vec![];
    // Every list is non-empty (clap and the checks above), so there is at least one run.
    for &p in &a.particles {
        for &v in &variants {
            for &s in &a.sensors {
                for (qi, _) in seqs.iter().enumerate() {
                    for seed in 0..a.seeds {
                        jobs.push((p, v, s, qi, seed));
                    }
                }
            }
        }
    }
    if jobs.is_empty() {
        bail!("no runs to make");
    }
    // Largest runs first so the pool stays busy at the end.
    jobs.sort_by_key(|j| std::cmp::Reverse(j.0));
    let bar = ProgressBar::new(jobs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs {elapsed}/{eta}").unwrap(),
    );
    let start = std::time::Instant::now();
    let results: Vec<RunResult> = jobs
        .par_iter()
        .map(|&(p, v, s, qi, seed)| {
            let cfg = RunConfig {
                particles: p,
                variant: v,
                sensors: s,
                seed: seed + 1,
                params,
                beams_per_sensor: a.beams,
                tracking: a.tracking,
            };
            let trace = run(&world, &seqs[qi], &cfg);
            let m = evaluate(&trace.t, &trace.errors(&seqs[qi]));
            bar.inc(1);
            ((p, v, s, qi, seed), m, trace)
        })
        .collect();
    bar.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();
    let mut configs: Vec<ConfigResult> = vec![];
    for &p in &a.particles {
        for &v in &variants {
            for &s in &a.sensors {
                let runs = results
                    .iter()
                    .filter(|r| r.0 .0 == p && r.0 .1 == v && r.0 .2 == s)
                    .map(|r| r.1.clone())
                    .collect();
                configs.push(ConfigResult {
                    particles: p,
                    variant: v,
                    sensors: s,
                    runs,
                });
            }
        }
    }
    let num = |x: f64| if x.is_finite() { json!(x) } else { json!(null) };
    if a.json {
        let rows: Vec<_> = configs
            .iter()
            .map(|c| {
                let s = summarize(&c.runs);
                json!({"particles": c.particles, "variant": c.variant.name(), "sensors": c.sensors,
                       "runs": s.runs, "success_rate": s.success_rate, "ate_rmse_m": num(s.ate_rmse),
                       "ate_mean_m": num(s.ate_mean), "convergence_s": num(s.convergence_s)})
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        println!(
            "global localization: {} sequences x {} seeds, sigma_obs {} m (annealed {} over {} updates), {} beams/sensor, native kernels ({:.1} s)",
            seqs.len(), a.seeds, a.sigma_obs, anneal.factor, anneal.updates, a.beams, elapsed
        );
        println!(
            "particles  variant  sensors  runs  success  ATE_rmse_m  ATE_mean_m  convergence_s"
        );
        for c in &configs {
            let s = summarize(&c.runs);
            println!(
                "{:9}  {:7}  {:7}  {:4}  {:6.1}%  {:10.3}  {:10.3}  {:13.1}",
                c.particles,
                c.variant.name(),
                c.sensors,
                s.runs,
                100.0 * s.success_rate,
                s.ate_rmse,
                s.ate_mean,
                s.convergence_s
            );
        }
    }
    if let Some(dir) = &a.plots {
        let rows: Vec<plots::Row> = configs
            .iter()
            .map(|c| {
                let times: Vec<f64> = (0..=60).map(|k| k as f64).collect();
                plots::Row {
                    particles: c.particles,
                    variant: c.variant.name().to_string(),
                    sensors: c.sensors,
                    summary: summarize(&c.runs),
                    curve: times
                        .iter()
                        .copied()
                        .zip(convergence_curve(&c.runs, &times))
                        .collect(),
                }
            })
            .collect();
        plots::accuracy_figures(dir, &rows)
            .with_context(|| format!("cannot write the figures into {}", dir.display()))?;
        // Fig. 1: the first run of the largest configuration with the most sensors.
        if let Some(r) = results
            .iter()
            .filter(|r| r.0 .3 == 0 && r.0 .4 == 0)
            .max_by_key(|r| (r.0 .2, r.0 .0))
        {
            let path = dir.join("trajectory.svg");
            plots::trajectory_figure(&path, &world.map, &seqs[0], &r.2)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        eprintln!("wrote figures into {}", dir.display());
    }
    Ok(0)
}

/// `--engine emu`: the first selected sequence (its first `--max-seconds`, 10 s by default) with
/// the first particle count, every variant and sensor count, on the emulated cluster (8 workers),
/// checked bit for bit against the native run.
fn emu_check(
    a: &Args,
    world: &World,
    seqs: &[Sequence],
    variants: &[Variant],
    params: MclParams,
) -> Result<i32> {
    let seq = seqs.first().ok_or_else(|| anyhow::anyhow!("no sequence"))?;
    let seq = if a.max_seconds.is_none() {
        seq.truncated(10.0)
    } else {
        seq.clone()
    };
    let particles = a.particles[0];
    for &v in variants {
        for &s in &a.sensors {
            let cfg = RunConfig {
                particles,
                variant: v,
                sensors: s,
                seed: 1,
                params,
                beams_per_sensor: a.beams,
                tracking: a.tracking,
            };
            let r = mclsim::eval::emu_check::check(world, &seq, &cfg)
                .map_err(|e| anyhow::anyhow!("{} {s} sensor(s): {e}", v.name()))?;
            println!(
                "{} {} sensor(s) {} particles, {} updates of {} ({:.1} s): emulated = native bit for bit ({} cluster cycles)",
                v.name(),
                s,
                r.particles,
                r.updates,
                seq.name,
                seq.duration(),
                r.cycles
            );
        }
    }
    Ok(0)
}

/// What a sequence (after `--max-seconds`) needs: 2 frames to run on; to be scored natively
/// (`score`), ground truth in some frame, some of it inside the map, and a filter update (the
/// odometry passing the update gate); `--tracking`, ground truth in the first frame. `sources`
/// name the sequences.
fn check_sequences(
    a: &Args,
    seqs: &[Sequence],
    sources: &[String],
    score: bool,
    map: &Map,
    params: &MclParams,
) -> Result<()> {
    for (s, src) in seqs.iter().zip(sources) {
        let n = s.frames.len();
        if n < 2 {
            match a.max_seconds {
                Some(m) => bail!(
                    "{src}: {n} frame(s) in the first {m} s (--max-seconds): a run needs at least 2"
                ),
                None => bail!("{src}: {n} frame(s): a run needs at least 2"),
            }
        }
        if a.tracking && s.frames[0].truth.is_none() {
            bail!("{src}: --tracking starts around the first frame's ground truth, which is empty");
        }
        if !score {
            continue;
        }
        let truth: Vec<Pose> = s.frames.iter().filter_map(|f| f.truth).collect();
        if truth.is_empty() {
            bail!(
                "{src}: no ground truth (gt_x, gt_y, gt_yaw are empty in every frame): nothing to score the localization against (--engine emu needs none)"
            );
        }
        let g = map.geometry;
        if truth.iter().all(|p| g.cell_of(p.x, p.y).is_none()) {
            bail!(
                "{src}: no ground-truth pose lies inside the map ({} x {} cells of {} m from ({}, {})): are the map and the sequence in the same frame?",
                g.width,
                g.height,
                show(g.resolution),
                show(g.origin_x),
                show(g.origin_y)
            );
        }
        let mut gate = UpdateGate::from_params(s.frames[0].odom, params);
        if !s.frames[1..].iter().any(|f| gate.check(f.odom).is_some()) {
            bail!(
                "{src}: no filter update in {n} frames ({:.1} s): the odometry never moves more than {} m or turns more than {} rad from its first pose (the update gate)",
                s.duration(),
                params.d_xy,
                params.d_theta
            );
        }
    }
    Ok(())
}

/// `FACTOR,UPDATES` of `--anneal`.
fn parse_anneal(s: &str) -> Result<Anneal> {
    let bad = || {
        anyhow::anyhow!(
            "--anneal {s:?}: expected FACTOR,UPDATES with FACTOR >= 1 (e.g. 3,10; 1,0 = off)"
        )
    };
    let (f, u) = s.split_once(',').ok_or_else(bad)?;
    let factor: f32 = f.trim().parse().map_err(|_| bad())?;
    let updates: u32 = u.trim().parse().map_err(|_| bad())?;
    if !(factor >= 1.0 && factor.is_finite()) {
        return Err(bad());
    }
    Ok(Anneal { factor, updates })
}
