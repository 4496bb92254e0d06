//! Lane extraction and insertion, shuffles and packing.

use super::*;

#[test]
fn extract_and_insert_lanes() {
    check(&[
        ("cv.extract.h", 0, 0x8001_7fff, 0, 0x0000_7fff),
        ("cv.extract.h", 0, 0x8001_7fff, 1, 0xffff_8001),
        ("cv.extract.h", 0, 0x8001_7fff, 63, 0xffff_8001),
        ("cv.extractu.h", 0, 0x8001_7fff, 1, 0x0000_8001),
        ("cv.extractu.h", 0, 0x7001_8fff, 62, 0x0000_8fff),
        ("cv.extract.b", 0, 0x8040_ff01, 0, 0x0000_0001),
        ("cv.extract.b", 0, 0x8040_ff01, 1, 0xffff_ffff),
        ("cv.extract.b", 0, 0x8040_ff01, 3, 0xffff_ff80),
        ("cv.extract.b", 0, 0x8040_ff01, 62, 0x0000_0040),
        ("cv.extractu.b", 0, 0x8040_ff01, 1, 0x0000_00ff),
        ("cv.extractu.b", 0, 0x8040_ff01, 63, 0x0000_0080),
        ("cv.insert.h", 0x1111_2222, 0xaaaa_bbbb, 1, 0xbbbb_2222),
        ("cv.insert.h", 0x1111_2222, 0xaaaa_bbbb, 0, 0x1111_bbbb),
        ("cv.insert.h", 0x1111_2222, 0xaaaa_bbbb, 62, 0x1111_bbbb),
        ("cv.insert.b", 0x1122_3344, 0xffff_ff99, 2, 0x1199_3344),
        ("cv.insert.b", 0x1122_3344, 0xffff_ff99, 63, 0x9922_3344),
        ("cv.insert.b", 0x1122_3344, 0xffff_ff99, 4, 0x1122_3399),
        ("cv.insert.b", 0x1122_3344, 0xffff_ff99, 1, 0x1122_9944),
    ]);
}

#[test]
fn shuffle_selectors() {
    check(&[
        // Bit 0 of each half of rs2 selects a half of rs1; the other bits are ignored.
        ("cv.shuffle.h", 0, 0xaaaa_bbbb, 0x0000_0001, 0xbbbb_aaaa),
        ("cv.shuffle.h", 0, 0xaaaa_bbbb, 0xfffe_fffe, 0xbbbb_bbbb),
        ("cv.shuffle.h", 0, 0xaaaa_bbbb, 0x0001_0001, 0xaaaa_aaaa),
        // Bits 1:0 of each byte of rs2.
        ("cv.shuffle.b", 0, 0x4433_2211, 0x0001_0203, 0x1122_3344),
        ("cv.shuffle.b", 0, 0x4433_2211, 0xfcfd_feff, 0x1122_3344),
        ("cv.shuffle.b", 0, 0x4433_2211, 0x0202_0202, 0x3333_3333),
        // Immediate bit k selects the source half of lane k.
        ("cv.shuffle.sci.h", 0, 0xaaaa_bbbb, 1, 0xbbbb_aaaa),
        ("cv.shuffle.sci.h", 0, 0xaaaa_bbbb, 2, 0xaaaa_bbbb),
        ("cv.shuffle.sci.h", 0, 0xaaaa_bbbb, 3, 0xaaaa_aaaa),
        ("cv.shuffle.sci.h", 0, 0xaaaa_bbbb, 60, 0xbbbb_bbbb),
        // Bytes 0..2 from imm bits 1:0, 3:2, 5:4 (27 = 0b01_10_11); byte 3 is byte n of rs1.
        ("cv.shufflei0.sci.b", 0, 0x4433_2211, 27, 0x1122_3344),
        ("cv.shufflei1.sci.b", 0, 0x4433_2211, 27, 0x2222_3344),
        ("cv.shufflei2.sci.b", 0, 0x4433_2211, 27, 0x3322_3344),
        ("cv.shufflei3.sci.b", 0, 0x4433_2211, 27, 0x4422_3344),
        ("cv.shufflei3.sci.b", 0, 0x4433_2211, 0, 0x4411_1111),
        ("cv.shufflei0.sci.b", 0, 0x4433_2211, 63, 0x1144_4444),
    ]);
}

#[test]
fn shuffle2_picks_rs1_or_old_rd() {
    check(&[
        // Half selector bit 1: 1 = rs1, 0 = old rd; bit 0: the half.
        (
            "cv.shuffle2.h",
            0xcccc_dddd,
            0xaaaa_bbbb,
            0x0002_0001,
            0xbbbb_cccc,
        ),
        (
            "cv.shuffle2.h",
            0xcccc_dddd,
            0xaaaa_bbbb,
            0x0003_0000,
            0xaaaa_dddd,
        ),
        (
            "cv.shuffle2.h",
            0xcccc_dddd,
            0xaaaa_bbbb,
            0xfffc_fffb,
            0xdddd_aaaa,
        ),
        // Byte selector bit 2: the source; bits 1:0: the byte.
        (
            "cv.shuffle2.b",
            0x8877_6655,
            0x4433_2211,
            0x0700_0403,
            0x4455_1188,
        ),
        (
            "cv.shuffle2.b",
            0x8877_6655,
            0x4433_2211,
            0xf8f9_fafb,
            0x5566_7788,
        ),
        (
            "cv.shuffle2.b",
            0x8877_6655,
            0x4433_2211,
            0x0405_0607,
            0x1122_3344,
        ),
    ]);
}

#[test]
fn pack_halves_and_bytes() {
    check(&[
        (
            "cv.pack",
            0xffff_ffff,
            0x1234_5678,
            0x9abc_def0,
            0x5678_def0,
        ),
        (
            "cv.pack.h",
            0xffff_ffff,
            0x1234_5678,
            0x9abc_def0,
            0x1234_9abc,
        ),
        (
            "cv.packhi.b",
            0x1111_2222,
            0xaaaa_aa33,
            0xbbbb_bb44,
            0x3344_2222,
        ),
        (
            "cv.packlo.b",
            0x1111_2222,
            0xaaaa_aa33,
            0xbbbb_bb44,
            0x1111_3344,
        ),
    ]);
}
