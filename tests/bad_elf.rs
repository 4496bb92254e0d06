//! Bad input to `mclsim run`: each malformed-ELF case gets one clear error line and exit status 2,
//! and no truncation or corruption of a valid file makes the loader panic.

mod common;
use common::{mclsim, text};
use emulator::{LoadError, Program};

/// A minimal ELF32 executable with the given PT_LOAD segments (vaddr, bytes, memsz).
fn elf(segments: &[(u32, &[u8], u32)], class: u8, machine: u16) -> Vec<u8> {
    let phoff = 52u32;
    let data_off = phoff + 32 * segments.len() as u32;
    let mut out = Vec::new();
    out.extend_from_slice(b"\x7fELF");
    out.extend_from_slice(&[class, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    out.extend_from_slice(&2u16.to_le_bytes()); // ET_EXEC
    out.extend_from_slice(&machine.to_le_bytes());
    out.extend_from_slice(&1u32.to_le_bytes());
    out.extend_from_slice(&segments.first().map_or(0, |s| s.0).to_le_bytes()); // entry
    out.extend_from_slice(&phoff.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes()); // shoff
    out.extend_from_slice(&0u32.to_le_bytes()); // flags
    out.extend_from_slice(&52u16.to_le_bytes());
    out.extend_from_slice(&32u16.to_le_bytes());
    out.extend_from_slice(&(segments.len() as u16).to_le_bytes());
    out.extend_from_slice(&40u16.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    let mut off = data_off;
    for (vaddr, data, memsz) in segments {
        for v in [1, off, *vaddr, *vaddr, data.len() as u32, *memsz, 7, 4] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        off += data.len() as u32;
    }
    for (_, data, _) in segments {
        out.extend_from_slice(data);
    }
    out
}

/// `sw` of 1 to the end-of-computation register, then a loop.
const PROGRAM: &[u8] = &[
    0xb7, 0x02, 0x20, 0x10, // lui t0, 0x10200
    0x13, 0x03, 0x00, 0x00, // addi t1, zero, 0
    0x23, 0xa0, 0x62, 0x00, // sw t1, 0(t0)
    0x6f, 0x00, 0x00, 0x00, // j .
];

fn run_file(name: &str, bytes: &[u8]) -> (Option<i32>, String) {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad_elf");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    let out = mclsim(&["run", p.to_str().unwrap()]);
    (out.status.code(), text(&out))
}

fn assert_error(name: &str, bytes: &[u8], message: &str) {
    let (code, t) = run_file(name, bytes);
    assert_eq!(code, Some(2), "{name}: {t}");
    assert_eq!(t.lines().count(), 1, "{name}: one line expected, got {t}");
    assert!(t.starts_with("error: "), "{name}: {t}");
    assert!(t.contains(message), "{name}: expected `{message}` in {t}");
    assert!(!t.contains("panicked"), "{name}: {t}");
}

#[test]
fn valid_minimal_elf_runs() {
    let (code, t) = run_file("ok.elf", &elf(&[(0x1c01_0000, PROGRAM, 16)], 1, 243));
    assert_eq!(code, Some(0), "{t}");
    assert!(t.contains("exit 0"), "{t}");
}

#[test]
fn not_an_elf() {
    assert_error("text.elf", b"hello, world\n", "not an ELF file");
    assert_error("empty.elf", b"", "not an ELF file");
}

#[test]
fn wrong_class() {
    assert_error(
        "elf64.elf",
        &elf(&[(0x1c01_0000, PROGRAM, 16)], 2, 243),
        "ELF64, expected ELF32",
    );
}

#[test]
fn wrong_machine() {
    assert_error(
        "x86.elf",
        &elf(&[(0x1c01_0000, PROGRAM, 16)], 1, 3),
        "e_machine = 3",
    );
}

#[test]
fn data_encoding() {
    let mut bytes = elf(&[(0x1c01_0000, PROGRAM, 16)], 1, 243);
    bytes[5] = 0; // EI_DATA: ELFDATANONE, invalid
    assert_error(
        "endian0.elf",
        &bytes,
        "invalid ELF data encoding: EI_DATA = 0, expected 1 (little-endian)",
    );
    bytes[5] = 7;
    assert_error("endian7.elf", &bytes, "EI_DATA = 7");
    bytes[5] = 2; // ELFDATA2MSB
    assert_error("bigendian.elf", &bytes, "big-endian ELF");
}

#[test]
fn odd_entry_point() {
    let mut bytes = elf(&[(0x1c01_0000, PROGRAM, 16)], 1, 243);
    bytes[24..28].copy_from_slice(&0x1c01_0001u32.to_le_bytes());
    assert_eq!(
        Program::parse(&bytes).map(|p| p.entry),
        Err(LoadError::OddEntry(0x1c01_0001))
    );
    assert_error(
        "odd_entry.elf",
        &bytes,
        "entry point 0x1c010001 is odd: instructions start at even addresses",
    );
    // 2 mod 4 is a legal entry (compressed code).
    bytes[24..28].copy_from_slice(&0x1c01_0002u32.to_le_bytes());
    assert_eq!(Program::parse(&bytes).map(|p| p.entry), Ok(0x1c01_0002));
}

#[test]
fn no_loadable_segment() {
    let message = "no loadable segment: the ELF has no PT_LOAD segment with p_memsz > 0";
    assert_error("noseg.elf", &elf(&[], 1, 243), message);
    // A PT_LOAD segment of 0 bytes loads nothing either.
    let empty: &[u8] = &[];
    assert_error(
        "empty_seg.elf",
        &elf(&[(0x1c01_0000, empty, 0)], 1, 243),
        message,
    );
}

#[test]
fn segment_outside_memory() {
    let bytes = elf(&[(0x2000_0000, PROGRAM, 16)], 1, 243);
    assert_error(
        "outside.elf",
        &bytes,
        "segment at 0x20000000 of 16 bytes lies outside mapped RAM",
    );
    // Straddling the end of L1.
    let bytes = elf(&[(0x1001_fff8, PROGRAM, 16)], 1, 243);
    assert_error("straddle.elf", &bytes, "outside mapped RAM");
    // memsz reaching past the end of the address space.
    let bytes = elf(&[(0xffff_fff0, PROGRAM, 0x100)], 1, 243);
    assert_error("wrap.elf", &bytes, "outside mapped RAM");
}

#[test]
fn overlapping_segments() {
    let bytes = elf(
        &[(0x1c01_0000, PROGRAM, 16), (0x1c01_0008, PROGRAM, 16)],
        1,
        243,
    );
    assert_error(
        "overlap.elf",
        &bytes,
        "segments overlap: 0x1c010000 and 0x1c010008",
    );
}

#[test]
fn truncated_file() {
    let good = elf(&[(0x1c01_0000, PROGRAM, 16)], 1, 243);
    assert_error("trunc.elf", &good[..good.len() - 4], "truncated ELF file");
    assert_error("trunc_hdr.elf", &good[..30], "truncated ELF file");
    // Every prefix of a valid file is rejected by the loader without panicking.
    for n in 0..good.len() {
        let r = std::panic::catch_unwind(|| Program::parse(&good[..n]));
        let r = r.unwrap_or_else(|_| panic!("loader panicked on a {n}-byte prefix"));
        assert!(r.is_err(), "a {n}-byte prefix was accepted");
    }
}

#[test]
fn filesz_larger_than_memsz() {
    let bytes = elf(&[(0x1c01_0000, PROGRAM, 8)], 1, 243);
    assert!(matches!(
        Program::parse(&bytes),
        Err(LoadError::Malformed(_))
    ));
    assert_error("filesz.elf", &bytes, "p_filesz 16 > p_memsz 8");
}

/// Random corruption of the bundled firmware never panics the loader.
#[test]
fn corrupted_firmware_never_panics() {
    let good = mclsim::firmware::ELF;
    let mut x = 0x9e37_79b9u32;
    for _ in 0..2000 {
        let mut bad = good.to_vec();
        for _ in 0..4 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            let i = (x as usize) % bad.len().min(4096);
            bad[i] = (x >> 8) as u8;
        }
        let r = std::panic::catch_unwind(|| Program::parse(&bad).map(|p| p.entry));
        assert!(r.is_ok(), "loader panicked");
    }
}

#[test]
fn missing_file() {
    let out = mclsim(&["run", "/nonexistent/program.elf"]);
    let t = text(&out);
    assert_eq!(out.status.code(), Some(2), "{t}");
    assert!(
        t.starts_with("error: cannot read /nonexistent/program.elf"),
        "{t}"
    );
}
