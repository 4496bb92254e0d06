//! Unit tests of the compressed instructions: decoding of the reserved forms and HINTs, and the
//! semantics of the expansions executed on a hart and the GAP9 bus.

use crate::hart::Hart;
use crate::isa::{cause, decode, Exception, Next};
use crate::memory::Bus;

const L1: u32 = 0x1000_0000;
const PC: u32 = L1 + 0x100;

/// Decode `word` and execute it once at `PC`.
fn exec(h: &mut Hart, bus: &mut Bus, word: u16) -> Next {
    let i = decode(word as u32).unwrap_or_else(|| panic!("{word:04x} does not decode"));
    assert_eq!(i.len, 2, "{word:04x}");
    h.pc = PC;
    (i.exec)(h, &i, bus)
}

fn setup() -> (Hart, Bus) {
    (Hart::new(PC, 0), Bus::gap9(0))
}

#[test]
fn jal_links_pc_plus_2() {
    let (mut h, mut bus) = setup();
    // c.jal 2046 = 0x2ffd; c.jal -2048 = 0x3001
    assert_eq!(exec(&mut h, &mut bus, 0x2ffd), Next::Jump(PC + 2046));
    assert_eq!(h.x[1], PC + 2);
    assert_eq!(exec(&mut h, &mut bus, 0x3001), Next::Jump(PC - 2048));
    // c.j -2048 = 0xb001 does not link.
    h.x[1] = 0;
    assert_eq!(exec(&mut h, &mut bus, 0xb001), Next::Jump(PC - 2048));
    assert_eq!(h.x[1], 0);
}

#[test]
fn jalr_and_jr() {
    let (mut h, mut bus) = setup();
    // c.jalr ra = 0x9082: the target is read before the link overwrites ra.
    h.x[1] = L1 + 0x401;
    assert_eq!(exec(&mut h, &mut bus, 0x9082), Next::Jump(L1 + 0x400));
    assert_eq!(h.x[1], PC + 2);
    // c.jr a0 = 0x8502
    h.x[10] = L1 + 0x800;
    assert_eq!(exec(&mut h, &mut bus, 0x8502), Next::Jump(L1 + 0x800));
    assert_eq!(h.x[1], PC + 2);
}

#[test]
fn branches() {
    let (mut h, mut bus) = setup();
    // c.beqz a0, -256 = 0xd101; c.bnez s1, 254 = 0xecfd
    assert_eq!(exec(&mut h, &mut bus, 0xd101), Next::Jump(PC - 256));
    assert_eq!(exec(&mut h, &mut bus, 0xecfd), Next::Seq);
    h.x[9] = 1;
    assert_eq!(exec(&mut h, &mut bus, 0xecfd), Next::Jump(PC + 254));
    h.x[10] = 1;
    assert_eq!(exec(&mut h, &mut bus, 0xd101), Next::Seq);
}

#[test]
fn addi16sp_and_addi4spn() {
    let (mut h, mut bus) = setup();
    h.x[2] = L1 + 0x1000;
    // c.addi16sp sp, -512 = 0x7101; c.addi16sp sp, 496 = 0x617d
    exec(&mut h, &mut bus, 0x7101);
    assert_eq!(h.x[2], L1 + 0x1000 - 512);
    exec(&mut h, &mut bus, 0x617d);
    assert_eq!(h.x[2], L1 + 0x1000 - 16);
    // c.addi4spn a5, sp, 1020 = 0x1ffc
    exec(&mut h, &mut bus, 0x1ffc);
    assert_eq!(h.x[15], L1 + 0x1000 - 16 + 1020);
}

#[test]
fn lui_li_addi_sign_extension() {
    let (mut h, mut bus) = setup();
    // c.lui a0, 1048575 = 0x757d (nzimm = -1 << 12); c.lui t6, 31 = 0x6ffd
    exec(&mut h, &mut bus, 0x757d);
    assert_eq!(h.x[10], 0xffff_f000);
    exec(&mut h, &mut bus, 0x6ffd);
    assert_eq!(h.x[31], 0x1f000);
    // c.li t6, -32 = 0x5f81; c.addi t6, -1 = 0x1ffd
    exec(&mut h, &mut bus, 0x5f81);
    assert_eq!(h.x[31], (-32i32) as u32);
    exec(&mut h, &mut bus, 0x1ffd);
    assert_eq!(h.x[31], (-33i32) as u32);
    // c.andi s0, -1 = 0x987d keeps everything; c.andi s0, 0 = 0x8801 clears.
    h.x[8] = 0x1234_5678;
    exec(&mut h, &mut bus, 0x987d);
    assert_eq!(h.x[8], 0x1234_5678);
    exec(&mut h, &mut bus, 0x8801);
    assert_eq!(h.x[8], 0);
}

