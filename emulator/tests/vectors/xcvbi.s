# XCVbi: immediate branches (imm5 signed, offset a B-type immediate)
cv.beqimm a0, 0, 0
cv.beqimm a1, -16, -4096
cv.beqimm t6, 15, 4094
cv.beqimm zero, -1, 2
cv.beqimm s0, 7, -2
cv.bneimm a0, 0, 8
cv.bneimm ra, -16, 4094
cv.bneimm s11, 15, -4096
cv.bneimm t3, 1, 2048
cv.bneimm sp, -8, -2048
