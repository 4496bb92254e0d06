//! Decode round trip with LLVM: words our decoder accepts, disassembled by us and reassembled by
//! LLVM's assembler, must give back the same encoding.
//!
//! The words are pseudo-random 32-bit words, words built from every registry row (every extension
//! the registry has, whatever helper added it) with random operand bits, and every 16-bit halfword.
//! We keep those our decoder accepts, disassemble them (`Inst::disasm`, LLVM's canonical syntax
//! without aliases), and assemble all the texts in two batches with `llc` (the rustup component
//! `llvm-tools`), exactly as `tools/gen_vectors.py` does: 32-bit words without the C extension (so
//! the assembler does not compress them), 16-bit words with it. Each encoding LLVM gives back must
//! equal our word bit for bit, except in the fields listed in [`IGNORED`]: fields an encoding
//! ignores, which the decoder accepts with any value but the assembler always writes as zero.
//! A word LLVM cannot assemble from our text is a failure too.
//!
//! A second test checks the decoder against LLVM's disassembler (`llvm-objdump`) in both
//! directions: every halfword, and random and row-derived 32-bit words, accepted or not (see
//! [`llvm_disassembler_agrees_with_our_decoder`] for what it compares).
//!
//! If `llc` is missing the tests fail and say to run `rustup component add llvm-tools`.

use emulator::isa::{decode, registry};
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// Target features: every extension the emulator implements (as `tools/gen_vectors.py` uses).
const ATTRS: &str =
    "+m,+a,+f,+zfh,+zicsr,+zifencei,+xcvalu,+xcvmem,+xcvsimd,+xcvelw,+xcvmac,+xcvbi,+xcvbitmanip";

/// Fields, by mnemonic, that an encoding ignores: the decoder accepts any value there, and LLVM
/// (which cannot express them in assembly) writes zeros. Everything else is compared.
///
/// * `fence`: `fm` (31:28), `rs1` (19:15) and `rd` (11:7). The spec says base implementations
///   ignore `rs1`/`rd` and treat reserved `fm` values as `fm = 0` (`fence.tso` has a row of its
///   own, an exact word).
/// * `fence.i`: `imm` (31:20), `rs1` and `rd`, which the spec says implementations ignore.
const IGNORED: &[(&str, u32)] = &[("fence", 0xf00f_8f80), ("fence.i", 0xffff_8f80)];

/// Words that LLVM's disassembler decodes but its assembler refuses to write back:
/// * the `cv.{srl,sra,sll}.sci.{h,b}` shifts with an immediate at or above the lane width: LLVM's
///   assembler takes 0-15 (`.h`) and 0-7 (`.b`); its disassembler (and ours) decode the whole
///   6-bit field, and the CV32E40P uses only its low 4 or 3 bits;
/// * `cv.bitrev` with a radix field (bits 29:27) above 3: the assembler takes 0-3, the
///   disassembler decodes 3 bits, and the hardware uses the low 2.
///
/// These words are still checked against `llvm-objdump` by
/// [`llvm_disassembler_agrees_with_our_decoder`].
fn assembler_refuses_what_llvm_decodes(name: &str, msg: &str) -> bool {
    let known = ["cv.srl.sci.", "cv.sra.sci.", "cv.sll.sci.", "cv.bitrev"]
        .iter()
        .any(|p| name.starts_with(p));
    known && msg.contains("immediate must be an integer in the range [0, ")
}

/// Path of an LLVM tool from the rustup component `llvm-tools`; panics with instructions when it
/// is not installed.
fn llvm_tool(name: &str) -> PathBuf {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let run = |args: &[&str]| {
        let out = Command::new(&rustc)
            .args(args)
            .output()
            .unwrap_or_else(|e| panic!("cannot run {rustc}: {e}"));
        String::from_utf8(out.stdout).unwrap()
    };
    let sysroot = run(&["--print", "sysroot"]);
    let host = run(&["-vV"])
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_owned))
        .expect("rustc -vV prints the host");
    let path = PathBuf::from(sysroot.trim())
        .join("lib/rustlib")
        .join(host)
        .join("bin")
        .join(name);
    assert!(
        path.exists(),
        "{} not found: run `rustup component add llvm-tools` (the LLVM oracle needs {name})",
        path.display()
    );
    path
}

