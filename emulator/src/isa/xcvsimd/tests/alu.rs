//! Lane-wise ALU operations and comparisons: wrap-around, signedness, shift masking, `.sc`
//! replication and `.sci` extension.

use super::*;

#[test]
fn add_sub_wrap_per_lane() {
    check(&[
        ("cv.add.h", 0, 0x7fff_ffff, 0x0001_0001, 0x8000_0000),
        ("cv.add.b", 0, 0x01ff_7f80, 0x0101_0180, 0x0200_8000),
        ("cv.sub.h", 0, 0x0000_0000, 0x0001_0001, 0xffff_ffff),
        ("cv.sub.b", 0, 0x0001_0203, 0x0101_0101, 0xff00_0102),
        // .sc: the low half/byte of rs2, whatever its other bits.
        ("cv.add.sc.h", 0, 0x0001_fffe, 0xdead_0002, 0x0003_0000),
        ("cv.add.sc.b", 0, 0x00ff_7f10, 0x1234_5601, 0x0100_8011),
        ("cv.sub.sc.h", 0, 0x0005_0000, 0x7777_0001, 0x0004_ffff),
        ("cv.sub.sc.b", 0, 0x0001_0203, 0xffff_ff02, 0xfeff_0001),
        // .sci: sign-extended.
        ("cv.add.sci.h", 0, 0x0000_0020, s6(-32), 0xffe0_0000),
        ("cv.add.sci.b", 0, 0x00e1_7fff, 31, 0x1f00_9e1e),
        ("cv.sub.sci.h", 0, 0x0000_0001, s6(-1), 0x0001_0002),
        ("cv.sub.sci.b", 0, 0x0000_0000, 31, 0xe1e1_e1e1),
    ]);
}

#[test]
fn avg_wraps_then_shifts() {
    check(&[
        // avg: arithmetic shift of the wrapped sum (0x7fff + 1 wraps to -32768: -16384).
        ("cv.avg.h", 0, 0x7fff_fffc, 0x0001_0002, 0xc000_ffff),
        // bytes: (3+0)>>1 = 1, (-3+0)>>1 = -2, 0x7f+0x7f wraps to -2: -1, 0x80+0x80 wraps to 0.
        ("cv.avg.b", 0, 0x807f_fd03, 0x807f_0000, 0x00ff_fe01),
        ("cv.avg.sc.b", 0, 0x0004_0206, 0x0000_0002, 0x0103_0204),
        ("cv.avg.sci.h", 0, 0x0000_0002, s6(-1), 0xffff_0000),
        // avgu: logical shift of the wrapped sum.
        ("cv.avgu.h", 0, 0xffff_7fff, 0x0001_7fff, 0x0000_7fff),
        ("cv.avgu.b", 0, 0xff80_0301, 0xff80_0100, 0x7f00_0200),
        ("cv.avgu.sc.h", 0, 0xfffc_0000, 0x1234_0002, 0x7fff_0001),
        ("cv.avgu.sc.h", 0, 0xfffe_0000, 0x1234_0002, 0x0000_0001),
        // avgu.sci is zero-extended: 63, not -1.
        ("cv.avgu.sci.b", 0, 0x0000_ff01, 63, 0x1f1f_1f20),
        ("cv.avgu.sci.h", 0, 0xffff_0001, 63, 0x001f_0020),
    ]);
}

