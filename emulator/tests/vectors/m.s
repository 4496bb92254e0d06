mul a0, a1, a2
mulh t0, t1, t2
mulhsu s0, s1, s2
mulhu zero, ra, sp
div a3, a4, a5
divu t3, t4, t5
rem s10, s11, t6
remu gp, tp, a0
