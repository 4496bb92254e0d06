//! A machine: the harts of the cluster, the shared bus and the predecoded cache, and the run loop
//! that executes a loaded program until it asks to stop, traps with no handler, or runs out of its
//! cycle budget.
//!
//! Start-up: every core starts at the ELF entry point with `mhartid = (cluster 0 << 5) | core`, as
//! PULP cluster cores all boot at the same address and tell themselves apart by `mhartid`; programs
//! that want one core to run park the others (for example in `wfi`).
//!
//! Functional mode (this module alone) counts one cycle per instruction; cores take turns in a fixed
//! order, a quantum of instructions at a time, so runs are deterministic. A trap is delivered to
//! `mtvec`; with `mtvec = 0` (its reset value) there is no handler and the run ends with a report.

use crate::decode_cache::DecodeCache;
use crate::hart::Hart;
use crate::isa::{self, cause, Exception, Next};
use crate::loader::{LoadError, Program};
use crate::memory::{Bus, Stop};
use std::io::Write;

/// Instructions a core runs before the next core's turn when several cores run functionally.
const QUANTUM: u64 = 16;

/// Run configuration.
#[derive(Clone, Debug)]
pub struct Config {
    /// Cores in the cluster (1..=9).
    pub cores: u32,
    /// Stop a run whose cycle count exceeds this.
    pub max_cycles: u64,
    /// Size of the RAM at 0x80000000 for RISC-V test programs (0 = none).
    pub test_ram: u32,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            cores: 1,
            max_cycles: 1_000_000_000,
            test_ram: cost_models::memory_map::TEST_RAM_SIZE,
        }
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Exit {
    /// `tohost` = 1.
    Pass,
    /// `tohost` = (n << 1) | 1: test n failed.
    Fail(u32),
    /// The end-of-computation register was written with this value (0 = success).
    Code(u32),
    /// A trap with no handler installed.
    Trap {
        core: u32,
        pc: u32,
        cause: u32,
        tval: u32,
        inst: String,
    },
    /// The cycle budget ran out.
    MaxCycles(u64),
    /// Every core sleeps and nothing can wake them.
    Deadlock { pc: Vec<u32> },
    /// `tohost` was written with an HTIF device command, which the emulator does not support.
    HtifCommand(u32),
}

impl Exit {
    /// Did the program report success?
    pub fn success(&self) -> bool {
        matches!(self, Exit::Pass | Exit::Code(0))
    }
}

impl std::fmt::Display for Exit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Exit::Pass => write!(f, "PASS"),
            Exit::Fail(n) => write!(f, "FAIL test {n}"),
            Exit::Code(0) => write!(f, "exit 0"),
            Exit::Code(c) => write!(f, "exit {c} (failure)"),
            Exit::Trap {
                core,
                pc,
                cause: c,
                tval,
                inst,
            } => write!(
                f,
                "unhandled trap on core {core}: {} (mcause {c}) at pc 0x{pc:08x}, mtval 0x{tval:08x}: {inst}",
                cause::name(*c)
            ),
            Exit::MaxCycles(n) => write!(f, "stopped: cycle limit of {n} reached (--max-cycles)"),
            Exit::Deadlock { pc } => {
                write!(f, "deadlock: every core sleeps with no event pending (pcs")?;
                for p in pc {
                    write!(f, " 0x{p:08x}")?;
                }
                write!(f, ")")
            }
            Exit::HtifCommand(v) => write!(f, "unsupported HTIF command 0x{v:08x} written to tohost"),
        }
    }
}

/// Per-core statistics of a run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CoreStats {
    pub core: u32,
    pub instructions: u64,
    pub cycles: u64,
}

/// The result of a run.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub exit: Exit,
    pub cores: Vec<CoreStats>,
    /// What the program wrote to the console register.
    pub console: Vec<u8>,
}

impl Outcome {
    pub fn instructions(&self) -> u64 {
        self.cores.iter().map(|c| c.instructions).sum()
    }
    pub fn cycles(&self) -> u64 {
        self.cores.iter().map(|c| c.cycles).max().unwrap_or(0)
    }
}

/// The emulated cluster.
pub struct Machine {
    pub harts: Vec<Hart>,
    pub bus: Bus,
    cache: DecodeCache,
    asleep: Vec<bool>,
    max_cycles: u64,
}

/// What one instruction step ended with.
enum Step {
    Ran,
    Slept,
    Stopped(Exit),
}

impl Machine {
    /// A machine with `program` loaded.
    pub fn new(program: &Program, config: &Config) -> Result<Machine, LoadError> {
        let mut bus = Bus::gap9(config.test_ram);
        program.load_into(&mut bus)?;
        let cores = config
            .cores
            .clamp(1, cost_models::memory_map::CLUSTER_CORES);
        Ok(Machine {
            harts: (0..cores).map(|c| Hart::new(program.entry, c)).collect(),
            bus,
            cache: DecodeCache::new(),
            asleep: vec![false; cores as usize],
            max_cycles: config.max_cycles,
        })
    }