#[test]
fn min_max_signed_and_unsigned() {
    check(&[
        ("cv.min.h", 0, 0x8000_0001, 0x7fff_ffff, 0x8000_ffff),
        ("cv.minu.h", 0, 0x8000_0001, 0x7fff_ffff, 0x7fff_0001),
        ("cv.max.h", 0, 0x8000_0001, 0x7fff_ffff, 0x7fff_0001),
        ("cv.maxu.h", 0, 0x8000_0001, 0x7fff_ffff, 0x8000_ffff),
        ("cv.max.b", 0, 0x8001_7f00, 0x7fff_8000, 0x7f01_7f00),
        ("cv.maxu.b", 0, 0x8001_7f00, 0x7fff_8000, 0x80ff_8000),
        ("cv.min.b", 0, 0x8001_7f00, 0x7fff_8000, 0x80ff_8000),
        ("cv.minu.b", 0, 0x8001_7f00, 0x7fff_8000, 0x7f01_7f00),
        ("cv.min.sc.h", 0, 0x8000_0005, 0x0000_fffe, 0x8000_fffe),
        ("cv.maxu.sc.b", 0, 0x0110_2080, 0x0000_0011, 0x1111_2080),
        ("cv.min.sci.h", 0, 0xffff_0010, s6(-1), 0xffff_ffff),
        ("cv.minu.sci.h", 0, 0xffff_0010, 63, 0x003f_0010),
        ("cv.max.sci.b", 0, 0x80ff_0020, s6(-32), 0xe0ff_0020),
        ("cv.maxu.sci.b", 0, 0x0040_3fff, 63, 0x3f40_3fff),
        ("cv.minu.sc.b", 0, 0xff00_8001, 0x0000_0080, 0x8000_8001),
        ("cv.max.sc.b", 0, 0xff00_8001, 0x0000_0080, 0xff00_8001),
    ]);
}

#[test]
fn shift_amounts_are_masked_per_lane() {
    check(&[
        // .h uses bits 3:0 of each lane's amount: 17 shifts by 1.
        ("cv.srl.h", 0, 0x8000_8000, 0x0011_000f, 0x4000_0001),
        ("cv.sra.h", 0, 0x8000_8000, 0x0011_000f, 0xc000_ffff),
        ("cv.sll.h", 0, 0x0001_0001, 0x0010_000f, 0x0001_8000),
        // .b uses bits 2:0: 8 shifts by 0, 9 by 1; no bit crosses a lane.
        ("cv.sll.b", 0, 0x0101_0101, 0x0807_0901, 0x0180_0202),
        ("cv.sll.b", 0, 0xffff_ffff, 0x0101_0101, 0xfefe_fefe),
        ("cv.srl.b", 0, 0xffff_ffff, 0x0101_0101, 0x7f7f_7f7f),
        ("cv.sra.b", 0, 0x807f_ff01, 0x0701_0700, 0xff3f_ff01),
        ("cv.srl.sc.b", 0, 0x8080_8080, 0xffff_ff01, 0x4040_4040),
        ("cv.sra.sc.b", 0, 0x8080_8080, 0xffff_ff01, 0xc0c0_c0c0),
        ("cv.sll.sc.h", 0, 0x0001_0003, 0xffff_0012, 0x0004_000c),
        ("cv.srl.sc.h", 0, 0x8000_0004, 0x0000_0002, 0x2000_0001),
        ("cv.sra.sc.h", 0, 0x8000_0004, 0x0000_0002, 0xe000_0001),
        ("cv.sra.sci.h", 0, 0x8000_7fff, 15, 0xffff_0000),
        ("cv.srl.sci.b", 0, 0x80ff_7f01, 7, 0x0101_0000),
        ("cv.sll.sci.b", 0, 0x0102_0381, 7, 0x8000_8080),
        ("cv.sll.sci.h", 0, 0x0001_ffff, 15, 0x8000_8000),
        // Encodable out-of-range immediates (LLVM decodes them) use only the low bits.
        ("cv.srl.sci.h", 0, 0x8000_0002, 17, 0x4000_0001),
        ("cv.sra.sci.b", 0, 0x8080_8080, 9, 0xc0c0_c0c0),
    ]);
}

