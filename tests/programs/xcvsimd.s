# xcvsimd self-checking program: every CORE-V packed-SIMD family in every form it has (.h/.b,
# vector, .sc, .sci), expected values worked out by hand from the CV32E40P user manual v2
# ("CORE-V Instruction Set Custom Extensions" > "SIMD"). Notation: lanes are written high to low,
# a .h word as `hi:lo`, a .b word as `b3 b2 b1 b0`; "s" = signed, "u" = unsigned reading.
# Edge values: lane wrap-around with no carry or borrow into the next lane, signed against
# unsigned readings of the same bits, .sci sign extension (-32..31) against zero extension
# (0..63, for avgu/minu/maxu/shifts/dotup/unsigned compares), shift amounts masked to 4 (.h) or
# 3 (.b) bits, and .sc using only the low lane of rs2.
# The manual states zero extension for avgu/minu/maxu and the shifts; for dotup/sdotup ("all
# operands are unsigned") and the unsigned compares ("unsigned comparison") it is read the same
# way, as LLVM (uimm6) and the CV32E40P v2 decoder (IMMB_VU) do; the checks that depend on it use
# an immediate (63) whose sign extension would give a different result.
# cplxmul is only checked where the 32-bit sum of products cannot overflow (the one case that
# can, -32768 * -32768 twice in cplxmul.i, is where the manual's unbounded ">>" and the
# hardware's 32-bit datapath could disagree).

# rd = op(\a, \b) with rd = a0 preset to \d: for the instructions that read rd (sdot*, insert,
# shuffle2, packhi/packlo, cplxmul).
.macro TEST_RRD n, op, val, d, a, b
    li a0, \d
    li a1, \a
    li a2, \b
    \op a0, a1, a2
    CHECK \n, a0, \val
.endm

# rd = op(\a, imm) with rd preset to \d.
.macro TEST_RID n, op, val, d, a, imm
    li a0, \d
    li a1, \a
    \op a0, a1, \imm
    CHECK \n, a0, \val
.endm

# rd = op(\a): one-source instructions.
.macro TEST_R n, op, val, a
    li a1, \a
    \op a0, a1
    CHECK \n, a0, \val
.endm

