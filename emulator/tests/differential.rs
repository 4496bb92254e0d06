//! Differential decoding against an independent decoder, the `riscv-decode` crate (0.2).
//!
//! For the base 32-bit encodings (RV32I, M, A, F, Zicsr, Zifencei and the machine-mode `mret` and
//! `wfi`), over a million deterministic pseudo-random words plus words built from every registry
//! row's match value with random operand bits:
//!
//! * where riscv-decode recognizes an instruction of those extensions, our decoder must decode the
//!   same mnemonic with the same operands (registers, immediate, rounding mode, aq/rl);
//! * where our decoder picks a row of those extensions, riscv-decode must recognize the same
//!   instruction.
//!
//! riscv-decode also decodes three compressed forms (`c.lw`, `c.sw`, `c.swsp`, expanded to `lw`/`sw`)
//! and the all-zero halfword as illegal; those are checked over every halfword.
//!
//! Exclusions (each counted, and each where we must reject the word is checked to be rejected):
//!
//! * RV64-only instructions riscv-decode knows (`ld`, `lwu`, `sd`, OP-IMM-32, OP-32, `*.d` atomics,
//!   and the RV64 compressed `c.ld`/`c.sd`, which are `c.flw`/`c.fsw` on RV32): we must reject the
//!   32-bit ones; the compressed ones are checked by the LLVM round trip instead.
//! * Supervisor and user-mode instructions (`uret`, `sret`, `sfence.vma`): the cluster cores are
//!   machine-mode only, so we must reject them.
//! * Words riscv-decode accepts although RV32 reserves them, which we (like LLVM) must reject:
//!   `slli`/`srli`/`srai` with `shamt[5] = 1` (riscv-decode takes RV64's 6-bit shift amount),
//!   `jalr` with `funct3 != 0` (riscv-decode ignores `funct3`), `lr.w` with `rs2 != 0`
//!   (riscv-decode ignores `rs2`).
//! * F instructions with the reserved rounding modes 5 and 6: riscv-decode accepts any `rm`;
//!   either answer is allowed from us (LLVM rejects them; the spec makes executing them illegal).
//! * F instructions for which the registry has no row of that name yet (F arithmetic arrives with
//!   the FPU module): we must reject the word, so that no other row claims it.
//! * `fence` with nonzero `fm`, `rs1` or `rd` and `fence.i` with nonzero `imm`, `rs1` or `rd`:
//!   riscv-decode rejects them, but the spec says base implementations ignore those fields (and
//!   treat reserved `fm` values as `fm = 0`), so we decode them as `fence`/`fence.i`. Likewise
//!   `fence.tso` (`fm = 1000`), which riscv-decode does not know.

use emulator::isa::{decode, registry, Inst};
use riscv_decode::types::{BType, CsrIType, CsrType, IType, JType, R4Type, RType, SType, UType};
use riscv_decode::Instruction as I;
use std::collections::BTreeMap;

/// The extensions compared with riscv-decode (registry `ext` names).
const BASE: &[&str] = &["rv32i", "m", "a", "f", "zicsr", "zifencei", "priv"];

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

/// What riscv-decode's answer says our decoder must produce. `None` fields are not compared.
#[derive(Debug, Default)]
struct Expect {
    name: &'static str,
    rd: Option<u32>,
    rs1: Option<u32>,
    rs2: Option<u32>,
    rs3: Option<u32>,
    imm: Option<i32>,
    rm: Option<u32>,
}

/// riscv-decode's view of a word.
enum Theirs {
    /// Not an instruction for riscv-decode (or none it decodes).
    Nothing,
    /// An instruction we must decode identically.
    Compare(Expect),
    /// An excluded instruction (see the module doc); `must_reject` says our decoder must not
    /// decode the word.
    Excluded {
        reason: &'static str,
        must_reject: bool,
    },
}

fn sext(v: u32, n: u32) -> i32 {
    ((v << (32 - n)) as i32) >> (32 - n)
}

