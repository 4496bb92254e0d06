//! The options that watch an emulated run, shared by `run` and `profile` (one grammar): what
//! they write and how the observers (`emulator::observe`) behind them are set up and finished.
//!
//! On `run` a PATH option names the file. On `profile`, with one configuration it names the file
//! too; with several it names a directory (created if missing) holding one file per
//! configuration, named after it.

use anyhow::{bail, Context, Result};
use emulator::observe::Fanout;
use mclsim::flame::folded::Cores;
use mclsim::timeline::{Timeline, Window, MAX_EVENTS};
use std::path::{Path, PathBuf};

/// The watching options (flattened into `run` and `profile`).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Args {
    // The timeline (`mclsim::timeline`); the help states the event cap.
    #[arg(long, value_name = "PATH",
          help = format!("Write a timeline of the run in the Chrome Trace Event Format (JSON; \
                          open it in ui.perfetto.dev or chrome://tracing): per core its regions, \
                          sleeps and stall counters, the DMA's transfers and the event unit's \
                          dispatches and barrier releases; at most {MAX_EVENTS} events are kept \
                          (later ones are dropped and counted in otherData.dropped_events). On \
                          `profile` with several configurations PATH is a directory with one \
                          <configuration>.json per run"))]
    pub timeline: Option<PathBuf>,
    /// Keep only the timeline's events that overlap cycles START to END (slices clipped to it).
    #[arg(long, value_name = "START:END", requires = "timeline", value_parser = Window::parse)]
    pub timeline_window: Option<Window>,
    /// Cycles per sample of the timeline's stall-counter tracks (1 to 1000000000).
    #[arg(long, value_name = "CYCLES", default_value_t = 1000, requires = "timeline",
          value_parser = clap::value_parser!(u64).range(1..=1_000_000_000))]
    pub timeline_sample: u64,
    /// Write the cycles by call stack as collapsed stacks (`frame;frame COUNT` lines, Brendan
    /// Gregg's folded format that inferno and speedscope read) to PATH.
    #[arg(long, value_name = "PATH")]
    pub folded: Option<PathBuf>,
    /// Write the cycles by call stack as an SVG flame graph (inferno) to PATH.
    #[arg(long, value_name = "PATH")]
    pub flamegraph: Option<PathBuf>,
    /// Stacks of the profile by function: each (one set per core, rooted at `core N`; the
    /// default) or merged (all cores in one set); given alone, it turns the profile on for
    /// --json only.
    #[arg(long, value_name = "MODE", value_parser = flame_cores)]
    pub flame_cores: Option<Cores>,
}

/// Parse `--flame-cores`: each or merged.
fn flame_cores(s: &str) -> Result<Cores, String> {
    match s {
        "each" => Ok(Cores::Each),
        "merged" => Ok(Cores::Merged),
        _ => Err("the stacks are `each` (one set per core) or `merged` (all cores)".into()),
    }
}

impl Args {
    /// True if any option asks for an observer.
    pub fn any(&self) -> bool {
        self.timeline.is_some() || self.flame()
    }

    /// True if the profile by function is on.
    pub fn flame(&self) -> bool {
        self.folded.is_some() || self.flamegraph.is_some() || self.flame_cores.is_some()
    }

    /// Check the options before any run (bad paths, windows): one error, nothing run.
    pub fn check(&self, configurations: usize) -> Result<()> {
        let paths = [
            ("--timeline", &self.timeline),
            ("--folded", &self.folded),
            ("--flamegraph", &self.flamegraph),
        ];
        for (option, path) in paths {
            if let Some(p) = path {
                check_path(option, p, configurations)?;
            }
        }
        if let (Some(a), Some(b)) = (&self.folded, &self.flamegraph) {
            if a == b {
                bail!(
                    "--folded and --flamegraph name the same PATH {}",
                    a.display()
                );
            }
        }
        Ok(())
    }
}

/// `path` can take the output of `configurations` runs: a file whose directory exists (one
/// run), or a directory (several; created if missing).
fn check_path(option: &str, path: &Path, configurations: usize) -> Result<()> {
    if configurations > 1 {
        if path.exists() && !path.is_dir() {
            bail!(
                "{option} {}: {configurations} configurations write one file each, so PATH must \
                 be a directory, and this is a file",
                path.display()
            );
        }
        return Ok(());
    }
    if path.is_dir() {
        bail!(
            "{option} {}: is a directory (one run writes one file)",
            path.display()
        );
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(d) = parent.filter(|d| !d.is_dir()) {
        bail!("{option} {}: no directory {}", path.display(), d.display());
    }
    Ok(())
}

/// The file a PATH option's output of one run goes to (`name`: see [`Watch::write`]).
fn output(path: &Path, name: Option<&str>, ext: &str) -> Result<PathBuf> {
    match name {
        None => Ok(path.to_path_buf()),
        Some(n) => {
            std::fs::create_dir_all(path)
                .with_context(|| format!("cannot create the directory {}", path.display()))?;
            Ok(path.join(format!("{n}.{ext}")))
        }
    }
}

/// What one run is, for the observers' output: the program's ELF image (symbols) and a label.
pub struct Subject<'a> {
    /// The ELF file's bytes.
    pub elf: &'a [u8],
    /// The instruction set it runs in.
    pub isa: emulator::isa::profile::Isa,
    /// The cluster clock, Hz (timestamps shown in ns).
    pub clock_hz: f64,
    /// What runs, for titles: the program (run) or the configuration (profile).
    pub label: &'a str,
}

