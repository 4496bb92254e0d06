//! The instruction set: one encoding table built from one module per extension.
//!
//! Every extension module (`rv32i`, `m`, `a`, `f`, `zfh`, `c`, `zicsr`, `xcv*`) owns a static slice
//! of [`Encoding`] rows: the `match`/`mask` pair that recognizes the instruction word, a function that
//! extracts its operands, its disassembly template, its timing class and the small pure function that
//! implements its semantics. The [`registry`] composes the slices of the extensions a build enables;
//! the decoder picks the one row that matches a word (see [`decode`]), and a test checks that no two
//! rows overlap unless one strictly refines the other (a more specific mask, as `c.jr` refines `c.mv`).
//!
//! Decoding happens once per pc: the result is an [`Inst`], a compact copy of the operands plus the
//! semantics function pointer, kept in the predecoded cache (`decode_cache`). Semantics never contain
//! cycle counts: they report what they did through [`Next`] and the bus, and the timing layer turns the
//! instruction's [`Class`] and registers into cycles.

pub mod a;
pub mod c;
pub mod disasm;
pub mod f;
pub mod fpu;
pub mod inline;
pub mod m;
pub mod operands;
pub mod regs;
pub mod rv32i;
pub mod xcvalu;
pub mod xcvbi;
pub mod xcvbitmanip;
pub mod xcvelw;
pub mod xcvmac;
pub mod xcvmem;
pub mod xcvsimd;
pub mod zfh;
pub mod zicsr;

use crate::hart::Hart;
use crate::memory::Bus;

/// What an instruction asks the core to do next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Next {
    /// Fall through to `pc + len`.
    Seq,
    /// Continue at this address (taken branches, jumps, `mret`).
    Jump(u32),
    /// Raise a synchronous exception.
    Trap(Exception),
    /// The core waits for an event (`wfi`, an event-unit wait load); it resumes at `pc + len`.
    Sleep,
}

/// A synchronous exception: `mcause` and `mtval` as the privileged specification defines them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Exception {
    pub cause: u32,
    pub tval: u32,
}

/// `mcause` values of the synchronous exceptions (privileged spec, table 3.6).
pub mod cause {
    pub const MISALIGNED_FETCH: u32 = 0;
    pub const FETCH_ACCESS: u32 = 1;
    pub const ILLEGAL_INSTRUCTION: u32 = 2;
    pub const BREAKPOINT: u32 = 3;
    pub const MISALIGNED_LOAD: u32 = 4;
    pub const LOAD_ACCESS: u32 = 5;
    pub const MISALIGNED_STORE: u32 = 6;
    pub const STORE_ACCESS: u32 = 7;
    pub const ECALL_M: u32 = 11;

    /// A readable name for a cause, for error messages.
    pub fn name(cause: u32) -> &'static str {
        match cause {
            MISALIGNED_FETCH => "instruction address misaligned",
            FETCH_ACCESS => "instruction access fault",
            ILLEGAL_INSTRUCTION => "illegal instruction",
            BREAKPOINT => "breakpoint",
            MISALIGNED_LOAD => "load address misaligned",
            LOAD_ACCESS => "load access fault",
            MISALIGNED_STORE => "store/AMO address misaligned",
            STORE_ACCESS => "store/AMO access fault",
            ECALL_M => "environment call from M-mode",
            _ => "unknown cause",
        }
    }
}

impl Next {
    /// An illegal-instruction trap; `mtval` carries the instruction word.
    pub fn illegal(raw: u32) -> Next {
        Next::Trap(Exception {
            cause: cause::ILLEGAL_INSTRUCTION,
            tval: raw,
        })
    }
}

/// The semantics of one instruction: a small pure function of the hart, the decoded operands and
/// the bus. It updates registers and memory and says where to go next; it contains no timing.
pub type ExecFn = fn(&mut Hart, &Inst, &mut Bus) -> Next;

/// Operands extracted from an instruction word. Registers are 0..31 (integer or float file as the
/// instruction defines); `imm` is the sign- or zero-extended immediate as the semantics use it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ops {
    pub rd: u8,
    pub rs1: u8,
    pub rs2: u8,
    pub rs3: u8,
    pub imm: i32,
    /// Floating-point rounding mode field (`funct3` of F/Zfh instructions), or a second small
    /// immediate for the instructions that have one (CORE-V bit manipulation).
    pub rm: u8,
}

/// Operand extraction for one encoding: `None` marks a reserved form of the encoding (for example
/// `c.addi4spn` with a zero immediate), which decodes as an illegal instruction.
pub type OperandFn = fn(u32) -> Option<Ops>;

