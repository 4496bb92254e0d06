//! `mclsim`: the command-line tool. Each subcommand lives in its own module under `commands/`;
//! the values its options take follow one grammar (`commands::values`). Errors, clap's own
//! included, print one line (`error: ...`) and exit with status 2. Output to a pipe that closes
//! early (`mclsim run ... | head`) ends the process quietly, as Unix filters do.

use clap::{Parser, Subcommand};

mod commands;

#[derive(Parser)]
#[command(
    name = "mclsim",
    version,
    about = "GAP9 cluster emulator and MCL workbench for nano-drones"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a bare-metal RV32IMAFC(+Zfh, CORE-V) ELF program on the emulated cluster.
    #[command(after_help = commands::values::GRAMMAR)]
    Run(commands::run::Args),
    /// The paper's Table I on the emulated cluster: ns per particle per MCL step, 1 and 8 cores.
    #[command(after_help = commands::values::GRAMMAR)]
    Profile(commands::profile::Args),
    /// Global localization accuracy on simulated flights (success rate, ATE, convergence time).
    #[command(after_help = commands::values::GRAMMAR)]
    Localize(Box<commands::localize::Args>),
    /// Fit the simulated ToF and odometry models on real recordings and print the numbers.
    #[command(after_help = commands::values::GRAMMAR)]
    FitSensors(commands::fit_sensors::Args),
    /// Convert a real flight recording into a sequence file.
    #[command(after_help = commands::values::GRAMMAR)]
    ImportRecording(commands::import_recording::Args),
    /// Memory planner (the paper's Fig. 8): what fits the firmware's L1 and L2, and by how much.
    #[command(after_help = commands::values::GRAMMAR)]
    Memory(commands::memory::Args),
    /// Placement study: every particle placement that fits side by side, the winner and why.
    #[command(after_help = commands::values::GRAMMAR)]
    Placement(commands::placement::Args),
    /// The paper's Table II: real-time frequency, power and energy per update of the cluster.
    #[command(after_help = commands::values::GRAMMAR)]
    Power(commands::power::Args),
    /// CI performance gate: rerun a baseline's configurations and fail on a cycle regression.
    #[command(after_help = commands::values::GRAMMAR)]
    Gate(commands::gate::Args),
    /// Compare two runs (--json of run, profile or placement): steps, functions, stall causes.
    #[command(after_help = commands::values::GRAMMAR)]
    Diff(commands::diff::Args),
    /// Join the JSON of the shards of a sweep (`--shard K/N`) into the unsharded result.
    #[command(after_help = commands::values::GRAMMAR)]
    Merge(commands::shard::MergeArgs),
}

/// Restore the default action of SIGPIPE, which the Rust runtime ignores: a write to a closed
/// pipe then ends the process silently (status 141 in a shell) instead of making `print!` panic.
#[cfg(unix)]
fn quiet_on_closed_pipe() {
    // SAFETY: `signal` with `SIG_DFL` only changes the signal's disposition; it runs first in
    // `main`, before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn quiet_on_closed_pipe() {}

fn main() {
    quiet_on_closed_pipe();
    let cli = Cli::try_parse().unwrap_or_else(|e| {
        use clap::error::ErrorKind;
        if matches!(
            e.kind(),
            ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
        ) {
            e.exit();
        }
        // clap's first paragraph says what is wrong (a list of missing arguments continues it
        // on indented lines); its usage and tips follow after a blank line.
        let text = e.render().to_string();
        let what: Vec<&str> = text
            .lines()
            .take_while(|l| !l.trim().is_empty())
            .map(str::trim)
            .collect();
        eprintln!(
            "{} (`mclsim COMMAND --help` lists the options)",
            what.join(" ")
        );
        std::process::exit(2);
    });
    let result = match cli.command {
        Command::Run(a) => commands::run::main(a),
        Command::Profile(a) => commands::profile::main(a),
        Command::Localize(a) => commands::localize::main(*a),
        Command::FitSensors(a) => commands::fit_sensors::main(a),
        Command::ImportRecording(a) => commands::import_recording::main(a),
        Command::Merge(a) => commands::shard::merge(a),
        Command::Diff(a) => commands::diff::main(a),
        Command::Gate(a) => commands::gate::main(a),
        Command::Memory(a) => commands::memory::main(a),
        Command::Power(a) => commands::power::main(a),
        Command::Placement(a) => commands::placement::main(a),
    };
    match result {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::exit(2);
        }
    }
}