/// The observers of one run, built from [`Args`].
#[derive(Default)]
pub struct Watch {
    timeline: Option<Timeline>,
    /// The profile by function, and the title of its flame graph.
    flame: Option<(mclsim::flame::Flame, String)>,
}

impl Watch {
    /// The observers `args` asks for, for a run of `subject` whose outputs go to the files
    /// `paths` gives (see [`Args`]).
    pub fn new(args: &Args, subject: &Subject<'_>) -> Result<Watch> {
        let timeline = args.timeline.as_ref().map(|_| {
            Timeline::new(mclsim::timeline::Options {
                clock_hz: subject.clock_hz,
                sample: args.timeline_sample,
                window: args.timeline_window.unwrap_or(Window::ALL),
                firmware_regions: subject.elf == mclsim::firmware::elf(subject.isa),
            })
        });
        let flame = if args.flame() {
            let cores = args.flame_cores.unwrap_or_default();
            let title = format!(
                "{} ({}): cycles by call stack, {} core{}",
                subject.label,
                subject.isa.name(),
                cores.name(),
                if cores == Cores::Each { "" } else { "s" },
            );
            Some((
                mclsim::flame::Flame::new(subject.elf).map_err(anyhow::Error::msg)?,
                title,
            ))
        } else {
            None
        };
        Ok(Watch { timeline, flame })
    }

    /// Add the observers to `fan`.
    pub fn attach<'a>(&'a mut self, fan: &mut Fanout<'a>) {
        if let Some(t) = self.timeline.as_mut() {
            fan.observers.push(t);
        }
        if let Some((f, _)) = &mut self.flame {
            fan.observers.push(f);
        }
    }

    /// After the run: what goes into `--json` (the `flame` field: the profile by function),
    /// if anything.
    pub fn json(&self, args: &Args) -> Option<(&'static str, serde_json::Value)> {
        let (f, _) = self.flame.as_ref()?;
        Some((
            "flame",
            f.profile().json(args.flame_cores.unwrap_or_default()),
        ))
    }

    /// After the run (the observers saw its end in `Observer::finish`): write the outputs
    /// (`name`: the configuration's file name stem on `profile` with several configurations,
    /// else `None`: the option's PATH is the file).
    pub fn write(self, args: &Args, name: Option<&str>) -> Result<()> {
        if let (Some(mut t), Some(path)) = (self.timeline, args.timeline.as_ref()) {
            let file = output(path, name, "json")?;
            let (n, dropped) = t.len();
            let mb = mclsim::timeline::estimate(&t) as f64 / 1e6;
            let cut = if dropped > 0 {
                format!(" ({dropped} more dropped past {MAX_EVENTS}: narrow --timeline-window)")
            } else {
                String::new()
            };
            eprintln!(
                "timeline: {n} events{cut}, about {mb:.1} MB -> {}",
                file.display()
            );
            let f = std::fs::File::create(&file)
                .with_context(|| format!("cannot write the timeline {}", file.display()))?;
            let mut w = std::io::BufWriter::new(f);
            t.write(&mut w)
                .and_then(|_| std::io::Write::flush(&mut w))
                .with_context(|| format!("cannot write the timeline {}", file.display()))?;
        }
        if let Some((f, title)) = &self.flame {
            let cores = args.flame_cores.unwrap_or_default();
            let profile = f.profile();
            if let Some(p) = &args.folded {
                let p = output(p, name, "folded")?;
                std::fs::write(&p, profile.text(cores))
                    .with_context(|| format!("cannot write {}", p.display()))?;
            }
            if let Some(p) = &args.flamegraph {
                let p = output(p, name, "svg")?;
                let svg = mclsim::flame::render::svg(&profile.folded(cores), title)
                    .context("cannot draw the flame graph")?;
                std::fs::write(&p, svg).with_context(|| format!("cannot write {}", p.display()))?;
            }
        }
        Ok(())
    }
}
