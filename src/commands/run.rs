//! `mclsim run`: load an ELF, run it on the emulated cluster, report how it ended with per-core
//! counters and the per-marker (region) profile, and with `--signature` dump the memory between
//! the ELF symbols `begin_signature` and `end_signature` in the format of Spike's `+signature=`
//! (what RISCOF compares against the riscv-arch-test reference signatures).
//!
//! Exit status, like Spike's: 0 when the program passes (`tohost` = 1 or end-of-computation 0);
//! the failing test number N for `FAIL test N` (capped at 255); the end-of-computation value for a
//! non-zero exit code (capped at 255); 1 for an unhandled trap, a DMA error (a transfer outside
//! memory), a dispatch FIFO overflow, the cycle limit or a deadlock; 2 for bad input (unreadable
//! or malformed ELF, bad arguments, a signature region that cannot be dumped or written).

use anyhow::{anyhow, bail, Context, Result};
use emulator::counters::{Counters, NAMES};
use emulator::devices::dma::{DmaError, Side};
use emulator::memory::Bus;
use emulator::observe::Fanout;
use emulator::{Config, Exit, Machine, Outcome, Program, Tracer};
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The ELF program; without it, the bundled MCL firmware built for --isa runs (with no
    /// configuration in its mailbox it says so and ends with status 3; `mclsim::mcl` configures
    /// it).
    program: Option<PathBuf>,
    /// Cores in the cluster (1 to 9); every core starts at the entry point.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=9))]
    cores: u32,
    /// The instruction set the program is decoded in: corev or gap9.
    #[arg(long, value_name = "ISA", default_value = "corev", value_parser = super::values::isa,
          help = format!("The instruction set the program is decoded in: {}", super::values::rule::ISAS))]
    isa: emulator::isa::profile::Isa,
    /// Stop the run after this many cycles.
    #[arg(long, default_value_t = 1_000_000_000)]
    max_cycles: u64,
    /// Size in bytes of the RAM at 0x80000000 for RISC-V test programs (0 = none; at most
    /// 2147483648, 2 GiB, which reaches the end of the 32-bit address space).
    #[arg(long, default_value_t = cost_models::memory_map::TEST_RAM_SIZE, value_parser = test_ram_size)]
    test_ram: u32,
    /// Print one line per executed instruction to stderr (pc, word, disassembly, registers written).
    #[arg(long)]
    trace: bool,
    /// Print per instruction the core, issue cycle and stall cause to stderr (timing model).
    #[arg(long, conflicts_with = "functional")]
    trace_timing: bool,
    /// Skip the timing model: functional execution only, one cycle per instruction.
    #[arg(long)]
    functional: bool,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    observe: super::observe::Args,
    /// After the run (whatever its end), write the memory from the ELF symbol `begin_signature` to
    /// `end_signature` to FILE as lowercase hex, one line per `--signature-granularity` bytes, most
    /// significant byte first (Spike's `+signature=`, Sail's `--test-signature`).
    #[arg(long, value_name = "FILE")]
    signature: Option<PathBuf>,
    /// Bytes per signature line: 4 (one word), 8 or 16; a short last line is padded with zeros.
    #[arg(long, value_name = "N", default_value_t = 4, requires = "signature",
          value_parser = signature_granularity)]
    signature_granularity: u32,
    /// Debug the run with gdb: serve the GDB remote protocol on ADDR (PORT or HOST:PORT; PORT
    /// alone listens on 127.0.0.1; port 0 picks a free one), wait for gdb to connect before the
    /// run, one thread per core (`target remote ADDR` in gdb).
    #[arg(long, value_name = "ADDR", value_parser = gdb_addr)]
    gdb: Option<std::net::SocketAddr>,
}