#[test]
fn bitwise_ops_and_abs() {
    check(&[
        ("cv.or.h", 0, 0x1200_0034, 0x0056_7800, 0x1256_7834),
        ("cv.and.h", 0, 0xf0f0_ffff, 0xff00_1234, 0xf000_1234),
        ("cv.xor.b", 0, 0xff00_ff00, 0x0f0f_0f0f, 0xf00f_f00f),
        ("cv.or.b", 0, 0x0102_0408, 0x1020_4080, 0x1122_4488),
        ("cv.and.b", 0, 0x0f0f_f0f0, 0xffff_0f0f, 0x0f0f_0000),
        ("cv.xor.h", 0, 0xffff_0000, 0x0f0f_0f0f, 0xf0f0_0f0f),
        ("cv.xor.sc.b", 0, 0x1234_5678, 0xffff_ff0f, 0x1d3b_5977),
        ("cv.or.sc.h", 0, 0x1000_0001, 0xffff_0100, 0x1100_0101),
        ("cv.and.sc.h", 0, 0xffff_ffff, 0x0000_8001, 0x8001_8001),
        ("cv.and.sc.b", 0, 0xffff_ffff, 0x0000_0081, 0x8181_8181),
        ("cv.or.sci.h", 0, 0x0000_0001, s6(-32), 0xffe0_ffe1),
        ("cv.and.sci.b", 0, 0xffff_ffff, 31, 0x1f1f_1f1f),
        ("cv.xor.sci.h", 0, 0x0000_ffff, s6(-1), 0xffff_0000),
        ("cv.xor.sci.b", 0, 0x0000_0000, s6(-32), 0xe0e0_e0e0),
        ("cv.or.sci.b", 0, 0x0000_0080, 1, 0x0101_0181),
        ("cv.and.sci.h", 0, 0x1234_5678, 31, 0x0014_0018),
        // abs wraps: the most negative lane stays itself; rs2 is not an operand.
        ("cv.abs.h", 0, 0x8000_fffe, 0xffff_ffff, 0x8000_0002),
        ("cv.abs.b", 0, 0x80ff_7f00, 0xffff_ffff, 0x8001_7f00),
    ]);
}

