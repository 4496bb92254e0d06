//! How a run ended and what it measured: the exit condition, per-core counters and the
//! per-region (marker) profile.

use crate::counters::{Counters, RegionProfile};
use crate::devices::dma::DmaError;
use crate::devices::event_unit::DispatchOverflow;
use crate::isa::cause;
use crate::isa::pulp::hwloop::Violation;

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
    /// The DMA refused a command or a transfer outside memory (`devices::dma`).
    Dma(DmaError),
    /// A push to the event unit's dispatch FIFO found a team core's FIFO full
    /// (`devices::event_unit`).
    DispatchOverflow(DispatchOverflow),
    /// A hardware loop broke a constraint of the core (`isa::pulp::hwloop`, checked when a core
    /// first reaches the loop's end).
    HwLoop(Violation),
    /// An observer ended the run (a debugger's kill or detach, `observe::Flow::Stop`).
    Stopped,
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
            Exit::Dma(e) => write!(f, "{e}"),
            Exit::DispatchOverflow(o) => write!(f, "{o}"),
            Exit::HwLoop(v) => write!(f, "{v}"),
            Exit::Stopped => write!(f, "stopped by an observer (the debugger ended the run)"),
        }
    }
}

/// Per-core statistics of a run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CoreStats {
    pub core: u32,
    pub instructions: u64,
    pub cycles: u64,
    /// Performance counters (timing model; in functional mode only cycles and instructions).
    pub counters: Counters,
}

/// The result of a run.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub exit: Exit,
    pub cores: Vec<CoreStats>,
    /// Per-region profile from the firmware's markers, sorted by region then core.
    pub regions: Vec<RegionProfile>,
    /// What the program wrote to the console register.
    pub console: Vec<u8>,
    /// The timing model ran (false: functional, one cycle per instruction).
    pub timed: bool,
    /// Timing model self-check: requests that reached a shared unit (TCDM bank, L2, FPU,
    /// divider) earlier than one it had already granted; 0 when the scheduler delivered every
    /// request in time order.
    pub late_requests: u64,
}

impl Outcome {
    pub fn instructions(&self) -> u64 {
        self.cores.iter().map(|c| c.instructions).sum()
    }
    pub fn cycles(&self) -> u64 {
        self.cores.iter().map(|c| c.cycles).max().unwrap_or(0)
    }
}
