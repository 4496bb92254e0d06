# C (RV32, with F, without D): every compressed form with boundary immediates and registers,
# including the HINT forms LLVM decodes (c.nop imm, c.addi rd 0, rd = zero, shift amount 0).
# Quadrant 0
c.addi4spn s0, sp, 4
c.addi4spn a5, sp, 1020
c.addi4spn a0, sp, 8
c.addi4spn s1, sp, 512
c.lw s0, 0(s0)
c.lw a5, 124(a5)
c.lw a0, 4(s1)
c.lw a2, 64(a4)
c.flw fs0, 0(s0)
c.flw fa5, 124(a5)
c.flw fa1, 64(a0)
c.sw s0, 0(s0)
c.sw a5, 124(a5)
c.sw a1, 4(a3)
c.fsw fs1, 0(a2)
c.fsw fa5, 124(s0)
c.fsw fa0, 8(a5)
# Quadrant 1
c.nop
c.nop 1
c.nop -32
c.nop 31
c.addi ra, 1
c.addi t6, -1
c.addi a0, -32
c.addi sp, 31
c.addi a0, 0
c.jal 0
c.jal -2
c.jal 2046
c.jal -2048
c.jal 1024
c.li zero, 0
c.li a0, -32
c.li t6, 31
c.li ra, -1
c.addi16sp sp, 16
c.addi16sp sp, -16
c.addi16sp sp, 496
c.addi16sp sp, -512
c.addi16sp sp, 32
c.lui ra, 1
c.lui t6, 31
c.lui a0, 1048575
c.lui s0, 1048544
c.lui gp, 16
c.lui zero, 5
c.srli s0, 1
c.srli a5, 31
c.srli a0, 0
c.srli a1, 16
c.srai s0, 1
c.srai a5, 31
c.srai a3, 0
c.andi s0, 0
c.andi a5, -1
c.andi a0, -32
c.andi a2, 31
c.sub s0, s0
c.sub a5, a0
c.xor s1, a5
c.xor a0, a1
c.or a2, a3
c.or a5, s0
c.and a4, a5
c.and s0, s1
c.j 0
c.j -2
c.j 2046
c.j -2048
c.j 170
c.beqz s0, 0
c.beqz a5, -256
c.beqz a0, 254
c.beqz s1, -2
c.bnez a1, 0
c.bnez a5, 254
c.bnez s0, -256
c.bnez a3, 42
# Quadrant 2
c.slli ra, 1
c.slli t6, 31
c.slli a0, 0
c.slli zero, 7
c.slli sp, 16
c.lwsp ra, 0(sp)
c.lwsp t6, 252(sp)
c.lwsp a0, 4(sp)
c.lwsp sp, 128(sp)
c.flwsp ft0, 0(sp)
c.flwsp ft11, 252(sp)
c.flwsp fa0, 64(sp)
c.jr ra
c.jr t6
c.jr a0
c.mv a0, a1
c.mv t6, ra
c.mv zero, t6
c.mv sp, s0
c.ebreak
c.jalr ra
c.jalr t6
c.jalr a0
c.add a0, a1
c.add t6, ra
c.add zero, t6
c.add sp, sp
c.swsp zero, 0(sp)
c.swsp t6, 252(sp)
c.swsp ra, 4(sp)
c.swsp a0, 128(sp)
c.fswsp ft0, 0(sp)
c.fswsp ft11, 252(sp)
c.fswsp fa0, 64(sp)
