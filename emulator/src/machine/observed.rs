//! How the run loop tells an observer (`crate::observe`) what happens: the view it gets between
//! instructions, each retired instruction with its data access, and the markers and device
//! records stored meanwhile. Only runs with an observer come here (the general path).

use super::Machine;
use crate::hart::Hart;
use crate::isa::Class;
use crate::observe::{Flow, Observer, Retired, View};

impl Machine {
    /// The machine as an observer sees it, with every core's clock `clock` ([`Machine::clocks`]).
    pub(super) fn view<'a>(&'a mut self, clock: &'a [u64]) -> View<'a> {
        View {
            isa: self.isa,
            harts: &mut self.harts,
            bus: &mut self.bus,
            clock,
            asleep: &self.asleep,
        }
    }

    /// Every core's clock (timing mode) or cycle count (functional mode).
    pub(super) fn clocks(&self) -> Vec<u64> {
        match &self.timing {
            Some(t) => t.clock[..self.harts.len()].to_vec(),
            None => self.harts.iter().map(|h| h.cycle).collect(),
        }
    }

    /// Ask the observer before core `c`'s next instruction.
    #[cold]
    pub(super) fn observe_before(&mut self, o: &mut dyn Observer, c: usize) -> Flow {
        let clock = self.clocks();
        let mut view = self.view(&clock);
        o.before(&mut view, c)
    }

    /// Tell the observer of core `c`'s instruction (state before it: `before`), then of the
    /// markers it stored.
    #[cold]
    pub(super) fn observe_retired(
        &mut self,
        o: &mut dyn Observer,
        c: usize,
        before: &Hart,
        issued: Option<crate::timing::Issued>,
    ) {
        let inst = self.cache.get(before.pc, &mut self.bus).ok().copied();
        let access = inst.and_then(|i| {
            matches!(
                i.class,
                Class::Load | Class::Store | Class::Amo | Class::EventLoad
            )
            .then_some(self.bus.last_access)
        });
        let clock = self.clocks();
        let mut view = self.view(&clock);
        let r = Retired {
            core: c,
            before,
            inst: inst.as_ref(),
            issued,
            access,
        };
        o.retired(&mut view, &r);
        self.flush_markers(o);
    }

    /// Tell the observer of the markers stored and of what the DMA and the event unit did.
    pub(super) fn flush_markers(&mut self, o: &mut dyn Observer) {
        for m in std::mem::take(&mut self.marker_log) {
            o.marker(&m);
        }
        if let Some(r) = self.bus.dma.records.as_mut().filter(|r| !r.is_empty()) {
            for d in r.drain(..) {
                o.dma(&d);
            }
        }
        if let Some(r) = self.bus.eu.records.as_mut().filter(|r| !r.is_empty()) {
            for e in r.drain(..) {
                o.event_unit(&e);
            }
        }
    }
}
