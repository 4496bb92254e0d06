# Compute-heavy program for the emulator speed benchmark: a loop nest mixing integer arithmetic,
# multiplies, loads and stores, float multiply/add/fma and branches (values stay normal floats).
#
# Assembly-time options (define the symbol before this file, e.g. `.set OUTER, 400000`):
#   OUTER     outer iterations (default 40000); each runs the 13-instruction inner loop 16 times.
#   INT_ONLY  integer-only variant: the four float instructions of the loop become integer ones
#             (flw -> lw, fmul.s -> mul, fmadd.s -> add) so the loop keeps its length and shape.
#   CODE_PAGE_DATA  leave the data on the code's 4 KiB page (as the program was first written): the
#             loop's stores then take the emulators' self-modifying-code checks (mclsim's
#             `attend`, QEMU's not-dirty write path), which real programs do not exercise.
# tools/compare_qemu.sh uses them to time the same loop on mclsim and on QEMU.
.ifndef OUTER
.set OUTER, 40000
.endif
RVTEST_CODE_BEGIN
    li s0, OUTER
    la s1, ints
    la s2, floats
.ifdef INT_ONLY
    li a7, 3
    li a6, 0
.else
    la t0, half
    flw fa2, 0(t0)
    fmv.w.x fa0, zero
.endif
    li a2, 0
    li a3, 0
outer:
    li t0, 16
    mv t1, s1
    mv t2, s2
inner:
    lw a0, 0(t1)
    mul a1, a0, a0
    add a2, a2, a1
    xor a3, a3, a0
    srli a4, a1, 3
    sw a4, 64(t1)
.ifdef INT_ONLY
    lw a5, 0(t2)
    mul a6, a6, a7
    add a6, a6, a5
.else
    flw fa1, 0(t2)
    fmul.s fa0, fa0, fa2
    fmadd.s fa0, fa1, fa1, fa0
.endif
    addi t1, t1, 4
    addi t2, t2, 4
    addi t0, t0, -1
    bnez t0, inner
    addi s0, s0, -1
    bnez s0, outer
loop_end:
.ifdef INT_ONLY
    sw a6, 0(s2)
.else
    fsw fa0, 0(s2)
.endif
    RVTEST_PASS
RVTEST_CODE_END
RVTEST_DATA_BEGIN
.ifndef CODE_PAGE_DATA
    .space 4096
.endif
    .align 4
half: .float 0.5
ints: .word 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16
    .space 64
floats: .float 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2
