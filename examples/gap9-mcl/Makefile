# gap9-mcl, GAP SDK style: `make all run platform=mclsim` (here) or `make all run platform=board`
# (with the GAP SDK set up: see README.md).
#
#   platform=mclsim   build with sdk/bin/mclsim-cc, link the kernels' C ABI built for
#                     riscv32imafc-unknown-none-elf, run on mclsim's emulated 9-core cluster;
#                     ISA=gap9: everything built for GAP9's ABI (riscv32imc + Zfinx/Zhinx, ilp32,
#                     floats in the integer registers: mclsim-cc --isa gap9, clang), run with
#                     `mclsim run --isa gap9`
#   platform=board    the GAP SDK's own rules (pmsis_rules.mk): gvsoc or a GAP9 board
#
# Variables: VARIANT (fp32, fp32qm or fp16qm; default fp32), ISA (corev or gap9; default
# corev), CAPI_LIB (the static library to link), MCLSIM (an mclsim binary to run instead of
# `cargo run --release`), CORES (cores of `mclsim run`: 9 = 8 workers + the cluster controller),
# BUILDDIR, CARGO.

APP = gap9-mcl
APP_SRCS = main.c
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
# -ffp-contract=off: no fused multiply-add in the C code (the float results must not depend on
# the compiler; the kernels' own arithmetic is in the Rust library).
APP_CFLAGS += -O3 -g -Wall -Wextra -Werror -ffp-contract=off -I$(ROOT)/capi/include
VARIANT ?= fp32
ifeq ($(filter $(VARIANT),fp32 fp32qm fp16qm),)
$(error VARIANT must be fp32, fp32qm or fp16qm, not $(VARIANT))
endif
APP_CFLAGS += -DVARIANT_$(VARIANT)

platform ?= mclsim

# The kernels' library for GAP9's ABI: riscv32imc with single and half floats in the integer
# registers (ABI ilp32, as the GAP SDK compiles), and the kernels' asm blocks in their Zfinx
# form (cfg mclsim_zfinx); the same flags as the gap9 firmware (firmware/.cargo/config.toml).
GAP9_TARGET = riscv32imc-unknown-none-elf
GAP9_CARGO_CONFIG = --config 'target.$(GAP9_TARGET).rustflags=["-C", "target-feature=+zfinx,+zhinx", "--cfg", "mclsim_zfinx"]'

ifeq ($(platform),mclsim)

CARGO ?= cargo
ISA ?= corev
ifeq ($(ISA),corev)
TARGET = riscv32imafc-unknown-none-elf
CARGO_CONFIG =
BUILDDIR ?= build
else ifeq ($(ISA),gap9)
TARGET = $(GAP9_TARGET)
CARGO_CONFIG = $(GAP9_CARGO_CONFIG)
BUILDDIR ?= build/gap9
else
$(error ISA must be corev or gap9, not $(ISA))
endif
CAPI_LIB ?= $(ROOT)/target/$(TARGET)/release/libmclsim_kernels_capi.a
# mclsim: `cargo run --release` (built or rebuilt as needed), or the binary MCLSIM names.
ifdef MCLSIM
RUN_MCLSIM = $(MCLSIM)
else
RUN_MCLSIM = cd $(ROOT) && $(CARGO) run --release -q --bin mclsim --
endif
CORES ?= 9
ELF = $(BUILDDIR)/$(APP).elf

all: $(ELF)

# Cargo decides whether the library is up to date: always ask it (a no-op when it is).
capi:
	cd $(ROOT) && $(CARGO) build --release -p mclsim-kernels-capi --target $(TARGET) $(CARGO_CONFIG)

$(CAPI_LIB): capi

$(ELF): $(APP_SRCS) scenario.h $(ROOT)/capi/include/mclsim_kernels.h $(ROOT)/capi/include/mclsim_robust.h $(CAPI_LIB)
	mkdir -p $(BUILDDIR)
	$(ROOT)/sdk/bin/mclsim-cc --isa $(ISA) $(APP_CFLAGS) $(APP_SRCS) $(CAPI_LIB) -o $@

run: $(ELF)
	$(RUN_MCLSIM) run $(abspath $(ELF)) --cores $(CORES) --isa $(ISA)

clean:
	rm -rf $(BUILDDIR)

.PHONY: all capi run clean

else

# platform=board (or gvsoc, or any other platform of the GAP SDK's rules).

# The GAP SDK's build (gap_sdk with `source configs/gap9_evk_audio.sh`, or any GAP9 config):
# its rules compile APP_SRCS with the GAP9 toolchain and link APP_LDFLAGS. The kernels' library
# is the GAP9 build (ilp32, floats in the integer registers: `make capi-gap9`), not the ilp32f
# of riscv32imafc-unknown-none-elf: see README.md. Not runnable on this machine.
CARGO ?= cargo
CAPI_LIB ?= $(ROOT)/target/$(GAP9_TARGET)/release/libmclsim_kernels_capi.a
APP_LDFLAGS += $(CAPI_LIB)

.PHONY: capi-gap9

capi-gap9:
	cd $(ROOT) && $(CARGO) build --release -p mclsim-kernels-capi --target $(GAP9_TARGET) $(GAP9_CARGO_CONFIG)
PMSIS_OS ?= freertos
io ?= uart

ifndef RULES_DIR
$(error RULES_DIR is not set: set up the GAP SDK first (source configs/gap9_evk_audio.sh or your board's configuration), see README.md)
endif
include $(RULES_DIR)/pmsis_rules.mk

endif
