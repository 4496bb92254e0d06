//! Contention, event-unit and DMA timing of the emulated cluster. Each expected figure is derived
//! from the model's rules (docs/reference/gap9-timing.md, `cost_models`), never read off a run:
//! TCDM banks grant one request per cycle; core i uses FPU instance i % 4; one shared divider busy
//! 14 cycles per fp32 division; a barrier releases its cores 11 cycles after the last arrival; a
//! DMA transfer takes its setup (one L2 latency, 14 cycles) plus one cycle per 8 bytes. Event-unit
//! and DMA behaviour is also checked on cycle-stamped logs (`[cycle] who event`), GVSoC style.

mod common;
use common::{assemble, assemble_linked};
use cost_models::cluster as cl;
use emulator::{Config, Machine, Outcome, Program, Tracer};

/// Every core: set up barrier 0 for the first `team` cores, run `setup`, then region 1 around
/// `body`, then meet at barrier 0; core 0 ends the run.
fn team_program(team: u32, setup: &str, body: &str) -> String {
    format!(
        "RVTEST_CODE_BEGIN
    csrr s1, mhartid
    andi s1, s1, 0x1f
    li s0, 0x10204000
    li t1, {mask}
    sw t1, 0x200(s0)
    sw t1, 0x20c(s0)
    li s2, 0x10000000
    li s3, 0x102000f8
    li s4, 0x102000fc
    li s5, 1
{setup}
    sw s5, 0(s3)
{body}
    sw s5, 0(s4)
    lw a0, 0x21c(s0)
    bnez s1, 3f
    li t6, 0x10200000
    sw zero, 0(t6)
3:  wfi
    j 3b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
",
        mask = (1u32 << team) - 1
    )
}

const ATTRS: &str = "+m,+a,+f,+zfh,+zicsr,+zifencei,+xcvelw";

fn run(elf: &std::path::Path, cores: u32) -> Outcome {
    run_logged(elf, cores, false).0
}

/// Run on `cores` cores; with `logs`, also return the event-unit and DMA logs.
fn run_logged(elf: &std::path::Path, cores: u32, logs: bool) -> (Outcome, Vec<String>) {
    let p = Program::parse(&std::fs::read(elf).unwrap()).unwrap();
    let config = Config {
        cores,
        ..Config::default()
    };
    let mut m = Machine::new(&p, &config).unwrap();
    if logs {
        m.bus.eu.log = Some(Vec::new());
        m.bus.dma.log = Some(Vec::new());
    }
    let o = m.run(None);
    assert!(o.exit.success(), "{}", o.exit);
    // The scheduler delivers every request to the shared units in time order.
    assert_eq!(o.late_requests, 0, "requests out of time order");
    let mut log = m.bus.eu.log.take().unwrap_or_default();
    log.extend(m.bus.dma.log.take().unwrap_or_default());
    log.sort_by_key(|l| l[1..l.find(']').unwrap()].parse::<u64>().unwrap());
    (o, log)
}

/// Region 1 cycles of each core.
fn region_cycles(o: &Outcome) -> Vec<u64> {
    o.regions
        .iter()
        .filter(|r| r.id == 1)
        .map(|r| r.counters.cycles)
        .collect()
}

fn repeat(line: &str, n: usize) -> String {
    (0..n).map(|_| format!("    {line}\n")).collect()
}

