//! The debugger's run control, apart from the protocol: breakpoints, watchpoints and what the
//! run is doing (continuing, or stepping one core), and the stop each instruction causes.
//!
//! All-stop on the cycle-exact scheduler: a stop holds the whole machine where it is (the
//! observer blocks, so no core advances). A step of core N lets the scheduler run until N has
//! retired (or trapped on) one instruction; the other cores run meanwhile as the schedule has
//! them, which keeps every cycle as it would be without gdb: gdb's "scheduler-locking off".
//! Software breakpoints are a set of pcs checked before each instruction (memory is never
//! patched, so code and timing stay the same); hardware ones are the same set, reported as such.

use crate::isa::Class;
use std::collections::BTreeSet;

/// What the run does while gdb is not being served.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Run until a breakpoint or watchpoint.
    Continue,
    /// Run until this core has retired one instruction (or a breakpoint or watchpoint).
    Step(usize),
}

/// The kind of a watchpoint (`Z2`, `Z3`, `Z4`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WatchKind {
    Write,
    Read,
    Access,
}

impl WatchKind {
    /// The stop reply's name for it.
    pub fn name(self) -> &'static str {
        match self {
            WatchKind::Write => "watch",
            WatchKind::Read => "rwatch",
            WatchKind::Access => "awatch",
        }
    }
}

/// Why the machine stopped (every stop is of one core: the one reported).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// Before the run's first instruction.
    Initial { core: usize },
    /// Before an instruction at a breakpoint (`hw`: set with `Z1`).
    Break { core: usize, hw: bool },
    /// The stepped core retired an instruction.
    Step { core: usize },
    /// After an access to a watched range: `addr` is the first watched byte it touched.
    Watch {
        core: usize,
        kind: WatchKind,
        addr: u32,
    },
    /// gdb interrupted the run (Ctrl-C).
    Interrupt { core: usize },
}

impl Stop {
    pub fn core(self) -> usize {
        match self {
            Stop::Initial { core }
            | Stop::Break { core, .. }
            | Stop::Step { core }
            | Stop::Watch { core, .. }
            | Stop::Interrupt { core } => core,
        }
    }

