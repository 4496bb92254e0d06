//! Profile by function: the cycles of a run attributed to call stacks.
//!
//! [`Flame`] is an observer of a run (`emulator::observe`) that keeps a shadow call stack per
//! core ([`stack`], from the program's function symbols: [`symbols`]) and gives each retired
//! instruction's cycles (the core's cycle delta since its previous instruction, stalls before it
//! included) to the stack it ran in. Of those, the stall cycles (the deltas of the core's stall
//! counters) become pseudo-frames under the function that stalled, named by cause (`[l2 wait]`,
//! `[tcdm contention]`, `[sleep]`, ...; [`STALLS`]); the rest stays in the function itself. At
//! the end of the run a core's cycles after its last instruction go to its last stack, so per
//! core the counts sum to the core's cycles in the run's outcome, and per stall cause to its
//! counter. The result ([`folded::Profile`]) is written as collapsed stacks ([`folded`]) or an
//! SVG flame graph ([`render`]).

pub mod folded;
pub mod render;
pub mod stack;
pub mod symbols;

use emulator::counters::Counters;
use emulator::isa::Class;
use emulator::observe::{Observer, Retired, View};
use emulator::Outcome;
use stack::{Frame, Stack, Tree};
use symbols::Symbols;

/// The stall causes' pseudo-frames, each under the function that stalled, in
/// `emulator::counters::STALL_CAUSES` order (the counter of `STALLS[k]` is `STALL_CAUSES[k]`,
/// read by `Counters::stall_cycles`).
pub const STALLS: [&str; 10] = [
    "[load stall]",
    "[jump stall]",
    "[icache stall]",
    "[tcdm contention]",
    "[fpu contention]",
    "[fpu stall]",
    "[l2 wait]",
    "[sleep]",
    "[muldiv stall]",
    "[periph stall]",
];

/// The registers that link a call: `ra` (x1) and `t0` (x5, the alternate link register).
fn is_link(r: u8) -> bool {
    r == 1 || r == 5
}

/// Per core: its stack, and its cycle and stall counters at its previous instruction.
struct Core {
    stack: Stack,
    cycle: u64,
    stalls: [u64; STALLS.len()],
    /// Stall cycles counted before the cycles that hold them (taken from the next self cycles).
    owed: u64,
}

/// The observer: shadow stacks of every core and the cycles of each stack.
pub struct Flame {
    symbols: Symbols,
    tree: Tree,
    cores: Vec<Option<Core>>,
    /// The function range of the last lookup (pc cache): (start, end, frame).
    cache: (u32, u32, Frame),
}

impl Flame {
    /// An observer for the program in the ELF image `elf`.
    pub fn new(elf: &[u8]) -> Result<Flame, String> {
        Ok(Flame {
            symbols: Symbols::parse(elf)?,
            tree: Tree::default(),
            cores: Vec::new(),
            cache: (1, 0, Frame::Unknown),
        })
    }

    /// The function `pc` lies in.
    fn frame(&mut self, pc: u32) -> Frame {
        let (start, end, f) = self.cache;
        if (start..end).contains(&pc) {
            return f;
        }
        let f = match self.symbols.find(pc) {
            Some(k) => {
                let func = &self.symbols.functions()[k];
                self.cache = (func.start, func.end, Frame::Function(k));
                Frame::Function(k)
            }
            None => Frame::Unknown,
        };
        f
    }

    /// Core `c`'s state, started at `pc` if it is new.
    fn core(&mut self, c: usize, pc: u32) -> &mut Core {
        if self.cores.len() <= c {
            self.cores.resize_with(c + 1, || None);
        }
        if self.cores[c].is_none() {
            let first = self.frame(pc);
            let stack = Stack::new(&mut self.tree, c as u32, first);
            self.cores[c] = Some(Core {
                stack,
                cycle: 0,
                stalls: [0; STALLS.len()],
                owed: 0,
            });
        }
        self.cores[c].as_mut().expect("just made")
    }

    /// Give core `c`'s cycles up to `cycle` (stall counters `counters`) to its current stack.
    fn attribute(&mut self, c: usize, cycle: u64, counters: &Counters) {
        let Some(core) = self.cores[c].as_mut() else {
            return;
        };
        let node = &mut self.tree.nodes[core.stack.top()];
        let cycles = cycle.saturating_sub(core.cycle);
        let mut stalled = 0u64;
        for (k, now) in counters.stall_cycles().into_iter().enumerate() {
            let d = now.saturating_sub(core.stalls[k]);
            node.stalls[k] += d;
            stalled += d;
            core.stalls[k] = now;
        }
        let mut own = cycles.saturating_sub(stalled);
        core.owed += stalled.saturating_sub(cycles);
        let paid = own.min(core.owed);
        own -= paid;
        core.owed -= paid;
        node.cycles += own;
        core.cycle = cycle;
    }

    /// The profile of what was seen so far.
    pub fn profile(&self) -> folded::Profile {
        folded::Profile::from_tree(&self.tree, &self.symbols)
    }
}

impl Observer for Flame {
    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        let c = r.core;
        let pc = r.before.pc;
        let here = self.frame(pc);
        self.core(c, pc);
        {
            let core = self.cores[c].as_mut().expect("made");
            core.stack.reseed(&mut self.tree, here);
        }
        let after = &view.harts[c];
        let (cycle, counters, next) = (after.cycle, after.counters, after.pc);
        let trapped = next == after.mtvec & !3 && after.mepc == pc;
        self.attribute(c, cycle, &counters);
        let target = self.frame(next);
        let starts = self.symbols.starting_at(next).map(Frame::Function);
        let core = self.cores[c].as_mut().expect("made");
        let tree = &mut self.tree;
        match r.inst {
            Some(i) if matches!(i.class, Class::Jal | Class::Jalr) => {
                if is_link(i.rd) {
                    core.stack.push(tree, target);
                } else if i.rd == 0 && i.class == Class::Jalr && is_link(i.rs1) {
                    core.stack.pop(tree, target);
                } else if i.rd == 0 && starts.is_some() && starts != core.stack.top_frame(tree) {
                    core.stack.reseed(tree, target);
                }
            }
            Some(i) if i.encoding().is_some_and(|e| e.name == "mret") => {
                core.stack.pop(tree, target);
            }
            _ if trapped && r.class() != Some(Class::Branch) => core.stack.push(tree, target),
            _ => {}
        }
    }

    fn finish(&mut self, view: &mut View<'_>, outcome: &Outcome) {
        for s in &outcome.cores {
            let c = s.core as usize;
            let started = self.cores.get(c).is_some_and(|x| x.is_some());
            if !started {
                if s.counters.cycles == 0 || c >= view.harts.len() {
                    continue;
                }
                let pc = view.harts[c].pc;
                self.core(c, pc);
            }
            self.attribute(c, s.counters.cycles, &s.counters);
        }
    }
}
