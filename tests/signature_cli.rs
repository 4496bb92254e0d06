//! `mclsim run --signature`: the memory between the ELF symbols `begin_signature` and
//! `end_signature` is written after the run in Spike's `+signature=` format (lowercase hex, one
//! line per 4, 8 or 16 bytes, the highest address first, a short last line padded with zeros), and
//! bad input (missing or misordered symbols, unaligned or unmapped regions, an unwritable file, a
//! granularity other than 4/8/16) gets one `error:` line and exit status 2.

mod common;
use common::{assemble, mclsim, text};
use std::path::{Path, PathBuf};

const ATTRS: &str = "+m,+zicsr";

/// A program that stores `stores` (one instruction a line, `s0` = begin_signature) and passes;
/// `data` is the signature region, with the labels `begin_signature`/`end_signature` where the
/// test puts them.
fn program(name: &str, stores: &str, data: &str) -> PathBuf {
    let src = format!(
        "RVTEST_CODE_BEGIN
    la s0, begin_signature
{stores}
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
{data}
"
    );
    assemble(name, &src, ATTRS)
}

fn out_path(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("signatures");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(format!("{name}.signature"))
}

/// Run with `--signature` (and `extra`); (exit status, all output).
fn run(elf: &Path, sig: &Path, extra: &[&str]) -> (Option<i32>, String) {
    let mut args = vec![
        "run",
        elf.to_str().unwrap(),
        "--functional",
        "--signature",
        sig.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = mclsim(&args);
    let t = text(&out);
    assert!(!t.contains("panicked"), "{t}");
    (out.status.code(), t)
}

/// A bad-input run: exit 2, one `error:` line that contains `what`.
fn assert_refused(elf: &Path, sig: &Path, extra: &[&str], what: &str) {
    let (code, t) = run(elf, sig, extra);
    assert_eq!(code, Some(2), "{t}");
    let errors: Vec<_> = t.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(errors.len(), 1, "{t}");
    assert!(errors[0].contains(what), "expected {what:?} in: {t}");
}

const SIX_WORDS: &str = "    .align 4
    .globl begin_signature
begin_signature:
    .word 0xdeadbeef, 0xdeadbeef, 0xdeadbeef, 0xdeadbeef, 0xdeadbeef, 0xdeadbeef
    .globl end_signature
end_signature:
    .word 0x11111111";

const STORES: &str = "    li t0, 0x01234567
    sw t0, 0(s0)
    li t0, 0x89abcdef
    sw t0, 4(s0)
    li t0, 0xa5
    sb t0, 9(s0)
    li t0, 0xfedc
    sh t0, 14(s0)
    sw zero, 16(s0)";

#[test]
fn words_are_written_one_a_line_after_the_run() {
    let elf = program("sig_words", STORES, SIX_WORDS);
    let sig = out_path("words");
    let (code, t) = run(&elf, &sig, &[]);
    assert_eq!(code, Some(0), "{t}");
    assert_eq!(
        std::fs::read_to_string(&sig).unwrap(),
        "01234567\n89abcdef\ndeada5ef\nfedcbeef\n00000000\ndeadbeef\n"
    );
    // The timing model gives the same signature.
    let sig_timed = out_path("words_timed");
    let out = mclsim(&[
        "run",
        elf.to_str().unwrap(),
        "--signature",
        sig_timed.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out));
    assert_eq!(
        std::fs::read(&sig_timed).unwrap(),
        std::fs::read(&sig).unwrap()
    );
}

#[test]
fn wider_lines_put_the_highest_address_first_and_pad_the_last_line() {
    let elf = program("sig_wide", STORES, SIX_WORDS);
    let sig = out_path("wide8");
    let (code, t) = run(&elf, &sig, &["--signature-granularity", "8"]);
    assert_eq!(code, Some(0), "{t}");
    assert_eq!(
        std::fs::read_to_string(&sig).unwrap(),
        "89abcdef01234567\nfedcbeefdeada5ef\ndeadbeef00000000\n"
    );
    let sig = out_path("wide16");
    let (code, t) = run(&elf, &sig, &["--signature-granularity", "16"]);
    assert_eq!(code, Some(0), "{t}");
    assert_eq!(
        std::fs::read_to_string(&sig).unwrap(),
        "fedcbeefdeada5ef89abcdef01234567\n0000000000000000deadbeef00000000\n"
    );
}

#[test]
fn an_empty_region_gives_an_empty_file_and_a_failing_run_still_dumps() {
    let empty = "    .globl begin_signature
    .globl end_signature
begin_signature:
end_signature:
    .word 0";
    let elf = program("sig_empty", "", empty);
    let sig = out_path("empty");
    let (code, t) = run(&elf, &sig, &[]);
    assert_eq!(code, Some(0), "{t}");
    assert_eq!(std::fs::read_to_string(&sig).unwrap(), "");
    // A program that fails test 3 after its stores: exit status 3, the signature is written.
    let failing = format!("{STORES}\n    li gp, 3\n    j fail");
    let elf = program("sig_failing", &failing, SIX_WORDS);
    let sig = out_path("failing");
    let (code, t) = run(&elf, &sig, &[]);
    assert_eq!(code, Some(3), "{t}");
    assert!(std::fs::read_to_string(&sig)
        .unwrap()
        .starts_with("01234567\n89abcdef\n"));
}

#[test]
fn bad_signature_input_is_refused_before_the_run() {
    let sig = out_path("refused");
    let missing = program(
        "sig_missing",
        "",
        "    .globl begin_signature\nbegin_signature: .word 0",
    );
    assert_refused(&missing, &sig, &[], "no `end_signature` symbol");
    let reversed = program(
        "sig_reversed",
        "",
        "    .globl end_signature\nend_signature: .word 0\n    .globl begin_signature\nbegin_signature: .word 0",
    );
    assert_refused(&reversed, &sig, &[], "lies before begin_signature");
    let unaligned = program(
        "sig_unaligned",
        "",
        "    .align 4\n    .byte 0\n    .globl begin_signature\nbegin_signature: .byte 0, 0, 0, 0\n    .globl end_signature\nend_signature: .word 0",
    );
    assert_refused(&unaligned, &sig, &[], "must be word-aligned");
    // Absolute symbols outside RAM (0x20000000 is not mapped).
    let unmapped = program(
        "sig_unmapped",
        "",
        "    .globl begin_signature\n    .globl end_signature\n    .set begin_signature, 0x20000000\n    .set end_signature, 0x20000010\n    .word 0",
    );
    assert_refused(&unmapped, &sig, &[], "not inside one RAM region");
    // A file in a directory that does not exist.
    let good = program("sig_good", STORES, SIX_WORDS);
    let nowhere = out_path("no_such_dir").join("x.signature");
    assert_refused(&good, &nowhere, &[], "cannot write the signature file");
    for bad in ["0", "2", "12", "32", "four"] {
        assert_refused(
            &good,
            &sig,
            &["--signature-granularity", bad],
            "--signature-granularity",
        );
    }
    // The granularity alone, without a signature file, is refused too.
    let out = mclsim(&[
        "run",
        good.to_str().unwrap(),
        "--signature-granularity",
        "8",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out));
    assert!(text(&out).starts_with("error:"), "{}", text(&out));
    // Without --signature nothing is needed of the program.
    let out = mclsim(&["run", missing.to_str().unwrap(), "--functional"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out));
}
