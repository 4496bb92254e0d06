//! Execution traces: one line per instruction, in the style of Spike's commit log
//! (`core N: 0xPC (0xWORD) disassembly` and the registers written), and with the timing model the
//! issue cycle and stall cause (`--trace-timing`).

use crate::hart::Hart;
use crate::isa;
use crate::memory::Bus;
use crate::observe::{Observer, Retired, View};
use crate::timing::Issued;
use std::io::Write;

/// Where trace lines go, and which.
pub struct Tracer<'a> {
    out: &'a mut dyn Write,
    /// Print the instruction lines (`--trace`).
    pub instructions: bool,
    /// The instruction set the lines are disassembled in (the machine sets its own).
    pub isa: isa::profile::Isa,
    /// Print issue cycle and stall cause (`--trace-timing`).
    pub timing: bool,
}

impl<'a> Tracer<'a> {
    pub fn new(out: &'a mut dyn Write, instructions: bool, timing: bool) -> Tracer<'a> {
        Tracer {
            out,
            instructions,
            isa: isa::profile::Isa::Corev,
            timing,
        }
    }

    /// Trace the instruction that took `before` to `after`.
    pub fn instruction(
        &mut self,
        before: &Hart,
        after: &Hart,
        bus: &mut Bus,
        issued: Option<(usize, Issued)>,
    ) {
        let c = before.core_id();
        let mut line = String::new();
        if self.timing {
            match issued {
                Some((_, i)) if i.cause.is_empty() => {
                    line.push_str(&format!("[{:>8}] ", i.issue));
                }
                Some((_, i)) => {
                    line.push_str(&format!("[{:>8}] stall {} {} ", i.issue, i.stall, i.cause));
                }
                None => line.push_str("[   trap ] "),
            }
        }
        match bus.fetch(before.pc) {
            Ok(w) if w & 3 == 3 => line.push_str(&format!(
                "core {c}: 0x{:08x} (0x{w:08x}) {}",
                before.pc,
                isa::disasm_word_at(self.isa, w, Some(before.pc))
            )),
            Ok(w) => line.push_str(&format!(
                "core {c}: 0x{:08x} (0x{w:04x}) {}",
                before.pc,
                isa::disasm_word_at(self.isa, w, Some(before.pc))
            )),
            Err(_) => line.push_str(&format!("core {c}: 0x{:08x} fetch fault", before.pc)),
        }
        if !self.instructions && !self.timing {
            return;
        }
        for r in 1..32 {
            if after.x[r] != before.x[r] {
                line.push_str(&format!(" x{r} 0x{:08x}", after.x[r]));
            }
        }
        for r in 0..32 {
            if after.f[r] != before.f[r] {
                line.push_str(&format!(" f{r} 0x{:08x}", after.f[r]));
            }
        }
        if after.mcause != before.mcause || after.mepc != before.mepc {
            line.push_str(&format!(
                " trap mcause {} mepc 0x{:08x}",
                after.mcause, after.mepc
            ));
        }
        let _ = writeln!(self.out, "{line}");
    }
}

impl Observer for Tracer<'_> {
    fn retired(&mut self, view: &mut View<'_>, r: &Retired<'_>) {
        self.isa = view.isa;
        let issued = r.issued.map(|i| (r.core, i));
        self.instruction(r.before, &view.harts[r.core], view.bus, issued);
    }
}
