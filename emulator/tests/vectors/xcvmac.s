# XCVmac: 32-bit mac/msu, 16x16 multiplies and multiply-accumulates
cv.mac a0, a1, a2
cv.mac zero, t6, ra
cv.mac s11, zero, s0
cv.msu t0, t1, t2
cv.msu a5, a5, a5
cv.mulsn a0, a1, a2, 0
cv.mulsn t6, zero, ra, 31
cv.muls s0, s1, s2
cv.mulhhsn a3, a4, a5, 16
cv.mulhhsn zero, t5, t6, 31
cv.mulhhs gp, tp, t0
cv.mulsrn s3, s4, s5, 0
cv.mulsrn a6, a7, s6, 31
cv.mulhhsrn t3, t4, t5, 1
cv.mulhhsrn s7, s8, s9, 31
cv.mulun a0, a1, a2, 0
cv.mulun ra, sp, gp, 31
cv.mulu s10, s11, t3
cv.mulhhun t0, t1, t2, 15
cv.mulhhun s0, zero, t6, 31
cv.mulhhu a4, a5, a6
cv.mulurn s1, s2, s3, 0
cv.mulurn t4, t5, t6, 31
cv.mulhhurn a0, a0, a0, 8
cv.mulhhurn zero, ra, sp, 31
cv.macsn a0, a1, a2, 0
cv.macsn t6, zero, ra, 31
cv.machhsn s0, s1, s2, 16
cv.machhsn a3, a4, a5, 31
cv.macsrn t0, t1, t2, 0
cv.macsrn s3, s4, s5, 31
cv.machhsrn a6, a7, s6, 1
cv.machhsrn zero, t5, t6, 31
cv.macun a0, a1, a2, 0
cv.macun gp, tp, t0, 31
cv.machhun s7, s8, s9, 4
cv.machhun s10, s11, t3, 31
cv.macurn t4, t5, t6, 0
cv.macurn ra, sp, gp, 31
cv.machhurn a0, a0, a0, 2
cv.machhurn s0, zero, t6, 31