/// Parse `--gdb`: PORT (on 127.0.0.1) or HOST:PORT.
fn gdb_addr(s: &str) -> Result<std::net::SocketAddr, String> {
    use std::net::{Ipv4Addr, SocketAddr, ToSocketAddrs};
    let bad = || format!("`{s}` is not PORT or HOST:PORT (e.g. 1234 or 127.0.0.1:1234)");
    if !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()) {
        let port: u16 = s.parse().map_err(|_| bad())?;
        return Ok(SocketAddr::from((Ipv4Addr::LOCALHOST, port)));
    }
    if let Ok(a) = s.parse() {
        return Ok(a);
    }
    match s.rsplit_once(':') {
        Some((host, port)) if !host.is_empty() && port.parse::<u16>().is_ok() => s
            .to_socket_addrs()
            .ok()
            .and_then(|mut a| a.next())
            .ok_or_else(|| format!("cannot resolve the host of `{s}`")),
        _ => Err(bad()),
    }
}

/// Parse `--signature-granularity`: 4, 8 or 16 bytes per line.
fn signature_granularity(s: &str) -> Result<u32, String> {
    match s.parse() {
        Ok(n @ (4 | 8 | 16)) => Ok(n),
        _ => Err("the signature granularity is 4, 8 or 16 bytes per line".into()),
    }
}

/// The signature region `[begin_signature, end_signature)` of `program`, checked before the run:
/// both symbols defined, word-aligned, in order, and inside one RAM region of `bus`.
fn signature_range(program: &Program, bus: &Bus) -> Result<(u32, u32)> {
    let symbol = |name: &str| {
        program.symbol(name).with_context(|| {
            format!("--signature: the program has no `{name}` symbol (the model header's RVMODEL_DATA_BEGIN/END define it)")
        })
    };
    let (begin, end) = (symbol("begin_signature")?, symbol("end_signature")?);
    if end < begin {
        bail!(
            "--signature: end_signature (0x{end:08x}) lies before begin_signature (0x{begin:08x})"
        );
    }
    if begin % 4 != 0 || end % 4 != 0 {
        bail!(
            "--signature: begin_signature (0x{begin:08x}) and end_signature (0x{end:08x}) must be word-aligned"
        );
    }
    if !bus.is_ram(begin, end - begin) {
        bail!("--signature: 0x{begin:08x}..0x{end:08x} is not inside one RAM region");
    }
    Ok((begin, end))
}

/// Format signature bytes as Spike does: `granularity` bytes per line, the highest address first,
/// two lowercase hex digits a byte, the last line padded with zero bytes.
fn format_signature(bytes: &[u8], granularity: usize) -> String {
    let mut out = String::with_capacity(bytes.len() / granularity * (2 * granularity + 1) + 1);
    for line in bytes.chunks(granularity) {
        for k in (0..granularity).rev() {
            out.push_str(&format!("{:02x}", line.get(k).copied().unwrap_or(0)));
        }
        out.push('\n');
    }
    out
}

/// Parse `--test-ram`: a byte count that fits between 0x80000000 and the end of the address space.
fn test_ram_size(s: &str) -> Result<u32, String> {
    let max = cost_models::memory_map::TEST_RAM_MAX;
    let n: u64 = s
        .parse()
        .map_err(|_| format!("not a byte count (0 to {max})"))?;
    u32::try_from(n).ok().filter(|&n| n <= max).ok_or(format!(
        "a test RAM at 0x80000000 can hold at most {max} bytes (2 GiB, up to the end of the 32-bit address space)"
    ))
}

