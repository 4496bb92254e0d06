//! Bad options and bad programs for `mclsim run` beyond malformed ELF files (tests/bad_elf.rs):
//! an option that does not fit gets one `error:` line naming it and exit status 2; a program that
//! misuses a device (a DMA transfer outside memory, an overflowing dispatch FIFO) stops with a
//! line that says what and where, and exit status 1, in timing and in functional mode alike.

mod common;
use common::{assemble_linked, mclsim, text};
use emulator::{Config, Exit, LoadError, Machine, Program};

const ATTRS: &str = "+m,+a,+zicsr";

/// Assemble `body` (linked in L2 at 0x1C010000); it should end the run with `end`.
fn program(name: &str, body: &str) -> std::path::PathBuf {
    let src = format!(
        "    .section .text.init, \"ax\"
    .globl _start
_start:
{body}
end:
    li t0, 0x10200000
    sw zero, 0(t0)
1:  j 1b
"
    );
    assemble_linked(name, &src, ATTRS, "link_l2.ld")
}

/// Run `elf` with the library, in timing or functional mode.
fn run_lib(elf: &std::path::Path, timing: bool, cores: u32) -> Exit {
    let p = Program::parse(&std::fs::read(elf).unwrap()).unwrap();
    let config = Config {
        cores,
        timing,
        max_cycles: 10_000_000,
        ..Config::default()
    };
    Machine::new(&p, &config).unwrap().run(None).exit
}

/// `mclsim run` on `elf` with `extra` options: (exit status, last line before the host line).
fn run_cli(elf: &std::path::Path, extra: &[&str]) -> (Option<i32>, String) {
    let mut args = vec!["run", elf.to_str().unwrap()];
    args.extend_from_slice(extra);
    let out = mclsim(&args);
    let t = text(&out);
    assert!(!t.contains("panicked"), "{t}");
    let lines: Vec<&str> = t.lines().collect();
    let ending = lines
        .iter()
        .rev()
        .find(|l| !l.starts_with("host:"))
        .unwrap_or(&"")
        .to_string();
    (out.status.code(), ending)
}

#[test]
fn test_ram_must_fit_below_the_end_of_the_address_space() {
    let elf = program("test_ram_ok", "");
    // The largest test RAM reaches 0xffffffff exactly.
    let max = cost_models::memory_map::TEST_RAM_MAX;
    assert_eq!(max, 1 << 31);
    let (code, end) = run_cli(&elf, &["--test-ram", &max.to_string()]);
    assert_eq!((code, end.as_str()), (Some(0), "exit 0"));
    for bad in ["2147483649", "4294967295", "4294967296", "lots"] {
        let out = mclsim(&["run", elf.to_str().unwrap(), "--test-ram", bad]);
        let t = text(&out);
        assert_eq!(out.status.code(), Some(2), "{bad}: {t}");
        let first = t.lines().next().unwrap();
        assert!(
            first.starts_with(&format!(
                "error: invalid value '{bad}' for '--test-ram <TEST_RAM>'"
            )),
            "{bad}: {t}"
        );
        assert!(first.contains("2147483648"), "{bad}: the limit: {t}");
        assert!(!t.contains("panicked"), "{bad}: {t}");
    }
    // The library refuses it too, with an error rather than a panic.
    let p = Program::parse(&std::fs::read(&elf).unwrap()).unwrap();
    let config = Config {
        test_ram: max + 1,
        ..Config::default()
    };
    let e = Machine::new(&p, &config).err().unwrap();
    assert_eq!(e, LoadError::TestRamTooLarge(max + 1));
    assert!(e.to_string().contains("at most 2147483648 bytes"), "{e}");
}

/// Allocate a transfer id on the DMA channel of this core and write `words` to its command
/// register, then wait until the transfer is done.
fn dma_program(words: &[u32]) -> String {
    let mut s = String::from("    li t0, 0x10204400\n    lw t1, 0(t0)\n");
    for w in words {
        s.push_str(&format!("    li t2, {w:#x}\n    sw t2, 0(t0)\n"));
    }
    s.push_str("2:\n    lw t3, 4(t0)\n    bnez t3, 2b\n");
    s
}

const TO_L1: u32 = 1 << 17;
const TWO_D: u32 = 1 << 19;