#[test]
fn tcdm_bank_conflicts() {
    let loads = repeat("lw a0, 0(s2)", 64);
    let same = assemble("bank_same", &team_program(8, "", &loads), ATTRS);
    let spread = assemble(
        "bank_spread",
        &team_program(8, "slli t2, s1, 2\n    add s2, s2, t2", &loads),
        ATTRS,
    );
    let o_same = run(&same, 8);
    let o_spread = run(&spread, 8);
    let (same_c, spread_c) = (region_cycles(&o_same), region_cycles(&o_spread));
    assert_eq!((same_c.len(), spread_c.len()), (8, 8));
    // Different banks: 64 pipelined loads, one per cycle, plus the marker store (2 cycles).
    for &c in &spread_c {
        assert!((64..=64 + 4).contains(&c), "spread: {spread_c:?}");
    }
    // One bank for 8 cores: it grants one load per cycle, so the last core needs 8 x 64 cycles.
    let worst = *same_c.iter().max().unwrap();
    assert!((512..=512 + 12).contains(&worst), "same bank: {same_c:?}");
    // Each load waits for the 7 others in steady state: 7 x 64 per core, ~3584 in all.
    let contention: u64 = o_same
        .regions
        .iter()
        .map(|r| r.counters.tcdm_contention)
        .sum();
    assert!(
        (3584 * 95 / 100..=3584 * 105 / 100).contains(&contention),
        "contention {contention}"
    );
    let spread_contention: u64 = o_spread
        .regions
        .iter()
        .map(|r| r.counters.tcdm_contention)
        .sum();
    assert_eq!(spread_contention, 0);
}

#[test]
fn eight_cores_divide_at_once() {
    // Operands come from each core's own TCDM bank (no FPU or bank contention before the
    // region, so the 8 divisions are requested in the same cycle).
    let setup = "slli t2, s1, 2\n    add t2, s2, t2\n    flw fa1, 0(t2)\n    flw fa2, 0(t2)";
    let body = "fdiv.s fa0, fa1, fa2\n    fmv.x.w a0, fa0";
    let elf = assemble("fdiv8", &team_program(8, setup, body), ATTRS);
    let o = run(&elf, 8);
    // The single divider serves one division every 14 cycles: waits of 0, 14, ..., 98.
    let contention: u64 = o.regions.iter().map(|r| r.counters.fpu_contention).sum();
    let expected: u64 = (0..8).map(|k| k * cl::FDIV_F32).sum();
    assert_eq!(contention, expected, "{:?}", o.regions);
    let worst = *region_cycles(&o).iter().max().unwrap();
    assert!(
        (8 * cl::FDIV_F32..=8 * cl::FDIV_F32 + 8).contains(&worst),
        "{worst}"
    );
}

#[test]
fn two_cores_share_each_fpu_instance() {
    let setup = "li t1, 0x3f800000\n    fmv.w.x fa1, t1\n    fmv.w.x fa2, t1";
    let body = repeat("fadd.s fa0, fa1, fa2", 64);
    let four = run(&assemble("fpu4", &team_program(4, setup, &body), ATTRS), 4);
    let eight = run(&assemble("fpu8", &team_program(8, setup, &body), ATTRS), 8);
    // 4 cores: one instance each, one fadd per cycle. 8 cores: cores i and i + 4 share instance
    // i % 4, so each gets an issue every other cycle: twice the time, one wait per fadd.
    let (t4, t8) = (
        *region_cycles(&four).iter().max().unwrap(),
        *region_cycles(&eight).iter().max().unwrap(),
    );
    assert!((64..=64 + 4).contains(&t4), "4 cores: {t4}");
    assert!((128..=128 + 4).contains(&t8), "8 cores: {t8}");
    let waits: u64 = eight
        .regions
        .iter()
        .map(|r| r.counters.fpu_contention)
        .sum();
    assert!((8 * 64 - 8..=8 * 64 + 8).contains(&waits), "waits {waits}");
}