fn named(name: &'static str) -> Expect {
    Expect {
        name,
        ..Expect::default()
    }
}
fn r(name: &'static str, t: RType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.rs1()),
        rs2: Some(t.rs2()),
        ..named(name)
    }
}
fn i(name: &'static str, t: IType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.rs1()),
        imm: Some(sext(t.imm(), 12)),
        ..named(name)
    }
}
fn s(name: &'static str, t: SType) -> Expect {
    Expect {
        rs1: Some(t.rs1()),
        rs2: Some(t.rs2()),
        imm: Some(sext(t.imm(), 12)),
        ..named(name)
    }
}
fn b(name: &'static str, t: BType) -> Expect {
    Expect {
        rs1: Some(t.rs1()),
        rs2: Some(t.rs2()),
        imm: Some(sext(t.imm(), 13)),
        ..named(name)
    }
}
fn u(name: &'static str, t: UType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        imm: Some(t.imm() as i32),
        ..named(name)
    }
}
fn j(name: &'static str, t: JType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        imm: Some(sext(t.imm(), 21)),
        ..named(name)
    }
}
fn csr(name: &'static str, t: CsrType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.rs1()),
        imm: Some(t.csr() as i32),
        ..named(name)
    }
}
fn csri(name: &'static str, t: CsrIType) -> Expect {
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.zimm()),
        imm: Some(t.csr() as i32),
        ..named(name)
    }
}
/// An atomic: rd, rs1, rs2 and aq/rl (bits 26:25) in `rm`.
fn amo(name: &'static str, t: RType) -> Expect {
    Expect {
        rm: Some((t.0 >> 25) & 3),
        ..r(name, t)
    }
}
/// A float operation with the listed register operands and, when `with_rm`, the rounding mode.
fn fp(name: &'static str, t: RType, regs: &str, with_rm: bool) -> Expect {
    let w = t.0;
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.rs1()),
        rs2: regs.contains('2').then_some(t.rs2()),
        rm: with_rm.then_some((w >> 12) & 7),
        ..named(name)
    }
}
fn fma(name: &'static str, t: R4Type) -> Expect {
    Expect {
        rd: Some(t.rd()),
        rs1: Some(t.rs1()),
        rs2: Some(t.rs2()),
        rs3: Some(t.rs3()),
        rm: Some((t.0 >> 12) & 7),
        ..named(name)
    }
}

fn excluded(reason: &'static str, must_reject: bool) -> Theirs {
    Theirs::Excluded {
        reason,
        must_reject,
    }
}

