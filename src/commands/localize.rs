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
//! 0.35 m with the Gaussian model and 0.25 m with the robust one, whose bounded cost per beam
//! affords the sharper term (`eval::runner::DEFAULT_SIGMA_OBS_ROBUST`; `--sigma-obs` sets any
//! value), annealed (`--anneal 3,10`, `kernels::params::Anneal`):
//! the first update uses 3 x sigma_obs, about the beam end-point error of the best of 4,096
//! uniformly spread particles, and the factor returns linearly to 1 over 10 updates; `--anneal
//! 1,0` is the paper's fixed sigma. The sweeps are in the README.
//!
//! By default the six standard simulated sequences run in the maze map, simulated with the
//! built-in sensor model (`data/sensor_model.toml`) or `--sensor-model`, and the stress overrides
//! `--tof-outliers`, `--yaw-drift`, `--odom-scale-error`, `--tof-dropout` applied to it
//! (`scenario::sensor_model`; refused with `--sequence-dir`, whose recorded sequences bring their
//! own sensor); `--map` with
//! `--sequence-dir` localizes recorded or user sequences (format: `scenario::sequence`) in a
//! user map; `--write-scenario DIR` writes the maze map (PGM + YAML) and the standard sequences.
//!
//! A run that could only report an empty 0 % is refused before any run, with one error line
//! naming the sequence: fewer than 2 frames (after `--max-seconds`, which must be positive),
//! no ground truth or none inside the map, or no filter update (the odometry never passes the
//! update gate); so are `--seeds 0` and a `--plots` path that is not a directory.

mod kidnap;
mod stress;
mod sweep;

