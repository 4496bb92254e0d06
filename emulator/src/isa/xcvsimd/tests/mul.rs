//! Dot products (sign mixes, accumulation, wrap) and the complex-number instructions.

use super::*;
use crate::hart::Hart;
use crate::isa::decode;
use crate::memory::Bus;

#[test]
fn dot_products_sign_mixes() {
    check(&[
        // (-1 or 65535, 2) . (3, -3 or 65533)
        ("cv.dotup.h", 0, 0xffff_0002, 0x0003_fffd, 327_671),
        ("cv.dotusp.h", 0, 0xffff_0002, 0x0003_fffd, 196_599),
        ("cv.dotsp.h", 0, 0xffff_0002, 0x0003_fffd, -9i32 as u32),
        // 2 * 0xfffe0001 wraps at 32 bits; 2 * (-32768)^2 = 2^31.
        ("cv.dotup.h", 0, 0xffff_ffff, 0xffff_ffff, 0xfffc_0002),
        ("cv.dotsp.h", 0, 0x8000_8000, 0x8000_8000, 0x8000_0000),
        // bytes (lane 0 first): rs1 (127, 2, -1, -128), rs2 (2, -2, 1, -128)
        ("cv.dotup.b", 0, 0x80ff_027f, 0x8001_fe02, 17_401),
        (
            "cv.dotusp.b",
            0,
            0x80ff_027f,
            0x8001_fe02,
            -15_879i32 as u32,
        ),
        ("cv.dotsp.b", 0, 0x80ff_027f, 0x8001_fe02, 16_633),
        // .sc replicates the low lane of rs2.
        ("cv.dotsp.sc.h", 0, 0x0002_0003, 0x7777_ffff, -5i32 as u32),
        ("cv.dotup.sc.b", 0, 0x0102_0304, 0xffff_ff02, 20),
        (
            "cv.dotusp.sc.h",
            0,
            0xffff_0001,
            0x0000_ffff,
            -65_536i32 as u32,
        ),
        (
            "cv.dotusp.sc.b",
            0,
            0xff00_0001,
            0x0000_00ff,
            -256i32 as u32,
        ),
        ("cv.dotup.sc.h", 0, 0xffff_0001, 0x0000_ffff, 0xffff_0000),
        ("cv.dotsp.sc.b", 0, 0xff00_0001, 0x0000_00ff, 0),
        // .sci: zero-extended for dotup, sign-extended for dotusp/dotsp.
        ("cv.dotup.sci.h", 0, 0x0001_0002, 63, 189),
        ("cv.dotup.sci.b", 0, 0xff00_0001, 63, 16_128),
        ("cv.dotsp.sci.h", 0, 0x0001_0002, s6(-1), -3i32 as u32),
        ("cv.dotsp.sci.b", 0, 0x0102_03ff, 31, 155),
        ("cv.dotusp.sci.b", 0, 0xff00_0001, s6(-32), -8192i32 as u32),
        ("cv.dotusp.sci.h", 0, 0xffff_0000, s6(-1), -65_535i32 as u32),
    ]);
}

#[test]
fn sdot_accumulates_into_old_rd_and_wraps() {
    check(&[
        (
            "cv.sdotsp.h",
            0x7fff_ffff,
            0x0000_0001,
            0x0000_0001,
            0x8000_0000,
        ),
        ("cv.sdotup.b", 0xffff_ffff, 0x0101_0101, 0x0101_0101, 3),
        ("cv.sdotusp.h", 10, 0xffff_0002, 0x0003_fffd, 196_609),
        ("cv.sdotsp.b", 100, 0x80ff_027f, 0x8001_fe02, 16_733),
        (
            "cv.sdotusp.b",
            0,
            0x80ff_027f,
            0x8001_fe02,
            -15_879i32 as u32,
        ),
        ("cv.sdotup.h", 1, 0xffff_ffff, 0xffff_ffff, 0xfffc_0003),
        ("cv.sdotusp.sc.b", 100, 0x0102_0304, 0x0000_00ff, 90),
        ("cv.sdotsp.sc.h", 1, 0x0002_0003, 0x0000_ffff, -4i32 as u32),
        ("cv.sdotup.sc.h", 5, 0x0002_0003, 0xffff_0002, 15),
        ("cv.sdotup.sc.b", 0, 0x0101_0101, 0x0000_00ff, 1020),
        ("cv.sdotsp.sc.b", 7, 0x0101_0101, 0x0000_00ff, 3),
        (
            "cv.sdotusp.sc.h",
            0,
            0x0001_0001,
            0x0000_8000,
            -65_536i32 as u32,
        ),
        ("cv.sdotsp.sci.b", 1, 0xffff_ffff, 31, -123i32 as u32),
        ("cv.sdotup.sci.h", 2, 0x0001_0001, 63, 128),
        (
            "cv.sdotusp.sci.h",
            0,
            0x0001_ffff,
            s6(-32),
            -2_097_152i32 as u32,
        ),
        (
            "cv.sdotsp.sci.h",
            0xffff_ffff,
            0x0001_0001,
            s6(-32),
            -65i32 as u32,
        ),
        ("cv.sdotup.sci.b", 0, 0x0101_0101, 63, 252),
        ("cv.sdotusp.sci.b", 0, 0x0101_01ff, s6(-1), -258i32 as u32),
    ]);
}

