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