/// Run `llc` on module-level assembly lines; returns stdout and stderr.
fn llc(lines: &[String], attrs: &str, filetype: &str, out: &str) -> (String, String) {
    let mut ll = String::new();
    for l in lines {
        let escaped = l.replace('\\', "\\5C").replace('"', "\\22");
        ll.push_str(&format!("module asm \"{escaped}\"\n"));
    }
    let mut child = Command::new(llvm_tool("llc"))
        .args([
            "-mtriple=riscv32",
            &format!("-mattr={attrs}"),
            &format!("-filetype={filetype}"),
            "-show-mc-encoding",
            "-riscv-no-aliases",
            "-o",
            out,
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run llc");
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        stdin.write_all(ll.as_bytes()).unwrap();
    });
    let output = child.wait_with_output().expect("llc output");
    writer.join().unwrap();
    (
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Assemble the lines; one result per line: the encoding's bytes or LLVM's error.
fn assemble(lines: &[String], compressed: bool) -> Vec<Result<Vec<u8>, String>> {
    let attrs = if compressed {
        format!("{ATTRS},+c")
    } else {
        ATTRS.to_string()
    };
    let (stdout, stderr) = llc(lines, &attrs, "asm", "-");
    // Errors name the line: `<inline asm>:LINE:COL: error: message`.
    let mut errors: BTreeMap<usize, String> = BTreeMap::new();
    for l in stderr.lines() {
        let Some(rest) = l.strip_prefix("<inline asm>:") else {
            continue;
        };
        let mut parts = rest.splitn(3, ':');
        let (Some(n), Some(_), Some(msg)) = (parts.next(), parts.next(), parts.next()) else {
            continue;
        };
        if let (Ok(n), Some(msg)) = (n.parse::<usize>(), msg.trim().strip_prefix("error:")) {
            errors.entry(n).or_insert_with(|| msg.trim().to_string());
        }
    }
    let mut encodings = stdout.lines().filter_map(|l| {
        let enc = l
            .split_once("# encoding: [")?
            .1
            .trim_end()
            .strip_suffix(']')?;
        Some(
            enc.split(',')
                .map(|b| u8::from_str_radix(b.trim().trim_start_matches("0x"), 16))
                .collect::<Result<Vec<u8>, _>>()
                .map_err(|_| format!("unparsed encoding [{enc}]")),
        )
    });
    let results: Vec<_> = (1..=lines.len())
        .map(|n| match errors.get(&n) {
            Some(msg) => Err(msg.clone()),
            None => encodings
                .next()
                .unwrap_or_else(|| Err("no encoding in llc's output".into())),
        })
        .collect();
    assert!(
        encodings.next().is_none(),
        "llc printed more encodings than lines; stderr:\n{stderr}"
    );
    results
}

/// Deterministic xorshift64 generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 16) as u32
    }
}

/// The words to round-trip: (length, word) for every word we decode.
fn words() -> BTreeSet<(u8, u32)> {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut set = BTreeSet::new();
    let mut add = |w: u32| {
        if let Some(i) = decode(w) {
            set.insert((i.len, i.raw));
        }
    };
    for _ in 0..100_000 {
        add(rng.next() | 3);
    }
    for e in &registry().rows {
        let n = if e.len == 4 { 64 } else { 0 };
        for _ in 0..n {
            add((rng.next() & !e.mask) | e.matches);
        }
        // Boundary operand fields: all zeros and all ones outside the mask.
        let top = if e.len == 4 { u32::MAX } else { 0xffff };
        add(e.matches);
        add((top & !e.mask) | e.matches);
    }
    for w in (0..0x1_0000).filter(|w| w & 3 != 3) {
        add(w);
    }
    set
}