    /// Run to the end. With `trace`, one line per instruction is written to it.
    pub fn run(&mut self, mut trace: Option<&mut dyn Write>) -> Outcome {
        let exit = loop {
            if let Some(e) = self.run_round(&mut trace) {
                break e;
            }
        };
        Outcome {
            exit,
            cores: self
                .harts
                .iter()
                .map(|h| CoreStats {
                    core: h.core_id(),
                    instructions: h.instret,
                    cycles: h.cycle,
                })
                .collect(),
            console: std::mem::take(&mut self.bus.console),
        }
    }

    /// Give every awake core one turn; `Some` when the run is over.
    fn run_round(&mut self, trace: &mut Option<&mut dyn Write>) -> Option<Exit> {
        let single = self.harts.len() == 1;
        let mut any_awake = false;
        for c in 0..self.harts.len() {
            if self.asleep[c] {
                continue;
            }
            any_awake = true;
            let quantum = if single { 4096 } else { QUANTUM };
            for _ in 0..quantum {
                let step = match trace {
                    Some(w) => self.step_traced(c, &mut **w),
                    None => self.step(c),
                };
                match step {
                    Step::Ran => {}
                    Step::Slept => {
                        self.asleep[c] = true;
                        break;
                    }
                    Step::Stopped(e) => return Some(e),
                }
            }
            if self.harts[c].cycle >= self.max_cycles {
                return Some(Exit::MaxCycles(self.max_cycles));
            }
        }
        if !any_awake {
            return Some(Exit::Deadlock {
                pc: self.harts.iter().map(|h| h.pc).collect(),
            });
        }
        None
    }

    /// Execute one instruction on core `c`.
    #[inline(always)]
    fn step(&mut self, c: usize) -> Step {
        let h = &mut self.harts[c];
        h.cycle += 1;
        let inst = match self.cache.get(h.pc, &mut self.bus) {
            Ok(i) => i,
            Err(e) => return self.trap(c, e),
        };
        let slept = match (inst.exec)(h, inst, &mut self.bus) {
            Next::Seq => {
                h.pc = h.pc.wrapping_add(inst.len as u32);
                false
            }
            Next::Jump(t) => {
                h.pc = t;
                false
            }
            Next::Sleep => {
                h.pc = h.pc.wrapping_add(inst.len as u32);
                true
            }
            Next::Trap(e) => return self.trap(c, e),
        };
        h.instret += 1;
        let step = if self.bus.attention() {
            self.attend()
        } else {
            Step::Ran
        };
        match step {
            Step::Ran if slept => Step::Slept,
            s => s,
        }
    }

    /// Handle what the bus flagged: stores into cached code, a request to stop.
    #[cold]
    fn attend(&mut self) -> Step {
        while let Some(a) = self.bus.pop_dirty_code() {
            self.cache.invalidate(a);
        }
        self.bus.clear_attention();
        match self.bus.stop {
            None => Step::Ran,
            Some(s) => Step::Stopped(match s {
                Stop::Tohost(1) => Exit::Pass,
                Stop::Tohost(v) if v & 1 == 1 => Exit::Fail(v >> 1),
                Stop::Tohost(v) => Exit::HtifCommand(v),
                Stop::Eoc(v) => Exit::Code(v),
            }),
        }
    }

    #[cold]
    fn trap(&mut self, c: usize, e: Exception) -> Step {
        let h = &mut self.harts[c];
        if h.mtvec == 0 {
            let inst = match self.bus.fetch(h.pc) {
                Ok(w) => isa::disasm_word(w),
                Err(_) => "<no instruction: address not mapped>".to_string(),
            };
            return Step::Stopped(Exit::Trap {
                core: h.core_id(),
                pc: h.pc,
                cause: e.cause,
                tval: e.tval,
                inst,
            });
        }
        h.take_trap(e);
        Step::Ran
    }

    /// One instruction with a trace line in the style of Spike's commit log:
    /// `core N: 0xPC (0xWORD) disassembly` followed by the registers it wrote.
    fn step_traced(&mut self, c: usize, w: &mut dyn Write) -> Step {
        let before = self.harts[c].clone();
        let text = self
            .cache
            .get(before.pc, &mut self.bus)
            .map(|i| (i.raw, i.len, i.disasm()));
        let step = self.step(c);
        let h = &self.harts[c];
        let mut line = match text {
            Ok((raw, 2, d)) => format!("core {c}: 0x{:08x} (0x{raw:04x}) {d}", before.pc),
            Ok((raw, _, d)) => format!("core {c}: 0x{:08x} (0x{raw:08x}) {d}", before.pc),
            Err(e) => format!(
                "core {c}: 0x{:08x} trap: {}",
                before.pc,
                cause::name(e.cause)
            ),
        };
        for r in 1..32 {
            if h.x[r] != before.x[r] {
                line.push_str(&format!(" x{r} 0x{:08x}", h.x[r]));
            }
        }
        for r in 0..32 {
            if h.f[r] != before.f[r] {
                line.push_str(&format!(" f{r} 0x{:08x}", h.f[r]));
            }
        }
        if h.mcause != before.mcause || h.mepc != before.mepc {
            line.push_str(&format!(" trap mcause {} mepc 0x{:08x}", h.mcause, h.mepc));
        }
        let _ = writeln!(w, "{line}");
        step
    }
}