pub fn main(a: Args) -> Result<i32> {
    a.observe.check(1)?;
    let (name, bytes) = match &a.program {
        Some(p) => (
            p.display().to_string(),
            mclsim::input::read_bytes(p, "an ELF program", mclsim::input::ELF_MAX)?,
        ),
        None => (
            mclsim::firmware::path(a.isa).to_string(),
            mclsim::firmware::elf(a.isa).to_vec(),
        ),
    };
    let program = Program::parse(&bytes).with_context(|| name.clone())?;
    let config = Config {
        cores: a.cores,
        max_cycles: a.max_cycles,
        test_ram: a.test_ram,
        timing: !a.functional,
        isa: a.isa,
    };
    let mut machine = Machine::new(&program, &config).with_context(|| name.clone())?;
    // Check the signature region and create its file before the run, so bad input costs no run.
    let signature = match &a.signature {
        Some(path) => {
            let range = signature_range(&program, &machine.bus)?;
            let file = std::fs::File::create(path)
                .with_context(|| format!("cannot write the signature file {}", path.display()))?;
            Some((path, file, range))
        }
        None => None,
    };
    let subject = super::observe::Subject {
        elf: &bytes,
        isa: a.isa,
        clock_hz: cost_models::CLOCK_HZ,
        label: &name,
    };
    let mut watch = super::observe::Watch::new(&a.observe, &subject)?;
    let mut gdb = match a.gdb {
        Some(addr) => {
            let (listener, local) = emulator::gdb::listen(addr)
                .with_context(|| format!("--gdb: cannot listen on {addr}"))?;
            eprintln!("gdb: listening on {local} (target remote {local})");
            let stream = emulator::gdb::accept(&listener)
                .with_context(|| format!("--gdb: no connection on {local}"))?;
            Some(emulator::gdb::Server::new(stream, exit_status))
        }
        None => None,
    };
    let start = std::time::Instant::now();
    let outcome = {
        let stderr = std::io::stderr();
        let mut w = std::io::BufWriter::new(stderr.lock());
        let mut tracer = Tracer::new(&mut w, a.trace, a.trace_timing);
        let mut fan = Fanout::default();
        if let Some(g) = gdb.as_mut() {
            fan.observers.push(g);
        }
        if a.trace || a.trace_timing {
            fan.observers.push(&mut tracer);
        }
        watch.attach(&mut fan);
        let o = if fan.observers.is_empty() {
            machine.run(None)
        } else {
            machine.run(Some(&mut fan))
        };
        drop(fan);
        w.flush()?;
        o
    };
    let watched = watch.json(&a.observe);
    watch.write(&a.observe, None)?;
    if let Some(e) = gdb.as_ref().and_then(|g| g.error()) {
        bail!("--gdb: {e}; the run ended there ({})", outcome.exit);
    }
    let host_seconds = start.elapsed().as_secs_f64();
    if let Some((path, mut file, (begin, end))) = signature {
        let bytes = machine
            .bus
            .read_bytes(begin, end - begin)
            .map_err(|f| anyhow!("--signature: cannot read 0x{:08x}", f.addr))?;
        file.write_all(format_signature(&bytes, a.signature_granularity as usize).as_bytes())
            .with_context(|| format!("cannot write the signature file {}", path.display()))?;
    }
    if a.json {
        let mut v = to_json(&name, &outcome);
        v["host_seconds"] = json!(host_seconds);
        v["isa"] = json!(a.isa.name());
        if let Some((key, value)) = watched {
            v[key] = value;
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print_table(&name, program.entry, &outcome);
        println!(
            "host: {:.3} s, {:.1} million emulated instructions per second",
            host_seconds,
            outcome.instructions() as f64 / host_seconds.max(1e-9) / 1e6
        );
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
    let model = if o.timed {
        "timing model, GAP9 cluster"
    } else {
        "functional, 1 cycle per instruction"
    };
    println!("program {name} (entry 0x{entry:08x}), {model}");
    let active: Vec<_> = o.cores.iter().filter(|c| c.instructions > 0).collect();
    print_counters(
        "core",
        active.iter().map(|c| (c.core.to_string(), &c.counters)),
        o.timed,
    );
    if !o.regions.is_empty() {
        println!("regions (markers):");
        print_counters(
            "region/core",
            o.regions
                .iter()
                .map(|r| (format!("{}/{} x{}", r.id, r.core, r.count), &r.counters)),
            o.timed,
        );
    }
    println!(
        "all cores: {} instructions, {} cycles",
        o.instructions(),
        o.cycles()
    );
    if o.late_requests > 0 {
        println!(
            "model check: {} requests reached a shared unit out of time order (a scheduler bug: \
             no such case is known); their contention is approximate",
            o.late_requests
        );
    }
    println!("{}", o.exit);
}

/// A table of counters, one row per item; the event columns only with the timing model.
fn print_counters<'a>(what: &str, rows: impl Iterator<Item = (String, &'a Counters)>, timed: bool) {
    let rows: Vec<_> = rows.collect();
    let events: Vec<usize> = (0..NAMES.len())
        .filter(|&k| timed && rows.iter().any(|(_, c)| c.events()[k] != 0))
        .collect();
    let mut head = format!("{what:>12} {:>12} {:>12}", "instructions", "cycles");
    for &k in &events {
        head.push_str(&format!(" {:>w$}", NAMES[k], w = NAMES[k].len().max(6)));
    }
    println!("{head}");
    for (label, c) in rows {
        let mut line = format!("{label:>12} {:>12} {:>12}", c.instructions, c.cycles);
        for &k in &events {
            line.push_str(&format!(
                " {:>w$}",
                c.events()[k],
                w = NAMES[k].len().max(6)
            ));
        }
        println!("{line}");
    }
}

