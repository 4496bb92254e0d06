//! The options that watch an emulated run, shared by `run` and `profile` (one grammar): what
//! they write and how the observers (`emulator::observe`) behind them are set up and finished.
//!
//! On `run` a PATH option names the file. On `profile`, with one configuration it names the file
//! too; with several it names a directory (created if missing) holding one file per
//! configuration, named after it.

use anyhow::Result;
use emulator::observe::Fanout;

/// The watching options (flattened into `run` and `profile`).
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Args {}

impl Args {
    /// True if any option asks for an observer.
    pub fn any(&self) -> bool {
        false
    }

    /// Check the options before any run (bad paths, windows): one error, nothing run.
    pub fn check(&self, _configurations: usize) -> Result<()> {
        Ok(())
    }
}

#[allow(dead_code)] // read by the observers that come next
/// What one run is, for the observers' output: the program's ELF image (symbols) and a label.
pub struct Subject<'a> {
    /// The ELF file's bytes.
    pub elf: &'a [u8],
    /// The instruction set it runs in.
    pub isa: emulator::isa::profile::Isa,
    /// The cluster clock, Hz (timestamps shown in ns).
    pub clock_hz: f64,
}

/// The observers of one run, built from [`Args`].
#[derive(Default)]
pub struct Watch {}

impl Watch {
    /// The observers `args` asks for, for a run of `subject` whose outputs go to the files
    /// `paths` gives (see [`Args`]).
    pub fn new(_args: &Args, _subject: &Subject<'_>) -> Result<Watch> {
        Ok(Watch {})
    }

    /// Add the observers to `fan`.
    pub fn attach<'a>(&'a mut self, _fan: &mut Fanout<'a>) {}

    /// After the run (the observers saw its end in `Observer::finish`): write the outputs
    /// (`name`: the configuration's file name stem on `profile` with several configurations,
    /// else `None`: the option's PATH is the file).
    pub fn write(self, _args: &Args, _name: Option<&str>) -> Result<()> {
        Ok(())
    }
}