/// riscv-decode's decoding of a 32-bit word, mapped to LLVM mnemonics and our operand layout.
fn theirs32(w: u32) -> Theirs {
    let Ok(ins) = riscv_decode::decode(w) else {
        return Theirs::Nothing;
    };
    let rv64 = || excluded("RV64-only instruction", true);
    let shift = |name, t: riscv_decode::types::ShiftType| {
        if t.shamt() >= 32 {
            excluded("RV32 shift with shamt[5] = 1", true)
        } else {
            Theirs::Compare(Expect {
                rd: Some(t.rd()),
                rs1: Some(t.rs1()),
                imm: Some(t.shamt() as i32),
                ..named(name)
            })
        }
    };
    let e = match ins {
        I::Lui(t) => u("lui", t),
        I::Auipc(t) => u("auipc", t),
        I::Jal(t) => j("jal", t),
        I::Jalr(_) if (w >> 12) & 7 != 0 => return excluded("jalr with funct3 != 0", true),
        I::Jalr(t) => i("jalr", t),
        I::Beq(t) => b("beq", t),
        I::Bne(t) => b("bne", t),
        I::Blt(t) => b("blt", t),
        I::Bge(t) => b("bge", t),
        I::Bltu(t) => b("bltu", t),
        I::Bgeu(t) => b("bgeu", t),
        I::Lb(t) => i("lb", t),
        I::Lh(t) => i("lh", t),
        I::Lw(t) => i("lw", t),
        I::Lbu(t) => i("lbu", t),
        I::Lhu(t) => i("lhu", t),
        I::Sb(t) => s("sb", t),
        I::Sh(t) => s("sh", t),
        I::Sw(t) => s("sw", t),
        I::Addi(t) => i("addi", t),
        I::Slti(t) => i("slti", t),
        I::Sltiu(t) => i("sltiu", t),
        I::Xori(t) => i("xori", t),
        I::Ori(t) => i("ori", t),
        I::Andi(t) => i("andi", t),
        I::Slli(t) => return shift("slli", t),
        I::Srli(t) => return shift("srli", t),
        I::Srai(t) => return shift("srai", t),
        I::Add(t) => r("add", t),
        I::Sub(t) => r("sub", t),
        I::Sll(t) => r("sll", t),
        I::Slt(t) => r("slt", t),
        I::Sltu(t) => r("sltu", t),
        I::Xor(t) => r("xor", t),
        I::Srl(t) => r("srl", t),
        I::Sra(t) => r("sra", t),
        I::Or(t) => r("or", t),
        I::And(t) => r("and", t),
        I::Mul(t) => r("mul", t),
        I::Mulh(t) => r("mulh", t),
        I::Mulhsu(t) => r("mulhsu", t),
        I::Mulhu(t) => r("mulhu", t),
        I::Div(t) => r("div", t),
        I::Divu(t) => r("divu", t),
        I::Rem(t) => r("rem", t),
        I::Remu(t) => r("remu", t),
        I::Fence(t) => Expect {
            imm: Some(((t.pred() << 4) | t.succ()) as i32),
            ..named("fence")
        },
        I::FenceI => named("fence.i"),
        I::Ecall => named("ecall"),
        I::Ebreak => named("ebreak"),
        I::Mret => named("mret"),
        I::Wfi => named("wfi"),
        I::Uret | I::Sret | I::SfenceVma(_) => {
            return excluded("supervisor/user-mode instruction", true)
        }
        I::Csrrw(t) => csr("csrrw", t),
        I::Csrrs(t) => csr("csrrs", t),
        I::Csrrc(t) => csr("csrrc", t),
        I::Csrrwi(t) => csri("csrrwi", t),
        I::Csrrsi(t) => csri("csrrsi", t),
        I::Csrrci(t) => csri("csrrci", t),
        I::LrW(t) if t.rs2() != 0 => return excluded("lr.w with rs2 != 0", true),
        I::LrW(t) => Expect {
            rs2: None,
            ..amo("lr.w", t)
        },
        I::ScW(t) => amo("sc.w", t),
        I::AmoswapW(t) => amo("amoswap.w", t),
        I::AmoaddW(t) => amo("amoadd.w", t),
        I::AmoxorW(t) => amo("amoxor.w", t),
        I::AmoandW(t) => amo("amoand.w", t),
        I::AmoorW(t) => amo("amoor.w", t),
        I::AmominW(t) => amo("amomin.w", t),
        I::AmomaxW(t) => amo("amomax.w", t),
        I::AmominuW(t) => amo("amominu.w", t),
        I::AmomaxuW(t) => amo("amomaxu.w", t),
        I::Flw(t) => i("flw", t),
        I::Fsw(t) => s("fsw", t),
        I::Fmadds(t) => fma("fmadd.s", t),
        I::Fmsubs(t) => fma("fmsub.s", t),
        I::Fnmsubs(t) => fma("fnmsub.s", t),
        I::Fnmadds(t) => fma("fnmadd.s", t),
        I::Fadds(t) => fp("fadd.s", t, "12", true),
        I::Fsubs(t) => fp("fsub.s", t, "12", true),
        I::Fmuls(t) => fp("fmul.s", t, "12", true),
        I::Fdivs(t) => fp("fdiv.s", t, "12", true),
        I::Fsqrts(t) => fp("fsqrt.s", t, "1", true),
        I::Fsgnjs(t) => fp("fsgnj.s", t, "12", false),
        I::Fsgnjns(t) => fp("fsgnjn.s", t, "12", false),
        I::Fsgnjxs(t) => fp("fsgnjx.s", t, "12", false),
        I::Fmins(t) => fp("fmin.s", t, "12", false),
        I::Fmaxs(t) => fp("fmax.s", t, "12", false),
        I::Fcvtws(t) => fp("fcvt.w.s", t, "1", true),
        I::Fcvtwus(t) => fp("fcvt.wu.s", t, "1", true),
        I::Fmvxw(t) => fp("fmv.x.w", t, "1", false),
        I::Feqs(t) => fp("feq.s", t, "12", false),
        I::Flts(t) => fp("flt.s", t, "12", false),
        I::Fles(t) => fp("fle.s", t, "12", false),
        I::Fclasss(t) => fp("fclass.s", t, "1", false),
        I::Fcvtsw(t) => fp("fcvt.s.w", t, "1", true),
        I::Fcvtswu(t) => fp("fcvt.s.wu", t, "1", true),
        I::Fmvwx(t) => fp("fmv.w.x", t, "1", false),
        I::Ld(_) | I::Lwu(_) | I::Sd(_) => return rv64(),
        I::Addiw(_) | I::Slliw(_) | I::Srliw(_) | I::Sraiw(_) => return rv64(),
        I::Addw(_) | I::Subw(_) | I::Sllw(_) | I::Srlw(_) | I::Sraw(_) => return rv64(),
        I::Mulw(_) | I::Divw(_) | I::Divuw(_) | I::Remw(_) | I::Remuw(_) => return rv64(),
        I::LrD(_) | I::ScD(_) | I::AmoswapD(_) | I::AmoaddD(_) | I::AmoxorD(_) => return rv64(),
        I::AmoandD(_) | I::AmoorD(_) | I::AmominD(_) | I::AmomaxD(_) => return rv64(),
        I::AmominuD(_) | I::AmomaxuD(_) => return rv64(),
        other => panic!("{w:08x}: riscv-decode gave {other:?}, not mapped by this test"),
    };
    let is_f = e.name.starts_with('f') && !e.name.starts_with("fence");
    if is_f && !registry().rows.iter().any(|r| r.name == e.name) {
        return excluded("F instruction not yet in the registry", true);
    }
    if is_f && matches!(e.rm, Some(5 | 6)) {
        return excluded("F instruction with reserved rm 5/6", false);
    }
    Theirs::Compare(e)
}