fn counters_json(c: &Counters) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    m.insert("instructions".into(), json!(c.instructions));
    m.insert("cycles".into(), json!(c.cycles));
    for (k, v) in NAMES.iter().zip(c.events()) {
        m.insert((*k).into(), json!(v));
    }
    serde_json::Value::Object(m)
}

fn dma_json(e: &DmaError) -> serde_json::Value {
    match *e {
        DmaError::NotAllocated { core, word } => json!({"core": core, "command_word": word}),
        DmaError::Bus {
            transfer: t,
            side,
            start,
            end,
        } => {
            let (side, row) = match side {
                Side::Tcdm => ("tcdm", None),
                Side::External(row) => ("external", row),
            };
            json!({
                "core": t.core, "id": t.id, "to_l1": t.to_l1, "len": t.len, "tcdm": t.tcdm,
                "ext": t.ext, "rows": t.rows.map(|(row, stride)| json!({"row": row, "stride": stride})),
                "side": side, "row": row, "start": start, "end": end,
            })
        }
    }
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
        Exit::Dma(e) => ("dma_error", dma_json(e)),
        Exit::DispatchOverflow(o) => (
            "dispatch_overflow",
            json!({"core": o.core, "value": o.value, "full_core": o.full,
                   "depth": cost_models::cluster::DISPATCH_FIFO_DEPTH}),
        ),
        Exit::HwLoop(v) => (
            "hwloop_violation",
            json!({"core": v.core, "loop": v.index, "lpstart": v.start, "lpend": v.end,
                   "lpcount": v.count, "rule": v.rule.to_string()}),
        ),
        Exit::Stopped => ("stopped", json!(null)),
    };
    json!({
        "program": name,
        "status": status,
        "detail": detail,
        "message": o.exit.to_string(),
        "instructions": o.instructions(),
        "cycles": o.cycles(),
        "model": if o.timed { "timing" } else { "functional" },
        "late_requests": o.late_requests,
        "cores": o.cores.iter().map(|c| {
            let mut v = counters_json(&c.counters);
            v["core"] = json!(c.core);
            v
        }).collect::<Vec<_>>(),
        "regions": o.regions.iter().map(|r| {
            let mut v = counters_json(&r.counters);
            v["region"] = json!(r.id);
            v["core"] = json!(r.core);
            v["count"] = json!(r.count);
            v
        }).collect::<Vec<_>>(),
        "console": String::from_utf8_lossy(&o.console),
    })
}