    /// The stop reply packet (`T` signal, then the reason, the thread and the pc).
    pub fn reply(self, pc: u32) -> String {
        let signal = if matches!(self, Stop::Interrupt { .. }) {
            2
        } else {
            5
        };
        let mut s = format!("T{signal:02x}");
        if let Stop::Watch { kind, addr, .. } = self {
            s.push_str(&format!("{}:{addr:x};", kind.name()));
        }
        s.push_str(&format!(
            "thread:{:x};{:02x}:{};",
            self.core() + 1,
            super::target::PC,
            super::target::hex_reg(pc)
        ));
        match self {
            Stop::Break { hw: false, .. } => s.push_str("swbreak:;"),
            Stop::Break { hw: true, .. } => s.push_str("hwbreak:;"),
            _ => {}
        }
        s
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Watchpoint {
    kind: WatchKind,
    addr: u32,
    len: u32,
}

/// Breakpoints, watchpoints and the run mode.
#[derive(Debug)]
pub struct Control {
    pub mode: Mode,
    sw: BTreeSet<u32>,
    hw: BTreeSet<u32>,
    watches: Vec<Watchpoint>,
}

/// At most this many watchpoints (gdb asks for one per watched expression).
pub const MAX_WATCHPOINTS: usize = 64;
/// At most this many breakpoints of each kind.
pub const MAX_BREAKPOINTS: usize = 4096;

impl Default for Control {
    fn default() -> Control {
        Control {
            mode: Mode::Continue,
            sw: BTreeSet::new(),
            hw: BTreeSet::new(),
            watches: Vec::new(),
        }
    }
}

impl Control {
    /// Insert (`on`) or remove a breakpoint at `pc`; `false` if the table is full.
    pub fn breakpoint(&mut self, hw: bool, pc: u32, on: bool) -> bool {
        let set = if hw { &mut self.hw } else { &mut self.sw };
        if !on {
            set.remove(&pc);
            return true;
        }
        if set.len() >= MAX_BREAKPOINTS && !set.contains(&pc) {
            return false;
        }
        set.insert(pc);
        true
    }

    /// Insert or remove a watchpoint on `[addr, addr + len)`; `false` if full or empty.
    pub fn watchpoint(&mut self, kind: WatchKind, addr: u32, len: u32, on: bool) -> bool {
        let w = Watchpoint { kind, addr, len };
        if !on {
            if let Some(k) = self.watches.iter().position(|x| *x == w) {
                self.watches.remove(k);
            }
            return true;
        }
        if len == 0 || self.watches.len() >= MAX_WATCHPOINTS {
            return false;
        }
        self.watches.push(w);
        true
    }

    /// Before core `core` executes the instruction at `pc`: a breakpoint there stops it.
    pub fn before(&self, core: usize, pc: u32) -> Option<Stop> {
        if self.sw.contains(&pc) {
            Some(Stop::Break { core, hw: false })
        } else if self.hw.contains(&pc) {
            Some(Stop::Break { core, hw: true })
        } else {
            None
        }
    }

    /// After core `core` retired an instruction of `class` that accessed `access` (address,
    /// bytes): a watched access stops it, and so does the end of a step of this core.
    pub fn retired(
        &self,
        core: usize,
        class: Option<Class>,
        access: Option<(u32, u32)>,
    ) -> Option<Stop> {
        if let (Some((a, n)), Some(class)) = (access, class) {
            let (read, write) = match class {
                Class::Store => (false, true),
                Class::Load | Class::EventLoad => (true, false),
                Class::Amo => (true, true),
                _ => (false, false),
            };
            let end = a as u64 + n as u64;
            for w in &self.watches {
                let wend = w.addr as u64 + w.len as u64;
                let hit = match w.kind {
                    WatchKind::Write => write,
                    WatchKind::Read => read,
                    WatchKind::Access => read || write,
                };
                if hit && (a as u64) < wend && (w.addr as u64) < end {
                    return Some(Stop::Watch {
                        core,
                        kind: w.kind,
                        addr: a.max(w.addr),
                    });
                }
            }
        }
        (self.mode == Mode::Step(core)).then_some(Stop::Step { core })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn breakpoints_stop_any_core_at_their_pc() {
        let mut c = Control::default();
        assert!(c.breakpoint(false, 0x100, true));
        assert!(c.breakpoint(true, 0x200, true));
        assert_eq!(c.before(3, 0x100), Some(Stop::Break { core: 3, hw: false }));
        assert_eq!(c.before(0, 0x200), Some(Stop::Break { core: 0, hw: true }));
        assert_eq!(c.before(0, 0x104), None);
        c.breakpoint(false, 0x100, false);
        assert_eq!(c.before(3, 0x100), None);
    }

    #[test]
    fn a_step_ends_when_its_core_retires_and_not_before() {
        let mut c = Control {
            mode: Mode::Step(2),
            ..Control::default()
        };
        assert_eq!(c.retired(1, Some(Class::Alu), None), None);
        assert_eq!(
            c.retired(2, Some(Class::Alu), None),
            Some(Stop::Step { core: 2 })
        );
        c.mode = Mode::Continue;
        assert_eq!(c.retired(2, Some(Class::Alu), None), None);
    }

    #[test]
    fn watchpoints_match_the_access_kind_and_overlap() {
        let mut c = Control::default();
        assert!(c.watchpoint(WatchKind::Write, 0x1000, 4, true));
        assert!(!c.watchpoint(WatchKind::Write, 0x1000, 0, true));
        // A load does not trigger a write watchpoint; a byte store inside it does.
        assert_eq!(c.retired(0, Some(Class::Load), Some((0x1000, 4))), None);
        assert_eq!(c.retired(0, Some(Class::Store), Some((0xffc, 4))), None);
        assert_eq!(
            c.retired(3, Some(Class::Store), Some((0x1002, 1))),
            Some(Stop::Watch {
                core: 3,
                kind: WatchKind::Write,
                addr: 0x1002
            })
        );
        // A word store that starts before the range reports the range's first byte.
        assert!(c.watchpoint(WatchKind::Read, 0x2001, 1, true));
        assert_eq!(
            c.retired(1, Some(Class::Amo), Some((0x2000, 4))),
            Some(Stop::Watch {
                core: 1,
                kind: WatchKind::Read,
                addr: 0x2001
            })
        );
        c.watchpoint(WatchKind::Read, 0x2001, 1, false);
        assert_eq!(c.retired(1, Some(Class::Amo), Some((0x2000, 4))), None);
        // A watch hit takes precedence over the end of a step.
        c.mode = Mode::Step(3);
        assert!(matches!(
            c.retired(3, Some(Class::Store), Some((0x1000, 4))),
            Some(Stop::Watch { .. })
        ));
    }

    #[test]
    fn stop_replies_name_the_reason_the_thread_and_the_pc() {
        assert_eq!(
            Stop::Break { core: 3, hw: false }.reply(0x8000_0010),
            "T05thread:4;20:10000080;swbreak:;"
        );
        assert_eq!(
            Stop::Watch {
                core: 3,
                kind: WatchKind::Access,
                addr: 0x8000_0400
            }
            .reply(4),
            "T05awatch:80000400;thread:4;20:04000000;"
        );
        assert_eq!(
            Stop::Interrupt { core: 0 }.reply(0),
            "T02thread:1;20:00000000;"
        );
    }
}
