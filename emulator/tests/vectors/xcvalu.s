# XCValu: general ALU operations
cv.abs a0, a1
cv.abs zero, t6
cv.abs s11, zero
cv.sle a0, a1, a2
cv.sle t6, zero, ra
cv.slet s0, s1, s2
cv.sleu a3, a4, a5
cv.sletu zero, t5, t6
cv.min a0, a1, a2
cv.min s3, s4, s5
cv.minu t0, t1, t2
cv.minu zero, ra, sp
cv.max a6, a7, s2
cv.max gp, tp, t0
cv.maxu s6, s7, s8
cv.maxu t3, t4, zero
cv.exths a0, a1
cv.exths t6, sp
cv.exthz s0, s1
cv.exthz zero, ra
cv.extbs a2, a3
cv.extbs s10, s11
cv.extbz t0, t1
cv.extbz gp, zero
cv.clip a0, a1, 0
cv.clip t6, zero, 31
cv.clip s0, s1, 8
cv.clipu a2, a3, 0
cv.clipu zero, t6, 31
cv.clipu s2, s3, 16
cv.clipr a0, a1, a2
cv.clipr t3, t4, t5
cv.clipur s4, s5, s6
cv.clipur ra, sp, gp
cv.addn a0, a1, a2, 0
cv.addn t6, zero, ra, 31
cv.addun s0, s1, s2, 1
cv.addun a3, a4, a5, 31
cv.addrn t0, t1, t2, 0
cv.addrn s3, s4, s5, 31
cv.addurn a6, a7, s6, 5
cv.addurn zero, t6, t5, 31
cv.subn a0, a1, a2, 0
cv.subn s7, s8, s9, 31
cv.subun gp, tp, t0, 2
cv.subun s10, s11, t3, 31
cv.subrn a4, a5, a6, 0
cv.subrn t4, t5, t6, 31
cv.suburn s0, zero, ra, 15
cv.suburn a0, a0, a0, 31
cv.addnr a0, a1, a2
cv.addnr t6, zero, s0
cv.addunr s1, s2, s3
cv.addrnr a3, a4, a5
cv.addurnr t0, t1, t2
cv.subnr s4, s5, s6
cv.subunr ra, sp, gp
cv.subrnr a6, a7, s7
cv.suburnr zero, t3, t4
