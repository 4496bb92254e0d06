//! `mclsim gate`: a CI performance gate. Reruns every configuration of a baseline file, compares
//! its cycles, prints the changes, and exits 1 if any measure grew beyond the tolerance (default
//! 0 %: the emulator is deterministic, so any growth is a change of the code or the model).
//!
//! The baseline (JSON, `benches/baseline.json` for the project's firmware):
//!
//! ```json
//! {"mclsim_baseline": 1,
//!  "profile": [{"particles": 1024, "cores": 8, "variant": "fp32", "placement": "l1",
//!               "layout": "aos", "beams_per_sensor": 8, "steps": 2,
//!               "cycles": {"observation": 0, "motion": 0, "resampling": 0, "pose": 0, "total": 0}}],
//!  "elf": [{"elf": "programs/gate_kernel.elf", "cores": 9, "max_cycles": 10000000,
//!           "cycles": {"run": 0, "region 1": 0, "region 2": 0}}]}
//! ```
//!
//! An entry may name its instruction set, `"isa": "gap9"` (default `corev`): a `profile` entry
//! then measures the firmware built for it, as `mclsim profile --isa` does, an `elf` entry
//! decodes its program in it, as `mclsim run --isa` does. A `profile` entry may name its
//! observation model, `"obs_model": "robust"` (default `gaussian`), as `mclsim profile
//! --obs-model` does.
//!
//! ```text
//! ```
//!
//! A `profile` entry is a configuration of `mclsim profile` (cycles per update of each step and
//! of the whole update, from the firmware's markers). An `elf` entry is a user's bare-metal
//! program (path relative to the baseline file) run as `mclsim run ELF --cores N [--isa I]`: `run` is the
//! run's cycles (the slowest core), `region R` the cycles of marker region R on its slowest core,
//! summed over its begin/end pairs; the program must pass. Exit status: 0 when nothing grew past
//! the tolerance (improvements are listed: `--update` records them), 1 on a regression or a
//! program that no longer passes, 2 on a malformed or stale baseline (an unknown key or value, a
//! configuration that no longer fits, a missing ELF, a measure the run no longer has) with one
//! `error:` line. `--update` rewrites the file with the new cycles.

use super::values::{self, Placement};
use anyhow::{bail, Context, Result};
use emulator::isa::profile::Isa;
use emulator::{Config, Machine, Program};
use mclsim::profile::{self as prof, Case};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// The baseline JSON file (see the README's `mclsim gate`).
    #[arg(long, value_name = "FILE.json")]
    baseline: PathBuf,
    /// Allowed growth of any measure, percent (0 to 1000); the emulator is deterministic, so the
    /// default 0 fails on any growth.
    #[arg(long, value_name = "PCT", default_value_t = 0.0, value_parser = tolerance)]
    tolerance: f64,
    /// Rewrite the baseline with the new cycles (exit 0 unless the baseline is stale).
    #[arg(long)]
    update: bool,
    /// Also write the table as Markdown to FILE (for a CI job summary).
    #[arg(long, value_name = "FILE.md")]
    summary: Option<PathBuf>,
    /// Print the comparisons as one JSON array of rows.
    #[arg(long)]
    json: bool,
}

fn tolerance(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if (0.0..=1000.0).contains(&v) => Ok(v),
        _ => Err(format!(
            "{s} is not a tolerance: expected 0 to 1000 percent"
        )),
    }
}

/// The baseline file.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Baseline {
    mclsim_baseline: u32,
    #[serde(default)]
    profile: Vec<ProfileEntry>,
    #[serde(default)]
    elf: Vec<ElfEntry>,
}

#[derive(Serialize, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
struct ProfileEntry {
    particles: u32,
    cores: u32,
    variant: String,
    placement: String,
    layout: String,
    beams_per_sensor: u32,
    steps: u32,
    /// The firmware build and instruction set (`corev` when absent, as `mclsim profile --isa`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    isa: Option<String>,
    /// The observation model (`gaussian` when absent, as `mclsim profile --obs-model`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    obs_model: Option<String>,
    cycles: BTreeMap<String, f64>,
}