#[test]
fn llvm_reassembles_our_disassembly_to_the_same_encoding() {
    let all = words();
    let mut failures = Vec::new();
    let mut per_ext: BTreeMap<&str, usize> = BTreeMap::new();
    for len in [4u8, 2] {
        let batch: Vec<u32> = all
            .iter()
            .filter(|(l, _)| *l == len)
            .map(|&(_, w)| w)
            .collect();
        let texts: Vec<String> = batch.iter().map(|&w| decode(w).unwrap().disasm()).collect();
        let results = assemble(&texts, len == 2);
        for ((&w, text), res) in batch.iter().zip(&texts).zip(results) {
            let inst = decode(w).unwrap();
            let e = inst.encoding().unwrap();
            *per_ext.entry(e.ext).or_default() += 1;
            let bytes = match res {
                Ok(b) => b,
                Err(msg) if assembler_refuses_what_llvm_decodes(e.name, &msg) => continue,
                Err(msg) => {
                    failures.push(format!("{w:08x} `{text}`: LLVM rejects it: {msg}"));
                    continue;
                }
            };
            if bytes.len() != len as usize {
                failures.push(format!(
                    "{w:08x} `{text}`: LLVM encodes it in {} bytes, not {len}",
                    bytes.len()
                ));
                continue;
            }
            let enc = bytes
                .iter()
                .rev()
                .fold(0u32, |acc, &b| (acc << 8) | b as u32);
            let ignored = IGNORED
                .iter()
                .find(|(n, _)| *n == e.name)
                .map_or(0, |&(_, m)| m);
            let diff = (enc ^ w) & !ignored;
            if diff != 0 {
                failures.push(format!(
                    "{w:08x} `{text}`: LLVM encodes {enc:08x} (differing bits {diff:08x})"
                ));
            } else if enc != w && decode(enc).map(|i| i.disasm()).as_deref() != Some(text) {
                failures.push(format!(
                    "{w:08x} `{text}`: LLVM's {enc:08x} does not decode to the same text"
                ));
            }
        }
    }
    println!("round-tripped {} words: {per_ext:?}", all.len());
    assert!(
        per_ext.get("rv32i").is_some_and(|&n| n > 1000)
            && per_ext.get("c").is_some_and(|&n| n > 30_000),
        "too few words round-tripped: {per_ext:?}"
    );
    assert!(
        failures.is_empty(),
        "{} words do not round-trip through LLVM (first 50):\n{}",
        failures.len(),
        failures[..failures.len().min(50)].join("\n")
    );
}

/// LLVM's disassembler text (`llvm-objdump -M no-aliases`) for each (length, word), `None` where
/// it does not decode the word; branch and jump targets are turned back into pc-relative offsets.
fn llvm_disassemble(words: &[(u8, u32)]) -> BTreeMap<(u8, u32), Option<String>> {
    let lines: Vec<String> = words
        .iter()
        .map(|&(len, w)| format!(".insn {len}, 0x{w:0width$x}", width = 2 * len as usize))
        .collect();
    let obj = std::env::temp_dir().join(format!("mclsim-roundtrip-{}.o", std::process::id()));
    let (_, stderr) = llc(&lines, &format!("{ATTRS},+c"), "obj", obj.to_str().unwrap());
    assert!(obj.exists(), "llc produced no object:\n{stderr}");
    let out = Command::new(llvm_tool("llvm-objdump"))
        .args(["-d", "-M", "no-aliases", "--no-print-imm-hex"])
        .arg(format!("--mattr={ATTRS},+c"))
        .arg(&obj)
        .output()
        .expect("run llvm-objdump");
    std::fs::remove_file(&obj).ok();
    let text = String::from_utf8(out.stdout).unwrap();
    let mut map = BTreeMap::new();
    for line in text.lines() {
        // `   addr: hex   \tmnemonic\toperands`
        let Some((addr, rest)) = line.trim_start().split_once(':') else {
            continue;
        };
        let (Ok(addr), Some((hex, asm))) = (
            u32::from_str_radix(addr, 16),
            rest.trim_start().split_once(char::is_whitespace),
        ) else {
            continue;
        };
        let Ok(w) = u32::from_str_radix(hex, 16) else {
            continue;
        };
        let tokens: Vec<String> = asm
            .split_whitespace()
            .filter(|t| !t.starts_with('<'))
            .map(|t| match t.strip_prefix("0x") {
                // Only branch and jump targets are printed in hex (`--no-print-imm-hex`).
                Some(target) => {
                    let target = u32::from_str_radix(target, 16).unwrap();
                    (target.wrapping_sub(addr) as i32).to_string()
                }
                None => t.to_string(),
            })
            .collect();
        let asm = tokens.join(" ");
        map.insert((hex.len() as u8 / 2, w), (!asm.is_empty()).then_some(asm));
    }
    assert_eq!(map.len(), words.len(), "llvm-objdump output not understood");
    map
}

/// Does `text` name a CSR by number where LLVM's `llvm` names the same instruction's CSR?
fn csr_number_for_name(ours: &str, llvm: &str) -> bool {
    let (o, l): (Vec<&str>, Vec<&str>) = (ours.split(' ').collect(), llvm.split(' ').collect());
    o.len() == 4
        && o[0].starts_with("csrr")
        && o.len() == l.len()
        && o[0] == l[0]
        && o[1] == l[1]
        && o[3] == l[3]
        && o[2].trim_end_matches(',').parse::<u32>().is_ok()
}

