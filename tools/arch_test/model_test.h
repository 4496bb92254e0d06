/* mclsim's model header for the RISC-V architectural tests (riscv-arch-test / RISCOF).
 *
 * Written for this project. A test includes it before arch_test.h; it says how a test starts,
 * how it stops, and where its signature lies:
 *   - RVMODEL_BOOT: nothing to do (the cores start in M-mode at the entry point, no MMU).
 *   - RVMODEL_HALT: store 1 to the HTIF word `tohost` (mclsim ends the run there) and spin; the
 *     global label `rvmodel_halt` marks it, so another platform (QEMU through its gdb stub, see
 *     tools/arch_test.sh) can stop the same ELF at the same place.
 *   - RVMODEL_DATA_BEGIN/END: the signature runs from `begin_signature` to `end_signature`, both
 *     16-byte aligned (the reference signatures are padded the same way), and DATA_END also places
 *     `tohost`/`fromhost` in their own section.
 *   - The I/O and interrupt macros are empty: the tests print nothing and mclsim's arch-test runs
 *     raise no interrupts.
 */
#ifndef MCLSIM_MODEL_TEST_H
#define MCLSIM_MODEL_TEST_H

#define RVMODEL_BOOT

#define RVMODEL_HALT                    \
  .global rvmodel_halt;                 \
rvmodel_halt:                           \
  li t0, 1;                             \
  la t1, tohost;                        \
  sw t0, 0(t1);                         \
1:                                      \
  j 1b;

#define RVMODEL_DATA_BEGIN              \
  .align 4;                             \
  .global begin_signature;              \
begin_signature:

#define RVMODEL_DATA_END                \
  .align 4;                             \
  .global end_signature;                \
end_signature:                          \
  .pushsection .tohost, "aw", @progbits; \
  .align 6;                             \
  .global tohost;                       \
tohost: .word 0, 0;                     \
  .align 6;                             \
  .global fromhost;                     \
fromhost: .word 0, 0;                   \
  .popsection;

#define RVMODEL_IO_INIT
#define RVMODEL_IO_WRITE_STR(_R, _STR)
#define RVMODEL_IO_CHECK()
#define RVMODEL_IO_ASSERT_GPR_EQ(_S, _R, _I)
#define RVMODEL_IO_ASSERT_SFPR_EQ(_F, _R, _I)
#define RVMODEL_IO_ASSERT_DFPR_EQ(_D, _R, _I)

#define RVMODEL_SET_MSW_INT
#define RVMODEL_CLEAR_MSW_INT
#define RVMODEL_CLEAR_MTIMER_INT
#define RVMODEL_CLEAR_MEXT_INT
#define RVMODEL_SET_SSW_INT
#define RVMODEL_CLEAR_SSW_INT
#define RVMODEL_CLEAR_STIMER_INT
#define RVMODEL_CLEAR_SEXT_INT
#define RVMODEL_SET_VSW_INT
#define RVMODEL_CLEAR_VSW_INT
#define RVMODEL_CLEAR_VTIMER_INT
#define RVMODEL_CLEAR_VEXT_INT

#endif