#[derive(Serialize, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
struct ElfEntry {
    elf: String,
    cores: u32,
    max_cycles: u64,
    /// The instruction set the program is decoded in (`corev` when absent, as `mclsim run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    isa: Option<String>,
    cycles: BTreeMap<String, f64>,
}

impl ElfEntry {
    /// The entry's instruction set, or why its `isa` is not one.
    fn isa(&self) -> Result<Isa> {
        isa_of(&self.isa)
    }
}

/// An entry's `isa` key: absent is `corev`.
fn isa_of(isa: &Option<String>) -> Result<Isa> {
    match isa {
        None => Ok(Isa::Corev),
        Some(s) => values::isa(s).map_err(|e| anyhow::anyhow!("isa: {e}")),
    }
}

/// One compared measure.
struct Row {
    entry: String,
    measure: String,
    old: f64,
    new: f64,
}

impl Row {
    fn change_pct(&self) -> f64 {
        if self.old == 0.0 {
            if self.new == 0.0 {
                0.0
            } else {
                f64::INFINITY
            }
        } else {
            100.0 * (self.new - self.old) / self.old
        }
    }
}

/// The one value of a list option's parser, or the baseline's error.
fn one<T: Clone>(
    what: &str,
    entry: usize,
    v: &str,
    parse: fn(&str) -> Result<values::List<T>, String>,
) -> Result<T> {
    let list = parse(v).map_err(|e| anyhow::anyhow!("profile entry {entry}: {what}: {e}"))?;
    match &list.0[..] {
        [x] => Ok(x.clone()),
        _ => bail!("profile entry {entry}: {what} {v:?} must be one value"),
    }
}

/// The case of a profile entry, checked like `mclsim profile` checks its options.
fn case_of(i: usize, e: &ProfileEntry) -> Result<Case> {
    let placement = match one("placement", i, &e.placement, values::placements)? {
        Placement::L1 => mailbox::ParticlePlacement::L1,
        Placement::L2 => mailbox::ParticlePlacement::L2,
        Placement::Dma => mailbox::ParticlePlacement::L2Streamed,
        Placement::Auto | Placement::Paper => {
            bail!(
                "profile entry {i}: placement {}: a baseline names l1, l2 or dma",
                e.placement
            )
        }
    };
    let particles = one("particles", i, &e.particles.to_string(), values::particles)?;
    let cores = one("cores", i, &e.cores.to_string(), values::workers)?;
    let beams = one(
        "beams_per_sensor",
        i,
        &e.beams_per_sensor.to_string(),
        values::beams,
    )?;
    if !(1..=64).contains(&e.steps) {
        bail!("profile entry {i}: steps {} is not 1 to 64", e.steps);
    }
    Ok(Case {
        particles,
        cores,
        variant: one("variant", i, &e.variant, values::variants)?.0,
        placement,
        layout: one("layout", i, &e.layout, values::layouts)?.0,
        steps: e.steps,
        beams: 2 * beams,
        obs_model: match &e.obs_model {
            None => kernels::params::ObsModel::Gaussian,
            Some(m) => one("obs_model", i, m, values::obs_models)?.0,
        },
    })
}

/// What a profile entry's case measures now.
fn measure_profile((case, isa): &(Case, Isa)) -> Result<BTreeMap<String, f64>> {
    let m = prof::measure_on(case, *isa).map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut out = BTreeMap::new();
    for (k, step) in mclsim::paper::STEPS.iter().enumerate() {
        out.insert(step.to_string(), m.steps[k]);
    }
    out.insert("total".into(), m.total);
    Ok(out)
}

/// What an ELF entry measures now; the program must pass.
fn measure_elf(path: &Path, e: &ElfEntry) -> Result<BTreeMap<String, f64>> {
    let bytes = mclsim::input::read_bytes(path, "an ELF program", mclsim::input::ELF_MAX)?;
    let program = Program::parse(&bytes).with_context(|| path.display().to_string())?;
    let config = Config {
        cores: e.cores,
        max_cycles: e.max_cycles,
        isa: e.isa()?,
        ..Config::default()
    };
    let mut m = Machine::new(&program, &config).with_context(|| path.display().to_string())?;
    let o = m.run(None);
    if !o.exit.success() {
        bail!(
            "{}: the program no longer passes: {}",
            path.display(),
            o.exit
        );
    }
    let mut out = BTreeMap::new();
    out.insert("run".to_string(), o.cycles() as f64);
    for r in &o.regions {
        let v = out.entry(format!("region {}", r.id)).or_insert(0.0);
        *v = v.max(r.counters.cycles as f64);
    }
    Ok(out)
}