#[test]
fn shifts() {
    let (mut h, mut bus) = setup();
    // c.srai s0, 1 = 0x8405; c.srli s0, 31 = 0x807d; c.slli a0, 31 = 0x057e
    h.x[8] = 0x8000_0000;
    exec(&mut h, &mut bus, 0x8405);
    assert_eq!(h.x[8], 0xc000_0000);
    exec(&mut h, &mut bus, 0x807d);
    assert_eq!(h.x[8], 1);
    h.x[10] = 3;
    exec(&mut h, &mut bus, 0x057e);
    assert_eq!(h.x[10], 0x8000_0000);
    // c.srli s0, 0 = 0x8001 is a HINT: no change.
    h.x[8] = 0xdead_beef;
    exec(&mut h, &mut bus, 0x8001);
    assert_eq!(h.x[8], 0xdead_beef);
}

#[test]
fn register_register() {
    let (mut h, mut bus) = setup();
    h.x[8] = 10;
    h.x[9] = 3;
    // c.sub s0, s1 = 0x8c05; c.xor = 0x8c25; c.or = 0x8c45; c.and = 0x8c65
    exec(&mut h, &mut bus, 0x8c05);
    assert_eq!(h.x[8], 7);
    exec(&mut h, &mut bus, 0x8c25);
    assert_eq!(h.x[8], 4);
    exec(&mut h, &mut bus, 0x8c45);
    assert_eq!(h.x[8], 7);
    exec(&mut h, &mut bus, 0x8c65);
    assert_eq!(h.x[8], 3);
    // c.mv a0, s1 = 0x8526; c.add a0, s1 = 0x9526
    exec(&mut h, &mut bus, 0x8526);
    assert_eq!(h.x[10], 3);
    exec(&mut h, &mut bus, 0x9526);
    assert_eq!(h.x[10], 6);
    // HINTs writing x0 leave it zero: c.mv zero, s1 = 0x8026; c.li zero, 5 = 0x4015
    exec(&mut h, &mut bus, 0x8026);
    exec(&mut h, &mut bus, 0x4015);
    assert_eq!(h.x[0], 0);
}

#[test]
fn stack_pointer_loads_and_stores() {
    let (mut h, mut bus) = setup();
    let sp = L1 + 0x2000;
    h.x[2] = sp;
    h.x[31] = 0xcafe_f00d;
    // c.swsp t6, 252(sp) = 0xdffe; c.lwsp ra, 252(sp) = 0x50fe
    exec(&mut h, &mut bus, 0xdffe);
    assert_eq!(bus.load(sp + 252, 4).unwrap(), 0xcafe_f00d);
    exec(&mut h, &mut bus, 0x50fe);
    assert_eq!(h.x[1], 0xcafe_f00d);
    // c.swsp t6, 4(sp) = 0xc27e lands at sp + 4 only.
    exec(&mut h, &mut bus, 0xc27e);
    assert_eq!(bus.load(sp + 4, 4).unwrap(), 0xcafe_f00d);
    assert_eq!(bus.load(sp, 4).unwrap(), 0);
    assert_eq!(bus.load(sp + 8, 4).unwrap(), 0);
    // c.fswsp ft11, 128(sp) = 0xe17e; c.flwsp ft0, 128(sp) = 0x600a
    h.f[31] = 0x3f80_0000;
    exec(&mut h, &mut bus, 0xe17e);
    assert_eq!(bus.load(sp + 128, 4).unwrap(), 0x3f80_0000);
    exec(&mut h, &mut bus, 0x600a);
    assert_eq!(h.f[0], 0x3f80_0000);
}

