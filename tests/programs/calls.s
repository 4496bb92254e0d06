# Calls, a tail call, a trap and returns without a call, for the profile by function
# (tests/flame.rs): the shadow call stack must see main;f;g (nested calls), main;g (t's tail
# call replaces t), main;handler (ecall traps, mret returns), main (entered by a `ret` that
# finds no frame: _start loads ra and returns into it) and done (main's `ret`, also without a
# call). Single core; the test reads the stacks and their cycles, not results.
RVTEST_CODE_BEGIN
    la t0, handler
    csrw mtvec, t0
    la ra, main
    ret

    .globl main
    .type main, @function
main:
    la s0, done
    call f
    call t
    ecall
    mv ra, s0
    ret
    .size main, .-main

    .globl f
    .type f, @function
f:
    mv s1, ra
    call g
    mv ra, s1
    ret
    .size f, .-f

    .globl g
    .type g, @function
g:
    addi a0, a0, 1
    ret
    .size g, .-g

    .globl t
    .type t, @function
t:
    addi a0, a0, 2
    tail g
    .size t, .-t

    .globl handler
    .type handler, @function
    .balign 4
handler:
    csrr t0, mepc
    addi t0, t0, 4
    csrw mepc, t0
    mret
    .size handler, .-handler

    .globl done
    .type done, @function
done:
    RVTEST_PASS
    .size done, .-done
RVTEST_CODE_END
RVTEST_DATA_BEGIN