RVTEST_CODE_BEGIN
    # ---- add: rD[i] = (rs1[i] + op2[i]) & mask ----
    # ffff+0001 = 0000 and 8000+8000 = 0000: neither carry reaches the next lane.
    TEST_RR 2, cv.add.h, 0x00000000, 0xffff8000, 0x00018000
    # ff+01=00, 7f+01=80, 80+80=00, 01+01=02
    TEST_RR 3, cv.add.b, 0x00800002, 0xff7f8001, 0x01018001
    # .sc: only rs2[15:0] = 0003 is used
    TEST_RR 4, cv.add.sc.h, 0x00040005, 0x00010002, 0xdead0003
    TEST_RR 5, cv.add.sc.b, 0x15253545, 0x10203040, 0x12345605
    # .sci -32 sign-extends to ffe0
    TEST_RI 6, cv.add.sci.h, 0xffe0ffe5, 0x00000005, -32
    TEST_RI 7, cv.add.sci.b, 0x20212223, 0x01020304, 31

    # ---- sub ----
    # lo 0000-0001 = ffff without borrowing from hi (which stays 0001)
    TEST_RR 8, cv.sub.h, 0x0001ffff, 0x00010000, 0x00000001
    # 00-01=ff, 80-01=7f, 01-01=00, 00-01=ff
    TEST_RR 9, cv.sub.b, 0xff7f00ff, 0x00800100, 0x01010101
    TEST_RR 10, cv.sub.sc.h, 0x0ffcffff, 0x10000003, 0x77770004
    TEST_RR 11, cv.sub.sc.b, 0x020100ff, 0x05040302, 0xaaaaaa03
    # 0 - ffff = 0001 in each lane
    TEST_RI 12, cv.sub.sci.h, 0x00010001, 0x00000000, -1
    TEST_RI 13, cv.sub.sci.b, 0xf0001020, 0x00102030, 16

    # ---- avg: the sum wraps to the lane, then shifts right arithmetically ----
    # hi 7fff+0001 = 8000 = -32768, >>1 = c000 (not 4000); lo (3+5)>>1 = 4
    TEST_RR 14, cv.avg.h, 0xc0000004, 0x7fff0003, 0x00010005
    # fe+fc=fa(-6)>>1=fd; 7f+01=80(-128)>>1=c0; 03+02=5>>1=2; ff+ff=fe(-2)>>1=ff
    TEST_RR 15, cv.avg.b, 0xfdc002ff, 0xfe7f03ff, 0xfc0102ff
    # hi (0010+0006)>>1 = 000b; lo fff0+0006 = fff6(-10)>>1 = fffb(-5)
    TEST_RR 16, cv.avg.sc.h, 0x000bfffb, 0x0010fff0, 0x12340006
    # 80+02=82(-126)>>1=c1(-63); 42>>1=21; 02>>1=01; 04>>1=02
    TEST_RR 17, cv.avg.sc.b, 0xc1210102, 0x80400002, 0x00000002
    # -3 = fffd: hi fffd(-3)>>1 = fffe(-2), lo fffe(-2)>>1 = ffff(-1)
    TEST_RI 18, cv.avg.sci.h, 0xfffeffff, 0x00000001, -3
    TEST_RI 19, cv.avg.sci.b, 0x0a121a22, 0x10203040, 4

    # ---- avgu: wrapped sum, logical shift; .sci zero-extended ----
    # hi ffff+0001 = 0000 -> 0; lo fff0+0002 = fff2 >> 1 = 7ff9 (arithmetic would give fff9)
    TEST_RR 20, cv.avgu.h, 0x00007ff9, 0xfffffff0, 0x00010002
    # f0+02=f2>>1=79; 80+80=00->00; ff+ff=fe>>1=7f; 01+03=4>>1=2
    TEST_RR 21, cv.avgu.b, 0x79007f02, 0xf080ff01, 0x0280ff03
    # op2 = 8000: hi 8000+8000 = 0000 -> 0; lo 8002>>1 = 4001
    TEST_RR 22, cv.avgu.sc.h, 0x00004001, 0x80000002, 0xffff8000
    TEST_RR 23, cv.avgu.sc.b, 0x00020203, 0xfc000102, 0x00000004
    # 63 = 003f (a sign-extended -1 would give 7fe0:7fff): hi ffc1+003f = 0000; lo 3f>>1 = 1f
    TEST_RI 24, cv.avgu.sci.h, 0x0000001f, 0xffc10000, 63
    # c1+3f=00; fe+3f=3d>>1=1e; 3f>>1=1f; 41>>1=20
    TEST_RI 25, cv.avgu.sci.b, 0x001e1f20, 0xc1fe0002, 63

    # ---- min (signed) ----
    # hi min(-32768, 32767) = 8000; lo min(1, -1) = ffff
    TEST_RR 26, cv.min.h, 0x8000ffff, 0x80000001, 0x7fffffff
    # min(-128,127)=80, min(127,-128)=80, min(1,-1)=ff, min(-1,0)=ff
    TEST_RR 27, cv.min.b, 0x8080ffff, 0x807f01ff, 0x7f80ff00
    TEST_RR 28, cv.min.sc.h, 0x0000fffb, 0x0005fffb, 0x12340000
    TEST_RR 29, cv.min.sc.b, 0x01020303, 0x01020304, 0x00000003
    # -31 = ffe1: hi min(0, -31) = ffe1; lo min(-32, -31) = ffe0
    TEST_RI 30, cv.min.sci.h, 0xffe1ffe0, 0x0000ffe0, -31
    TEST_RI 31, cv.min.sci.b, 0x1f801f1f, 0x7f801f20, 31

    # ---- minu ----
    TEST_RR 32, cv.minu.h, 0x7fff0001, 0x80000001, 0x7fffffff
    TEST_RR 33, cv.minu.b, 0x7f7f0100, 0x807f01ff, 0x7f80ff00
    TEST_RR 34, cv.minu.sc.h, 0x80000003, 0xffff0003, 0x00008000
    TEST_RR 35, cv.minu.sc.b, 0x20102020, 0xff102030, 0x00000020
    # 63 zero-extended: min(ffff, 003f) = 003f
    TEST_RI 36, cv.minu.sci.h, 0x003f0010, 0xffff0010, 63
    TEST_RI 37, cv.minu.sci.b, 0x3f3f3f00, 0xff403f00, 63

    # ---- max (signed) ----
    TEST_RR 38, cv.max.h, 0x7fff0001, 0x80000001, 0x7fffffff
    TEST_RR 39, cv.max.b, 0x7f7f0100, 0x807f01ff, 0x7f80ff00
    TEST_RR 40, cv.max.sc.h, 0x00050000, 0x0005fffb, 0x12340000
    TEST_RR 41, cv.max.sc.b, 0x03030304, 0x01020304, 0x00000003
    # -32 = ffe0: hi max(-32768, -32) = ffe0; lo max(32, -32) = 0020
    TEST_RI 42, cv.max.sci.h, 0xffe00020, 0x80000020, -32
    # max(-128,-1)=ff, max(0,-1)=00, max(127,-1)=7f, max(-32,-1)=ff
    TEST_RI 43, cv.max.sci.b, 0xff007fff, 0x80007fe0, -1

    # ---- maxu ----
    TEST_RR 44, cv.maxu.h, 0x8000ffff, 0x80000001, 0x7fffffff
    TEST_RR 45, cv.maxu.b, 0x8080ffff, 0x807f01ff, 0x7f80ff00
    TEST_RR 46, cv.maxu.sc.h, 0xffff8000, 0xffff0003, 0x00008000
    TEST_RR 47, cv.maxu.sc.b, 0xff202030, 0xff102030, 0x00000020
    TEST_RI 48, cv.maxu.sci.h, 0x0040003f, 0x00400000, 63
    # max(80,3f)=80, max(3e,3f)=3f, max(40,3f)=40, max(00,3f)=3f (sign-extended ff would win)
    TEST_RI 49, cv.maxu.sci.b, 0x803f403f, 0x803e4000, 63

    # ---- srl: only rs2[3:0] (.h) / rs2[2:0] (.b) of each lane's amount is used ----
    # hi 8000 >> 15 = 0001; lo amount 0x11 = 17 -> 1: 8000 >> 1 = 4000
    TEST_RR 50, cv.srl.h, 0x00014000, 0x80008000, 0x000f0011
    # bits of hi do not enter lo: ffff:0000 >> 4 = 0fff:0000
    TEST_RR 51, cv.srl.h, 0x0fff0000, 0xffff0000, 0x00040004
    # 80>>7=01; amount 9 -> 1: 80>>1=40; ff>>0=ff; ff>>4=0f
    TEST_RR 52, cv.srl.b, 0x0140ff0f, 0x8080ffff, 0x07090004
    # amount rs2[15:0] = 0x14 = 20 -> 4
    TEST_RR 53, cv.srl.sc.h, 0x0f0000f0, 0xf0000f00, 0xffff0014
    # amount 0x0c = 12 -> 4
    TEST_RR 54, cv.srl.sc.b, 0x08040201, 0x80402010, 0x0000000c
    TEST_RI 55, cv.srl.sci.h, 0x00010001, 0x8000ffff, 15
    TEST_RI 56, cv.srl.sci.b, 0x01010000, 0x80ff7f01, 7

    # ---- sra ----
    # hi 8000 >>> 15 = ffff; lo amount 18 -> 2: 4000 >>> 2 = 1000
    TEST_RR 57, cv.sra.h, 0xffff1000, 0x80004000, 0x000f0012
    # 80>>>7=ff; amount 0x0a -> 2: 80>>>2=e0; 7f>>>7=00; 40>>>1=20
    TEST_RR 58, cv.sra.b, 0xffe00020, 0x80807f40, 0x070a0701
    TEST_RR 59, cv.sra.sc.h, 0xc0003fff, 0x80007fff, 0xabcd0001
    TEST_RR 60, cv.sra.sc.b, 0xc0e02000, 0x80c04001, 0x00000001
    TEST_RI 61, cv.sra.sci.h, 0xffff0010, 0xfff00100, 4
    # 80>>>3=f0, f8>>>3=ff, 7f>>>3=0f, 08>>>3=01
    TEST_RI 62, cv.sra.sci.b, 0xf0ff0f01, 0x80f87f08, 3

    # ---- sll ----
    # hi 0001 << 15 = 8000; lo amount 16 -> 0: 0001
    TEST_RR 63, cv.sll.h, 0x80000001, 0x00010001, 0x000f0010
    # bits of lo do not enter hi: 0000:ffff << 4 = 0000:fff0
    TEST_RR 64, cv.sll.h, 0x0000fff0, 0x0000ffff, 0x00040004
    # 01<<7=80; ff<<4=f0; amount 8 -> 0: 01; 81<<1=02
    TEST_RR 65, cv.sll.b, 0x80f00102, 0x01ff0181, 0x07040801
    # amount 0x11 = 17 -> 1
    TEST_RR 66, cv.sll.sc.h, 0x01fe0002, 0x00ff8001, 0x00000011
    TEST_RR 67, cv.sll.sc.b, 0x040810fc, 0x010204ff, 0x00000002
    TEST_RI 68, cv.sll.sci.h, 0x80008000, 0x00030001, 15
    TEST_RI 69, cv.sll.sci.b, 0x80808000, 0x0103ff00, 7

    # ---- or / xor / and (.sci sign-extended) ----
    TEST_RR 70, cv.or.h, 0x12341234, 0x12000034, 0x00341200
    TEST_RR 71, cv.or.b, 0x11224488, 0x01020408, 0x10204080
    TEST_RR 72, cv.or.sc.h, 0x0ff000f0, 0x0f000000, 0xffff00f0
    TEST_RR 73, cv.or.sc.b, 0x40414243, 0x00010203, 0x00000040
    TEST_RI 74, cv.or.sci.h, 0xffe0fff4, 0x00001234, -32
    TEST_RI 75, cv.or.sci.b, 0x10901150, 0x00800140, 16
    TEST_RR 76, cv.xor.h, 0xf0f0f0f0, 0xffff0f0f, 0x0f0fffff
    TEST_RR 77, cv.xor.b, 0x00030205, 0x01020304, 0x01010101
    TEST_RR 78, cv.xor.sc.h, 0xedcba987, 0x12345678, 0x0000ffff
    TEST_RR 79, cv.xor.sc.b, 0x00fff00f, 0xff000ff0, 0x000000ff
    TEST_RI 80, cv.xor.sci.h, 0x5555aaaa, 0xaaaa5555, -1
    TEST_RI 81, cv.xor.sci.b, 0x00203f1f, 0x1f3f2000, 31
    TEST_RR 82, cv.and.h, 0x0f00f000, 0xff00f0f0, 0x0ff0ff00
    TEST_RR 83, cv.and.b, 0x01807f00, 0xffffffff, 0x01807f00
    TEST_RR 84, cv.and.sc.h, 0x02300670, 0x12345678, 0xffff0ff0
    TEST_RR 85, cv.and.sc.b, 0x02040608, 0x12345678, 0xffffff0f
    TEST_RI 86, cv.and.sci.h, 0xfff01230, 0xffff1234, -16
    TEST_RI 87, cv.and.sci.b, 0x1e0e1c1e, 0xff8f3c7e, 30

    # ---- abs: |-32768| and |-128| wrap to themselves ----
    TEST_R 88, cv.abs.h, 0x80000001, 0x8000ffff
    TEST_R 89, cv.abs.h, 0x7fff0000, 0x7fff0000
    TEST_R 90, cv.abs.b, 0x80017f00, 0x80ff7f00
    # |fe|=02, 02, |81|=7f, |c0|=40
    TEST_R 91, cv.abs.b, 0x02027f40, 0xfe0281c0

    # ---- extract / extractu: lane imm[0] (.h) or imm[1:0] (.b); other bits unused ----
    TEST_RI 92, cv.extract.h, 0x00007ffe, 0x80017ffe, 0
    TEST_RI 93, cv.extract.h, 0xffff8001, 0x80017ffe, 1
    TEST_RI 94, cv.extract.h, 0xffff8001, 0x80017ffe, 3
    TEST_RI 95, cv.extract.b, 0xffffffff, 0x807f01ff, 0
    TEST_RI 96, cv.extract.b, 0x00000001, 0x807f01ff, 1
    TEST_RI 97, cv.extract.b, 0x0000007f, 0x807f01ff, 2
    TEST_RI 98, cv.extract.b, 0xffffff80, 0x807f01ff, 3
    # 6 = 0b110: I1:I0 = 2
    TEST_RI 99, cv.extract.b, 0x0000007f, 0x807f01ff, 6
    TEST_RI 100, cv.extractu.h, 0x00008001, 0x80017ffe, 1
    TEST_RI 101, cv.extractu.h, 0x00007ffe, 0x80017ffe, 0
    TEST_RI 102, cv.extractu.b, 0x000000ff, 0x807f01ff, 0
    TEST_RI 103, cv.extractu.b, 0x00000080, 0x807f01ff, 3
    # 61 = 0b111101: I1:I0 = 1
    TEST_RI 104, cv.extractu.b, 0x00000001, 0x807f01ff, 61

    # ---- insert: the low lane of rs1 into lane imm of rd; the rest of rd is kept ----
    TEST_RID 105, cv.insert.h, 0x12342222, 0x11112222, 0xabcd1234, 1
    TEST_RID 106, cv.insert.h, 0x11111234, 0x11112222, 0xabcd1234, 0
    TEST_RID 107, cv.insert.b, 0x112233aa, 0x11223344, 0xffffffaa, 0
    TEST_RID 108, cv.insert.b, 0x1122aa44, 0x11223344, 0xffffffaa, 1
    TEST_RID 109, cv.insert.b, 0x11aa3344, 0x11223344, 0xffffffaa, 2
    TEST_RID 110, cv.insert.b, 0xaa223344, 0x11223344, 0xffffffaa, 3
    # 6 = 0b110: lane 2
    TEST_RID 111, cv.insert.b, 0x11aa3344, 0x11223344, 0xffffffaa, 6

    # ---- dot products: rD = [rD +] sum rs1[i] * op2[i], wrapping at 32 bits ----
    # dotup (all unsigned): 2 * ffff*ffff = 2 * fffe0001 = 1_fffc0002 -> fffc0002
    TEST_RR 112, cv.dotup.h, 0xfffc0002, 0xffffffff, 0xffffffff
    # 4 * ff*ff = 4 * fe01 = 3f804
    TEST_RR 113, cv.dotup.b, 0x0003f804, 0xffffffff, 0xffffffff
    # op2 = 0002: 8000*2 + 1*2 = 10002
    TEST_RR 114, cv.dotup.sc.h, 0x00010002, 0x80000001, 0x12340002
    # 255 * (1+2+3+128) = 255 * 134 = 34170 = 857a
    TEST_RR 115, cv.dotup.sc.b, 0x0000857a, 0x01020380, 0x000000ff
    # 63 * (ffff + 1) = 63 * 65536 = 3f0000 (zero-extended immediate)
    TEST_RI 116, cv.dotup.sci.h, 0x003f0000, 0xffff0001, 63
    # 63 * 4 * 128 = 32256 = 7e00
    TEST_RI 117, cv.dotup.sci.b, 0x00007e00, 0x80808080, 63
    # dotusp (rs1 unsigned, op2 signed): 65535 * -1 + 2 * 3 = -65529 = ffff0007
    TEST_RR 118, cv.dotusp.h, 0xffff0007, 0xffff0002, 0xffff0003
    # 255*-1 + 128*-128 + 1*127 + 2*1 = -255 - 16384 + 127 + 2 = -16510 = ffffbf82
    TEST_RR 119, cv.dotusp.b, 0xffffbf82, 0xff800102, 0xff807f01
    # op2 = ffff = -1: -(32768 + 1) = -32769 = ffff7fff
    TEST_RR 120, cv.dotusp.sc.h, 0xffff7fff, 0x80000001, 0x0000ffff
    # op2 = fe = -2: -2 * (1 + 2 + 3 + 255) = -522 = fffffdf6
    TEST_RR 121, cv.dotusp.sc.b, 0xfffffdf6, 0x010203ff, 0x000000fe
    # -32 * (1 + 2) = -96
    TEST_RI 122, cv.dotusp.sci.h, 0xffffffa0, 0x00010002, -32
    # -1 * (255 + 1) = -256
    TEST_RI 123, cv.dotusp.sci.b, 0xffffff00, 0xff000001, -1
    # dotsp (all signed): 2 * (-32768)^2 = 2^31 -> 80000000
    TEST_RR 124, cv.dotsp.h, 0x80000000, 0x80008000, 0x80008000
    # -1*3 + 2*-1 = -5
    TEST_RR 125, cv.dotsp.h, 0xfffffffb, 0xffff0002, 0x0003ffff
    # 4 * (-128)^2 = 65536
    TEST_RR 126, cv.dotsp.b, 0x00010000, 0x80808080, 0x80808080
    # -1*2 + 127*127 + -128*127 + 1*-1 = -2 + 16129 - 16256 - 1 = -130 = ffffff7e
    TEST_RR 127, cv.dotsp.b, 0xffffff7e, 0xff7f8001, 0x027f7fff
    # op2 = fffd = -3: -3 * (3 + -2) = -3
    TEST_RR 128, cv.dotsp.sc.h, 0xfffffffd, 0x0003fffe, 0x1234fffd
    # op2 = 81 = -127: -127 * (1 - 1 + 3 - 2) = -127 = ffffff81
    TEST_RR 129, cv.dotsp.sc.b, 0xffffff81, 0x01ff03fe, 0x00000081
    # -32 * (32767 - 32768) = 32
    TEST_RI 130, cv.dotsp.sci.h, 0x00000020, 0x7fff8000, -32
    # 31 * (127 - 128 + 16 - 16) = -31
    TEST_RI 131, cv.dotsp.sci.b, 0xffffffe1, 0x7f8010f0, 31
    # sdotup: -1 + 1 + 1 = 1 (the accumulator wraps)
    TEST_RRD 132, cv.sdotup.h, 0x00000001, 0xffffffff, 0x00010001, 0x00010001
    # 16 + 255 + 1 + 2 + 3 = 277 = 115
    TEST_RRD 133, cv.sdotup.b, 0x00000115, 0x00000010, 0xff010203, 0x01010101
    # 100 + 16 * (2 + 3) = 180
    TEST_RRD 134, cv.sdotup.sc.h, 0x000000b4, 100, 0x00020003, 0xffff0010
    # 80000000 + 2 * 4 * 128 = 80000400
    TEST_RRD 135, cv.sdotup.sc.b, 0x80000400, 0x80000000, 0x80808080, 0x00000002
    # 1 + 63 * 2 * 32768 = 3f0001
    TEST_RID 136, cv.sdotup.sci.h, 0x003f0001, 1, 0x80008000, 63
    TEST_RID 137, cv.sdotup.sci.b, 0x00000003, -1, 0x01010101, 1
    # sdotusp: 4096 + 65535*1 + 1*-1 = 69630 = 10ffe
    TEST_RRD 138, cv.sdotusp.h, 0x00010ffe, 0x00001000, 0xffff0001, 0x0001ffff
    # 4 * 128 * -128 = -65536
    TEST_RRD 139, cv.sdotusp.b, 0xffff0000, 0, 0x80808080, 0x80808080
    # 5 + -1 * (1 + 2) = 2
    TEST_RRD 140, cv.sdotusp.sc.h, 0x00000002, 5, 0x00010002, 0x0000ffff
    # 256 + -1 * 4 * 255 = -764 = fffffd04
    TEST_RRD 141, cv.sdotusp.sc.b, 0xfffffd04, 0x00000100, 0xffffffff, 0x000000ff
    # 0 + -1 * 2 * 65535 = -131070 = fffe0002
    TEST_RID 142, cv.sdotusp.sci.h, 0xfffe0002, 0, 0xffffffff, -1
    # 10 + -2 * (1 + 2 + 3 + 4) = -10
    TEST_RID 143, cv.sdotusp.sci.b, 0xfffffff6, 10, 0x01020304, -2
    # sdotsp: 7fffffff + 1 = 80000000
    TEST_RRD 144, cv.sdotsp.h, 0x80000000, 0x7fffffff, 0x00000001, 0x00000001
    # -100 + -1 * (1 + 2 + 3 + 4) = -110 = ffffff92
    TEST_RRD 145, cv.sdotsp.b, 0xffffff92, -100, 0xffffffff, 0x01020304
    # 1000 + 2 * (-32768 + 32767) = 998
    TEST_RRD 146, cv.sdotsp.sc.h, 0x000003e6, 1000, 0x80007fff, 0x00000002
    # -128 * (-128 + 127 - 128 + 127) = 256
    TEST_RRD 147, cv.sdotsp.sc.b, 0x00000100, 0, 0x807f807f, 0x00000080
    # 7 + -32 * (-2 + 3) = -25 = ffffffe7
    TEST_RID 148, cv.sdotsp.sci.h, 0xffffffe7, 7, 0xfffe0003, -32
    TEST_RID 149, cv.sdotsp.sci.b, 0x123456f4, 0x12345678, 0x01010101, 31

    # ---- shuffle: rD[i] = rs1[sel_i], sel_i = rs2[16i] (.h) or rs2[8i+1:8i] (.b) ----
    # hi sel = bit 16 = 0 -> bbbb; lo sel = bit 0 = 1 -> aaaa
    TEST_RR 150, cv.shuffle.h, 0xbbbbaaaa, 0xaaaabbbb, 0x00000001
    # bit 17 and bit 1 are not selectors: sels 1 and 0, the identity
    TEST_RR 151, cv.shuffle.h, 0xaaaabbbb, 0xaaaabbbb, 0x00030002
    # sels 0,1,2,3 (b3..b0): the byte reversal
    TEST_RR 152, cv.shuffle.b, 0x11223344, 0x44332211, 0x00010203
    # only bits 1:0 of each byte: fc fd fe ff select 0,1,2,3
    TEST_RR 153, cv.shuffle.b, 0x11223344, 0x44332211, 0xfcfdfeff
    TEST_RR 154, cv.shuffle.b, 0x44332211, 0x44332211, 0x07060504
    # shuffle.sci.h: hi selector I1, lo selector I0
    TEST_RI 155, cv.shuffle.sci.h, 0xbbbbaaaa, 0xaaaabbbb, 1
    TEST_RI 156, cv.shuffle.sci.h, 0xaaaabbbb, 0xaaaabbbb, 2
    TEST_RI 157, cv.shuffle.sci.h, 0xaaaaaaaa, 0xaaaabbbb, 3
    # 60 = 0b111100: I1 = I0 = 0
    TEST_RI 158, cv.shuffle.sci.h, 0xbbbbbbbb, 0xaaaabbbb, 60
    # shuffleIn.sci.b: b3 = byte n of rs1, b2/b1/b0 = bytes I5:I4 / I3:I2 / I1:I0
    # 39 = 0b10_01_11: bytes 2, 1, 3 = 33 22 44, b3 = byte 0 = 11
    TEST_RI 159, cv.shufflei0.sci.b, 0x11332244, 0x44332211, 39
    # 6 = 0b00_01_10: 11 22 33, b3 = byte 1 = 22
    TEST_RI 160, cv.shufflei1.sci.b, 0x22112233, 0x44332211, 6
    TEST_RI 161, cv.shufflei2.sci.b, 0x33444444, 0x44332211, 63
    # 27 = 0b01_10_11: 22 33 44, b3 = byte 3 = 44
    TEST_RI 162, cv.shufflei3.sci.b, 0x44223344, 0x44332211, 27

    # ---- shuffle2: the bit above each selector picks rs1 (1) or the old rD (0) ----
    # rD = dddd:cccc, rs1 = aaaa:bbbb. rs2 hi 0003: rs1[1] = aaaa; lo 0000: rD[0] = cccc
    TEST_RRD 163, cv.shuffle2.h, 0xaaaacccc, 0xddddcccc, 0xaaaabbbb, 0x00030000
    # hi 0001: rD[1] = dddd; lo 0002: rs1[0] = bbbb
    TEST_RRD 164, cv.shuffle2.h, 0xddddbbbb, 0xddddcccc, 0xaaaabbbb, 0x00010002
    # higher bits ignored: hi fffc -> rD[0] = cccc; lo fffb -> rs1[1] = aaaa
    TEST_RRD 165, cv.shuffle2.h, 0xccccaaaa, 0xddddcccc, 0xaaaabbbb, 0xfffcfffb
    # rD = 88 77 66 55, rs1 = 44 33 22 11. sels 07: rs1 b3 = 44; 00: rD b0 = 55;
    # 05: rs1 b1 = 22; 02: rD b2 = 77
    TEST_RRD 166, cv.shuffle2.b, 0x44552277, 0x88776655, 0x44332211, 0x07000502
    # f8: rD b0 = 55; fb: rD b3 = 88; 0c: rs1 b0 = 11; 13: rD b3 = 88
    TEST_RRD 167, cv.shuffle2.b, 0x55881188, 0x88776655, 0x44332211, 0xf8fb0c13

    # ---- pack ----
    TEST_RR 168, cv.pack, 0x5678def0, 0x12345678, 0x9abcdef0
    TEST_RR 169, cv.pack.h, 0x12349abc, 0x12345678, 0x9abcdef0
    # packhi.b: rD[31:24] = rs1[7:0], rD[23:16] = rs2[7:0], rD[15:0] kept
    TEST_RRD 170, cv.packhi.b, 0xaabb3344, 0x11223344, 0xffffffaa, 0x123456bb
    # packlo.b: rD[15:8] = rs1[7:0], rD[7:0] = rs2[7:0], rD[31:16] kept
    TEST_RRD 171, cv.packlo.b, 0x1122ccdd, 0x11223344, 0x000000cc, 0xabcdefdd

    # ---- comparisons: a lane is all ones when the comparison holds ----
    # .h: hi 8000 vs 7fff (s: -32768 < 32767; u: 32768 > 32767), lo 0005 == 0005
    TEST_RR 172, cv.cmpeq.h, 0x0000ffff, 0x80000005, 0x7fff0005
    TEST_RR 173, cv.cmpne.h, 0xffff0000, 0x80000005, 0x7fff0005
    TEST_RR 174, cv.cmpgt.h, 0x00000000, 0x80000005, 0x7fff0005
    TEST_RR 175, cv.cmpge.h, 0x0000ffff, 0x80000005, 0x7fff0005
    TEST_RR 176, cv.cmplt.h, 0xffff0000, 0x80000005, 0x7fff0005
    TEST_RR 177, cv.cmple.h, 0xffffffff, 0x80000005, 0x7fff0005
    TEST_RR 178, cv.cmpgtu.h, 0xffff0000, 0x80000005, 0x7fff0005
    TEST_RR 179, cv.cmpgeu.h, 0xffffffff, 0x80000005, 0x7fff0005
    TEST_RR 180, cv.cmpltu.h, 0x00000000, 0x80000005, 0x7fff0005
    TEST_RR 181, cv.cmpleu.h, 0x0000ffff, 0x80000005, 0x7fff0005
    # .b: 80 vs 7f (s <, u >), 05 == 05, 01 vs 02 (<), 03 vs fe (s: 3 > -2; u: 3 < 254)
    TEST_RR 182, cv.cmpeq.b, 0x00ff0000, 0x80050103, 0x7f0502fe
    TEST_RR 183, cv.cmpne.b, 0xff00ffff, 0x80050103, 0x7f0502fe
    TEST_RR 184, cv.cmpgt.b, 0x000000ff, 0x80050103, 0x7f0502fe
    TEST_RR 185, cv.cmpge.b, 0x00ff00ff, 0x80050103, 0x7f0502fe
    TEST_RR 186, cv.cmplt.b, 0xff00ff00, 0x80050103, 0x7f0502fe
    TEST_RR 187, cv.cmple.b, 0xffffff00, 0x80050103, 0x7f0502fe
    TEST_RR 188, cv.cmpgtu.b, 0xff000000, 0x80050103, 0x7f0502fe
    TEST_RR 189, cv.cmpgeu.b, 0xffff0000, 0x80050103, 0x7f0502fe
    TEST_RR 190, cv.cmpltu.b, 0x0000ffff, 0x80050103, 0x7f0502fe
    TEST_RR 191, cv.cmpleu.b, 0x00ffffff, 0x80050103, 0x7f0502fe
    # .sc.h: op2 = rs2[15:0] = 0003 (rs2[31:16] = fffe would make hi equal if it were used);
    # hi fffe vs 3 (s: -2 < 3; u: 65534 > 3), lo 3 == 3
    TEST_RR 192, cv.cmpeq.sc.h, 0x0000ffff, 0xfffe0003, 0xfffe0003
    TEST_RR 193, cv.cmpne.sc.h, 0xffff0000, 0xfffe0003, 0xfffe0003
    TEST_RR 194, cv.cmpgt.sc.h, 0x00000000, 0xfffe0003, 0xfffe0003
    TEST_RR 195, cv.cmpge.sc.h, 0x0000ffff, 0xfffe0003, 0xfffe0003
    TEST_RR 196, cv.cmplt.sc.h, 0xffff0000, 0xfffe0003, 0xfffe0003
    TEST_RR 197, cv.cmple.sc.h, 0xffffffff, 0xfffe0003, 0xfffe0003
    TEST_RR 198, cv.cmpgtu.sc.h, 0xffff0000, 0xfffe0003, 0xfffe0003
    TEST_RR 199, cv.cmpgeu.sc.h, 0xffffffff, 0xfffe0003, 0xfffe0003
    TEST_RR 200, cv.cmpltu.sc.h, 0x00000000, 0xfffe0003, 0xfffe0003
    TEST_RR 201, cv.cmpleu.sc.h, 0x0000ffff, 0xfffe0003, 0xfffe0003
    # .sc.b: op2 = 02; 81 (s: -127 < 2; u: 129 > 2), 7f > 2, 02 == 2, 01 < 2
    TEST_RR 202, cv.cmpeq.sc.b, 0x0000ff00, 0x817f0201, 0x01020302
    TEST_RR 203, cv.cmpne.sc.b, 0xffff00ff, 0x817f0201, 0x01020302
    TEST_RR 204, cv.cmpgt.sc.b, 0x00ff0000, 0x817f0201, 0x01020302
    TEST_RR 205, cv.cmpge.sc.b, 0x00ffff00, 0x817f0201, 0x01020302
    TEST_RR 206, cv.cmplt.sc.b, 0xff0000ff, 0x817f0201, 0x01020302
    TEST_RR 207, cv.cmple.sc.b, 0xff00ffff, 0x817f0201, 0x01020302
    TEST_RR 208, cv.cmpgtu.sc.b, 0xffff0000, 0x817f0201, 0x01020302
    TEST_RR 209, cv.cmpgeu.sc.b, 0xffffff00, 0x817f0201, 0x01020302
    TEST_RR 210, cv.cmpltu.sc.b, 0x000000ff, 0x817f0201, 0x01020302
    TEST_RR 211, cv.cmpleu.sc.b, 0x0000ffff, 0x817f0201, 0x01020302
    # .sci.h, signed: -1 = ffff. ffff:0000 -> hi == -1, lo 0 > -1; ffff:8000 -> lo -32768 < -1
    TEST_RI 212, cv.cmpeq.sci.h, 0xffff0000, 0xffff0000, -1
    TEST_RI 213, cv.cmpne.sci.h, 0x0000ffff, 0xffff0000, -1
    TEST_RI 214, cv.cmpgt.sci.h, 0x0000ffff, 0xffff0000, -1
    TEST_RI 215, cv.cmpge.sci.h, 0xffffffff, 0xffff0000, -1
    TEST_RI 216, cv.cmplt.sci.h, 0x0000ffff, 0xffff8000, -1
    TEST_RI 217, cv.cmple.sci.h, 0xffffffff, 0xffff8000, -1
    # .sci.h, unsigned: 63 = 003f (zero-extended; ffff if it were sign-extended)
    TEST_RI 218, cv.cmpgtu.sci.h, 0x0000ffff, 0x003fffff, 63
    TEST_RI 219, cv.cmpgeu.sci.h, 0xffffffff, 0x003fffff, 63
    TEST_RI 220, cv.cmpltu.sci.h, 0x0000ffff, 0x003f0001, 63
    TEST_RI 221, cv.cmpleu.sci.h, 0xffff0000, 0x003f0040, 63
    # .sci.b, signed: -32 = e0; e0 == -32, df = -33 <, e1 = -31 >, 00 >
    TEST_RI 222, cv.cmpeq.sci.b, 0xff000000, 0xe0dfe100, -32
    TEST_RI 223, cv.cmpne.sci.b, 0x00ffffff, 0xe0dfe100, -32
    TEST_RI 224, cv.cmpgt.sci.b, 0x0000ffff, 0xe0dfe100, -32
    TEST_RI 225, cv.cmpge.sci.b, 0xff00ffff, 0xe0dfe100, -32
    TEST_RI 226, cv.cmplt.sci.b, 0x00ff0000, 0xe0dfe100, -32
    TEST_RI 227, cv.cmple.sci.b, 0xffff0000, 0xe0dfe100, -32
    # .sci.b, unsigned: 63 = 3f; 3f ==, 40 >, 3e <, ff > (== if it were sign-extended)
    TEST_RI 228, cv.cmpgtu.sci.b, 0x00ff00ff, 0x3f403eff, 63
    TEST_RI 229, cv.cmpgeu.sci.b, 0xffff00ff, 0x3f403eff, 63
    TEST_RI 230, cv.cmpltu.sci.b, 0x0000ff00, 0x3f403eff, 63
    TEST_RI 231, cv.cmpleu.sci.b, 0xff00ff00, 0x3f403eff, 63

    # ---- complex numbers: {Re = [15:0], Im = [31:16]}, Q1.15 ----
    # cplxmul.r: rD[0] = (a0*b0 - a1*b1) >>> {15,16,17,18}, rD[1] kept;
    # cplxmul.i: rD[1] = (a0*b1 + a1*b0) >>> {15..18}, rD[0] kept.
    # a = 0.5 + 0.25j = 2000:4000, b = 0.25 + 0.75j = 6000:2000:
    # re = 2^14*2^13 - 2^13*3*2^13 = -2^26 (-0.0625), im = 2^14*3*2^13 + 2^13*2^13 = 7*2^26
    # (0.4375). -2^26 >>> 15..18 = f800, fc00, fe00, ff00; 7*2^26 >>> 15..18 = 3800, 1c00,
    # 0e00, 0700.
    TEST_RRD 232, cv.cplxmul.r, 0xaaaaf800, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 233, cv.cplxmul.r.div2, 0xaaaafc00, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 234, cv.cplxmul.r.div4, 0xaaaafe00, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 235, cv.cplxmul.r.div8, 0xaaaaff00, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 236, cv.cplxmul.i, 0x38005555, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 237, cv.cplxmul.i.div2, 0x1c005555, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 238, cv.cplxmul.i.div4, 0x0e005555, 0xaaaa5555, 0x20004000, 0x60002000
    TEST_RRD 239, cv.cplxmul.i.div8, 0x07005555, 0xaaaa5555, 0x20004000, 0x60002000
    # the shift is arithmetic (floor): 1 * -1 = -1 >>> 15 = -1 = ffff
    TEST_RRD 240, cv.cplxmul.r, 0x0000ffff, 0, 0x00000001, 0x0000ffff
    # a = -1 - j, b = -1 + 0.99997j: re = 2^30 + 2^30 - 2^15 = 7fff8000, which >>> 15 = ffff
    # (65535 wraps in the 16-bit lane) and >>> 16 = 7fff
    TEST_RRD 241, cv.cplxmul.r, 0x0000ffff, 0, 0x80008000, 0x7fff8000
    TEST_RRD 242, cv.cplxmul.r.div2, 0x00007fff, 0, 0x80008000, 0x7fff8000
    # im = -32768*32767 + -32768*-32768 = 2^15 >>> 15 = 1
    TEST_RRD 243, cv.cplxmul.i, 0x00010000, 0, 0x80008000, 0x7fff8000
    # cplxconj: {-Im, Re}; -(-32768) wraps to 8000
    TEST_R 244, cv.cplxconj, 0xffff8000, 0x00018000
    TEST_R 245, cv.cplxconj, 0x80001234, 0x80001234
    TEST_R 246, cv.cplxconj, 0x00010000, 0xffff0000
    # subrotmj: (a - b) * -j: rD[1] = (b0 - a0) >>> n, rD[0] = (a1 - b1) >>> n, each difference
    # wrapped to 16 bits first. a = 5 + 3j, b = 2 + 1j: rD = {2 - 5, 3 - 1} = fffd:0002
    TEST_RR 247, cv.subrotmj, 0xfffd0002, 0x00030005, 0x00010002
    # a = 32 + 16j, b = 8 + 4j: rD[1] = -24, rD[0] = 12, shifted by 1, 2, 3
    TEST_RR 248, cv.subrotmj.div2, 0xfff40006, 0x00100020, 0x00040008
    TEST_RR 249, cv.subrotmj.div4, 0xfffa0003, 0x00100020, 0x00040008
    TEST_RR 250, cv.subrotmj.div8, 0xfffd0001, 0x00100020, 0x00040008
    # a = -32768 + 32767j, b = 1 - 32768j: b0 - a0 = 32769 -> 8001, a1 - b1 = 65535 -> ffff;
    # .div2: 8001 (-32767) >>> 1 = c000, ffff (-1) >>> 1 = ffff (not 4000:7fff)
    TEST_RR 251, cv.subrotmj, 0x8001ffff, 0x7fff8000, 0x80000001
    TEST_RR 252, cv.subrotmj.div2, 0xc000ffff, 0x7fff8000, 0x80000001
    # add.divN / sub.divN: ((a[i] +- b[i]) & ffff) >>> n
    # hi (7 + 2) >>> 1 = 4; lo (-3 + -2) = -5 >>> 1 = -3
    TEST_RR 253, cv.add.div2, 0x0004fffd, 0x0007fffd, 0x0002fffe
    # 100 >>> 2 = 25 = 0019; -100 >>> 2 = -25 = ffe7
    TEST_RR 254, cv.add.div4, 0x0019ffe7, 0x0064ff9c, 0x00000000
    # 7fff + 0001 = 8000 and 4000 + 4000 = 8000: -32768 >>> 3 = f000 (not 1000)
    TEST_RR 255, cv.add.div8, 0xf000f000, 0x7fff4000, 0x00014000
    # hi 0 - 1 = -1 >>> 1 = ffff; lo 3 >>> 1 = 1
    TEST_RR 256, cv.sub.div2, 0xffff0001, 0x00000003, 0x00010000
    # hi 16 - -16 = 32 >>> 2 = 8; lo -16 - 16 = -32 >>> 2 = -8
    TEST_RR 257, cv.sub.div4, 0x0008fff8, 0x0010fff0, 0xfff00010
    # hi -32768 - 1 wraps to 7fff >>> 3 = 0fff; lo 32767 - -1 wraps to 8000 >>> 3 = f000
    TEST_RR 258, cv.sub.div8, 0x0ffff000, 0x80007fff, 0x0001ffff

    # ---- rd aliasing a source: rs1 is read before rd is written ----
    li a1, 0x00020003
    cv.dotup.h a1, a1, a1
    CHECK 259, a1, 13
    li a0, 0x00000005
    cv.sdotsp.h a0, a0, a0
    CHECK 260, a0, 30
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