#[test]
fn compares_produce_all_ones_lanes() {
    check(&[
        ("cv.cmpeq.h", 0, 0x1234_5678, 0x1234_0000, 0xffff_0000),
        ("cv.cmpne.b", 0, 0x0102_0304, 0x0100_0300, 0x00ff_00ff),
        ("cv.cmpeq.b", 0, 0x0102_0304, 0x0100_0300, 0xff00_ff00),
        ("cv.cmpne.h", 0, 0x1234_5678, 0x1234_0000, 0x0000_ffff),
        // Signed vs unsigned.
        ("cv.cmpgt.h", 0, 0x8000_0001, 0x0001_8000, 0x0000_ffff),
        ("cv.cmpgtu.h", 0, 0x8000_0001, 0x0001_8000, 0xffff_0000),
        ("cv.cmpge.h", 0, 0x8000_7fff, 0x8000_7fff, 0xffff_ffff),
        ("cv.cmpgeu.h", 0, 0x8000_7fff, 0x8000_7fff, 0xffff_ffff),
        ("cv.cmpge.b", 0, 0x8000_7fff, 0x7f00_80fe, 0x00ff_ffff),
        ("cv.cmpgeu.b", 0, 0x8000_7fff, 0x7f00_80fe, 0xffff_00ff),
        ("cv.cmpgt.b", 0, 0x8000_7fff, 0x7f00_80fe, 0x0000_ffff),
        ("cv.cmpgtu.b", 0, 0x8000_7fff, 0x7f00_80fe, 0xff00_00ff),
        ("cv.cmplt.b", 0, 0x807f_00ff, 0, 0xff00_00ff),
        ("cv.cmpltu.b", 0, 0x807f_00ff, 0, 0),
        ("cv.cmple.b", 0, 0x807f_00ff, 0, 0xff00_ffff),
        ("cv.cmpleu.b", 0, 0x807f_00ff, 0, 0x0000_ff00),
        ("cv.cmplt.h", 0, 0x8000_0001, 0x0001_8000, 0xffff_0000),
        ("cv.cmpltu.h", 0, 0x8000_0001, 0x0001_8000, 0x0000_ffff),
        ("cv.cmple.h", 0, 0x8000_0001, 0x8000_8000, 0xffff_0000),
        ("cv.cmpleu.h", 0, 0x8000_0001, 0x8000_8000, 0xffff_ffff),
        // .sc: only the low lane of rs2 counts.
        ("cv.cmpeq.sc.h", 0, 0x0005_0005, 0xffff_0005, 0xffff_ffff),
        ("cv.cmpne.sc.h", 0, 0x0005_0006, 0xffff_0005, 0x0000_ffff),
        ("cv.cmpgt.sc.h", 0, 0x0001_ffff, 0x0000_0000, 0xffff_0000),
        ("cv.cmpge.sc.h", 0, 0x0001_ffff, 0x0000_ffff, 0xffff_ffff),
        ("cv.cmplt.sc.h", 0, 0x0001_ffff, 0x0000_0000, 0x0000_ffff),
        ("cv.cmple.sc.h", 0, 0x0001_ffff, 0x0000_0001, 0xffff_ffff),
        ("cv.cmpgtu.sc.h", 0, 0x0001_ffff, 0x0000_0001, 0x0000_ffff),
        ("cv.cmpgeu.sc.h", 0, 0x0001_ffff, 0x0000_0001, 0xffff_ffff),
        ("cv.cmpltu.sc.h", 0, 0x0001_ffff, 0x0000_0002, 0xffff_0000),
        ("cv.cmpleu.sc.h", 0, 0x0001_ffff, 0x0000_0001, 0xffff_0000),
        ("cv.cmpeq.sc.b", 0, 0x0101_0201, 0x0000_0001, 0xffff_00ff),
        ("cv.cmpne.sc.b", 0, 0x0101_0201, 0x0000_0001, 0x0000_ff00),
        ("cv.cmpgt.sc.b", 0, 0x8001_0201, 0x0000_0001, 0x0000_ff00),
        ("cv.cmpge.sc.b", 0, 0x8001_0201, 0x0000_0001, 0x00ff_ffff),
        ("cv.cmplt.sc.b", 0, 0x8001_0201, 0x0000_0001, 0xff00_0000),
        ("cv.cmple.sc.b", 0, 0x8001_0201, 0x0000_0001, 0xffff_00ff),
        ("cv.cmpgtu.sc.b", 0, 0x8001_0201, 0x0000_0001, 0xff00_ff00),
        ("cv.cmpgeu.sc.b", 0, 0x8001_0201, 0x0000_0001, 0xffff_ffff),
        ("cv.cmpltu.sc.b", 0, 0x8001_0201, 0x0000_0002, 0x00ff_00ff),
        ("cv.cmpleu.sc.b", 0, 0x8001_0201, 0x0000_0001, 0x00ff_00ff),
        // .sci: sign-extended for the signed compares, zero-extended for the unsigned ones.
        ("cv.cmpeq.sci.h", 0, 0xffe0_0020, s6(-32), 0xffff_0000),
        ("cv.cmpne.sci.b", 0, 0xff1f_1f00, 31, 0xff00_00ff),
        ("cv.cmpgt.sci.b", 0, 0x00ff_807f, s6(-1), 0xff00_00ff),
        ("cv.cmpge.sci.h", 0, 0xffe0_ffdf, s6(-32), 0xffff_0000),
        ("cv.cmplt.sci.b", 0, 0x1e1f_20ff, 31, 0xff00_00ff),
        ("cv.cmple.sci.h", 0, 0xffff_0000, s6(-1), 0xffff_0000),
        ("cv.cmpgtu.sci.b", 0, 0x403f_ff00, 63, 0xff00_ff00),
        ("cv.cmpgeu.sci.h", 0, 0x003f_ffff, 63, 0xffff_ffff),
        ("cv.cmpltu.sci.h", 0, 0x003e_ffff, 63, 0xffff_0000),
        ("cv.cmpleu.sci.b", 0, 0x403f_ff00, 63, 0x00ff_00ff),
        ("cv.cmpgtu.sci.h", 0, 0x0000_0001, 0, 0x0000_ffff),
        ("cv.cmpltu.sci.b", 0, 0x0000_0001, 0, 0),
        ("cv.cmpeq.sci.b", 0, 0x00ff_e0e0, s6(-32), 0x0000_ffff),
        ("cv.cmpne.sci.h", 0, 0x001f_0000, 31, 0x0000_ffff),
        ("cv.cmpgt.sci.h", 0, 0x0020_001f, 31, 0xffff_0000),
        ("cv.cmpge.sci.b", 0, 0xe0df_0000, s6(-32), 0xff00_ffff),
        ("cv.cmplt.sci.h", 0, 0x8000_0000, s6(-32), 0xffff_0000),
        ("cv.cmple.sci.b", 0, 0xe0df_0000, s6(-32), 0xffff_0000),
        ("cv.cmpgeu.sci.b", 0, 0x403f_3e00, 63, 0xffff_0000),
        ("cv.cmpleu.sci.h", 0, 0x003f_0040, 63, 0xffff_0000),
    ]);
}
