# mstatus.FS = Off: every instruction that touches the float state (F and Zfh arithmetic, moves
# and conversions, float loads and stores, the fflags/frm/fcsr CSRs) is an illegal instruction,
# with mepc at the instruction and mtval holding its word; it has no effect (no register, memory
# or flag written) and leaves FS Off. Integer code and other CSRs still work, and once FS is on
# again the same instructions run. The handler counts traps in s4 and steps over the instruction.
RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    li s4, 0
    li s5, 0

    # Known float state first: fa0 = 1.0, fa1 = 2.0, fflags = 0.
    li a0, 0x3f800000
    fmv.w.x fa0, a0
    li a0, 0x40000000
    fmv.w.x fa1, a0
    csrwi fflags, 0

    # FS = Off.
    li t0, 0x6000
    csrc mstatus, t0
    csrr a0, mstatus
    and a0, a0, t0
    CHECK 2, a0, 0

    li gp, 3
    fadd.s fa2, fa0, fa1
    CHECK 4, s4, 1
    CHECK 5, s2, 2
    la a1, 1f
    li gp, 6
    flw fa0, 0(a1)
1:  CHECK 7, s4, 2
    la a1, slot
    li gp, 8
    fsw fa1, 0(a1)
    CHECK 9, s4, 3
    lw a2, 0(a1)
    CHECK 10, a2, 0x12345678
    li gp, 11
    fmv.x.w a3, fa0
    CHECK 12, s4, 4
    li gp, 13
    fmv.w.x fa0, zero
    CHECK 14, s4, 5
    li gp, 15
    fcvt.s.w fa0, a0
    CHECK 16, s4, 6
    li gp, 17
    fmv.h.x fa0, zero
    CHECK 18, s4, 7
    li gp, 19
    flh fa0, 0(a1)
    CHECK 20, s4, 8
    li gp, 21
    fsh fa1, 0(a1)
    CHECK 22, s4, 9
    li gp, 23
    fsqrt.h fa0, fa1
    CHECK 24, s4, 10
    # The float CSRs, read or written.
    li a3, 0x55
    li gp, 25
    csrr a3, fflags
    CHECK 26, s4, 11
    CHECK 27, a3, 0x55
    li gp, 28
    csrwi frm, 1
    CHECK 29, s4, 12
    li gp, 30
    csrs fcsr, a3
    CHECK 31, s4, 13
    # Every trap was an illegal instruction whose mtval the handler matched to the word at mepc.
    CHECK 32, s5, 0
    # Other CSRs and integer code are unaffected; FS is still Off (nothing dirtied it).
    csrw mscratch, a3
    csrr a4, mscratch
    CHECK 33, a4, 0x55
    csrr a0, mstatus
    li t0, 0x80006000
    and a0, a0, t0
    CHECK 34, a0, 0
    CHECK 35, s4, 13

    # FS = Initial: the same instructions run, with the float state as it was left.
    li t0, 0x2000
    csrs mstatus, t0
    fadd.s fa2, fa0, fa1
    fmv.x.w a0, fa2
    CHECK 36, a0, 0x40400000
    csrr a0, fcsr
    CHECK 37, a0, 0
    la a1, slot
    fsw fa1, 0(a1)
    lw a2, 0(a1)
    CHECK 38, a2, 0x40000000
    CHECK 39, s4, 13
    RVTEST_PASS

    .align 2
# Counts traps in s4 and keeps mcause in s2; s5 counts traps that were not an illegal instruction
# with mtval = the trapping word. Resumes after the instruction (2 or 4 bytes).
handler:
    csrr s2, mcause
    addi s4, s4, 1
    csrr t0, mepc
    lhu t1, 0(t0)
    andi t2, t1, 3
    li t3, 3
    addi t0, t0, 2
    bne t2, t3, 1f
    lhu t2, 0(t0)
    slli t2, t2, 16
    or t1, t1, t2
    addi t0, t0, 2
1:  csrr t2, mtval
    bne t1, t2, 2f
    li t2, 2
    beq s2, t2, 3f
2:  addi s5, s5, 1
3:  csrw mepc, t0
    mret
RVTEST_CODE_END
RVTEST_DATA_BEGIN
    .align 2
slot: .word 0x12345678
