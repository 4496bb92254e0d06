//! Core pipeline costs of the RI5CY / CV32E40P-class cores (gap9-timing.md, "Core pipeline").
//!
//! Convention used by the timing model: an instruction *issues* at a cycle; an ALU result is
//! ready for an instruction issuing one cycle later. A unit with `latency` L pipeline stages makes
//! its result ready L cycles after that (so a dependent instruction right behind it stalls L).

/// Cycles of a simple ALU instruction (RTL).
pub const ALU: u64 = 1;

/// Extra cycles before a TCDM load's value can be used: load-use bubble of 1 (RTL: "value usable
/// by the next-but-one instruction"; 128 (lw; dependent addi) pairs take 384 cycles).
pub const LOAD_USE: u64 = 1;

/// Cycles of a taken branch (RTL: 3; 128 taken branches in a row take about 387 cycles).
pub const BRANCH_TAKEN: u64 = 3;
/// Extra cycle when the taken target is a misaligned 32-bit instruction (RTL).
pub const MISALIGNED_TARGET: u64 = 1;
/// Cycles of a not-taken branch (RTL).
pub const BRANCH_NOT_TAKEN: u64 = 1;
/// Cycles of `jal` / `jalr` (RTL: 2, 3 to a misaligned 32-bit target).
pub const JUMP: u64 = 2;
/// Extra cycle of a `jalr` whose register is written by the previous instruction (RTL).
pub const JALR_DEPENDENCY: u64 = 1;

/// Extra cycles before a `mul` result is usable (RTL / MODEL: GVSoC's GAP9 model makes the result
/// ready one cycle later than an ALU result).
pub const MUL_LATENCY: u64 = 1;
/// Cycles of `mulh`, `mulhsu`, `mulhu`: blocking, dependent or not (RTL: 64 take about 323).
pub const MULH: u64 = 5;
/// Base cycles of `div`/`rem`: the total is `DIV_BASE + clz(divisor)`, 3..35; a zero divisor
/// takes 35 (RTL: divisor 0x9876 -> 19, 1 -> 34, 0x40000000 -> 4, 0 -> 35).
pub const DIV_BASE: u64 = 3;

/// Cycles of a CSR access to `mstatus`, the counters and the performance counters (RTL, manual).
pub const CSR_SLOW: u64 = 4;
/// Cycles of any other CSR access (RTL, manual).
pub const CSR_FAST: u64 = 1;
