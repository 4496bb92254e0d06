flw fa0, 0(a1)
flw ft11, -2048(sp)
fsw fs0, 2047(a0)
fsw ft0, -4(t6)
fmadd.s ft5, fs0, ft9, fa6, rne
fmadd.s fs5, fs8, fa3, ft0, rtz
fmadd.s ft5, fs0, ft9, fa6, rdn
fmadd.s fs5, fs8, fa3, ft0, rup
fmadd.s ft5, fs0, ft9, fa6, rmm
fmadd.s fs5, fs8, fa3, ft0, dyn
fmsub.s ft5, fs0, ft9, fa6, rne
fmsub.s fs5, fs8, fa3, ft0, rtz
fmsub.s ft5, fs0, ft9, fa6, rdn
fmsub.s fs5, fs8, fa3, ft0, rup
fmsub.s ft5, fs0, ft9, fa6, rmm
fmsub.s fs5, fs8, fa3, ft0, dyn
fnmsub.s ft5, fs0, ft9, fa6, rne
fnmsub.s fs5, fs8, fa3, ft0, rtz
fnmsub.s ft5, fs0, ft9, fa6, rdn
fnmsub.s fs5, fs8, fa3, ft0, rup
fnmsub.s ft5, fs0, ft9, fa6, rmm
fnmsub.s fs5, fs8, fa3, ft0, dyn
fnmadd.s ft5, fs0, ft9, fa6, rne
fnmadd.s fs5, fs8, fa3, ft0, rtz
fnmadd.s ft5, fs0, ft9, fa6, rdn
fnmadd.s fs5, fs8, fa3, ft0, rup
fnmadd.s ft5, fs0, ft9, fa6, rmm
fnmadd.s fs5, fs8, fa3, ft0, dyn
fadd.s ft5, fs0, ft9, rne
fadd.s fa6, fs5, fs8, rtz
fadd.s fa3, ft0, ft5, rdn
fadd.s fs0, ft9, fa6, rup
fadd.s fs5, fs8, fa3, rmm
fadd.s ft0, ft5, fs0, dyn
fsub.s ft9, fa6, fs5, rne
fsub.s fs8, fa3, ft0, rtz
fsub.s ft5, fs0, ft9, rdn
fsub.s fa6, fs5, fs8, rup
fsub.s fa3, ft0, ft5, rmm
fsub.s fs0, ft9, fa6, dyn
fmul.s fs5, fs8, fa3, rne
fmul.s ft0, ft5, fs0, rtz
fmul.s ft9, fa6, fs5, rdn
fmul.s fs8, fa3, ft0, rup
fmul.s ft5, fs0, ft9, rmm
fmul.s fa6, fs5, fs8, dyn
fdiv.s fa3, ft0, ft5, rne
fdiv.s fs0, ft9, fa6, rtz
fdiv.s fs5, fs8, fa3, rdn
fdiv.s ft0, ft5, fs0, rup
fdiv.s ft9, fa6, fs5, rmm
fdiv.s fs8, fa3, ft0, dyn
fsqrt.s ft5, fs0, rne
fsqrt.s ft9, fa6, rtz
fsqrt.s fs5, fs8, rdn
fsqrt.s fa3, ft0, rup
fsqrt.s ft5, fs0, rmm
fsqrt.s ft9, fa6, dyn
fsgnj.s fs5, fs8, fa3
fsgnj.s ft0, ft5, fs0
fsgnjn.s ft9, fa6, fs5
fsgnjn.s fs8, fa3, ft0
fsgnjx.s ft5, fs0, ft9
fsgnjx.s fa6, fs5, fs8
fmin.s fa3, ft0, ft5
fmin.s fs0, ft9, fa6
fmax.s fs5, fs8, fa3
fmax.s ft0, ft5, fs0
fcvt.w.s s11, ft2, rne
fcvt.w.s s9, fs4, rtz
fcvt.w.s t6, ft10, rdn
fcvt.w.s a3, ft0, rup
fcvt.w.s gp, fs10, rmm
fcvt.w.s ra, fa2, dyn
fcvt.wu.s t2, fs6, rne
fcvt.wu.s s5, fs8, rtz
fcvt.wu.s a1, fs2, rdn
fcvt.wu.s s1, ft4, rup
fcvt.wu.s a5, fa4, rmm
fcvt.wu.s t4, fa6, dyn
fcvt.s.w fs5, a0, rne
fcvt.s.w fa1, t3, rtz
fcvt.s.w fs1, t1, rdn
fcvt.s.w fa5, s0, rup
fcvt.s.w ft9, sp, rmm
fcvt.s.w fs3, s4, dyn
fcvt.s.wu fa7, t5, rne
fcvt.s.wu fs7, zero, rtz
fcvt.s.wu ft5, s10, rdn
fcvt.s.wu fs11, a2, rup
fcvt.s.wu fs9, s6, rmm
fcvt.s.wu ft11, s8, dyn
fmv.x.w a1, fs2
fmv.x.w s1, ft4
fmv.w.x ft1, a4
fmv.w.x ft7, a6
feq.s s3, fa0, fa1
feq.s t3, fs1, ft4
flt.s a5, fa4, ft7
flt.s a6, fs5, fs8
fle.s a1, fs2, ft3
fle.s tp, ft1, fa2
fclass.s t2, fs6
fclass.s s5, fs8
