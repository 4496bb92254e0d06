# RV32I: every instruction, with boundary immediates and assorted registers
lui a0, 0
lui t6, 1048575
lui s0, 74565
auipc ra, 0
auipc a5, 524288
jal ra, 0
jal zero, -1048576
jal t0, 1048574
jal a0, -2
jalr ra, 0(a0)
jalr zero, -2048(t1)
jalr s11, 2047(sp)
beq a0, a1, 16
beq zero, zero, -4096
bne t0, t1, 4094
blt s1, s2, -2
bge a2, a3, 2
bltu t3, t4, 100
bgeu ra, sp, -100
lb a0, 0(a1)
lb t0, -2048(sp)
lh a1, 2047(s0)
lw a0, -4(sp)
lbu zero, 1(a0)
lhu t6, -1(t5)
sb a0, 0(sp)
sb zero, -2048(a0)
sh s1, 2047(t2)
sw ra, -4(sp)
addi a0, zero, 1
addi zero, zero, 0
addi sp, sp, -2048
addi t1, t2, 2047
slti a0, a1, -1
sltiu a0, a1, 1
xori a0, a1, -1
ori s3, s4, 1234
andi s5, s6, -256
slli a0, a1, 0
slli a0, a1, 31
srli t0, t1, 17
srai s0, s1, 31
add a0, a1, a2
sub t0, t1, t2
sll s2, s3, s4
slt a3, a4, a5
sltu a6, a7, s8
xor s9, s10, s11
srl t3, t4, t5
sra t6, zero, ra
or gp, tp, sp
and a0, a0, a0
fence iorw, iorw
fence rw, w
fence i, o
ecall
ebreak