use super::shard::{self, Shard};
use super::values::{self, List, Named};
use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use kernels::gate::UpdateGate;
use kernels::params::{Anneal, MclParams};
use kernels::particles::Pose;
use kernels::variant::Variant;
use mclsim::eval::metrics::{convergence_curve, evaluate, summarize, RunMetrics};
use mclsim::eval::plots;
use mclsim::eval::runner::{check_geometry, default_sigma_obs, run, RunConfig, World};
use mclsim::eval::scenarios::standard_set_with;
use mclsim::scenario::map_io::{read_map, write_map, Map};
use mclsim::scenario::maze::{real_only, world};
use mclsim::scenario::sensor_model::{Overrides, SensorModel};
use mclsim::scenario::sequence::{self, Sequence};
use mclsim::scenario::show;
use rayon::prelude::*;
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Particle counts: a list, each a multiple of 8 from 8 to 1048576.
    #[arg(long, value_name = "N,...", default_value = "64,256,1024,4096,16384",
          value_parser = values::particles, allow_hyphen_values = true)]
    particles: List<u32>,
    /// Precision variants: a list of fp32, fp32qm, fp16qm.
    #[arg(long, value_name = "V,...", default_value = "fp32,fp32qm,fp16qm",
          value_parser = values::variants, allow_hyphen_values = true)]
    variant: List<Named<Variant>>,
    /// Sensor counts: a list of 1 (front) and 2 (front and rear).
    #[arg(long, value_name = "S,...", default_value = "2", value_parser = values::sensors,
          allow_hyphen_values = true)]
    sensors: List<u8>,
    /// Filter seeds: a list of seeds 1 to 1000000, ranges A-B allowed; every sequence runs once
    /// with each.
    #[arg(long, value_name = "SEED,...", default_value = "1-6", value_parser = values::seeds,
          allow_hyphen_values = true)]
    seeds: List<u32>,
    /// Standard sequences: `all` or a list of indices 0 to 5 (not with --sequence-dir).
    #[arg(long, value_name = "all|I,...", default_value = "all",
          value_parser = values::sequences, allow_hyphen_values = true,
          conflicts_with = "sequence_dir")]
    sequences: List<usize>,
    /// Use only the first SECONDS of each sequence (positive).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    max_seconds: Option<f64>,
    /// sigma_obs of the observation model, metres (positive); by default 0.35 with --obs-model
    /// gaussian and 0.25 with robust (--stress: each model's own, unless given)
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    sigma_obs: Option<f32>,
    /// Beams per sensor: a list of 4, 8, 16, 24, ..., 64 (4: every other zone of the middle row;
    /// 8 to 64: that many middle rows of the 8x8 zones).
    #[arg(long, value_name = "B,...", default_value = "8", value_parser = values::beams,
          allow_hyphen_values = true)]
    beams: List<u32>,
    /// sigma_obs annealing `FACTOR,UPDATES` (a pair, not a list): the first update uses FACTOR
    /// (>= 1) x sigma_obs, which returns linearly to sigma_obs over UPDATES updates; `1,0` is
    /// the paper's fixed sigma.
    #[arg(long, value_name = "FACTOR,UPDATES", default_value = "3,10")]
    anneal: String,
    /// Observation model: gaussian (the beam end-point model of Eq. 1, the paper's) or robust
    /// (Eq. 1 mixed with a uniform term for wrong-target readings: z_hit 0.2, z_rand 0.8 over
    /// 4 m, as AMCL's laser_z_hit/laser_z_rand); on the host and with --engine emu alike.
    #[arg(long, value_name = "MODEL", default_value = "gaussian", value_parser = values::obs_model)]
    obs_model: Named<kernels::params::ObsModel>,
    /// Recovery from a wrong convergence or a kidnapping: off or SLOW,FAST (a pair, not a list):
    /// augmented MCL with 0 < SLOW < FAST <= 1 (AMCL's recovery_alpha_slow, recovery_alpha_fast;
    /// e.g. 0.001,0.1): random free-space particles when the short-term mean likelihood falls
    /// below the long-term one; off during the annealed updates.
    #[arg(long, value_name = "off|SLOW,FAST", default_value = "off", value_parser = values::recovery)]
    recovery: kernels::params::Recovery,
    /// The simulated world: `maze` (the real maze and three artificial ones, 31.2 m^2) or
    /// `real` (the real maze only, 16 m^2); not with --map.
    #[arg(
        long,
        value_name = "WORLD",
        default_value = "maze",
        conflicts_with = "map"
    )]
    world: String,
    /// A map_server YAML map to localize in instead of the simulated world; goes with
    /// --sequence-dir (the sequences must be in the map's frame).
    #[arg(long, value_name = "MAP.yaml", requires = "sequence_dir")]
    map: Option<PathBuf>,
    /// Directory of sequence files (*.csv) to localize instead of the standard sequences; goes
    /// with --map.
    #[arg(long, value_name = "DIR", requires = "map")]
    sequence_dir: Option<PathBuf>,
    /// Sensor model of the simulated sequences: a TOML file as `mclsim fit-sensors --out` writes
    /// (default: the built-in data/sensor_model.toml, fitted on data/flights); not with
    /// --sequence-dir (recorded sequences carry their own sensor).
    #[arg(long, value_name = "MODEL.toml", conflicts_with = "sequence_dir")]
    sensor_model: Option<PathBuf>,
    /// Stress override of the sensor model: FRACTION (0 to 1) of the valid zones read a wrong
    /// target (uniform over 0-4 m, more than 1 m from the truth), at every range (model key
    /// tof.wrong_target_rate); not with --sequence-dir.
    #[arg(long, value_name = "FRACTION", value_parser = values::tof_outliers,
          allow_hyphen_values = true, conflicts_with = "sequence_dir")]
    tof_outliers: Option<f64>,
    /// Stress override: the odometry's yaw drifts DEG_PER_S (signed, -90 to 90) degrees per
    /// second (model key odometry.yaw_drift_deg_per_s); not with --sequence-dir.
    #[arg(long, value_name = "DEG_PER_S", value_parser = values::yaw_drift,
          allow_hyphen_values = true, conflicts_with = "sequence_dir")]
    yaw_drift: Option<f64>,
    /// Stress override: the odometry's signed scale error FRACTION (-0.5 to 1; 0.08 = 8% more
    /// path than flown) (model key odometry.scale_error); not with --sequence-dir.
    #[arg(long, value_name = "FRACTION", value_parser = values::odom_scale_error,
          allow_hyphen_values = true, conflicts_with = "sequence_dir")]
    odom_scale_error: Option<f64>,
    /// Stress override: the ToF stream stops SECONDS (0 to 3600) before the end of each
    /// sequence, the odometry continues (model key tof.dropout_s); not with --sequence-dir.
    #[arg(long, value_name = "SECONDS", value_parser = values::tof_dropout,
          allow_hyphen_values = true, conflicts_with = "sequence_dir")]
    tof_dropout: Option<f64>,
    /// Write the maze map and the standard sequences into DIR, then exit.
    #[arg(long, value_name = "DIR")]
    write_scenario: Option<PathBuf>,
    /// Write the figures (SVG) into DIR.
    #[arg(long, value_name = "DIR")]
    plots: Option<PathBuf>,
    /// native (the kernels on the host) or emu (the firmware on the emulator: the first
    /// sequence and particle count, checked bit for bit against the native run).
    #[arg(long, value_name = "ENGINE", default_value = "native")]
    engine: String,
    /// Tracking instead of global localization: particles start around the first true pose.
    #[arg(long)]
    tracking: bool,
    /// Print the rows as one pretty-printed JSON array.
    #[arg(long, conflicts_with = "json_lines")]
    json: bool,
    /// Print the rows as JSON lines: one compact object per line, for jq or pandas.
    #[arg(long)]
    json_lines: bool,
    /// Run only the K-th of N contiguous slices of the configuration list (1 <= K <= N <= 4096)
    /// and print it as JSON for `mclsim merge` (needs --json or --json-lines).
    #[arg(long, value_name = "K/N", value_parser = shard::parse, conflicts_with_all = ["plots", "write_scenario"])]
    shard: Option<Shard>,
    /// Stress sweep: every configuration at wrong-target rates 0, 0.5, 1, 2 and 5 % (as
    /// --tof-outliers) with both observation models (gaussian, robust), on the standard
    /// sequences; it sets those two itself, so not with --tof-outliers or --obs-model, nor with
    /// --kidnap, --sequence-dir or --engine emu.
    #[arg(long, conflicts_with_all = ["kidnap", "sequence_dir", "write_scenario", "tof_outliers", "obs_model"])]
    stress: bool,
    /// Kidnapped drone: the truth of each standard sequence jumps 2 m at SECONDS (positive,
    /// inside the flight; the odometry does not see it); every configuration runs with recovery
    /// off and on (--recovery, or 0.01,0.5 when that is off) and reports the recovery time; not
    /// with --sequence-dir or --engine emu.
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true,
          conflicts_with_all = ["sequence_dir", "write_scenario"])]
    kidnap: Option<f64>,
}

