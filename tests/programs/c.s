# C extension self-checking program: every RV32C form (Zca + Zcf, no D) written as its explicit
# c.* mnemonic, so the compressed encodings run whatever LLVM would pick for the plain ones.
# Immediate edges (c.li/c.addi/c.andi -32..31, c.lui sign extension from nzimm[17], the largest
# scaled offsets of c.lw/c.sw/c.lwsp/c.swsp/c.addi4spn/c.addi16sp), shifts by 31, links of
# c.jal/c.jalr (pc + 2), branches taken and not, forward and backward, a c.j across more than
# 1 KiB, and c.ebreak delivered to mtvec with mcause 3 and mepc at the c.ebreak.
# F loads and stores (c.flw, c.fsw, c.flwsp, c.fswsp) are checked through memory only.
RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    # mstatus.FS = Initial, so the F loads and stores are enabled on any implementation.
    li t0, 0x2000
    csrs mstatus, t0
    li s4, 0

    # ---- c.li: 6-bit signed immediate ----
    c.li a0, 31
    CHECK 2, a0, 31
    c.li a0, -32
    CHECK 3, a0, 0xffffffe0
    c.li t3, -1
    CHECK 4, t3, 0xffffffff

    # ---- c.lui: nzimm[17:12], sign-extended from bit 17 ----
    c.lui a0, 1
    CHECK 5, a0, 0x00001000
    c.lui a0, 31
    CHECK 6, a0, 0x0001f000
    # nzimm = 0b100000: the value -32 << 12
    c.lui a0, 0xfffe0
    CHECK 7, a0, 0xfffe0000
    c.lui t4, 0xfffff
    CHECK 8, t4, 0xfffff000

    # ---- c.addi, c.nop ----
    c.li a0, 5
    c.addi a0, -32
    CHECK 9, a0, 0xffffffe5
    c.addi a0, 31
    CHECK 10, a0, 4
    li t5, 0x7fffffff
    c.addi t5, 1
    CHECK 11, t5, 0x80000000
    c.li a0, 7
    c.nop
    CHECK 12, a0, 7

    # ---- c.mv, c.add (any register) ----
    li a1, 0x12345678
    c.mv a0, a1
    CHECK 13, a0, 0x12345678
    c.add a0, a1
    CHECK 14, a0, 0x2468acf0
    li t1, 0xffffffff
    li t2, 1
    c.add t1, t2
    CHECK 15, t1, 0

    # ---- CA format on x8..x15: c.sub, c.xor, c.or, c.and ----
    li s0, 5
    li s1, 7
    c.sub s0, s1
    CHECK 16, s0, 0xfffffffe
    li a4, 0x80000000
    li a5, 1
    c.sub a4, a5
    CHECK 17, a4, 0x7fffffff
    li a4, 0xff00ff00
    li a5, 0x0ff00ff0
    c.xor a4, a5
    CHECK 18, a4, 0xf0f0f0f0
    li a4, 0xff00ff00
    c.or a4, a5
    CHECK 19, a4, 0xfff0fff0
    li a4, 0xff00ff00
    c.and a4, a5
    CHECK 20, a4, 0x0f000f00

    # ---- c.andi: sign-extended 6-bit immediate ----
    li a3, 0x12345678
    c.andi a3, -32
    CHECK 21, a3, 0x12345660
    li a3, 0xffffffff
    c.andi a3, 31
    CHECK 22, a3, 0x0000001f
    li a3, 0xffffffff
    c.andi a3, 0
    CHECK 23, a3, 0

    # ---- c.slli (any register), c.srli, c.srai (x8..x15) ----
    c.li t2, 1
    c.slli t2, 31
    CHECK 24, t2, 0x80000000
    li a2, 0x0000ffff
    c.slli a2, 4
    CHECK 25, a2, 0x000ffff0
    li s1, 0x80000000
    c.srli s1, 31
    CHECK 26, s1, 1
    li s1, 0x80000000
    c.srai s1, 31
    CHECK 27, s1, 0xffffffff
    li a5, 0x80000010
    c.srli a5, 4
    CHECK 28, a5, 0x08000001
    li a5, 0x80000010
    c.srai a5, 4
    CHECK 29, a5, 0xf8000001
    li a5, 0x7ffffff0
    c.srai a5, 1
    CHECK 30, a5, 0x3ffffff8

    # ---- stack pointer forms ----
    la sp, buf
    mv s6, sp
    # c.addi16sp: nzimm a multiple of 16 in -512..496
    c.addi16sp sp, 496
    addi t0, s6, 496
    CHECK_REG 31, sp, t0
    c.addi16sp sp, -512
    addi t0, s6, -16
    CHECK_REG 32, sp, t0
    c.addi16sp sp, 16
    CHECK_REG 33, sp, s6
    # c.addi4spn: rd' = sp + nzuimm, a multiple of 4 in 4..1020
    c.addi4spn a0, sp, 1020
    addi t0, s6, 1020
    CHECK_REG 34, a0, t0
    c.addi4spn s1, sp, 4
    addi t0, s6, 4
    CHECK_REG 35, s1, t0
    # c.swsp / c.lwsp at offsets 0 and 252, any register
    li t3, 0xcafef00d
    li t4, 0x01234567
    c.swsp t3, 0(sp)
    c.swsp t4, 252(sp)
    lw a0, 0(s6)
    CHECK 36, a0, 0xcafef00d
    lw a0, 252(s6)
    CHECK 37, a0, 0x01234567
    c.lwsp t5, 252(sp)
    CHECK 38, t5, 0x01234567
    c.lwsp ra, 0(sp)
    CHECK 39, ra, 0xcafef00d

    # ---- c.lw / c.sw on x8..x15 at offsets 0 and 124 ----
    la s0, buf
    addi s0, s0, 256
    li a1, 0x89abcdef
    li a2, 0x76543210
    c.sw a1, 124(s0)
    c.sw a2, 0(s0)
    lw a0, 124(s0)
    CHECK 40, a0, 0x89abcdef
    lw a0, 0(s0)
    CHECK 41, a0, 0x76543210
    c.lw a3, 124(s0)
    CHECK 42, a3, 0x89abcdef
    # rd' = rs1': the base is read before the load writes it
    mv a4, s0
    c.lw a4, 0(a4)
    CHECK 43, a4, 0x76543210

    # ---- c.flw / c.fsw (f8..f15, x8..x15) and c.flwsp / c.fswsp (any f register) ----
    li a1, 0xdeadbeef
    sw a1, 8(s0)
    c.flw fa0, 8(s0)
    c.fsw fa0, 124(s0)
    lw a0, 124(s0)
    CHECK 44, a0, 0xdeadbeef
    li a1, 0x3f800000
    sw a1, 248(sp)
    c.flwsp ft11, 248(sp)
    c.fswsp ft11, 4(sp)
    lw a0, 4(s6)
    CHECK 45, a0, 0x3f800000
    c.flwsp fs1, 252(sp)
    fsw fs1, 12(s0)
    lw a0, 12(s0)
    CHECK 46, a0, 0x01234567
    flw fa5, 124(s0)
    c.fswsp fa5, 8(sp)
    lw a0, 8(s6)
    CHECK 47, a0, 0xdeadbeef

    # ---- c.j forward and backward ----
    li gp, 48
    c.li a0, 0
    c.j 1f
    c.li a0, 1