/// Our decoding's name and extension.
fn row(i: &Inst) -> (&'static str, &'static str) {
    let e = i.encoding().unwrap();
    (e.name, e.ext)
}

/// Compare our decoding with the expectation; `Err` describes the difference.
fn agree(w: u32, ours: Option<Inst>, e: &Expect) -> Result<(), String> {
    let Some(i) = ours else {
        return Err(format!(
            "{w:08x}: riscv-decode says {}, we reject it",
            e.name
        ));
    };
    let (name, _) = row(&i);
    let mut diffs = Vec::new();
    if name != e.name {
        diffs.push(format!("mnemonic {name}"));
    }
    let fields = [
        ("rd", e.rd, i.rd as u32),
        ("rs1", e.rs1, i.rs1 as u32),
        ("rs2", e.rs2, i.rs2 as u32),
        ("rs3", e.rs3, i.rs3 as u32),
        ("rm", e.rm, i.rm as u32),
    ];
    for (f, want, got) in fields {
        if want.is_some_and(|v| v != got) {
            diffs.push(format!("{f} {got} (theirs {})", want.unwrap()));
        }
    }
    if e.imm.is_some_and(|v| v != i.imm) {
        diffs.push(format!("imm {} (theirs {})", i.imm, e.imm.unwrap()));
    }
    if diffs.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{w:08x}: riscv-decode says {}, we decode `{}`: {}",
            e.name,
            i.disasm(),
            diffs.join(", ")
        ))
    }
}

/// Fence and fence.i words whose ignored fields are nonzero (riscv-decode rejects them).
fn fence_with_ignored_fields(w: u32, name: &str) -> bool {
    match name {
        "fence" => w & 0xf00f_8f80 != 0,
        "fence.tso" => true,
        "fence.i" => w & 0xffff_8f80 != 0,
        _ => false,
    }
}

#[derive(Default)]
struct Tally {
    compared: usize,
    excluded: BTreeMap<&'static str, usize>,
    failures: Vec<String>,
}

impl Tally {
    fn check32(&mut self, w: u32) {
        let ours = decode(w);
        let ours_base = ours.filter(|i| BASE.contains(&row(i).1));
        match theirs32(w) {
            Theirs::Compare(e) => {
                self.compared += 1;
                if let Err(m) = agree(w, ours, &e) {
                    self.failures.push(m);
                }
            }
            Theirs::Excluded {
                reason,
                must_reject,
            } => {
                *self.excluded.entry(reason).or_default() += 1;
                if must_reject {
                    if let Some(i) = ours {
                        self.failures.push(format!(
                            "{w:08x}: excluded ({reason}) and must be illegal, we decode `{}`",
                            i.disasm()
                        ));
                    }
                }
            }
            Theirs::Nothing => {
                if let Some(i) = ours_base {
                    let name = row(&i).0;
                    if fence_with_ignored_fields(w, name) {
                        *self
                            .excluded
                            .entry("fence/fence.i with nonzero ignored fields")
                            .or_default() += 1;
                    } else {
                        self.failures.push(format!(
                            "{w:08x}: we decode `{}`, riscv-decode does not",
                            i.disasm()
                        ));
                    }
                }
            }
        }
    }
}