#[test]
fn barrier_cost_does_not_depend_on_team_size() {
    // Core k spins 8k iterations before the barrier, so core team-1 arrives last.
    let stagger = "slli t2, s1, 3\n1:  beqz t2, 2f\n    addi t2, t2, -1\n    j 1b\n2:";
    let mut last = Vec::new();
    for team in [2u32, 4, 8] {
        let src = team_program(team, stagger, "");
        let (o, log) = run_logged(
            &assemble(&format!("barrier{team}"), &src, ATTRS),
            team,
            true,
        );
        // Cycle-stamped: the last arrival completes the barrier, event 16 reaches each core
        // BARRIER - EU_WAKEUP later, and the sleeping cores wake BARRIER after the completion.
        let done = log
            .iter()
            .find(|l| l.contains("completes barrier 0"))
            .expect("barrier completes");
        let t: u64 = done[1..done.find(']').unwrap()].parse().unwrap();
        for c in 0..team - 1 {
            let wake = format!("[{}] core {c} wakes, value 0x10000", t + cl::BARRIER);
            assert!(log.contains(&wake), "missing `{wake}` in {log:#?}");
        }
        let ev = format!("[{}] core 0 event 16", t + cl::BARRIER - cl::EU_WAKEUP);
        assert!(log.contains(&ev), "missing `{ev}`");
        // Region 1 is empty here: the last core's barrier wait is measured by its sleep.
        let _ = o;
        last.push(t);
    }
    assert!(
        last.windows(2).all(|w| w[0] < w[1]),
        "later arrivals for bigger teams: {last:?}"
    );
}

/// Core 0 moves `len` bytes from L2 to L1 with the DMA and waits for its event; with `loaders`,
/// cores 1..=loaders keep loading from the destination's banks meanwhile.
fn dma_program(len: u32, loaders: bool) -> String {
    let body = format!(
        "    bnez s1, 5f
    li t0, 0x10204400
    li t1, 0x100
    sw t1, 0x08(s0)
    lw t2, 0(t0)
    li t3, {cmd}
    sw t3, 0(t0)
    li t3, 0x10001000
    sw t3, 0(t0)
    li t3, 0x1c020000
    sw t3, 0(t0)
    lw a0, 0x3c(s0)
    li t1, 1
    sll t1, t1, t2
    sw t1, 4(t0)
    j 6f
5:
{loads}
6:",
        cmd = len | (1 << 17) | (1 << 18) | (1 << 20),
        loads = if loaders {
            "    slli t2, s1, 2\n    li t3, 0x10001000\n    add t3, t3, t2\n".to_string()
                + &repeat("lw a1, 0(t3)", 400)
        } else {
            String::new()
        }
    );
    team_program(8, "", &body)
}

#[test]
fn dma_transfer_time() {
    let len = 4096u32;
    let (alone, log) = run_logged(
        &assemble("dma_alone", &dma_program(len, false), ATTRS),
        8,
        true,
    );
    let stamp = |pat: &str| -> u64 {
        let l = log
            .iter()
            .find(|l| l.contains(pat))
            .unwrap_or_else(|| panic!("{pat}: {log:#?}"));
        l[1..l.find(']').unwrap()].parse().unwrap()
    };
    let queued = stamp("dma queue id 0 len 4096");
    let done = stamp("dma done id 0");
    // Alone: setup (one L2 latency) + one beat of 8 bytes per cycle.
    let expected = cl::DMA_SETUP + (len / cl::DMA_BYTES_PER_CYCLE) as u64;
    assert_eq!(done - queued, expected, "{log:#?}");
    // The completion event reaches core 0 at once and wakes it EU_WAKEUP later.
    assert!(
        log.contains(&format!("[{done}] core 0 event 8")),
        "{log:#?}"
    );
    assert!(log.contains(&format!(
        "[{}] core 0 wakes, value 0x100",
        done + cl::EU_WAKEUP
    )));

    // With 7 cores loading from the destination's first banks, the beats that need those banks
    // wait for them: the transfer takes longer, but at most one extra cycle per beat.
    let (busy, log2) = run_logged(
        &assemble("dma_busy", &dma_program(len, true), ATTRS),
        8,
        true,
    );
    let t2 = {
        let q = log2.iter().find(|l| l.contains("dma queue")).unwrap();
        let d = log2.iter().find(|l| l.contains("dma done")).unwrap();
        let p = |l: &String| l[1..l.find(']').unwrap()].parse::<u64>().unwrap();
        p(d) - p(q)
    };
    assert!(
        t2 > expected && t2 <= 2 * expected,
        "contended DMA: {t2} vs {expected}"
    );
    let waits: u64 = busy.cores.iter().map(|c| c.counters.tcdm_contention).sum();
    assert!(waits > 0, "the loading cores waited for the DMA's banks");
    let _ = alone;
}