1:  bnez a0, fail
    c.j 3f
2:  c.li a0, 2
    c.j 4f
3:  c.j 2b
    c.li a0, 3
4:  CHECK 49, a0, 2

    # ---- c.j across more than 1 KiB each way (offset bits 10..1), over c.li a0, 1 filler ----
    c.li a0, 0
    c.j 6f
5:  CHECK 50, a0, 0
    c.j 7f
    .rept 560
    c.li a0, 1
    .endr
6:  c.j 5b
7:

    # ---- c.beqz / c.bnez taken and not, forward and backward ----
    li gp, 51
    c.li s0, 1
    c.beqz s0, 1f
    c.j 2f
1:  j fail
2:  c.li s0, 0
    c.beqz s0, 3f
    j fail
3:  li gp, 52
    c.li s1, 0
    c.bnez s1, 1f
    c.j 2f
1:  j fail
2:  c.li s1, -1
    c.bnez s1, 3f
    j fail
3:  # a backward c.bnez loop: 5 iterations of += 3
    c.li a0, 5
    c.li a1, 0
4:  c.addi a1, 3
    c.addi a0, -1
    c.bnez a0, 4b
    CHECK 53, a1, 15
    # a backward c.beqz, taken on the first pass only
    c.li a2, 0
    c.li a3, 0
5:  c.addi a2, 1
    c.bnez a3, 6f
    c.li a3, 1
    c.li s0, 0
    c.beqz s0, 5b
    j fail
6:  CHECK 54, a2, 2

    # ---- c.jal links pc + 2; c.jr returns ----
8:  c.jal sub1
    la t0, 8b
    sub a0, s2, t0
    CHECK 55, a0, 2
    CHECK 56, s3, 1

    # ---- c.jalr links pc + 2 ----
    la a5, sub2
9:  c.jalr a5
    la t0, 9b
    sub a0, s2, t0
    CHECK 57, a0, 2
    CHECK 58, s3, 2
    # c.jalr ra: the target is the old ra, the link the new one
    la ra, sub2
10: c.jalr ra
    la t0, 10b
    sub a0, s2, t0
    CHECK 59, a0, 2
    sub a0, ra, t0
    CHECK 60, a0, 2
    # c.jr to a register other than ra
    la t1, 11f
    c.jr t1
    j fail
11:

    # ---- c.ebreak: mcause 3, mepc at the c.ebreak, resumes 2 bytes on ----
12: c.ebreak
    CHECK 61, s7, 3
    la t0, 12b
    CHECK_REG 62, s8, t0
    CHECK 63, s4, 1
    CHECK 64, s9, 0x9002
    RVTEST_PASS

# s2 = the link, s3 = 1, back through c.jr ra.
sub1:
    mv s2, ra
    c.li s3, 1
    c.jr ra
# s2 = the link, s3 = 2.
sub2:
    mv s2, ra
    c.li s3, 2
    c.jr ra

    .align 2
# Records mcause (s7), mepc (s8) and the trapping halfword (s9), counts traps in s4 and resumes
# after the instruction (2 or 4 bytes).
handler:
    csrr s7, mcause
    csrr s8, mepc
    addi s4, s4, 1
    lhu s9, 0(s8)
    andi t1, s9, 3
    li t2, 3
    addi t0, s8, 2
    bne t1, t2, 1f
    addi t0, t0, 2
1:  csrw mepc, t0
    mret
RVTEST_CODE_END
RVTEST_DATA_BEGIN
buf: .fill 256, 4, 0