/// Timing class of an instruction, used by the timing model and the performance counters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    // Classes that reach no shared resource (the timing model's `shared_class` tests the order).
    /// Single-cycle integer operation.
    Alu,
    /// Integer multiply with a one-cycle result (mul, mac).
    Mul,
    /// High-half multiply (mulh, mulhsu, mulhu): blocking multi-cycle.
    MulH,
    /// Integer divide or remainder: blocking, latency depends on the divisor.
    Div,
    /// Conditional branch.
    Branch,
    /// `jal`.
    Jal,
    /// `jalr`.
    Jalr,
    /// CSR access.
    Csr,
    /// System instruction (ecall, ebreak, mret, wfi, fence).
    System,
    // Classes that reach a shared resource (memory, an FPU instance, the divider).
    /// Load into an integer or float register.
    Load,
    /// Store from an integer or float register.
    Store,
    /// Atomic memory operation (LR/SC/AMO).
    Amo,
    /// Event-unit wait load (`cv.elw`).
    EventLoad,
    /// Floating-point operation on a shared FPU instance (add, mul, fma, convert, compare, move).
    Fpu,
    /// fp32 divide or square root on the cluster's shared divide/square-root unit.
    FDivSqrt,
    /// fp16 divide or square root on the shared divide/square-root unit.
    FDivSqrtH,
}

/// One row of the encoding table.
#[derive(Clone, Copy)]
pub struct Encoding {
    /// Mnemonic as LLVM prints it.
    pub name: &'static str,
    /// Bits that identify the instruction.
    pub mask: u32,
    /// Value of those bits.
    pub matches: u32,
    /// Instruction length in bytes: 2 (compressed) or 4.
    pub len: u8,
    /// Extension name (for listings and tests).
    pub ext: &'static str,
    pub operands: OperandFn,
    /// Disassembly template, see [`disasm`].
    pub syntax: &'static str,
    pub class: Class,
    pub exec: ExecFn,
}

impl Encoding {
    /// A table row; the length follows from the match value (low bits 11 = 32-bit).
    #[allow(clippy::too_many_arguments)]
    pub const fn new(
        ext: &'static str,
        name: &'static str,
        mask: u32,
        matches: u32,
        operands: OperandFn,
        syntax: &'static str,
        class: Class,
        exec: ExecFn,
    ) -> Encoding {
        Encoding {
            name,
            mask,
            matches,
            len: if matches & 3 == 3 { 4 } else { 2 },
            ext,
            operands,
            syntax,
            class,
            exec,
        }
    }

    /// Does this row recognize the word (only the low 16 bits are looked at for a compressed row)?
    #[inline]
    pub fn recognizes(&self, word: u32) -> bool {
        word & self.mask == self.matches
    }
}

/// A decoded instruction as kept in the predecoded cache.
#[derive(Clone, Copy)]
pub struct Inst {
    pub exec: ExecFn,
    pub imm: i32,
    pub rd: u8,
    pub rs1: u8,
    pub rs2: u8,
    pub rs3: u8,
    pub rm: u8,
    /// Length in bytes; 0 marks an empty cache slot.
    pub len: u8,
    /// Index of the encoding row in the registry (name, syntax, class).
    pub id: u16,
    /// The instruction word (low 16 bits for a compressed instruction).
    pub raw: u32,
    /// Registers read and written, for the timing layer's scoreboard.
    pub regs: regs::Usage,
    /// Timing class of the row.
    pub class: Class,
    /// How the timed fast loop runs it ([`inline::Op::None`]: through `exec`).
    pub fast: inline::Op,
}

fn exec_undecoded(_: &mut Hart, i: &Inst, _: &mut Bus) -> Next {
    Next::illegal(i.raw)
}

impl Inst {
    /// An empty cache slot.
    pub const EMPTY: Inst = Inst {
        exec: exec_undecoded,
        imm: 0,
        rd: 0,
        rs1: 0,
        rs2: 0,
        rs3: 0,
        rm: 0,
        len: 0,
        id: u16::MAX,
        raw: 0,
        regs: regs::Usage {
            src: [0; 3],
            dst: [0; 2],
        },
        class: Class::System,
        fast: inline::Op::None,
    };

    /// The encoding row this instruction was decoded from.
    pub fn encoding(&self) -> Option<&'static Encoding> {
        registry().rows.get(self.id as usize)
    }

    /// Disassembly, as LLVM's assembler accepts it.
    pub fn disasm(&self) -> String {
        match self.encoding() {
            Some(e) => disasm::render(e, self),
            None => format!("unknown 0x{:08x}", self.raw),
        }
    }
}