/// A DMA transfer outside memory stops the run with the transfer and the range, in both modes,
/// instead of hanging (TCDM range wrapping past 0xffffffff) or being dropped while the program
/// reports success.
#[test]
fn dma_transfer_outside_memory_stops_the_run() {
    let cases: [(&str, Vec<u32>, &str); 5] = [
        (
            "dma_wrap",
            vec![TO_L1 | 2, 0xffff_fffd, 0x1c01_0000],
            "DMA bus error: transfer 0 of core 0 (L2 to L1, 2 bytes, TCDM 0xfffffffd, external \
             0x1c010000): TCDM side 0xfffffffd..0xffffffff is not inside L1 (0x10000000..0x10020000)",
        ),
        (
            "dma_past_l1",
            vec![64, 0x1001_fff0, 0x1c01_0000],
            "DMA bus error: transfer 0 of core 0 (L1 to L2, 64 bytes, TCDM 0x1001fff0, external \
             0x1c010000): TCDM side 0x1001fff0..0x10020030 is not inside L1 (0x10000000..0x10020000)",
        ),
        (
            "dma_unmapped",
            vec![TO_L1 | 64, 0x1000_0000, 0x3000_0000],
            "DMA bus error: transfer 0 of core 0 (L2 to L1, 64 bytes, TCDM 0x10000000, external \
             0x30000000): external side 0x30000000..0x30000040 is not in mapped RAM",
        ),
        (
            "dma_periph",
            vec![TO_L1 | 4, 0x1000_0000, 0x1020_0000],
            "external side 0x10200000..0x10200004 is not in mapped RAM",
        ),
        (
            "dma_2d_bigstride",
            vec![TO_L1 | TWO_D | 64, 0x1000_0000, 0x1c01_0000, 8, 0x4000_0000],
            "DMA bus error: transfer 0 of core 0 (L2 to L1, 64 bytes in rows of 8 bytes every \
             1073741824 bytes, TCDM 0x10000000, external 0x1c010000): external row 1 \
             0x5c010000..0x5c010008 is not in mapped RAM",
        ),
    ];
    for (name, words, message) in cases {
        let elf = program(name, &dma_program(&words));
        for timing in [true, false] {
            let exit = run_lib(&elf, timing, 1);
            assert!(matches!(exit, Exit::Dma(_)), "{name}: {exit}");
            assert!(exit.to_string().contains(message), "{name}: {exit}");
        }
        for mode in [&[][..], &["--functional"][..]] {
            let (code, end) = run_cli(&elf, mode);
            assert_eq!(code, Some(1), "{name} {mode:?}: {end}");
            assert!(end.contains(message), "{name} {mode:?}: {end}");
        }
    }
}

#[test]
fn dma_command_without_allocation_stops_the_run() {
    // Command words with no load of the command register first.
    let src = "    li t0, 0x10204400
    li t2, 0x20040
    sw t2, 0(t0)
    li t2, 0x10000000
    sw t2, 0(t0)
    li t2, 0x1c010000
    sw t2, 0(t0)
";
    let elf = program("dma_noalloc", src);
    let message = "DMA command error on core 0: word 0x00020040 written to the command register \
                   with no transfer id allocated (a load of the command register allocates one)";
    for timing in [true, false] {
        let exit = run_lib(&elf, timing, 1);
        assert_eq!(exit.to_string(), message);
    }
    let (code, end) = run_cli(&elf, &[]);
    assert_eq!((code, end.as_str()), (Some(1), message));
    let out = mclsim(&["run", elf.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "dma_error");
    assert_eq!(v["detail"]["command_word"], 0x20040);
    assert_eq!(v["message"], message);
}

/// Valid transfers are unaffected: the largest one, ending exactly at the end of L1, and a 2D one,
/// both copy their bytes (compared with the program's own code in L2).
#[test]
fn dma_transfers_inside_memory_still_run() {
    let src = format!(
        "{}    li t4, 0x10010001
    lbu a0, 0(t4)
    li t5, 0x1c010000
    lbu a1, 0(t5)
    bne a0, a1, fail
    beqz a0, fail
    li t4, 0x1001ffff
    lbu a0, 0(t4)
{}    li t4, 0x10000000
    lw a0, 12(t4)
    lw a1, 0x14(t5)
    bne a0, a1, fail
    j end
fail:
    li t0, 0x10200000
    li t1, 7
    sw t1, 0(t0)
",
        dma_program(&[TO_L1 | 0x1ffff, 0x1000_0001, 0x1c00_0000]),
        dma_program(&[TO_L1 | TWO_D | 16, 0x1000_0000, 0x1c01_0000, 8, 0x10]),
    );
    let elf = program("dma_ok", &src);
    for timing in [true, false] {
        assert_eq!(run_lib(&elf, timing, 1), Exit::Code(0));
    }
}

/// Pushing to the dispatch FIFO with nobody popping stops the run at the FIFO's depth (it used to
/// grow without bound: 700 MB in 10 M cycles); pushing and popping within the depth still works.
#[test]
fn dispatch_fifo_overflow_stops_the_run() {
    let src = "    li t0, 0x10204080
    li t1, 0x1ff
    sw t1, 4(t0)
1:  sw t1, 0(t0)
    j 1b
";
    let elf = program("dispatch_flood", src);
    let message = "dispatch FIFO overflow: core 0 pushed 0x000001ff while core 0 still had 8 \
                   values not popped (the FIFO holds 8; the hardware would overwrite one)";
    for timing in [true, false] {
        assert_eq!(run_lib(&elf, timing, 1).to_string(), message);
    }
    for mode in [&["--functional"][..], &[][..]] {
        let (code, end) = run_cli(&elf, mode);
        assert_eq!((code, end.as_str()), (Some(1), message), "{mode:?}");
    }
    let out = mclsim(&["run", elf.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["status"], "dispatch_overflow");
    assert_eq!(v["detail"]["depth"], 8);

    // Eight values fit: push 1..=8, pop them back in order.
    let src = "    li t0, 0x10204080
    li t1, 1
    sw t1, 4(t0)
    li t2, 9
2:  sw t1, 0(t0)
    addi t1, t1, 1
    bne t1, t2, 2b
    li t1, 1
3:  lw t3, 0(t0)
    bne t3, t1, fail
    addi t1, t1, 1
    bne t1, t2, 3b
    j end
fail:
    li t0, 0x10200000
    li t1, 7
    sw t1, 0(t0)
";
    let elf = program("dispatch_eight", src);
    for timing in [true, false] {
        assert_eq!(run_lib(&elf, timing, 1), Exit::Code(0));
    }
}