/// One configuration: particles, variant, sensors, beams per sensor.
#[derive(Clone, Copy, PartialEq)]
struct Config {
    particles: usize,
    variant: Variant,
    sensors: u8,
    beams: usize,
}

impl std::fmt::Display for Config {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{} particles, {}, {} sensor(s), {} beams/sensor",
            self.particles,
            self.variant.name(),
            self.sensors,
            self.beams
        )
    }
}

/// (configuration index, sequence index, seed), the run's metrics and its trace.
type RunResult = ((usize, usize, u32), RunMetrics, mclsim::eval::runner::Trace);

/// One configuration's runs.
struct ConfigResult {
    config: Config,
    runs: Vec<RunMetrics>,
}

pub fn main(a: Args) -> Result<i32> {
    let emu = match a.engine.as_str() {
        "native" => false,
        "emu" => true,
        e => bail!("--engine {e:?}: expected native or emu"),
    };
    if emu && a.shard.is_some() {
        bail!("--shard cuts a sweep of native runs; --engine emu checks one sequence, not a sweep");
    }
    shard::check_output(a.shard, a.json || a.json_lines)?;
    if emu && (a.stress || a.kidnap.is_some()) {
        bail!("--stress and --kidnap sweep native runs; --engine emu checks one sequence");
    }
    if let Some(k) = a.kidnap.filter(|k| !(*k > 0.0 && k.is_finite())) {
        bail!("--kidnap {k}: expected a positive time in seconds for the jump");
    }
    let variants: Vec<Variant> = a.variant.iter().map(|v| v.0).collect();
    let mut configs = vec![];
    for &p in a.particles.iter() {
        for &variant in &variants {
            for &sensors in a.sensors.iter() {
                for &b in a.beams.iter() {
                    configs.push(Config {
                        particles: p as usize,
                        variant,
                        sensors,
                        beams: b as usize,
                    });
                }
            }
        }
    }
    let anneal = parse_anneal(&a.anneal)?;
    if let Some(s) = a.sigma_obs.filter(|s| !(*s > 0.0 && s.is_finite())) {
        bail!("--sigma-obs {s}: must be positive");
    }
    if let Some(m) = a.max_seconds.filter(|m| !(*m > 0.0 && m.is_finite())) {
        bail!("--max-seconds {m}: expected a positive number of seconds");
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
            let model = sensor_model(&a)?;
            let seqs = standard_set_with(&map, &a.sequences, &model);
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
        sigma_obs: sigma_obs(&a, &a.obs_model.0),
        anneal,
        obs_model: a.obs_model.0,
        recovery: a.recovery,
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
        return emu_check(&a, &world, &seqs, &configs, params);
    }
    if a.stress {
        return stress::main(&a, &world, &sensor_model(&a)?, &configs, params);
    }
    if let Some(jump_s) = a.kidnap {
        return kidnap::main(&a, &world, &sensor_model(&a)?, &configs, params, jump_s);
    }
    let total = configs.len();
    if let Some(s) = a.shard {
        configs = configs[s.range(total)].to_vec();
    }
    // (configuration index, sequence index, seed); every list is non-empty (clap), so there is
    // at least one run.
    let mut jobs = vec![];
    for ci in 0..configs.len() {
        for qi in 0..seqs.len() {
            for &seed in a.seeds.iter() {
                jobs.push((ci, qi, seed));
            }
        }
    }
    // Largest runs first so the pool stays busy at the end.
    jobs.sort_by_key(|j| std::cmp::Reverse(configs[j.0].particles));
    let per_config = seqs.len() * a.seeds.len();
    let progress = Progress::new(jobs.len(), configs.len(), per_config);
    let start = std::time::Instant::now();
    let results: Vec<RunResult> = jobs
        .par_iter()
        .map(|&(ci, qi, seed)| {
            let c = configs[ci];
            let cfg = RunConfig {
                particles: c.particles,
                variant: c.variant,
                sensors: c.sensors,
                seed,
                params,
                beams_per_sensor: c.beams,
                tracking: a.tracking,
            };
            let trace = run(&world, &seqs[qi], &cfg);
            let m = evaluate(&trace.t, &trace.errors(&seqs[qi]));
            progress.finished(ci, &c, m.success, start);
            ((ci, qi, seed), m, trace)
        })
        .collect();
    progress.done();
    let elapsed = start.elapsed().as_secs_f64();
    let results_of = |ci: usize| {
        results
            .iter()
            .filter(|r| r.0 .0 == ci)
            .map(|r| r.1.clone())
            .collect()
    };
    let configs: Vec<ConfigResult> = configs
        .iter()
        .enumerate()
        .map(|(ci, &config)| ConfigResult {
            config,
            runs: results_of(ci),
        })
        .collect();
    let num = |x: f64| if x.is_finite() { json!(x) } else { json!(null) };
    if a.json || a.json_lines {
        let rows: Vec<_> = configs
            .iter()
            .map(|c| {
                let s = summarize(&c.runs);
                json!({"particles": c.config.particles, "variant": c.config.variant.name(),
                       "obs_model": a.obs_model.0.name(), "sigma_obs": decimal(sigma_obs(&a, &a.obs_model.0)),
                       "recovery": recovery_name(&a.recovery),
                       "sensors": c.config.sensors, "beams_per_sensor": c.config.beams,
                       "runs": s.runs, "success_rate": s.success_rate, "ate_rmse_m": num(s.ate_rmse),
                       "ate_mean_m": num(s.ate_mean), "convergence_s": num(s.convergence_s)})
            })
            .collect();
        shard::print("localize", a.shard, total, &rows, a.json_lines)?;
    } else {
        print_table(&a, &seqs, anneal, elapsed, &configs);
    }
    if let Some(dir) = &a.plots {
        let several_beams = a.beams.len() > 1;
        let rows: Vec<plots::Row> = configs
            .iter()
            .map(|c| {
                let times: Vec<f64> = (0..=60).map(|k| k as f64).collect();
                plots::Row {
                    particles: c.config.particles,
                    variant: if several_beams {
                        format!("{} {} beams", c.config.variant.name(), c.config.beams)
                    } else {
                        c.config.variant.name().to_string()
                    },
                    sensors: c.config.sensors,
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
        // Fig. 1: the first run (first sequence, first seed) of the largest configuration with
        // the most sensors.
        if let Some(r) = results
            .iter()
            .filter(|r| r.0 .1 == 0 && r.0 .2 == a.seeds[0])
            .max_by_key(|r| {
                let c = configs[r.0 .0].config;
                (c.sensors, c.particles)
            })
        {
            let path = dir.join("trajectory.svg");
            plots::trajectory_figure(&path, &world.map, &seqs[0], &r.2)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        eprintln!("wrote figures into {}", dir.display());
    }
    Ok(0)
}

/// The results table; a figure over no run (ATE without a successful run, convergence time
/// without a converged one) is `-`, and a note under the table says why.
fn print_table(
    a: &Args,
    seqs: &[Sequence],
    anneal: Anneal,
    elapsed: f64,
    configs: &[ConfigResult],
) {
    println!(
        "global localization: {} sequences x {} seeds, sigma_obs {} m (annealed {} over {} updates), {} observation model, native kernels ({:.1} s)",
        seqs.len(), a.seeds.len(), sigma_obs(a, &a.obs_model.0), anneal.factor, anneal.updates, a.obs_model.0.name(), elapsed
    );
    println!(
        "particles  variant  sensors  beams  runs  success  ATE_rmse_m  ATE_mean_m  convergence_s"
    );
    let cell = |x: f64, width: usize, digits: usize| {
        if x.is_finite() {
            format!("{x:width$.digits$}")
        } else {
            format!("{:>width$}", "-")
        }
    };
    let (mut no_success, mut no_convergence) = (false, false);
    for c in configs {
        let s = summarize(&c.runs);
        no_success |= !s.ate_rmse.is_finite();
        no_convergence |= !s.convergence_s.is_finite();
        println!(
            "{:9}  {:7}  {:7}  {:5}  {:4}  {:6.1}%  {}  {}  {}",
            c.config.particles,
            c.config.variant.name(),
            c.config.sensors,
            c.config.beams,
            s.runs,
            100.0 * s.success_rate,
            cell(s.ate_rmse, 10, 3),
            cell(s.ate_mean, 10, 3),
            cell(s.convergence_s, 13, 1)
        );
    }
    if no_success {
        println!("-: ATE is taken over the successful runs, and that configuration had none");
    }
    if no_convergence {
        println!(
            "-: convergence time is taken over the converged runs, and that configuration had none"
        );
    }
}

/// Progress on stderr: a bar on a terminal; elsewhere (a pipe, a CI log) one plain line per
/// finished configuration. Either way a line per finished configuration says how it went.
struct Progress {
    bar: ProgressBar,
    terminal: bool,
    configs: usize,
    per_config: usize,
    /// Finished runs and successes of each configuration, and configurations finished.
    state: std::sync::Mutex<(Vec<(usize, usize)>, usize)>,
}

impl Progress {
    fn new(runs: usize, configs: usize, per_config: usize) -> Progress {
        use std::io::IsTerminal;
        let bar = ProgressBar::new(runs as u64);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs {elapsed}/{eta}")
                .expect("valid template"),
        );
        Progress {
            bar,
            terminal: std::io::stderr().is_terminal(),
            configs,
            per_config,
            state: std::sync::Mutex::new((vec![(0, 0); configs], 0)),
        }
    }

    /// Run of configuration `ci` (shown as `c`) finished, successful or not.
    fn finished(
        &self,
        ci: usize,
        c: &dyn std::fmt::Display,
        success: bool,
        start: std::time::Instant,
    ) {
        self.bar.inc(1);
        let mut st = self.state.lock().unwrap_or_else(|e| e.into_inner());
        st.0[ci].0 += 1;
        st.0[ci].1 += success as usize;
        if st.0[ci].0 < self.per_config {
            return;
        }
        st.1 += 1;
        let line = format!(
            "finished {c}: {}/{} runs succeeded ({} of {} configurations, {:.1} s)",
            st.0[ci].1,
            self.per_config,
            st.1,
            self.configs,
            start.elapsed().as_secs_f64()
        );
        if self.terminal {
            self.bar.println(line);
        } else {
            eprintln!("{line}");
        }
    }

    fn done(&self) {
        self.bar.finish_and_clear();
    }
}

/// `--engine emu`: the first selected sequence (its first `--max-seconds`, 10 s by default) with
/// the first particle count and the first seed, every variant, sensor count and beam count, on
/// the emulated cluster (8 workers), checked bit for bit against the native run.
fn emu_check(
    a: &Args,
    world: &World,
    seqs: &[Sequence],
    configs: &[Config],
    params: MclParams,
) -> Result<i32> {
    let seq = seqs.first().ok_or_else(|| anyhow::anyhow!("no sequence"))?;
    let seq = if a.max_seconds.is_none() {
        seq.truncated(10.0)
    } else {
        seq.clone()
    };
    let first = configs[0].particles;
    let mut rows = vec![];
    for c in configs.iter().filter(|c| c.particles == first) {
        let cfg = RunConfig {
            particles: c.particles,
            variant: c.variant,
            sensors: c.sensors,
            seed: a.seeds[0],
            params,
            beams_per_sensor: c.beams,
            tracking: a.tracking,
        };
        let r = mclsim::eval::emu_check::check(world, &seq, &cfg)
            .map_err(|e| anyhow::anyhow!("{c}: {e}"))?;
        if a.json || a.json_lines {
            rows.push(
                json!({"particles": r.particles, "variant": c.variant.name(),
                "obs_model": a.obs_model.0.name(), "recovery": recovery_name(&a.recovery),
                "sensors": c.sensors, "beams_per_sensor": c.beams, "seed": a.seeds[0],
                "sequence": seq.name, "seconds": seq.duration(), "updates": r.updates,
                "cluster_cycles": r.cycles, "bit_identical": true}),
            );
            continue;
        }
        println!(
            "{} {} sensor(s) {} particles {} beams/sensor, {} updates of {} ({:.1} s): emulated = native bit for bit ({} cluster cycles)",
            c.variant.name(),
            c.sensors,
            r.particles,
            c.beams,
            r.updates,
            seq.name,
            seq.duration(),
            r.cycles
        );
    }
    if a.json || a.json_lines {
        super::print_rows(&rows, a.json_lines)?;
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

/// The sensor model of the simulated sequences: `--sensor-model` or the built-in one, with the
/// stress overrides applied.
fn sensor_model(a: &Args) -> Result<SensorModel> {
    let model = match &a.sensor_model {
        Some(p) => SensorModel::read(p).context("--sensor-model")?,
        None => SensorModel::fitted(),
    };
    Ok(model.with(&Overrides {
        tof_outliers: a.tof_outliers,
        yaw_drift_deg_per_s: a.yaw_drift,
        odom_scale_error: a.odom_scale_error,
        tof_dropout_s: a.tof_dropout,
    }))
}

/// `--recovery` as written: `off` or `SLOW,FAST`.
fn recovery_name(r: &kernels::params::Recovery) -> String {
    if r.is_on() {
        format!("{},{}", r.alpha_slow, r.alpha_fast)
    } else {
        "off".into()
    }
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

/// The sigma_obs a run of `model` uses: `--sigma-obs`, else the model's default.
pub(crate) fn sigma_obs(a: &Args, model: &kernels::params::ObsModel) -> f32 {
    a.sigma_obs.unwrap_or_else(|| default_sigma_obs(model))
}

/// An f32 as the JSON number of its shortest decimal form (0.35, not the f64 0.3499999940395355).
pub(crate) fn decimal(x: f32) -> serde_json::Value {
    x.to_string()
        .parse::<f64>()
        .map_or(serde_json::Value::Null, serde_json::Value::from)
}
