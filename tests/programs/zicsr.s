# Zicsr and machine mode: CSR read/write/set/clear (register and immediate forms), counters,
# misa and mhartid, and traps: ecall, ebreak, an illegal instruction and an unknown CSR, each
# delivered to mtvec with mcause, mepc and mtval, and mret back; an instruction access fault on a
# jump to unmapped memory.
RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    csrr a0, mtvec
    CHECK_REG 2, a0, t0

    li a1, 0x1234
    csrw mscratch, a1
    csrrw a0, mscratch, zero
    CHECK 3, a0, 0x1234
    csrrsi a0, mscratch, 5
    CHECK 4, a0, 0
    csrrci a0, mscratch, 1
    CHECK 5, a0, 5
    csrr a0, mscratch
    CHECK 6, a0, 4
    li a1, 0xf0
    csrs mscratch, a1
    li a1, 0x14
    csrc mscratch, a1
    csrr a0, mscratch
    CHECK 7, a0, 0xe0

    csrr a0, misa
    srli a0, a0, 30
    CHECK 8, a0, 1
    csrr a0, mhartid
    CHECK 9, a0, 0

    # Counters advance.
    csrr a1, minstret
    nop
    nop
    csrr a2, minstret
    sub a0, a2, a1
    CHECK 10, a0, 3
    # A write to minstret sets what the next instruction reads: the writing instruction does not
    # count itself. Writing all ones to both halves, one more instruction wraps the 64-bit
    # counter to 0.
    csrwi minstret, 5
    csrr a0, minstret
    CHECK 25, a0, 5
    li a1, -1
    csrw minstret, a1
    csrw minstreth, a1
    nop
    csrr a0, minstret
    csrr a2, minstreth
    CHECK 26, a0, 0
    CHECK 27, a2, 0
    rdcycle a1
    rdcycle a2
    li gp, 11
    bgeu a1, a2, fail

    # fcsr = frm << 5 | fflags
    csrwi fcsr, 0
    csrwi frm, 3
    csrwi fflags, 0x11
    csrr a0, fcsr
    CHECK 12, a0, 0x71

    # Traps: the handler records mcause and mtval in s2/s3 and returns past the instruction.
    li s4, 0
    ecall
    CHECK 13, s2, 11
    CHECK 14, s4, 1
    ebreak
    CHECK 15, s2, 3
    .half 0x0000
    CHECK 16, s2, 2
    CHECK 17, s3, 0
    csrr a0, 0x7c0
    CHECK 18, s2, 2
    CHECK 19, s3, 0x7c002573
    csrw mhartid, a0
    CHECK 20, s2, 2
    # mret restores MIE from MPIE
    li a0, 0x80
    csrs mstatus, a0
    la a0, 8f
    csrw mepc, a0
    mret
    j fail
8:  csrr a0, mstatus
    andi a0, a0, 8
    CHECK 21, a0, 8
    csrci mstatus, 8
    # A jump to unmapped memory: instruction access fault with mtval = mepc = the target; the
    # handler resumes at s5 for that cause.
    la s5, 10f
    li t0, 0x20000000
    jalr ra, 0(t0)
    j fail
10: CHECK 22, s2, 1
    CHECK 23, s3, 0x20000000
    CHECK 24, s6, 0x20000000
    RVTEST_PASS

    .align 2
handler:
    csrr s2, mcause
    csrr s3, mtval
    csrr s6, mepc
    addi s4, s4, 1
    li t0, 1
    bne s2, t0, 11f
    csrr t0, mepc
    mv t0, s5
    csrw mepc, t0
    j 12f
11: csrr t0, mepc
    # Step over the trapping instruction: 2 or 4 bytes.
    lhu t1, 0(t0)
    andi t1, t1, 3
    li t2, 3
    addi t0, t0, 2
    bne t1, t2, 9f
    addi t0, t0, 2
9:  csrw mepc, t0
12: mret
RVTEST_CODE_END
RVTEST_DATA_BEGIN
