# XCVmem: post-increment (immediate and register) and register-offset loads and stores
cv.lb a0, (a1), 0
cv.lb zero, (ra), -2048
cv.lb t6, (sp), 2047
cv.lb a0, (a0), 1
cv.lbu s0, (s1), -1
cv.lbu t3, (zero), 2047
cv.lh a2, (a3), 2
cv.lh s11, (t6), -2048
cv.lhu gp, (tp), 2046
cv.lhu a4, (a5), -2
cv.lw t0, (t1), 4
cv.lw s2, (s3), -2048
cv.lw a7, (a7), 2047
cv.lb a0, (a1), a2
cv.lb zero, (t6), ra
cv.lbu s4, (s5), s6
cv.lbu t4, (t5), zero
cv.lh ra, (sp), gp
cv.lh s7, (s8), s9
cv.lhu tp, (t0), t1
cv.lhu s10, (a0), a0
cv.lw t2, (s0), s1
cv.lw a6, (a6), a7
cv.lb a0, a2(a1)
cv.lb t6, zero(ra)
cv.lbu s0, s2(s1)
cv.lbu zero, t6(t5)
cv.lh a3, a5(a4)
cv.lh sp, sp(sp)
cv.lhu gp, t0(tp)
cv.lhu s11, s9(s10)
cv.lw t1, t3(t2)
cv.lw a0, a0(a0)
cv.sb a0, (a1), 0
cv.sb zero, (t6), -2048
cv.sb t6, (sp), 2047
cv.sh a2, (a3), -2
cv.sh s0, (s1), 2046
cv.sh ra, (ra), -2048
cv.sw a4, (a5), 4
cv.sw t0, (t1), -2048
cv.sw s11, (zero), 2047
cv.sb a0, (a1), a2
cv.sb zero, (t6), s0
cv.sh a3, (a4), a5
cv.sh t3, (t4), t5
cv.sw s2, (s3), s4
cv.sw a0, (a0), a0
cv.sb a0, a2(a1)
cv.sb t6, zero(ra)
cv.sh s5, s7(s6)
cv.sh gp, t0(tp)
cv.sw a6, s8(a7)
cv.sw zero, t6(s11)
