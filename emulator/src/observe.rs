//! Observers of a run: what tools that look at a program while it runs (the instruction trace,
//! timelines, cycle profiles by function, a debugger) see, and the one place the run loop tells
//! them.
//!
//! A run with an observer takes the run loop's general path, one instruction at a time, which
//! makes the same scheduling picks as the fast loops (see `machine`): a run observed ends with
//! the same exit, cycles and counters as the same run unobserved, whatever the observer does,
//! as long as it changes no architectural state (a debugger that writes registers or memory
//! changes the program, not the rules). Per retired instruction the observer gets the core's
//! state before and after and the timing model's issue record; the core's [`Counters`] after the
//! instruction are in [`Hart::counters`], so counter deltas between consecutive calls for one
//! core sum to the core's totals (the cycles a core spends between instructions, such as the
//! sleep before a wake-up, show up in the delta of its next instruction; what remains after the
//! last one is in [`Observer::finish`]'s outcome).
//!
//! [`Observer::before`] is called before a core executes an instruction (timing mode: after it
//! won its turn and issued, at the cycle in [`View::clock`]); it may stop the run
//! ([`Flow::Stop`]), which ends it with [`crate::Exit::Stopped`]. Several observers run together
//! through [`Fanout`].

use crate::counters::Counters;
use crate::devices::dma::DmaRecord;
use crate::devices::event_unit::EuRecord;
use crate::hart::Hart;
use crate::isa::{Class, Inst};
use crate::memory::Bus;
use crate::outcome::Outcome;
use crate::timing::Issued;

/// What the run does after [`Observer::before`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Flow {
    /// Execute the instruction.
    #[default]
    Go,
    /// End the run before it ([`crate::Exit::Stopped`]).
    Stop,
}

/// The machine as an observer sees it between instructions.
pub struct View<'a> {
    /// The instruction set the program runs in.
    pub isa: crate::isa::profile::Isa,
    /// Every core's architectural state (a debugger may write it).
    pub harts: &'a mut [Hart],
    /// The memory and devices (read memory with [`Bus::read_bytes`] and [`Bus::peek32`], which
    /// have no side effects; writes with [`Bus::write_bytes`]).
    pub bus: &'a mut Bus,
    /// Per core, its clock in cluster cycles (functional mode: the instructions it ran), and
    /// whether it sleeps.
    pub clock: &'a [u64],
    pub asleep: &'a [bool],
}

/// One retired (or trapped) instruction.
#[derive(Clone, Copy)]
pub struct Retired<'a> {
    /// The core (index into [`View::harts`]).
    pub core: usize,
    /// Its state before the instruction (after: `view.harts[core]`).
    pub before: &'a Hart,
    /// The decoded instruction (`None`: its fetch faulted).
    pub inst: Option<&'a Inst>,
    /// Timing model: its issue record (`None`: functional mode, or it trapped).
    pub issued: Option<Issued>,
    /// The data access it made, (address, bytes), for a load, store or atomic.
    pub access: Option<(u32, u32)>,
}

impl Retired<'_> {
    /// The instruction's class, if it decoded.
    pub fn class(&self) -> Option<Class> {
        self.inst.map(|i| i.class)
    }
}

/// A marker store: a region began or ended on a core.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Marker {
    pub core: u32,
    pub id: u32,
    pub begin: bool,
    /// The core's counters at the marker (cycles: the cycle of the store).
    pub counters: Counters,
}

/// Something that watches a run. Every method has a default that does nothing.
pub trait Observer {
    /// Before core `core` executes the instruction at `view.harts[core].pc`.
    fn before(&mut self, _view: &mut View<'_>, _core: usize) -> Flow {
        Flow::Go
    }
    /// After an instruction retired or trapped.
    fn retired(&mut self, _view: &mut View<'_>, _r: &Retired<'_>) {}
    /// After a marker store.
    fn marker(&mut self, _m: &Marker) {}
    /// The run ended (`outcome` holds the exit and every core's final counters).
    fn finish(&mut self, _view: &mut View<'_>, _outcome: &Outcome) {}
    /// A DMA transfer was queued or completed (records carry their cycle; they come after the
    /// instruction that queued the transfer, a completion after the next observed instruction
    /// or at the end of the run, before [`Observer::finish`]).
    fn dma(&mut self, _r: &DmaRecord) {}
    /// The event unit dispatched a value or released a barrier (delivered as [`Observer::dma`]).
    fn event_unit(&mut self, _r: &EuRecord) {}
}

/// Several observers, called in order.
#[derive(Default)]
pub struct Fanout<'a> {
    pub observers: Vec<&'a mut dyn Observer>,
}

impl Observer for Fanout<'_> {
    fn before(&mut self, view: &mut View<'_>, core: usize) -> Flow {
        let mut flow = Flow::Go;
        for o in self.observers.iter_mut() {
            if o.before(view, core) == Flow::Stop {
                flow = Flow::Stop;
            }
        }
        flow
    }
    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        for o in self.observers.iter_mut() {
            o.retired(view, r);
        }
    }
    fn marker(&mut self, m: &Marker) {
        for o in self.observers.iter_mut() {
            o.marker(m);
        }
    }
    fn finish(&mut self, view: &mut View<'_>, outcome: &Outcome) {
        for o in self.observers.iter_mut() {
            o.finish(view, outcome);
        }
    }
    fn dma(&mut self, r: &DmaRecord) {
        for o in self.observers.iter_mut() {
            o.dma(r);
        }
    }
    fn event_unit(&mut self, r: &EuRecord) {
        for o in self.observers.iter_mut() {
            o.event_unit(r);
        }
    }
}