#[test]
fn sdot_reads_rd_before_writing_it() {
    // cv.sdotsp.h a1, a1, a1 with a1 = (3, 2): 9 + 4 + a1.
    let w = word("cv.sdotsp.h", 0) & !(0x1f << 7 | 0x1f << 20) | 11 << 7 | 11 << 20;
    let i = decode(w).unwrap();
    let mut h = Hart::new(0, 0);
    h.x[11] = 0x0002_0003;
    (i.exec)(&mut h, &i, &mut Bus::gap9(0));
    assert_eq!(h.x[11], 13 + 0x0002_0003);
}

#[test]
fn complex_multiply_with_div_shifts() {
    // Q15: rs1 = 0.5 + 0.25j, rs2 = 0.5 + 0.5j; product = 0.125 + 0.375j.
    let (a, b, rd) = (0x2000_4000, 0x4000_4000, 0xabcd_1234);
    check(&[
        // .r writes the real half (>> 15, 16, 17, 18) and keeps the old imaginary half.
        ("cv.cplxmul.r", rd, a, b, 0xabcd_1000),
        ("cv.cplxmul.r.div2", rd, a, b, 0xabcd_0800),
        ("cv.cplxmul.r.div4", rd, a, b, 0xabcd_0400),
        ("cv.cplxmul.r.div8", rd, a, b, 0xabcd_0200),
        // .i writes the imaginary half and keeps the old real half.
        ("cv.cplxmul.i", rd, a, b, 0x3000_1234),
        ("cv.cplxmul.i.div2", rd, a, b, 0x1800_1234),
        ("cv.cplxmul.i.div4", rd, a, b, 0x0c00_1234),
        ("cv.cplxmul.i.div8", rd, a, b, 0x0600_1234),
        // Negative results shift arithmetically: -0.5 * 0.5 = -0.25.
        ("cv.cplxmul.r", 0, 0x0000_c000, 0x0000_4000, 0x0000_e000),
        (
            "cv.cplxmul.r.div2",
            0,
            0x0000_c000,
            0x0000_4000,
            0x0000_f000,
        ),
        (
            "cv.cplxmul.i.div8",
            0,
            0x0000_c000,
            0x4000_0000,
            0xfc00_0000,
        ),
        // (-1 - j)^2 = 2j: the 2^31 sum wraps at 32 bits as in the CV32E40P datapath.
        (
            "cv.cplxmul.r",
            0x5555_5555,
            0x8000_8000,
            0x8000_8000,
            0x5555_0000,
        ),
        (
            "cv.cplxmul.i",
            0x5555_5555,
            0x8000_8000,
            0x8000_8000,
            0x0000_5555,
        ),
        (
            "cv.cplxmul.i.div8",
            0,
            0x8000_8000,
            0x8000_8000,
            0xe000_0000,
        ),
    ]);
}

#[test]
fn complex_conj_subrotmj_and_div() {
    check(&[
        ("cv.cplxconj", 0, 0x0001_1234, 0xffff_ffff, 0xffff_1234),
        ("cv.cplxconj", 0, 0x8000_8000, 0, 0x8000_8000),
        ("cv.cplxconj", 0, 0xfff0_0007, 0, 0x0010_0007),
        // (10 + 3j) - (4 + j) = 6 + 2j; times -j = 2 - 6j.
        ("cv.subrotmj", 0, 0x0003_000a, 0x0001_0004, 0xfffa_0002),
        ("cv.subrotmj.div2", 0, 0x0003_000a, 0x0001_0004, 0xfffd_0001),
        ("cv.subrotmj.div4", 0, 0x0003_000a, 0x0001_0004, 0xfffe_0000),
        ("cv.subrotmj.div8", 0, 0x0003_000a, 0x0001_0004, 0xffff_0000),
        // Differences wrap to 16 bits before the arithmetic shift.
        ("cv.subrotmj.div2", 0, 0x7fff_8000, 0x8000_0001, 0xc000_ffff),
        ("cv.add.div2", 0, 0x7fff_0003, 0x0001_0004, 0xc000_0003),
        ("cv.add.div4", 0, 0x7fff_0003, 0x0001_0004, 0xe000_0001),
        ("cv.add.div8", 0, 0x7fff_0003, 0x0001_0004, 0xf000_0000),
        ("cv.sub.div2", 0, 0x0000_0001, 0x0001_0004, 0xffff_fffe),
        ("cv.sub.div4", 0, 0x0010_8000, 0x0000_0001, 0x0004_1fff),
        ("cv.sub.div8", 0, 0x0000_0001, 0x0001_0004, 0xffff_ffff),
    ]);
}