#[test]
fn icache_misses_on_a_loop_larger_than_the_cache() {
    // Code in L2 runs through the 4 KiB instruction cache: a loop over 8 KiB of code misses every
    // 16-byte line on every pass (LRU), one over 2 KiB only on the first pass.
    let program = |bytes: usize, passes: u32| {
        format!(
            "RVTEST_CODE_BEGIN
    .option norvc
    li s1, {passes}
1:
{body}
    addi s1, s1, -1
    bnez s1, 1b
    li t6, 0x10200000
    sw zero, 0(t6)
2:  j 2b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
",
            body = repeat("addi zero, zero, 0", bytes / 4)
        )
    };
    let misses = |name: &str, bytes: usize, passes: u32| {
        let elf = assemble_linked(name, &program(bytes, passes), ATTRS, "link_l2.ld");
        run(&elf, 1).cores[0].counters.icache_misses
    };
    let big = misses("icache_8k", 8192, 2);
    assert!((1024..=1024 + 8).contains(&big), "8 KiB loop: {big} misses");
    let small = misses("icache_2k", 2048, 3);
    assert!(
        (128..=128 + 8).contains(&small),
        "2 KiB loop: {small} misses"
    );
}

#[test]
fn requests_after_operand_waits_and_fetches_arrive_in_time_order() {
    // Cores 0-3 divide (the shared divider, 14 cycles) and add the quotient, so their fadd
    // issues well after their clock; cores 4-7 start a little later and add all the time, on
    // the same FPU instances (core i uses i % 4). An fadd waiting for its quotient must not reach
    // its instance before the other core's earlier fadds: `run` checks that every shared unit
    // saw its requests in time order. With the code in L2, requests that follow an
    // instruction-cache refill are checked too.
    let setup = "li t1, 0x3f800000\n    fmv.w.x fa1, t1\n    fmv.w.x fa2, t1";
    let body = format!(
        "    li t2, 4\n    blt s1, t2, 5f\n{}{}    j 6f\n5:\n{}6:",
        repeat("nop", 6),
        repeat("fadd.s fa3, fa1, fa2", 64),
        repeat("fdiv.s fa0, fa1, fa2\n    fadd.s fa3, fa0, fa1", 16),
    );
    for (name, script) in [("fpu_wait", "link.ld"), ("fpu_wait_l2", "link_l2.ld")] {
        let elf = assemble_linked(name, &team_program(8, setup, &body), ATTRS, script);
        let o = run(&elf, 8);
        let waits: u64 = o.cores[..4].iter().map(|c| c.counters.fpu_stall).sum();
        assert!(waits > 0, "{name}: the fadds wait for their quotients");
    }
}