pub fn main(a: Args) -> Result<i32> {
    let text =
        mclsim::input::read_text(&a.baseline, "a baseline JSON file", mclsim::input::JSON_MAX)?;
    let shown = a.baseline.display().to_string();
    let mut base: Baseline =
        serde_json::from_str(&text).map_err(|e| anyhow::anyhow!("{shown}: not a baseline: {e}"))?;
    if base.mclsim_baseline != 1 {
        bail!(
            "{shown}: mclsim_baseline {} (this mclsim reads version 1)",
            base.mclsim_baseline
        );
    }
    if base.profile.is_empty() && base.elf.is_empty() {
        bail!("{shown}: no profile or elf entry to gate");
    }
    if let Some(p) = &a.summary {
        // Refuse an unwritable summary before the runs.
        std::fs::write(p, "")
            .with_context(|| format!("--summary: cannot write {}", p.display()))?;
    }
    let dir = a.baseline.parent().unwrap_or(Path::new(".")).to_path_buf();
    // Check every entry before running any (a stale baseline costs no run).
    let mut caps = BTreeMap::new();
    let cases: Vec<(Case, Isa)> = base
        .profile
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let c = case_of(i, e).with_context(|| shown.clone())?;
            let isa = isa_of(&e.isa).with_context(|| format!("{shown}: profile entry {i}"))?;
            let cap = match caps.entry(isa) {
                std::collections::btree_map::Entry::Occupied(o) => o.into_mut(),
                std::collections::btree_map::Entry::Vacant(v) => {
                    v.insert(mclsim::mcl::capacity_for(isa).map_err(|e| anyhow::anyhow!("{e}"))?)
                }
            };
            prof::check(&c, cap).map_err(|m| anyhow::anyhow!("{shown}: profile entry {i}: {m}"))?;
            Ok((c, isa))
        })
        .collect::<Result<_>>()?;
    for (i, e) in base.elf.iter().enumerate() {
        let p = dir.join(&e.elf);
        if !p.is_file() {
            bail!("{shown}: elf entry {i}: {} does not exist", p.display());
        }
        if !(1..=9).contains(&e.cores) {
            bail!("{shown}: elf entry {i}: cores {} is not 1 to 9", e.cores);
        }
        e.isa().with_context(|| format!("{shown}: elf entry {i}"))?;
    }
    let profile_now: Vec<BTreeMap<String, f64>> = cases
        .par_iter()
        .map(measure_profile)
        .collect::<Result<_>>()?;
    let mut elf_now = vec![];
    let mut failed = vec![];
    for e in &base.elf {
        match measure_elf(&dir.join(&e.elf), e) {
            Ok(m) => elf_now.push(m),
            Err(err) => {
                failed.push(format!("{err:#}"));
                elf_now.push(BTreeMap::new());
            }
        }
    }
    let mut rows = vec![];
    let label_profile = |e: &ProfileEntry| {
        let isa = e.isa.as_ref().map(|i| format!(" {i}")).unwrap_or_default();
        let obs = e
            .obs_model
            .as_ref()
            .map(|m| format!(" {m}"))
            .unwrap_or_default();
        format!(
            "profile {} {} {}c {} {} {}b/s {}u{isa}{obs}",
            e.particles, e.variant, e.cores, e.placement, e.layout, e.beams_per_sensor, e.steps
        )
    };
    for (i, (e, now)) in base.profile.iter().zip(&profile_now).enumerate() {
        let entry = format!("profile entry {i}");
        compare(
            &shown,
            &entry,
            &label_profile(e),
            &e.cycles,
            now,
            a.update,
            &mut rows,
        )?;
    }
    for (i, (e, now)) in base.elf.iter().zip(&elf_now).enumerate() {
        if now.is_empty() {
            continue;
        }
        let label = format!("elf {} {}c", e.elf, e.cores);
        let entry = format!("elf entry {i}");
        compare(&shown, &entry, &label, &e.cycles, now, a.update, &mut rows)?;
    }
    let regressions = rows.iter().filter(|r| r.change_pct() > a.tolerance).count();
    report(&a, &rows, &failed)?;
    if a.update {
        for (e, now) in base.profile.iter_mut().zip(&profile_now) {
            e.cycles = now.clone();
        }
        for (e, now) in base.elf.iter_mut().zip(&elf_now) {
            if !now.is_empty() {
                e.cycles = now.clone();
            }
        }
        let text = serde_json::to_string_pretty(&base)? + "\n";
        std::fs::write(&a.baseline, text).with_context(|| format!("cannot write {shown}"))?;
        eprintln!("updated {shown}");
        return Ok(if failed.is_empty() { 0 } else { 1 });
    }
    Ok(if regressions > 0 || !failed.is_empty() {
        1
    } else {
        0
    })
}

