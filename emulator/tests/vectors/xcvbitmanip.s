# XCVbitmanip: field extract/insert/clear/set, bit reverse, rotate and bit counts
cv.extract a0, a1, 0, 0
cv.extract t6, zero, 31, 31
cv.extract s0, s1, 7, 24
cv.extractu a2, a3, 0, 31
cv.extractu zero, t6, 31, 0
cv.extractu s2, s3, 15, 16
cv.insert a0, a1, 0, 0
cv.insert t5, t6, 31, 31
cv.insert s4, zero, 3, 4
cv.bclr a4, a5, 0, 0
cv.bclr ra, sp, 31, 31
cv.bclr s5, s6, 5, 27
cv.bset t0, t1, 0, 0
cv.bset zero, gp, 31, 31
cv.bset s7, s8, 1, 30
cv.bitrev a0, a1, 0, 0
cv.bitrev t6, zero, 3, 31
cv.bitrev s9, s10, 1, 4
cv.bitrev a6, a7, 2, 16
cv.extractr a0, a1, a2
cv.extractr zero, t6, ra
cv.extractur s0, s1, s2
cv.extractur t3, t4, t5
cv.insertr a3, a4, a5
cv.insertr s11, zero, t6
cv.bclrr t0, t1, t2
cv.bclrr gp, tp, s3
cv.bsetr s4, s5, s6
cv.bsetr a0, a0, a0
cv.ror a0, a1, a2
cv.ror t6, zero, ra
cv.ff1 a0, a1
cv.ff1 zero, t6
cv.fl1 s0, s1
cv.fl1 t3, zero
cv.clb a2, a3
cv.clb s11, sp
cv.cnt t0, t1
cv.cnt gp, tp