#[test]
fn second_accesses_reach_the_banks_in_time_order() {
    // A misaligned word load that crosses a word is two accesses, an atomic a read and a write;
    // the second is requested when the first is granted. With 8 cores on the same banks it comes
    // after other cores' requests, and must wait for them like any request (the core stops
    // between the two). `run` asserts that no request reached a bank out of time order.
    let run_body =
        |name: &str, body: &str| run(&assemble(name, &team_program(8, "", body), ATTRS), 8);
    for (name, body) in [
        ("misaligned_late", repeat("lw a0, 2(s2)", 32)),
        (
            "lrsc_late",
            repeat("lr.w a0, (s2)\n    sc.w a1, a0, (s2)", 16),
        ),
        ("aligned_on_time", repeat("lw a0, 4(s2)", 32)),
    ] {
        run_body(name, &body);
    }
    // 8 cores x 32 `amoadd.w` on one word: 512 accesses through one bank, one grant per cycle,
    // so the region of the last core to finish lasts at least 512 cycles (it also waits for its
    // own accesses and the region's markers: a few cycles more). Each core on its own word (own
    // bank): 2 cycles per atomic, no contention.
    let region = |o: &Outcome| o.regions.iter().map(|r| r.counters.cycles).max().unwrap();
    let same = run_body("amo_same_word", &repeat("amoadd.w a0, s5, (s2)", 32));
    assert!((512..=520).contains(&region(&same)), "{}", region(&same));
    let own = format!(
        "slli t3, s1, 2\n    add t3, t3, s2\n{}",
        repeat("amoadd.w a0, s5, (t3)", 32)
    );
    let spread = run_body("amo_own_word", &own);
    assert!((64..70).contains(&region(&spread)), "{}", region(&spread));
    assert_eq!(
        spread
            .cores
            .iter()
            .map(|c| c.counters.tcdm_contention)
            .sum::<u64>(),
        0
    );
}

#[test]
fn runs_are_deterministic() {
    let elf = assemble("determinism", &dma_program(2048, true), ATTRS);
    let a = run(&elf, 8);
    let b = run(&elf, 8);
    assert_eq!(a.cores, b.cores);
    assert_eq!(a.regions, b.regions);
}

/// Run a self-checking program through `mclsim run` on `cores` cores; it must PASS.
fn passes(name: &str, src: &str, cores: u32) {
    let elf = assemble(name, src, ATTRS);
    let out = common::mclsim(&["run", elf.to_str().unwrap(), "--cores", &cores.to_string()]);
    let t = common::text(&out);
    assert!(out.status.success() && t.contains("PASS"), "{name}: {t}");
}

#[test]
fn firmware_reads_performance_counters() {
    // 8 (lw; dependent addi) pairs: 8 load-use stall cycles (mhpmcounter3), 8 loads
    // (mhpmcounter6); 3 taken branches (mhpmcounter9).
    let pairs = repeat("lw a0, 0(s2)\n    addi a1, a0, 1", 8);
    let src = format!(
        "RVTEST_CODE_BEGIN
    li s2, 0x10000000
    csrr s3, mhpmcounter3
    csrr s4, mhpmcounter6
    csrr s5, mhpmcounter9
{pairs}
    beq zero, zero, 1f
1:  beq zero, zero, 1f
1:  beq zero, zero, 1f
1:  csrr a0, mhpmcounter3
    sub a0, a0, s3
    CHECK 2, a0, 8
    csrr a0, mhpmcounter6
    sub a0, a0, s4
    CHECK 3, a0, 8
    csrr a0, mhpmcounter9
    sub a0, a0, s5
    CHECK 4, a0, 3
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
"
    );
    passes("perf_counters", &src, 1);
}

#[test]
fn team_fork_through_the_dispatch_fifo() {
    // PMSIS-style fork: the cluster controller (core 8) sets the team to cores 0-7, pushes entry
    // and argument into the dispatch FIFO; each worker pops them, calls entry(arg), and meets the
    // controller at barrier 0 (participants: all 9 cores). The entry writes arg + core id.
    let src = "RVTEST_CODE_BEGIN
    csrr s1, mhartid
    andi s1, s1, 0x1f
    li s0, 0x10204000
    li t1, 0x1ff
    sw t1, 0x200(s0)
    sw t1, 0x20c(s0)
    li t0, 8
    bne s1, t0, worker
    li t1, 0xff
    sw t1, 0x84(s0)
    la t2, entry
    sw t2, 0x80(s0)
    li t3, 100
    sw t3, 0x80(s0)
    lw a0, 0x21c(s0)
    la s2, results
    li s3, 0
    li t4, 0
1:  lw t5, 0(s2)
    add s3, s3, t5
    addi s2, s2, 4
    addi t4, t4, 1
    li t5, 8
    bne t4, t5, 1b
    CHECK 2, s3, 828
    RVTEST_PASS
worker:
    lw t2, 0x80(s0)
    lw a0, 0x80(s0)
    jalr ra, 0(t2)
    lw a0, 0x21c(s0)
2:  wfi
    j 2b
entry:
    add a0, a0, s1
    la t3, results
    slli t4, s1, 2
    add t3, t3, t4
    sw a0, 0(t3)
    ret
RVTEST_CODE_END
RVTEST_DATA_BEGIN
results: .word 0, 0, 0, 0, 0, 0, 0, 0
";
    // 8 workers: sum of (100 + k) for k = 0..8 = 828.
    passes("dispatch", src, 9);
}

