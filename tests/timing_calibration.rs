//! Calibration of the core timing model against the RTL cycle counts of gap9-timing.md: straight
//! blocks of instructions, measured as the difference between a run with the block and one without,
//! must be within 3% of the RTL figure. The code runs from the single-cycle test RAM and its data
//! lives in L1 (TCDM), so no instruction-cache or L2 effects enter the count.

mod common;
use common::{assemble, mclsim};

/// Total cycles of a one-core run of `setup` then `block` repeated `n` times, then an exit
/// through the end-of-computation register.
fn cycles(name: &str, setup: &str, block: &str, n: usize) -> u64 {
    let body: String = (0..n).map(|_| format!("{block}\n")).collect();
    let src = format!(
        "RVTEST_CODE_BEGIN
    li s2, 0x10000000
{setup}
{body}
    li t0, 0x10200000
    sw zero, 0(t0)
1:  j 1b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
"
    );
    let elf = assemble(name, &src, "+m,+a,+f,+zfh,+zicsr,+zifencei");
    let out = mclsim(&["run", elf.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", common::text(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["cores"][0]["cycles"].as_u64().unwrap()
}

/// Cycles of the block: a run with it minus the same run without it.
fn block_cycles(name: &str, setup: &str, block: &str, n: usize) -> u64 {
    cycles(name, setup, block, n) - cycles(&format!("{name}_empty"), setup, "", 0)
}

fn within(name: &str, got: u64, rtl: u64) {
    let err = (got as f64 - rtl as f64).abs() / rtl as f64;
    assert!(
        err <= 0.03,
        "{name}: {got} cycles, RTL {rtl} ({:.1}% off)",
        err * 100.0
    );
}

#[test]
fn load_use_pairs() {
    // 128 (lw; dependent addi) pairs: 384 cycles (RTL).
    let got = block_cycles("load_use", "", "lw a0, 0(s2)\naddi a1, a0, 1", 128);
    within("load-use pairs", got, 384);
}

#[test]
fn independent_loads_are_pipelined() {
    // 256 independent loads: 256 cycles (RTL).
    let got = block_cycles("loads", "", "lw a0, 0(s2)\nlw a1, 4(s2)", 128);
    within("independent loads", got, 256);
}

#[test]
fn taken_branches() {
    // 128 always-taken branches in a row: about 387 cycles (RTL).
    let block = "beq zero, zero, 1f\n1:";
    let got = block_cycles("branches", "", block, 128);
    within("taken branches", got, 387);
}

#[test]
fn mulh_dependent_and_independent() {
    // 64 mulh, dependent or independent: about 323 cycles (RTL).
    let dep = block_cycles("mulh_dep", "li a1, 3", "mulh a0, a0, a1", 64);
    let indep = block_cycles("mulh_indep", "li a1, 3", "mulh a0, a1, a1", 64);
    within("dependent mulh", dep, 323);
    within("independent mulh", indep, 323);
}

#[test]
fn div_latency_by_divisor() {
    // div latency by divisor (RTL): 0x9876 -> 19, 1 -> 34, 0x40000000 -> 4, 0 -> 35.
    for (divisor, rtl) in [(0x9876u32, 19u64), (1, 34), (0x4000_0000, 4), (0, 35)] {
        let setup = format!("li a1, {divisor}\nli a2, 1000");
        let got = block_cycles(&format!("div_{divisor:x}"), &setup, "div a0, a2, a1", 16);
        within(&format!("div by {divisor:#x}"), got, 16 * rtl);
    }
}

#[test]
fn misaligned_loads_take_two_accesses() {
    // A misaligned word load is two bus accesses, each paying the TCDM latency: 2 cycles each
    // when independent (RTL rule).
    let got = block_cycles("misaligned", "", "lw a0, 1(s2)\nlw a1, 6(s2)", 64);
    within("misaligned loads", got, 256);
}

#[test]
fn jalr_dependency() {
    // jalr costs 2 cycles, +1 when its register comes from the previous instruction (RTL).
    let indep = block_cycles("jalr_indep", "", "la t1, 1f\nnop\njalr zero, 0(t1)\n1:", 32);
    let dep = block_cycles("jalr_dep", "", "la t1, 1f\njalr zero, 0(t1)\n1:", 32);
    // Dependent: la (auipc + addi, 2 cycles) then jalr on the addi's result, 2 + 1 = 3: 5 per
    // block (4 without the dependency rule). With a nop in between the +1 is hidden: 2 + 1 + 2
    // = 5 (6 if the rule ignored the intervening instruction).
    assert_eq!(dep, 32 * 5, "dependent jalr");
    assert_eq!(indep, 32 * 5, "independent jalr");
}
