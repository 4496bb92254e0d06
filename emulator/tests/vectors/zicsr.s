csrrw a0, mstatus, a1
csrrs a0, mstatus, zero
csrrc t0, mie, t1
csrrwi zero, mtvec, 31
csrrsi a0, fflags, 1
csrrci a0, frm, 0
csrrs a0, cycle, zero
csrrs a1, cycleh, zero
csrrs a2, instret, zero
csrrs a3, mhartid, zero
csrrw a4, mscratch, a5
csrrw a4, mepc, a5
csrrw a4, mcause, a5
csrrw a4, mtval, a5
csrrw a4, mip, a5
csrrs a4, misa, zero
csrrw a4, mcycle, a5
csrrw a4, minstreth, a5
csrrw a4, fcsr, a5
csrrs a0, 1984, zero
fence.i
mret
wfi
csrrs a0, mhpmcounter3, zero
csrrw a0, mhpmcounter31h, a1
csrrs a0, hpmcounter17, zero
csrrs a0, hpmcounter4h, zero
csrrw zero, mhpmevent9, a2