/// Random words and words built from every 32-bit registry row, each checked both ways.
#[test]
fn base_32_bit_encodings_agree_with_riscv_decode() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut t = Tally::default();
    for _ in 0..1_000_000 {
        t.check32(rng.next() | 3);
    }
    let random_compared = t.compared;
    // Exact encodings that random words rarely hit: the system instructions (including the
    // excluded sret, uret, sfence.vma), fence.tso, fence.i and boundary immediates.
    for w in [
        0x0000_0073,
        0x0010_0073,
        0x3020_0073,
        0x1050_0073,
        0x1020_0073,
        0x0020_0073,
        0x1200_0073,
        0x12b5_0073,
        0x8330_000f,
        0x0ff0_000f,
        0x0000_100f,
        0x7ff0_0013,
        0x8000_0013,
        0xfff0_0093,
        0x8000_006f,
        0x7fff_f06f,
        0x8000_0063,
        0x7e00_0fe3,
        0x01f0_1013,
        0x4000_5013,
        0x41f0_5013,
        0x1000_202f,
        0x1600_a52f,
        0xfff0_2073,
        0xc000_2573,
        0x0000_f073,
    ] {
        t.check32(w);
    }
    for e in registry().rows.iter().filter(|e| e.len == 4) {
        for _ in 0..2_000 {
            t.check32((rng.next() & !e.mask) | e.matches);
        }
    }
    println!(
        "compared {} words ({random_compared} random); excluded: {:?}",
        t.compared, t.excluded
    );
    assert!(
        random_compared > 200_000,
        "too few random words compared: {random_compared}"
    );
    assert!(
        t.failures.is_empty(),
        "{} disagreements with riscv-decode (first 50):\n{}",
        t.failures.len(),
        t.failures[..t.failures.len().min(50)].join("\n")
    );
}

/// riscv-decode's compressed decoding (`c.lw`, `c.sw`, `c.swsp` expanded to `lw`/`sw`; the zero
/// halfword illegal) over every halfword, both ways.
#[test]
fn compressed_loads_and_stores_agree_with_riscv_decode() {
    let mut failures = Vec::new();
    let mut compared = 0;
    for w in (0u32..0x1_0000).filter(|w| w & 3 != 3) {
        let ours = decode(w);
        let ours_name = ours.map(|i| row(&i).0);
        let theirs = match riscv_decode::decode(w) {
            Ok(I::Lw(t)) => Some(i("c.lw", t)),
            Ok(I::Sw(t)) if w & 3 == 0 => Some(s("c.sw", t)),
            Ok(I::Sw(t)) => Some(s("c.swsp", t)),
            Ok(I::Illegal) => {
                if let Some(i) = ours {
                    failures.push(format!(
                        "{w:04x}: illegal for riscv-decode, we decode `{}`",
                        i.disasm()
                    ));
                }
                continue;
            }
            // c.ld/c.sd and c.sdsp are RV64 forms (c.flw/c.fsw/c.fswsp here).
            Ok(I::Ld(_) | I::Sd(_)) => None,
            Ok(other) => panic!("{w:04x}: riscv-decode gave {other:?}, not mapped by this test"),
            Err(_) => None,
        };
        match theirs {
            Some(e) => {
                compared += 1;
                if let Err(m) = agree(w, ours, &e) {
                    failures.push(m);
                }
            }
            None if matches!(ours_name, Some("c.lw" | "c.sw" | "c.swsp")) => {
                failures.push(format!(
                    "{w:04x}: we decode `{}`, riscv-decode does not",
                    ours.unwrap().disasm()
                ))
            }
            None => {}
        }
    }
    // c.lw and c.sw: 2048 words each; c.swsp: 2048.
    assert_eq!(compared, 3 * 2048, "compressed words compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
