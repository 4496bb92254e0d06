# Counter CSRs as a program sees them (emulator/src/csr.rs), the same in functional and timing
# mode: a write sets what the next instruction reads and the counter counts on from there (the
# writing instruction does not count itself in minstret), a half written keeps the other half,
# mcountinhibit freezes a counter and clearing it resumes from the frozen value, and the
# implemented mhpmcounters are writable. The emulator's own instruction and cycle counts, which
# `mclsim run` reports, are not affected: tests/isa_programs.rs checks them against a trace of
# the same run.
RVTEST_CODE_BEGIN
    # A few thousand cycles first: an absolute cycle count is far above the bound below.
    li t0, 1000
1:  addi t0, t0, -1
    bnez t0, 1b

    # mcycle written to 0 counts from 0: a few instructions later it reads more than 0 and less
    # than 64, in timing mode too, where the emulator's cycle count is the core's clock.
    csrw mcycle, zero
    csrw mcycleh, zero
    nop
    nop
    csrr a0, mcycle
    csrr a1, mcycleh
    rdcycle a2
    CHECK 2, a1, 0
    li gp, 3
    beqz a0, fail
    li t0, 64
    bgeu a0, t0, fail
    # The user alias reads the same counter, a little later.
    li gp, 4
    bltu a2, a0, fail
    bgeu a2, t0, fail

    # minstret: the instruction after a write reads the value written; minstreth written, the
    # low half goes on from where it was; instret (the user alias) reads the same.
    li t0, 0x12345678
    csrwi minstret, 3
    csrr a0, minstret
    csrr a1, minstret
    csrw minstreth, t0
    csrr a2, minstreth
    csrr a3, minstret
    rdinstreth a4
    CHECK 5, a0, 3
    CHECK 6, a1, 4
    CHECK 7, a2, 0x12345678
    CHECK 8, a3, 6
    CHECK 9, a4, 0x12345678

    # mcountinhibit.IR freezes minstret at its value after the writing instruction; cleared,
    # minstret counts again from the instruction after the clearing one.
    csrwi mcountinhibit, 4
    csrr a0, minstret
    nop
    nop
    nop
    csrr a1, minstret
    csrr a5, mcountinhibit
    csrwi mcountinhibit, 0
    csrr a2, minstret
    csrr a3, minstret
    CHECK_REG 10, a1, a0
    CHECK_REG 11, a2, a0
    addi a0, a0, 1
    CHECK_REG 12, a3, a0
    CHECK 13, a5, 4

    # mcountinhibit.CY freezes mcycle; cleared, mcycle counts on from the frozen value.
    csrwi mcountinhibit, 1
    csrr a0, mcycle
    li t0, 100
1:  addi t0, t0, -1
    bnez t0, 1b
    csrr a1, mcycle
    csrwi mcountinhibit, 0
    nop
    csrr a2, mcycle
    CHECK_REG 14, a1, a0
    li gp, 15
    bgeu a1, a2, fail
    sub a2, a2, a1
    li t0, 64
    bgeu a2, t0, fail

    # mhpmcounter6 (loads) written to 100: two loads later it reads 100 in functional mode (no
    # events counted) and 102 in timing mode; hpmcounter6 reads the same.
    la a4, words
    li t0, 100
    csrw mhpmcounter6, t0
    lw t1, 0(a4)
    lw t2, 4(a4)
    csrr a0, mhpmcounter6
    csrr a1, hpmcounter6
    csrr a2, mhpmcounter6h
    li gp, 16
    li t0, 100
    bltu a0, t0, fail
    li t0, 103
    bgeu a0, t0, fail
    CHECK_REG 17, a1, a0
    CHECK 18, a2, 0
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
words: .word 1, 2