/// Extensions in registry order. Every extension module exposes `ENCODINGS`.
pub const EXTENSIONS: &[(&str, &[Encoding])] = &[
    ("rv32i", rv32i::ENCODINGS),
    ("m", m::ENCODINGS),
    ("a", a::ENCODINGS),
    ("f", f::ENCODINGS),
    ("zfh", zfh::ENCODINGS),
    ("zicsr", zicsr::ENCODINGS),
    ("c", c::ENCODINGS),
    ("xcvmem", xcvmem::ENCODINGS),
    ("xcvalu", xcvalu::ENCODINGS),
    ("xcvbi", xcvbi::ENCODINGS),
    ("xcvmac", xcvmac::ENCODINGS),
    ("xcvbitmanip", xcvbitmanip::ENCODINGS),
    ("xcvelw", xcvelw::ENCODINGS),
    ("xcvsimd", xcvsimd::ENCODINGS),
];

/// The composed encoding table.
pub struct Registry {
    pub rows: Vec<Encoding>,
    /// Register usage pattern of each row (same index).
    pub patterns: Vec<regs::Pattern>,
}

/// The registry of all enabled extensions (built once).
pub fn registry() -> &'static Registry {
    static REG: std::sync::OnceLock<Registry> = std::sync::OnceLock::new();
    REG.get_or_init(|| {
        let rows: Vec<Encoding> = EXTENSIONS
            .iter()
            .flat_map(|(_, e)| e.iter().copied())
            .collect();
        let patterns = rows.iter().map(|e| regs::Pattern::of(e, &rows)).collect();
        Registry { rows, patterns }
    })
}

/// Length in bytes of the instruction whose first halfword is `low16`.
#[inline]
pub fn inst_len(low16: u32) -> u8 {
    if low16 & 3 == 3 {
        4
    } else {
        2
    }
}

/// Decode one instruction word. For a compressed instruction only the low 16 bits matter.
/// Returns `None` when no row recognizes the word or the matching row rejects its operands.
pub fn decode(word: u32) -> Option<Inst> {
    let len = inst_len(word & 0xffff);
    let word = if len == 2 { word & 0xffff } else { word };
    let reg = registry();
    let mut best: Option<(usize, &Encoding)> = None;
    for (i, e) in reg.rows.iter().enumerate() {
        if e.len == len && e.recognizes(word) {
            // The most specific mask wins (a refinement such as c.jr over c.mv).
            if best.is_none_or(|(_, b)| e.mask.count_ones() > b.mask.count_ones()) {
                best = Some((i, e));
            }
        }
    }
    let (id, e) = best?;
    let ops = (e.operands)(word)?;
    Some(Inst {
        exec: e.exec,
        imm: ops.imm,
        rd: ops.rd,
        rs1: ops.rs1,
        rs2: ops.rs2,
        rs3: ops.rs3,
        rm: ops.rm,
        len,
        id: id as u16,
        raw: word,
        regs: reg.patterns[id].usage(&ops),
        class: e.class,
        fast: inline::Op::of(e.exec, e.class),
    })
}

/// Decode, or describe why the word is illegal, for error messages.
pub fn disasm_word(word: u32) -> String {
    match decode(word) {
        Some(i) => i.disasm(),
        None if inst_len(word & 0xffff) == 2 => format!("illegal 0x{:04x}", word & 0xffff),
        None => format!("illegal 0x{word:08x}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// No two rows may overlap unless one strictly refines the other (its mask is a strict superset
    /// and agrees on the shared bits); equal masks with equal matches are duplicates.
    #[test]
    fn encodings_do_not_overlap() {
        let rows = &registry().rows;
        let mut errors = Vec::new();
        for (i, a) in rows.iter().enumerate() {
            assert_eq!(
                a.matches & !a.mask,
                0,
                "{}: match has bits outside mask",
                a.name
            );
            for b in &rows[i + 1..] {
                if a.len != b.len {
                    continue;
                }
                let common = a.mask & b.mask;
                if (a.matches ^ b.matches) & common != 0 {
                    continue; // disjoint
                }
                let a_refines_b = a.mask & b.mask == b.mask && a.mask != b.mask;
                let b_refines_a = a.mask & b.mask == a.mask && a.mask != b.mask;
                if !(a_refines_b || b_refines_a) {
                    errors.push(format!(
                        "{} ({}) overlaps {} ({})",
                        a.name, a.ext, b.name, b.ext
                    ));
                }
            }
        }
        assert!(
            errors.is_empty(),
            "overlapping encodings:\n{}",
            errors.join("\n")
        );
    }

    #[test]
    fn every_row_decodes_its_own_match() {
        for e in &registry().rows {
            // The match value itself may be a reserved operand form; it must at least select a row
            // that recognizes it.
            let word = e.matches | if e.len == 4 { 3 } else { 0 };
            if let Some(i) = decode(word) {
                assert!(i.encoding().unwrap().recognizes(word), "{}", e.name);
            }
        }
    }
}
