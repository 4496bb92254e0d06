//! `mclsim run`: load an ELF, run it on the emulator, report how it ended with per-core
//! instruction and cycle counts.
//!
//! Exit status, like Spike's: 0 when the program passes (`tohost` = 1 or end-of-computation 0);
//! the failing test number N for `FAIL test N` (capped at 255); the end-of-computation value for a
//! non-zero exit code (capped at 255); 1 for an unhandled trap, the cycle limit or a deadlock;
//! 2 for bad input (unreadable or malformed ELF, bad arguments).

use anyhow::{Context, Result};
use emulator::{Config, Exit, Machine, Outcome, Program};
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The ELF program; without it, the bundled firmware runs.
    program: Option<PathBuf>,
    /// Cores in the cluster (1 to 9); every core starts at the entry point.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=9))]
    cores: u32,
    /// Stop the run after this many cycles.
    #[arg(long, default_value_t = 1_000_000_000)]
    max_cycles: u64,
    /// Size in bytes of the RAM at 0x80000000 for RISC-V test programs (0 = none).
    #[arg(long, default_value_t = cost_models::memory_map::TEST_RAM_SIZE)]
    test_ram: u32,
    /// Print one line per executed instruction to stderr (pc, word, disassembly, registers written).
    #[arg(long)]
    trace: bool,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

pub fn main(a: Args) -> Result<i32> {
    let (name, bytes) = match &a.program {
        Some(p) => (
            p.display().to_string(),
            std::fs::read(p).with_context(|| format!("cannot read {}", p.display()))?,
        ),
        None => (
            mclsim::firmware::PATH.to_string(),
            mclsim::firmware::ELF.to_vec(),
        ),
    };
    let program = Program::parse(&bytes).with_context(|| name.clone())?;
    let config = Config {
        cores: a.cores,
        max_cycles: a.max_cycles,
        test_ram: a.test_ram,
    };
    let mut machine = Machine::new(&program, &config).with_context(|| name.clone())?;
    let outcome = if a.trace {
        let stderr = std::io::stderr();
        let mut w = std::io::BufWriter::new(stderr.lock());
        let o = machine.run(Some(&mut w));
        w.flush()?;
        o
    } else {
        machine.run(None)
    };
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&to_json(&name, &outcome))?
        );
    } else {
        print_table(&name, program.entry, &outcome);
    }
    Ok(exit_status(&outcome.exit))
}

fn exit_status(e: &Exit) -> i32 {
    match e {
        Exit::Pass | Exit::Code(0) => 0,
        Exit::Fail(n) => (*n).clamp(1, 255) as i32,
        Exit::Code(c) => (*c).clamp(1, 255) as i32,
        _ => 1,
    }
}

fn print_table(name: &str, entry: u32, o: &Outcome) {
    let console = String::from_utf8_lossy(&o.console);
    print!("{console}");
    if !console.is_empty() && !console.ends_with('\n') {
        println!();
    }
    println!("program {name} (entry 0x{entry:08x})");
    println!("{:>5} {:>14} {:>14}", "core", "instructions", "cycles");
    for c in &o.cores {
        println!("{:>5} {:>14} {:>14}", c.core, c.instructions, c.cycles);
    }
    println!("{:>5} {:>14} {:>14}", "all", o.instructions(), o.cycles());
    println!("{}", o.exit);
}

fn to_json(name: &str, o: &Outcome) -> serde_json::Value {
    let (status, detail) = match &o.exit {
        Exit::Pass => ("pass", json!(null)),
        Exit::Code(0) => ("pass", json!({"code": 0})),
        Exit::Fail(n) => ("fail", json!({"test": n})),
        Exit::Code(c) => ("fail", json!({"code": c})),
        Exit::Trap {
            core,
            pc,
            cause,
            tval,
            inst,
        } => (
            "trap",
            json!({"core": core, "pc": pc, "mcause": cause, "mtval": tval, "instruction": inst}),
        ),
        Exit::MaxCycles(n) => ("max_cycles", json!({"max_cycles": n})),
        Exit::Deadlock { pc } => ("deadlock", json!({"pc": pc})),
        Exit::HtifCommand(v) => ("htif_command", json!({"tohost": v})),
    };
    json!({
        "program": name,
        "status": status,
        "detail": detail,
        "message": o.exit.to_string(),
        "instructions": o.instructions(),
        "cycles": o.cycles(),
        "cores": o.cores.iter().map(|c| json!({
            "core": c.core, "instructions": c.instructions, "cycles": c.cycles
        })).collect::<Vec<_>>(),
        "console": String::from_utf8_lossy(&o.console),
    })
}