/// Compare the baseline's measures of one entry with the run's; every baseline measure must
/// still exist (new measures of the run are not gated until `--update` records them). An entry
/// without cycles is an error but with `update` (which records them).
fn compare(
    file: &str,
    entry: &str,
    label: &str,
    old: &BTreeMap<String, f64>,
    now: &BTreeMap<String, f64>,
    update: bool,
    rows: &mut Vec<Row>,
) -> Result<()> {
    if old.is_empty() && update {
        return Ok(());
    }
    if old.is_empty() {
        bail!(
            "{file}: {entry} ({label}) has no cycles to compare (run with --update to record them)"
        );
    }
    for (measure, &o) in old {
        let Some(&n) = now.get(measure) else {
            bail!(
                "{file}: {entry} ({label}): the run has no measure {measure:?} (it has {}): the baseline is stale",
                now.keys().cloned().collect::<Vec<_>>().join(", ")
            );
        };
        rows.push(Row {
            entry: label.to_string(),
            measure: measure.clone(),
            old: o,
            new: n,
        });
    }
    Ok(())
}

/// The table of changes (stdout, and Markdown with `--summary`), or JSON rows.
fn report(a: &Args, rows: &[Row], failed: &[String]) -> Result<()> {
    let verdict = |r: &Row| {
        let c = r.change_pct();
        if c > a.tolerance {
            "REGRESSION"
        } else if r.new < r.old {
            "faster"
        } else if r.new > r.old {
            "slower, within tolerance"
        } else {
            "same"
        }
    };
    if a.json {
        let v: Vec<_> = rows
            .iter()
            .map(|r| {
                serde_json::json!({"entry": r.entry, "measure": r.measure, "baseline": r.old,
                    "now": r.new, "change_pct": r.change_pct(), "verdict": verdict(r)})
            })
            .collect();
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{:<44} {:<12} {:>14} {:>14} {:>9}  verdict (tolerance {}%)",
            "entry", "measure", "baseline", "now", "change", a.tolerance
        );
        for r in rows {
            println!(
                "{:<44} {:<12} {:>14.1} {:>14.1} {:>+8.2}%  {}",
                r.entry,
                r.measure,
                r.old,
                r.new,
                r.change_pct(),
                verdict(r)
            );
        }
        for f in failed {
            println!("FAILED: {f}");
        }
        let worse = rows.iter().filter(|r| verdict(r) == "REGRESSION").count();
        let better = rows.iter().filter(|r| r.new < r.old).count();
        println!(
            "{} measures: {worse} regressions, {better} faster{}",
            rows.len(),
            if better > 0 && !a.update {
                " (--update records them)"
            } else {
                ""
            }
        );
    }
    if let Some(path) = &a.summary {
        let mut md = String::from(
            "| entry | measure | baseline | now | change | verdict |\n|---|---|---|---|---|---|\n",
        );
        for r in rows {
            md += &format!(
                "| {} | {} | {:.1} | {:.1} | {:+.2}% | {} |\n",
                r.entry,
                r.measure,
                r.old,
                r.new,
                r.change_pct(),
                verdict(r)
            );
        }
        for f in failed {
            md += &format!("\n**FAILED:** {f}\n");
        }
        std::fs::write(path, md).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}