/// The other direction, with LLVM's disassembler: every halfword, and the random and row-derived
/// 32-bit words whether we decode them or not.
///
/// * Compressed: we decode exactly the halfwords LLVM decodes, with the same text, except the
///   all-zero halfword (the spec's defined illegal instruction, which LLVM names `c.unimp`).
/// * 32-bit words we decode: LLVM's text must be ours, except that the words with nonzero
///   [`IGNORED`] fields do not decode in LLVM, and that a CSR we print by number may have a name
///   in LLVM (the CSR name table is the emulator's; the round trip checks the numbers agree).
/// * 32-bit words we reject: LLVM must not decode them as an instruction the registry has a row
///   for (a mnemonic we implement but an encoding of it we miss). Instructions of extensions not
///   (yet) in the registry are only counted.
#[test]
fn llvm_disassembler_agrees_with_our_decoder() {
    let mut rng = Rng(0x5851_f42d_4c95_7f2d);
    let mut words: BTreeSet<(u8, u32)> = (0..0x1_0000)
        .filter(|w| w & 3 != 3)
        .map(|w| (2, w))
        .collect();
    // 32-bit words only: low bits 11 and bits 4:2 != 111 (those prefixes mark longer lengths,
    // which LLVM's disassembler would consume as such).
    let mut add32 = |w: u32| {
        let w = w | 3;
        if w & 0x1c != 0x1c {
            words.insert((4, w));
        }
    };
    for _ in 0..100_000 {
        add32(rng.next());
    }
    for e in registry().rows.iter().filter(|e| e.len == 4) {
        for _ in 0..64 {
            add32((rng.next() & !e.mask) | e.matches);
        }
    }
    let words: Vec<(u8, u32)> = words.into_iter().collect();
    let llvm = llvm_disassemble(&words);
    let names: BTreeSet<&str> = registry().rows.iter().map(|e| e.name).collect();
    let mut failures = Vec::new();
    let mut tolerated: BTreeMap<&str, usize> = BTreeMap::new();
    for (&(len, w), theirs) in &llvm {
        let inst = decode(w);
        let ours = inst.map(|i| i.disasm());
        let theirs = theirs.as_deref();
        if len == 2 {
            let theirs = if w == 0 && theirs == Some("c.unimp") {
                None
            } else {
                theirs
            };
            if ours.as_deref() != theirs {
                failures.push(format!("{w:04x}: ours {ours:?}, LLVM {theirs:?}"));
            }
            continue;
        }
        match (ours.as_deref(), theirs) {
            (Some(o), Some(t)) if o == t => {}
            (Some(o), Some(t)) if csr_number_for_name(o, t) => {
                *tolerated
                    .entry("CSR by number where LLVM has a name")
                    .or_default() += 1;
            }
            (Some(o), None) => {
                let e = inst.unwrap().encoding().unwrap();
                let ignored = IGNORED
                    .iter()
                    .find(|(n, _)| *n == e.name)
                    .map_or(0, |&(_, m)| m);
                if w & ignored != 0 {
                    *tolerated.entry("nonzero ignored fields").or_default() += 1;
                } else {
                    failures.push(format!("{w:08x}: ours `{o}`, LLVM does not decode it"));
                }
            }
            (None, Some(t)) => {
                let m = t.split(' ').next().unwrap();
                if names.contains(m) {
                    failures.push(format!("{w:08x}: LLVM decodes `{t}`, we reject it"));
                } else {
                    *tolerated
                        .entry("LLVM decodes, not in the registry")
                        .or_default() += 1;
                }
            }
            (None, None) => {}
            (Some(o), Some(t)) => failures.push(format!("{w:08x}: ours `{o}`, LLVM `{t}`")),
        }
    }
    println!("checked {} words; tolerated: {tolerated:?}", llvm.len());
    assert!(
        failures.is_empty(),
        "{} words decode differently from llvm-objdump (first 50):\n{}",
        failures.len(),
        failures[..failures.len().min(50)].join("\n")
    );
}

/// The `llc` wrapper maps LLVM's errors to their lines and the encodings to the others.
#[test]
fn assembler_wrapper_reports_errors_by_line() {
    let lines = ["bogus a0", "lui a0, 74565", "c.nop 0", "c.addi a0, 1"].map(String::from);
    let r = assemble(&lines, true);
    assert!(
        r[0].as_ref().is_err_and(|e| e.contains("unrecognized")),
        "{r:?}"
    );
    assert_eq!(r[1], Ok(vec![0x37, 0x55, 0x34, 0x12]));
    assert!(r[2].is_err(), "{r:?}");
    assert_eq!(r[3], Ok(vec![0x05, 0x05]));
}