#[test]
fn hardware_mutex_serializes_increments() {
    // 8 cores increment a shared counter 10 times each under hardware mutex 0.
    let src = "RVTEST_CODE_BEGIN
    csrr s1, mhartid
    andi s1, s1, 0x1f
    li s0, 0x10204000
    li t1, 0xff
    sw t1, 0x200(s0)
    sw t1, 0x20c(s0)
    la s2, counter
    li s3, 10
1:  lw t0, 0xc0(s0)
    lw t1, 0(s2)
    addi t1, t1, 1
    sw t1, 0(s2)
    sw zero, 0xc0(s0)
    addi s3, s3, -1
    bnez s3, 1b
    lw a0, 0x21c(s0)
    bnez s1, 2f
    lw t1, 0(s2)
    CHECK 2, t1, 80
    RVTEST_PASS
2:  wfi
    j 2b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
counter: .word 0
";
    passes("mutex", src, 8);
}

#[test]
fn timing_trace_shows_issue_cycle_and_stall_cause() {
    let src = "RVTEST_CODE_BEGIN
    li s2, 0x10000000
    lw a0, 0(s2)
    addi a1, a0, 1
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
";
    let elf = assemble("trace_timing", src, ATTRS);
    let out = common::mclsim(&["run", elf.to_str().unwrap(), "--trace-timing"]);
    let err = String::from_utf8_lossy(&out.stderr);
    let line = err
        .lines()
        .find(|l| l.contains("addi a1, a0, 1"))
        .unwrap_or_else(|| panic!("{err}"));
    assert!(line.contains("stall 1 load-use core 0:"), "{line}");
    let lw = err.lines().find(|l| l.contains("lw a0, 0(s2)")).unwrap();
    let cycle = |l: &str| l[1..l.find(']').unwrap()].trim().parse::<u64>().unwrap();
    assert_eq!(cycle(line), cycle(lw) + 2, "{lw}\n{line}");
}

#[test]
fn cores_woken_by_a_barrier_compete_from_their_wake_time() {
    // Core 1 spins, then arrives last at barrier 0 while core 0 sleeps there; both wake at the
    // same cycle and load the same word 200 times. The bank grants one load per cycle, so they
    // take turns and each waits about one cycle per load. (A scheduler that let the last arrival
    // run on past the other core's wake-up would grant it all its loads first and charge core 0
    // one long wait instead.)
    let setup =
        "slli t2, s1, 5\n1:  beqz t2, 2f\n    addi t2, t2, -1\n    j 1b\n2:  lw a0, 0x21c(s0)";
    let body = repeat("lw a0, 0(s2)", 200);
    let o = run(
        &assemble("wake_compete", &team_program(2, setup, &body), ATTRS),
        2,
    );
    let waits: Vec<u64> = o
        .regions
        .iter()
        .filter(|r| r.id == 1)
        .map(|r| r.counters.tcdm_contention)
        .collect();
    assert_eq!(waits.len(), 2);
    for &w in &waits {
        assert!((150..=250).contains(&w), "contention per core: {waits:?}");
    }
    let cycles = region_cycles(&o);
    for &c in &cycles {
        assert!((400..=400 + 12).contains(&c), "region cycles: {cycles:?}");
    }
}

