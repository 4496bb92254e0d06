# XCVelw: event load
cv.elw a0, 0(a1)
cv.elw zero, -2048(ra)
cv.elw t6, 2047(t6)
cv.elw s0, -4(sp)
cv.elw a5, 64(zero)