#[test]
fn register_based_loads_and_stores() {
    let (mut h, mut bus) = setup();
    let base = L1 + 0x3000;
    h.x[15] = base;
    h.x[8] = 0x1122_3344;
    // c.sw s0, 124(a5) = 0xdfe0; c.lw a0, 124(a5) = 0x5fe8
    exec(&mut h, &mut bus, 0xdfe0);
    assert_eq!(bus.load(base + 124, 4).unwrap(), 0x1122_3344);
    exec(&mut h, &mut bus, 0x5fe8);
    assert_eq!(h.x[10], 0x1122_3344);
    // c.flw fa5, 124(a5) = 0x7ffc loads into the float file, not x15.
    exec(&mut h, &mut bus, 0x7ffc);
    assert_eq!(h.f[15], 0x1122_3344);
    assert_eq!(h.x[15], base);
    // c.fsw fs0, 4(a5) = 0xe3c0 stores f8.
    h.f[8] = 0x4049_0fdb;
    exec(&mut h, &mut bus, 0xe3c0);
    assert_eq!(bus.load(base + 4, 4).unwrap(), 0x4049_0fdb);
}

#[test]
fn ebreak_traps() {
    let (mut h, mut bus) = setup();
    assert_eq!(
        exec(&mut h, &mut bus, 0x9002),
        Next::Trap(Exception {
            cause: cause::BREAKPOINT,
            tval: PC
        })
    );
}

#[test]
fn reserved_and_absent_encodings_are_illegal() {
    let illegal: &[(u16, &str)] = &[
        (0x0000, "all-zero halfword"),
        (0x0004, "c.addi4spn with nzuimm = 0"),
        (0x001c, "c.addi4spn a5 with nzuimm = 0"),
        (0x6101, "c.addi16sp with nzimm = 0"),
        (0x6501, "c.lui a0 with nzimm = 0"),
        (0x6001, "c.lui zero with nzimm = 0"),
        (0x4002, "c.lwsp with rd = x0"),
        (0x5ffe & !0x0f80, "c.lwsp with rd = x0, nonzero offset"),
        (0x8002, "c.jr with rs1 = x0"),
        (0x1502, "c.slli with shamt[5] = 1"),
        (0x9005, "c.srli with shamt[5] = 1"),
        (0x9405, "c.srai with shamt[5] = 1"),
        (0x2000, "c.fld"),
        (0xa000, "c.fsd"),
        (0x2002, "c.fldsp"),
        (0xa002, "c.fsdsp"),
        (0x8000, "reserved quadrant-0 funct3 100"),
        (0x9c01, "c.subw (RV64)"),
        (0x9c21, "c.addw (RV64)"),
        (0x9c41, "reserved CA"),
        (0x9c61, "reserved CA"),
    ];
    for &(w, what) in illegal {
        assert!(decode(w as u32).is_none(), "{what} ({w:04x}) decodes");
    }
}

#[test]
fn hints_and_refinements_decode() {
    let cases: &[(u16, &str)] = &[
        (0x0001, "c.nop"),
        (0x0005, "c.nop 1"),
        (0x1001, "c.nop -32"),
        (0x0501, "c.addi a0, 0"),
        (0x4001, "c.li zero, 0"),
        (0x7001, "c.lui zero, 1048544"),
        (0x6105, "c.addi16sp sp, 32"),
        (0x6505, "c.lui a0, 1"),
        (0x0002, "c.slli zero, 0"),
        (0x0502, "c.slli a0, 0"),
        (0x8401, "c.srai s0, 0"),
        (0x8006, "c.mv zero, ra"),
        (0x8082, "c.jr ra"),
        (0x9006, "c.add zero, ra"),
        (0x9082, "c.jalr ra"),
        (0x9002, "c.ebreak"),
        (0x6002, "c.flwsp ft0, 0(sp)"),
        (0x0020, "c.addi4spn s0, sp, 8"),
    ];
    for &(w, text) in cases {
        let i = decode(w as u32).unwrap_or_else(|| panic!("{w:04x} does not decode"));
        assert_eq!(i.disasm(), text, "{w:04x}");
        assert_eq!(i.len, 2);
    }
}

#[test]
fn only_the_low_halfword_matters() {
    // A compressed instruction followed by arbitrary bits in the upper halfword.
    let i = decode(0xdead_0505).unwrap();
    assert_eq!(i.disasm(), "c.addi a0, 1");
    assert_eq!(i.raw, 0x0505);
}
