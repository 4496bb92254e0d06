flw fa0, 0(a1)
flw ft11, -2048(sp)
fsw fs0, 2047(a0)
fsw ft0, -4(t6)