/// A timing trace makes the same turns as a plain run, so it shows the run's own cycles (the
/// rotation that breaks ties follows the turns). On 9 cores (3 of them on FPU instance 0) racing
/// on a TCDM word, with atomics, misaligned loads, console output, and one core ending the run
/// while the others still work, every core's counters, the regions and the console are the same
/// with and without the trace, with the code in the test RAM and in L2 (through the instruction
/// cache), and when the cycle limit stops the run; so they are on 8 cores loading from the banks
/// a DMA transfer writes and meeting at a barrier.
#[test]
fn a_timing_trace_shows_the_runs_own_cycles() {
    let src = "RVTEST_CODE_BEGIN
    csrr s1, mhartid
    andi s1, s1, 0x1f
    li t0, 0x3f800000
    fmv.w.x fa1, t0
    fmv.w.x fa2, t0
    li s2, 0x10000000
    li s3, 0x102000f0
    li s4, 0x102000f8
    li s5, 1
    sw s5, 0(s4)
    li t1, 24
1:  fadd.s fa0, fa1, fa2
    fmul.s fa1, fa0, fa2
    lw t2, 0(s2)
    add t2, t2, s1
    sw t2, 0(s2)
    addi t3, s2, 4
    amoadd.w t3, s1, (t3)
    lw t4, 10(s2)
    addi t5, s1, 0x41
    sw t5, 0(s3)
    addi t1, t1, -1
    bnez t1, 1b
    sw s5, 4(s4)
    bnez s1, 2f
    li t6, 0x10200000
    sw zero, 0(t6)
2:  li t1, 200
3:  fadd.s fa0, fa0, fa1
    addi t1, t1, -1
    bnez t1, 3b
4:  j 4b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
";
    let both_until = |name: &str, elf: &std::path::Path, cores: u32, max_cycles: u64| {
        let p = Program::parse(&std::fs::read(elf).unwrap()).unwrap();
        let config = Config {
            cores,
            max_cycles,
            ..Config::default()
        };
        let plain = Machine::new(&p, &config).unwrap().run(None);
        let mut lines = Vec::new();
        let traced = {
            let mut tracer = Tracer::new(&mut lines, false, true);
            Machine::new(&p, &config).unwrap().run(Some(&mut tracer))
        };
        assert!(
            lines.len() > 1_000,
            "{name}: the trace has the instructions"
        );
        assert_eq!(plain.late_requests, 0, "{name}");
        assert_eq!(plain.cores, traced.cores, "{name}");
        assert_eq!(plain.regions, traced.regions, "{name}");
        assert_eq!(plain.console, traced.console, "{name}");
        assert_eq!(plain.exit, traced.exit, "{name}");
        plain
    };
    let both = |name: &str, elf: &std::path::Path, cores: u32| {
        let o = both_until(name, elf, cores, Config::default().max_cycles);
        assert!(o.exit.success(), "{name}: {}", o.exit);
        o
    };
    let elf = assemble("trace_same", src, ATTRS);
    let o = both("trace_same", &elf, 9);
    assert!(o.cores.iter().any(|c| c.counters.fpu_contention > 0));
    assert!(o.cores.iter().any(|c| c.counters.tcdm_contention > 0));
    // Stopped by the cycle limit: at the same point.
    let o = both_until("trace_same_limit", &elf, 9, 300);
    assert_eq!(o.exit, emulator::Exit::MaxCycles(300));
    // The same code in L2, fetched through the shared instruction cache.
    let l2 = assemble_linked("trace_same_l2", src, ATTRS, "link_l2.ld");
    let o = both("trace_same_l2", &l2, 9);
    assert!(o.cores.iter().any(|c| c.counters.icache_misses > 0));
    // DMA beats competing with the cores' loads for the banks, and the last core at the barrier
    // woken by its own arrival.
    let dma = assemble("trace_same_dma", &dma_program(2048, true), ATTRS);
    both("trace_same_dma", &dma, 8);
}
