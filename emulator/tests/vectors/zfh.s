flh fa0, 0(a1)
flh ft11, -2048(sp)
flh fs3, 2(zero)
fsh fs0, 2047(a0)
fsh ft0, -4(t6)
fsh fa5, 1(s11)
fmadd.h ft5, fs0, ft9, fa6, rne
fmadd.h fs5, fs8, fa3, ft0, rtz
fmadd.h ft5, fs0, ft9, fa6, rdn
fmadd.h fs5, fs8, fa3, ft0, rup
fmadd.h ft5, fs0, ft9, fa6, rmm
fmadd.h fs5, fs8, fa3, ft0, dyn
fmsub.h ft5, fs0, ft9, fa6, rne
fmsub.h fs5, fs8, fa3, ft0, rtz
fmsub.h ft5, fs0, ft9, fa6, rdn
fmsub.h fs5, fs8, fa3, ft0, rup
fmsub.h ft5, fs0, ft9, fa6, rmm
fmsub.h fs5, fs8, fa3, ft0, dyn
fnmsub.h ft5, fs0, ft9, fa6, rne
fnmsub.h fs5, fs8, fa3, ft0, rtz
fnmsub.h ft5, fs0, ft9, fa6, rdn
fnmsub.h fs5, fs8, fa3, ft0, rup
fnmsub.h ft5, fs0, ft9, fa6, rmm
fnmsub.h fs5, fs8, fa3, ft0, dyn
fnmadd.h ft5, fs0, ft9, fa6, rne
fnmadd.h fs5, fs8, fa3, ft0, rtz
fnmadd.h ft5, fs0, ft9, fa6, rdn
fnmadd.h fs5, fs8, fa3, ft0, rup
fnmadd.h ft5, fs0, ft9, fa6, rmm
fnmadd.h fs5, fs8, fa3, ft0, dyn
fadd.h ft5, fs0, ft9, rne
fadd.h fa6, fs5, fs8, rtz
fadd.h fa3, ft0, ft5, rdn
fadd.h fs0, ft9, fa6, rup
fadd.h fs5, fs8, fa3, rmm
fadd.h ft0, ft5, fs0, dyn
fsub.h ft9, fa6, fs5, rne
fsub.h fs8, fa3, ft0, rtz
fsub.h ft5, fs0, ft9, rdn
fsub.h fa6, fs5, fs8, rup
fsub.h fa3, ft0, ft5, rmm
fsub.h fs0, ft9, fa6, dyn
fmul.h fs5, fs8, fa3, rne
fmul.h ft0, ft5, fs0, rtz
fmul.h ft9, fa6, fs5, rdn
fmul.h fs8, fa3, ft0, rup
fmul.h ft5, fs0, ft9, rmm
fmul.h fa6, fs5, fs8, dyn
fdiv.h fa3, ft0, ft5, rne
fdiv.h fs0, ft9, fa6, rtz
fdiv.h fs5, fs8, fa3, rdn
fdiv.h ft0, ft5, fs0, rup
fdiv.h ft9, fa6, fs5, rmm
fdiv.h fs8, fa3, ft0, dyn
fsqrt.h ft5, fs0, rne
fsqrt.h ft9, fa6, rtz
fsqrt.h fs5, fs8, rdn
fsqrt.h fa3, ft0, rup
fsqrt.h ft5, fs0, rmm
fsqrt.h ft9, fa6, dyn
fsgnj.h fs5, fs8, fa3
fsgnj.h ft0, ft5, fs0
fsgnjn.h ft9, fa6, fs5
fsgnjn.h fs8, fa3, ft0
fsgnjx.h ft5, fs0, ft9
fsgnjx.h fa6, fs5, fs8
fmin.h fa3, ft0, ft5
fmin.h fs0, ft9, fa6
fmax.h fs5, fs8, fa3
fmax.h ft0, ft5, fs0
fcvt.w.h s11, ft2, rne
fcvt.w.h s9, fs4, rtz
fcvt.w.h t6, ft10, rdn
fcvt.w.h a3, ft0, rup
fcvt.w.h gp, fs10, rmm
fcvt.w.h ra, fa2, dyn
fcvt.wu.h t2, fs6, rne
fcvt.wu.h s5, fs8, rtz
fcvt.wu.h a1, fs2, rdn
fcvt.wu.h s1, ft4, rup
fcvt.wu.h a5, fa4, rmm
fcvt.wu.h t4, fa6, dyn
fcvt.h.w fs5, a0, rne
fcvt.h.w fa1, t3, rtz
fcvt.h.w fs1, t1, rdn
fcvt.h.w fa5, s0, rup
fcvt.h.w ft9, sp, rmm
fcvt.h.w fs3, s4, dyn
fcvt.h.wu fa7, t5, rne
fcvt.h.wu fs7, zero, rtz
fcvt.h.wu ft5, s10, rdn
fcvt.h.wu fs11, a2, rup
fcvt.h.wu fs9, s6, rmm
fcvt.h.wu ft11, s8, dyn
fmv.x.h a1, fs2
fmv.x.h s1, ft4
fmv.h.x ft1, a4
fmv.h.x ft7, a6
feq.h s3, fa0, fa1
feq.h t3, fs1, ft4
flt.h a5, fa4, ft7
flt.h a6, fs5, fs8
fle.h a1, fs2, ft3
fle.h tp, ft1, fa2
fclass.h t2, fs6
fclass.h s5, fs8
fcvt.s.h fa3, ft0, rne
fcvt.s.h ft5, fs0, rtz
fcvt.s.h ft9, fa6, rdn
fcvt.s.h fs5, fs8, rup
fcvt.s.h fa3, ft0, rmm
fcvt.s.h ft5, fs0, dyn
fcvt.s.h ft9, fa6
fcvt.h.s fs5, fs8, rne
fcvt.h.s fa3, ft0, rtz
fcvt.h.s ft5, fs0, rdn
fcvt.h.s ft9, fa6, rup
fcvt.h.s fs5, fs8, rmm
fcvt.h.s fa3, ft0, dyn
