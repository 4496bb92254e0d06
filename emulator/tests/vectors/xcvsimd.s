# xcvsimd: every instruction and form of LLVM 22's XCVsimd, with boundary immediates.
# Regenerate the .vec with: python3 tools/gen_vectors.py xcvsimd
# cv.add
cv.add.h ra, a2, s7
cv.add.b s0, s3, t5
cv.add.sc.h a5, s10, t0
cv.add.sc.b s6, ra, a2
cv.add.sci.h t4, s0, -32
cv.add.sci.h tp, a5, -1
cv.add.sci.h a1, s6, 31
cv.add.sci.b s2, t4, -32
cv.add.sci.b s9, tp, -1
cv.add.sci.b zero, a1, 31
# cv.sub
cv.sub.h t2, s2, t4
cv.sub.b a4, s9, tp
cv.sub.sc.h s5, zero, a1
cv.sub.sc.b t3, t2, s2
cv.sub.sci.h gp, a4, -32
cv.sub.sci.h a0, s5, -1
cv.sub.sci.h a7, t3, 31
cv.sub.sci.b s8, gp, -32
cv.sub.sci.b t6, a0, -1
cv.sub.sci.b t1, a7, 31
# cv.avg
cv.avg.h a3, s8, gp
cv.avg.b s4, t6, a0
cv.avg.sc.h s11, t1, a7
cv.avg.sc.b sp, a3, s8
cv.avg.sci.h s1, s4, -32
cv.avg.sci.h a6, s11, -1
cv.avg.sci.h s7, sp, 31
cv.avg.sci.b t5, s1, -32
cv.avg.sci.b t0, a6, -1
cv.avg.sci.b a2, s7, 31
# cv.avgu
cv.avgu.h s3, t5, s1
cv.avgu.b s10, t0, a6
cv.avgu.sc.h ra, a2, s7
cv.avgu.sc.b s0, s3, t5
cv.avgu.sci.h a5, s10, 0
cv.avgu.sci.h s6, ra, 63
cv.avgu.sci.b t4, s0, 0
cv.avgu.sci.b tp, a5, 63
# cv.min
cv.min.h a1, s6, ra
cv.min.b s2, t4, s0
cv.min.sc.h s9, tp, a5
cv.min.sc.b zero, a1, s6
cv.min.sci.h t2, s2, -32
cv.min.sci.h a4, s9, -1
cv.min.sci.h s5, zero, 31
cv.min.sci.b t3, t2, -32
cv.min.sci.b gp, a4, -1
cv.min.sci.b a0, s5, 31
# cv.minu
cv.minu.h a7, t3, t2
cv.minu.b s8, gp, a4
cv.minu.sc.h t6, a0, s5
cv.minu.sc.b t1, a7, t3
cv.minu.sci.h a3, s8, 0
cv.minu.sci.h s4, t6, 63
cv.minu.sci.b s11, t1, 0
cv.minu.sci.b sp, a3, 63
# cv.max
cv.max.h s1, s4, t6
cv.max.b a6, s11, t1
cv.max.sc.h s7, sp, a3
cv.max.sc.b t5, s1, s4
cv.max.sci.h t0, a6, -32
cv.max.sci.h a2, s7, -1
cv.max.sci.h s3, t5, 31
cv.max.sci.b s10, t0, -32
cv.max.sci.b ra, a2, -1
cv.max.sci.b s0, s3, 31
# cv.maxu
cv.maxu.h a5, s10, t0
cv.maxu.b s6, ra, a2
cv.maxu.sc.h t4, s0, s3
cv.maxu.sc.b tp, a5, s10
cv.maxu.sci.h a1, s6, 0
cv.maxu.sci.h s2, t4, 63
cv.maxu.sci.b s9, tp, 0
cv.maxu.sci.b zero, a1, 63
# cv.srl
cv.srl.h t2, s2, t4
cv.srl.b a4, s9, tp
cv.srl.sc.h s5, zero, a1
cv.srl.sc.b t3, t2, s2
cv.srl.sci.h gp, a4, 0
cv.srl.sci.h a0, s5, 15
cv.srl.sci.b a7, t3, 0
cv.srl.sci.b s8, gp, 7
# cv.sra
cv.sra.h t6, a0, s5
cv.sra.b t1, a7, t3
cv.sra.sc.h a3, s8, gp
cv.sra.sc.b s4, t6, a0
cv.sra.sci.h s11, t1, 0
cv.sra.sci.h sp, a3, 15
cv.sra.sci.b s1, s4, 0
cv.sra.sci.b a6, s11, 7
# cv.sll
cv.sll.h s7, sp, a3
cv.sll.b t5, s1, s4
cv.sll.sc.h t0, a6, s11
cv.sll.sc.b a2, s7, sp
cv.sll.sci.h s3, t5, 0
cv.sll.sci.h s10, t0, 15
cv.sll.sci.b ra, a2, 0
cv.sll.sci.b s0, s3, 7
# cv.or
cv.or.h a5, s10, t0
cv.or.b s6, ra, a2
cv.or.sc.h t4, s0, s3
cv.or.sc.b tp, a5, s10
cv.or.sci.h a1, s6, -32
cv.or.sci.h s2, t4, -1
cv.or.sci.h s9, tp, 31
cv.or.sci.b zero, a1, -32
cv.or.sci.b t2, s2, -1
cv.or.sci.b a4, s9, 31
# cv.xor
cv.xor.h s5, zero, a1
cv.xor.b t3, t2, s2
cv.xor.sc.h gp, a4, s9
cv.xor.sc.b a0, s5, zero
cv.xor.sci.h a7, t3, -32
cv.xor.sci.h s8, gp, -1
cv.xor.sci.h t6, a0, 31
cv.xor.sci.b t1, a7, -32
cv.xor.sci.b a3, s8, -1
cv.xor.sci.b s4, t6, 31
# cv.and
cv.and.h s11, t1, a7
cv.and.b sp, a3, s8
cv.and.sc.h s1, s4, t6
cv.and.sc.b a6, s11, t1
cv.and.sci.h s7, sp, -32
cv.and.sci.h t5, s1, -1
cv.and.sci.h t0, a6, 31
cv.and.sci.b a2, s7, -32
cv.and.sci.b s3, t5, -1
cv.and.sci.b s10, t0, 31
# abs
cv.abs.h ra, a2
cv.abs.b s0, s3
# cv.dotup
cv.dotup.h a5, s10, t0
cv.dotup.b s6, ra, a2
cv.dotup.sc.h t4, s0, s3
cv.dotup.sc.b tp, a5, s10
cv.dotup.sci.h a1, s6, 0
cv.dotup.sci.h s2, t4, 63
cv.dotup.sci.b s9, tp, 0
cv.dotup.sci.b zero, a1, 63
# cv.dotusp
cv.dotusp.h t2, s2, t4
cv.dotusp.b a4, s9, tp
cv.dotusp.sc.h s5, zero, a1
cv.dotusp.sc.b t3, t2, s2
cv.dotusp.sci.h gp, a4, -32
cv.dotusp.sci.h a0, s5, -1
cv.dotusp.sci.h a7, t3, 31
cv.dotusp.sci.b s8, gp, -32
cv.dotusp.sci.b t6, a0, -1
cv.dotusp.sci.b t1, a7, 31
# cv.dotsp
cv.dotsp.h a3, s8, gp
cv.dotsp.b s4, t6, a0
cv.dotsp.sc.h s11, t1, a7
cv.dotsp.sc.b sp, a3, s8
cv.dotsp.sci.h s1, s4, -32
cv.dotsp.sci.h a6, s11, -1
cv.dotsp.sci.h s7, sp, 31
cv.dotsp.sci.b t5, s1, -32
cv.dotsp.sci.b t0, a6, -1
cv.dotsp.sci.b a2, s7, 31
# cv.sdotup
cv.sdotup.h s3, t5, s1
cv.sdotup.b s10, t0, a6
cv.sdotup.sc.h ra, a2, s7
cv.sdotup.sc.b s0, s3, t5
cv.sdotup.sci.h a5, s10, 0
cv.sdotup.sci.h s6, ra, 63
cv.sdotup.sci.b t4, s0, 0
cv.sdotup.sci.b tp, a5, 63
# cv.sdotusp
cv.sdotusp.h a1, s6, ra
cv.sdotusp.b s2, t4, s0
cv.sdotusp.sc.h s9, tp, a5
cv.sdotusp.sc.b zero, a1, s6
cv.sdotusp.sci.h t2, s2, -32
cv.sdotusp.sci.h a4, s9, -1
cv.sdotusp.sci.h s5, zero, 31
cv.sdotusp.sci.b t3, t2, -32
cv.sdotusp.sci.b gp, a4, -1
cv.sdotusp.sci.b a0, s5, 31
# cv.sdotsp
cv.sdotsp.h a7, t3, t2
cv.sdotsp.b s8, gp, a4
cv.sdotsp.sc.h t6, a0, s5
cv.sdotsp.sc.b t1, a7, t3
cv.sdotsp.sci.h a3, s8, -32
cv.sdotsp.sci.h s4, t6, -1
cv.sdotsp.sci.h s11, t1, 31
cv.sdotsp.sci.b sp, a3, -32
cv.sdotsp.sci.b s1, s4, -1
cv.sdotsp.sci.b a6, s11, 31
# extract, insert
cv.extract.h s7, sp, 0
cv.extract.h t5, s1, 1
cv.extract.h t0, a6, 63
cv.extract.b a2, s7, 0
cv.extract.b s3, t5, 1
cv.extract.b s10, t0, 63
cv.extractu.h ra, a2, 0
cv.extractu.h s0, s3, 1
cv.extractu.h a5, s10, 63
cv.extractu.b s6, ra, 0
cv.extractu.b t4, s0, 1
cv.extractu.b tp, a5, 63
cv.insert.h a1, s6, 0
cv.insert.h s2, t4, 1
cv.insert.h s9, tp, 63
cv.insert.b zero, a1, 0
cv.insert.b t2, s2, 1
cv.insert.b a4, s9, 63
# shuffle, pack
cv.shuffle.h s5, zero, a1
cv.shuffle.b t3, t2, s2
cv.shuffle.sci.h gp, a4, 0
cv.shuffle.sci.h a0, s5, 63
cv.shufflei0.sci.b a7, t3, 0
cv.shufflei0.sci.b s8, gp, 27
cv.shufflei0.sci.b t6, a0, 63
cv.shufflei1.sci.b t1, a7, 0
cv.shufflei1.sci.b a3, s8, 27
cv.shufflei1.sci.b s4, t6, 63
cv.shufflei2.sci.b s11, t1, 0
cv.shufflei2.sci.b sp, a3, 27
cv.shufflei2.sci.b s1, s4, 63
cv.shufflei3.sci.b a6, s11, 0
cv.shufflei3.sci.b s7, sp, 27
cv.shufflei3.sci.b t5, s1, 63
cv.shuffle2.h t0, a6, s11
cv.shuffle2.b a2, s7, sp
cv.pack s3, t5, s1
cv.pack.h s10, t0, a6
cv.packhi.b ra, a2, s7
cv.packlo.b s0, s3, t5
# cv.cmpeq
cv.cmpeq.h a5, s10, t0
cv.cmpeq.b s6, ra, a2
cv.cmpeq.sc.h t4, s0, s3
cv.cmpeq.sc.b tp, a5, s10
cv.cmpeq.sci.h a1, s6, -32
cv.cmpeq.sci.h s2, t4, -1
cv.cmpeq.sci.h s9, tp, 31
cv.cmpeq.sci.b zero, a1, -32
cv.cmpeq.sci.b t2, s2, -1
cv.cmpeq.sci.b a4, s9, 31
# cv.cmpne
cv.cmpne.h s5, zero, a1
cv.cmpne.b t3, t2, s2
cv.cmpne.sc.h gp, a4, s9
cv.cmpne.sc.b a0, s5, zero
cv.cmpne.sci.h a7, t3, -32
cv.cmpne.sci.h s8, gp, -1
cv.cmpne.sci.h t6, a0, 31
cv.cmpne.sci.b t1, a7, -32
cv.cmpne.sci.b a3, s8, -1
cv.cmpne.sci.b s4, t6, 31
# cv.cmpgt
cv.cmpgt.h s11, t1, a7
cv.cmpgt.b sp, a3, s8
cv.cmpgt.sc.h s1, s4, t6
cv.cmpgt.sc.b a6, s11, t1
cv.cmpgt.sci.h s7, sp, -32
cv.cmpgt.sci.h t5, s1, -1
cv.cmpgt.sci.h t0, a6, 31
cv.cmpgt.sci.b a2, s7, -32
cv.cmpgt.sci.b s3, t5, -1
cv.cmpgt.sci.b s10, t0, 31
# cv.cmpge
cv.cmpge.h ra, a2, s7
cv.cmpge.b s0, s3, t5
cv.cmpge.sc.h a5, s10, t0
cv.cmpge.sc.b s6, ra, a2
cv.cmpge.sci.h t4, s0, -32
cv.cmpge.sci.h tp, a5, -1
cv.cmpge.sci.h a1, s6, 31
cv.cmpge.sci.b s2, t4, -32
cv.cmpge.sci.b s9, tp, -1
cv.cmpge.sci.b zero, a1, 31
# cv.cmplt
cv.cmplt.h t2, s2, t4
cv.cmplt.b a4, s9, tp
cv.cmplt.sc.h s5, zero, a1
cv.cmplt.sc.b t3, t2, s2
cv.cmplt.sci.h gp, a4, -32
cv.cmplt.sci.h a0, s5, -1
cv.cmplt.sci.h a7, t3, 31
cv.cmplt.sci.b s8, gp, -32
cv.cmplt.sci.b t6, a0, -1
cv.cmplt.sci.b t1, a7, 31
# cv.cmple
cv.cmple.h a3, s8, gp
cv.cmple.b s4, t6, a0
cv.cmple.sc.h s11, t1, a7
cv.cmple.sc.b sp, a3, s8
cv.cmple.sci.h s1, s4, -32
cv.cmple.sci.h a6, s11, -1
cv.cmple.sci.h s7, sp, 31
cv.cmple.sci.b t5, s1, -32
cv.cmple.sci.b t0, a6, -1
cv.cmple.sci.b a2, s7, 31
# cv.cmpgtu
cv.cmpgtu.h s3, t5, s1
cv.cmpgtu.b s10, t0, a6
cv.cmpgtu.sc.h ra, a2, s7
cv.cmpgtu.sc.b s0, s3, t5
cv.cmpgtu.sci.h a5, s10, 0
cv.cmpgtu.sci.h s6, ra, 63
cv.cmpgtu.sci.b t4, s0, 0
cv.cmpgtu.sci.b tp, a5, 63
# cv.cmpgeu
cv.cmpgeu.h a1, s6, ra
cv.cmpgeu.b s2, t4, s0
cv.cmpgeu.sc.h s9, tp, a5
cv.cmpgeu.sc.b zero, a1, s6
cv.cmpgeu.sci.h t2, s2, 0
cv.cmpgeu.sci.h a4, s9, 63
cv.cmpgeu.sci.b s5, zero, 0
cv.cmpgeu.sci.b t3, t2, 63
# cv.cmpltu
cv.cmpltu.h gp, a4, s9
cv.cmpltu.b a0, s5, zero
cv.cmpltu.sc.h a7, t3, t2
cv.cmpltu.sc.b s8, gp, a4
cv.cmpltu.sci.h t6, a0, 0
cv.cmpltu.sci.h t1, a7, 63
cv.cmpltu.sci.b a3, s8, 0
cv.cmpltu.sci.b s4, t6, 63
# cv.cmpleu
cv.cmpleu.h s11, t1, a7
cv.cmpleu.b sp, a3, s8
cv.cmpleu.sc.h s1, s4, t6
cv.cmpleu.sc.b a6, s11, t1
cv.cmpleu.sci.h s7, sp, 0
cv.cmpleu.sci.h t5, s1, 63
cv.cmpleu.sci.b t0, a6, 0
cv.cmpleu.sci.b a2, s7, 63
# complex
cv.cplxmul.r s3, t5, s1
cv.cplxmul.r.div2 s10, t0, a6
cv.cplxmul.r.div4 ra, a2, s7
cv.cplxmul.r.div8 s0, s3, t5
cv.cplxmul.i a5, s10, t0
cv.cplxmul.i.div2 s6, ra, a2
cv.cplxmul.i.div4 t4, s0, s3
cv.cplxmul.i.div8 tp, a5, s10
cv.cplxconj a1, s6
cv.subrotmj s2, t4, s0
cv.subrotmj.div2 s9, tp, a5
cv.subrotmj.div4 zero, a1, s6
cv.subrotmj.div8 t2, s2, t4
cv.add.div2 a4, s9, tp
cv.add.div4 s5, zero, a1
cv.add.div8 t3, t2, s2
cv.sub.div2 gp, a4, s9
cv.sub.div4 a0, s5, zero
cv.sub.div8 a7, t3, t2
